// The step response (issue 27 §3) on a small box: every target continues the final states of
// its own start files (not of another target), its ensemble is written, a rerun finds it
// finished, two ranks write what one process writes, and bad plans are refused before
// anything runs.
#include <fmt/core.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <mutex>

#include "ensemble/step_response.hpp"
#include "io/h5_file.hpp"
#include "sim/bed_preparation.hpp"
#include "sim/run.hpp"
#include "continuation_box.hpp"
#include "thread_ranks.hpp"

using namespace saltation;

namespace {
sim::SimulationConfig small_config() { return testing_support::continuation_config(); }
sim::Provenance provenance_of(const sim::SimulationConfig& c) { return testing_support::continuation_provenance(c); }

// Two "saturated" samples at each of 0.4 and 0.6 m/s; targets 0.6 (from 0.4) and 0.8 (from 0.6).
struct Fixture {
  sim::SimulationConfig config = small_config();
  sim::PreparedBed bed = sim::prepare_bed(config);
  std::filesystem::path dir = testing_support::fresh_test_folder("saltation_test_step_");
  ensemble::StepResponsePlan plan;
  Fixture() {
    plan.targets.folder = dir;
    plan.targets.samples = 2;
    std::uint64_t sample = 0;
    for (const double from : {0.4, 0.6}) {
      std::vector<std::filesystem::path> files;
      for (int k = 0; k < 2; ++k) {
        auto c = config;
        c.wind.shear_velocity = from;
        c.run.sample = sample++;
        sim::RunOptions o;
        o.output = dir / fmt::format("start_{}_{}.h5", from, k);
        o.provenance = provenance_of(c);
        EXPECT_EQ(sim::run_sample(c, bed, o), sim::RunOutcome::Completed);
        files.push_back(o.output);
      }
      auto c = config;
      c.wind.shear_velocity = from + 0.2;
      plan.targets.points.push_back({ensemble::step_label(from + 0.2), c, 20 + plan.targets.points.size(), {}});
      plan.from_shear_velocities.push_back(from);
      plan.start_files.push_back(files);
    }
  }
  ~Fixture() { std::filesystem::remove_all(dir); }
};

ensemble::JobsOptions threads(int n) {
  ensemble::JobsOptions o;
  o.threads = n;
  return o;
}

Eigen::MatrixXd first_snapshot(const std::filesystem::path& file, const char* what) {
  const auto f = io::H5File::open_read(file);
  return f.read_matrix("/snapshots/" + f.list("/snapshots").front() + "/" + what);
}

std::vector<Eigen::MatrixXd> final_positions(const ensemble::StepResponsePlan& plan) {
  std::vector<Eigen::MatrixXd> out;
  for (const auto& p : plan.targets.points)
    for (const auto& f : ensemble::sample_files(plan.targets, p))
      out.push_back(io::H5File::open_read(f).read_matrix("/final_state/position"));
  return out;
}
}  // namespace

TEST(StepResponse, EachTargetContinuesItsOwnStartStatesAtItsOwnWind) {
  Fixture fx;
  ensemble::SingleProcess alone;
  const auto r = ensemble::run_step_response(fx.plan, fx.bed, threads(2), provenance_of, alone);
  ASSERT_TRUE(r.errors.empty()) << r.errors.front();
  EXPECT_EQ(r.completed, 4u);
  for (std::size_t j = 0; j < 2; ++j) {
    const auto& point = fx.plan.targets.points[j];
    EXPECT_EQ(point.label, j == 0 ? "step_ustar_0.60" : "step_ustar_0.80");
    EXPECT_TRUE(std::filesystem::exists(ensemble::ensemble_file(fx.plan.targets, point)));
    const auto files = ensemble::sample_files(fx.plan.targets, point);
    for (std::size_t k = 0; k < 2; ++k) {
      const auto parent = io::H5File::open_read(fx.plan.start_files[j][k]);
      EXPECT_EQ(first_snapshot(files[k], "position"), parent.read_matrix("/final_state/position"))
          << "target " << j << " sample " << k;
      EXPECT_EQ(first_snapshot(files[k], "velocity"), parent.read_matrix("/final_state/velocity"));
      // It runs at the target's wind, with its own run.sample (stream block 20 + j).
      const auto child = io::H5File::open_read(files[k]);
      const std::string toml = child.read_string("/provenance/config");
      EXPECT_EQ(toml, provenance_of(point.config).config_toml);
    }
  }
  // A rerun finds everything finished.
  const auto again = ensemble::run_step_response(fx.plan, fx.bed, threads(2), provenance_of, alone);
  EXPECT_EQ(again.completed, 0u);
  EXPECT_EQ(again.skipped, 4u);
}

TEST(StepResponse, TwoRanksWriteWhatOneProcessWrites) {
  Fixture fx;
  ensemble::SingleProcess alone;
  ASSERT_TRUE(ensemble::run_step_response(fx.plan, fx.bed, threads(1), provenance_of, alone).errors.empty());
  const auto expected = final_positions(fx.plan);
  for (const auto& p : fx.plan.targets.points) {
    for (const auto& f : ensemble::sample_files(fx.plan.targets, p)) std::filesystem::remove(f);
    std::filesystem::remove(ensemble::ensemble_file(fx.plan.targets, p));
  }
  ensemble::fake::ThreadRanks world(2);
  std::mutex m;
  std::vector<ensemble::JobsResult> results(2);
  world.run([&](ensemble::Communicator& comm) {
    auto r = ensemble::run_step_response(fx.plan, fx.bed, threads(1), provenance_of, comm);
    std::lock_guard lock(m);
    results[static_cast<std::size_t>(comm.rank())] = std::move(r);
  });
  for (const auto& r : results) {
    ASSERT_TRUE(r.errors.empty()) << r.errors.front();
    EXPECT_EQ(r.completed, 4u);  // the totals over both ranks, on each
  }
  EXPECT_EQ(final_positions(fx.plan), expected);  // bit for bit
  for (const auto& p : fx.plan.targets.points)
    EXPECT_TRUE(std::filesystem::exists(ensemble::ensemble_file(fx.plan.targets, p)));
}

TEST(StepResponse, BadPlansAreRefusedBeforeAnythingRuns) {
  Fixture fx;
  ensemble::SingleProcess alone;
  auto plan = fx.plan;
  plan.from_shear_velocities[1] = 0.9;  // above its target: a step down
  ASSERT_FALSE(plan.validate().empty());
  EXPECT_NE(plan.validate().front().find("not below it"), std::string::npos) << plan.validate().front();
  EXPECT_THROW((void)ensemble::run_step_response(plan, fx.bed, threads(1), provenance_of, alone), std::invalid_argument);
  plan = fx.plan;
  plan.start_files[0].pop_back();  // one start file for two samples
  EXPECT_FALSE(plan.validate().empty());
  plan = fx.plan;
  plan.start_files[1][0] = fx.dir / "missing.h5";
  try {
    (void)ensemble::run_step_response(plan, fx.bed, threads(1), provenance_of, alone);
    ADD_FAILURE() << "a missing start state was not refused";
  } catch (const ensemble::CollectiveError& e) {
    EXPECT_NE(std::string(e.what()).find("missing.h5"), std::string::npos) << e.what();
  }
  for (const auto& p : plan.targets.points)  // nothing ran: not even the targets with their start states
    EXPECT_FALSE(std::filesystem::exists(ensemble::sample_files(plan.targets, p)[0]));
  // A sample of another configuration in the folder is refused by name, having run nothing.
  const auto f = ensemble::sample_files(fx.plan.targets, fx.plan.targets.points[0])[0];
  std::filesystem::create_directories(f.parent_path());
  std::filesystem::copy_file(fx.plan.start_files[0][0], f);  // made at 0.4 m/s, not 0.6
  EXPECT_THROW((void)ensemble::run_step_response(fx.plan, fx.bed, threads(1), provenance_of, alone),
               ensemble::CollectiveError);
  EXPECT_FALSE(std::filesystem::exists(ensemble::sample_files(fx.plan.targets, fx.plan.targets.points[1])[0]));
}
