// A run that continues from an earlier run's final state (the threshold's descent, issue 13):
// it starts exactly where the earlier run ended, launches nothing, and resumes bit-identically.
#include <gtest/gtest.h>

#include <atomic>
#include <filesystem>
#include <vector>

#include "io/h5_file.hpp"
#include "sim/bed_preparation.hpp"
#include "sim/run.hpp"
#include "../small_box.hpp"
#include "small_run.hpp"

using namespace saltation;

namespace {
// The tests' small box (tests/unit/small_box.hpp).
sim::SimulationConfig small_config() {
  return testing_support::small_box_config();
}

sim::RunOptions options_for(const std::filesystem::path& output, const std::string& tag) {
  sim::RunOptions o;
  o.output = output;
  o.provenance.config_toml = "test config " + tag;
  return o;
}

std::filesystem::path temp_dir() {
  auto d = std::filesystem::temp_directory_path() /
           ("saltation_test_run_from_state_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
            "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

struct Fixture {
  sim::SimulationConfig config = small_config();
  sim::PreparedBed bed = sim::prepare_bed(config);
  std::filesystem::path dir = temp_dir();
  std::filesystem::path parent = dir / "parent.h5";
  Fixture() { EXPECT_EQ(sim::run_sample(config, bed, options_for(parent, "parent")), sim::RunOutcome::Completed); }
  ~Fixture() { std::filesystem::remove_all(dir); }
};
}  // namespace

TEST(RunFromState, StartsExactlyWhereTheEarlierRunEndedAndLaunchesNothing) {
  Fixture fx;
  const core::ParticleState start = sim::load_final_state(fx.parent);
  ASSERT_EQ(start.size(), 63u);  // 60 bed grains + 3 launched, no more
  auto c = fx.config;
  c.wind.shear_velocity = 0.5;  // a lower wind, as in the descent
  c.time.snapshot_interval = 0.01;
  const auto child = fx.dir / "child.h5";
  ASSERT_EQ(sim::run_from_state(c, start, options_for(child, "child")), sim::RunOutcome::Completed);
  const auto p = io::H5File::open_read(fx.parent);
  const auto f = io::H5File::open_read(child);
  const auto snaps = f.list("/snapshots");
  ASSERT_FALSE(snaps.empty());
  EXPECT_EQ(f.attribute_double("/snapshots/" + snaps.front(), "time"), 0.0);  // time restarts
  // The first snapshot is the parent's final state, bit for bit.
  EXPECT_EQ(f.read_matrix("/snapshots/" + snaps.front() + "/position"), p.read_matrix("/final_state/position"));
  EXPECT_EQ(f.read_matrix("/snapshots/" + snaps.front() + "/velocity"), p.read_matrix("/final_state/velocity"));
  EXPECT_EQ(f.read_vector("/final_state/radius").size(), 63u);
  // The parent's transported grains are aloft at the start: nothing was launched, yet the
  // first sample counts grains above the bed.
  EXPECT_GE(f.read_vector("/timeseries/grains_above_bed").front(), 1.0);
}

TEST(RunFromState, ResumedContinuationIsBitIdenticalToAnUninterruptedOne) {
  Fixture fx;
  const core::ParticleState start = sim::load_final_state(fx.parent);
  auto c = fx.config;
  c.wind.shear_velocity = 0.5;
  const auto whole = options_for(fx.dir / "whole.h5", "child");
  ASSERT_EQ(sim::run_from_state(c, start, whole), sim::RunOutcome::Completed);
  static std::atomic<bool> stop{true};
  auto part = options_for(fx.dir / "part.h5", "child");
  part.stop_requested = &stop;
  ASSERT_EQ(sim::run_from_state(c, start, part), sim::RunOutcome::Interrupted);
  ASSERT_TRUE(std::filesystem::exists(sim::checkpoint_path(part)));
  const double checkpoint_time = test::checkpoint_time(sim::checkpoint_path(part));
  part.stop_requested = nullptr;
  part.resume = true;
  ASSERT_EQ(sim::run_from_state(c, start, part), sim::RunOutcome::Completed);
  // From the checkpoint (a continuation restarted at t = 0 would write the same bytes), and
  // every dataset as the uninterrupted one's.
  EXPECT_EQ(test::resumed_from(part.output), std::vector<double>{checkpoint_time});
  EXPECT_GT(checkpoint_time, 0.0);
  EXPECT_TRUE(test::differing_datasets(part.output, whole.output).empty());
}

TEST(RunFromState, ABedFileIsNotARunOutputAndAnEmptyStateIsRefused) {
  Fixture fx;
  const auto bed_file = fx.dir / "bed.h5";
  sim::save_bed(bed_file, fx.bed, {});
  EXPECT_THROW((void)sim::load_final_state(bed_file), std::runtime_error);
  EXPECT_THROW((void)sim::run_from_state(fx.config, core::ParticleState{}, options_for(fx.dir / "x.h5", "x")),
               std::invalid_argument);
}
