// The threshold's descent (issue 13) on a small box: each step continues the previous
// step's final states, the ensemble of each step is written, the callback's "no transport
// left" ends the descent, and a rerun finds everything done.
#include <gtest/gtest.h>

#include <atomic>
#include <filesystem>
#include <mutex>

#include "ensemble/descent.hpp"
#include "io/h5_file.hpp"
#include "sim/bed_preparation.hpp"
#include "sim/run.hpp"
#include "continuation_box.hpp"
#include "thread_ranks.hpp"

using namespace saltation;

namespace {
sim::SimulationConfig small_config() { return testing_support::continuation_config(); }
sim::Provenance provenance_of(const sim::SimulationConfig& c) { return testing_support::continuation_provenance(c); }

struct Fixture {
  sim::SimulationConfig config = small_config();
  sim::PreparedBed bed = sim::prepare_bed(config);
  std::filesystem::path dir = testing_support::fresh_test_folder("saltation_test_descent_");
  ensemble::DescentPlan plan;
  Fixture() {
    plan.folder = dir;
    for (int k = 0; k < 2; ++k) {  // two "saturated" samples at 0.8 m/s
      auto c = config;
      c.run.sample = static_cast<std::uint64_t>(k);
      sim::RunOptions o;
      o.output = dir / ("start_" + std::to_string(k) + ".h5");
      o.provenance = provenance_of(c);
      EXPECT_EQ(sim::run_sample(c, bed, o), sim::RunOutcome::Completed);
      plan.start_files.push_back(o.output);
    }
    for (double u : {0.6, 0.4}) {
      auto c = config;
      c.wind.shear_velocity = u;
      plan.steps.push_back(c);
    }
    plan.stream_block = 10;
  }
  ~Fixture() { std::filesystem::remove_all(dir); }
};

ensemble::JobsOptions two_threads() {
  ensemble::JobsOptions o;
  o.threads = 2;
  return o;
}
}  // namespace

TEST(Descent, EachStepContinuesThePreviousStepsFinalStates) {
  Fixture fx;
  std::vector<std::size_t> asked;
  const auto r = ensemble::run_descent(fx.plan, fx.bed, two_threads(), provenance_of,
                                       [&](std::size_t j, const auto& files) {
                                         asked.push_back(j);
                                         EXPECT_EQ(files.size(), 2u);
                                         return true;
                                       });
  ASSERT_TRUE(r.errors.empty()) << r.errors.front();
  EXPECT_EQ(r.steps_done, 2u);
  EXPECT_FALSE(r.transport_died);
  EXPECT_EQ(r.completed, 4u);
  EXPECT_EQ(asked, (std::vector<std::size_t>{0, 1}));
  for (std::size_t j = 0; j < 2; ++j) {
    const auto step = ensemble::descent_step(fx.plan, j);
    EXPECT_EQ(step.points[0].label, j == 0 ? "descent_ustar_0.60" : "descent_ustar_0.40");
    EXPECT_TRUE(std::filesystem::exists(ensemble::ensemble_file(step, step.points[0])));
    const auto files = ensemble::sample_files(step, step.points[0]);
    for (std::size_t k = 0; k < 2; ++k) {
      const auto from = j == 0 ? fx.plan.start_files[k]
                               : ensemble::sample_files(ensemble::descent_step(fx.plan, 0),
                                                        ensemble::descent_step(fx.plan, 0).points[0])[k];
      const auto parent = io::H5File::open_read(from);
      const auto child = io::H5File::open_read(files[k]);
      const auto first = child.list("/snapshots").front();
      EXPECT_EQ(child.read_matrix("/snapshots/" + first + "/position"), parent.read_matrix("/final_state/position"))
          << "step " << j << " sample " << k;
    }
  }
  // The two samples started from different states, so they differ.
  const auto files = ensemble::sample_files(ensemble::descent_step(fx.plan, 1), ensemble::descent_step(fx.plan, 1).points[0]);
  EXPECT_NE(io::H5File::open_read(files[0]).read_matrix("/final_state/position"),
            io::H5File::open_read(files[1]).read_matrix("/final_state/position"));
  // A rerun finds every step finished.
  const auto again = ensemble::run_descent(fx.plan, fx.bed, two_threads(), provenance_of,
                                           [](std::size_t, const auto&) { return true; });
  EXPECT_EQ(again.completed, 0u);
  EXPECT_EQ(again.skipped, 4u);
}

TEST(Descent, StopsAfterTheFirstStepWithNoTransportLeft) {
  Fixture fx;
  const auto r = ensemble::run_descent(fx.plan, fx.bed, two_threads(), provenance_of,
                                       [](std::size_t, const auto&) { return false; });
  EXPECT_TRUE(r.transport_died);
  EXPECT_EQ(r.steps_done, 1u);
  const auto second = ensemble::descent_step(fx.plan, 1);
  EXPECT_FALSE(std::filesystem::exists(ensemble::sample_files(second, second.points[0])[0]));
}

TEST(Descent, BadPlansAreRefusedWithTheReason) {
  Fixture fx;
  auto plan = fx.plan;
  std::swap(plan.steps[0], plan.steps[1]);  // rising u*
  EXPECT_FALSE(plan.validate().empty());
  EXPECT_THROW((void)ensemble::run_descent(plan, fx.bed, two_threads(), provenance_of,
                                           [](std::size_t, const auto&) { return true; }),
               std::invalid_argument);
  plan = fx.plan;
  plan.start_files[0] = fx.dir / "missing.h5";
  EXPECT_THROW((void)ensemble::run_descent(plan, fx.bed, two_threads(), provenance_of,
                                           [](std::size_t, const auto&) { return true; }),
               std::runtime_error);
}

namespace {
// Every step's final positions, sample by sample.
std::vector<Eigen::MatrixXd> final_positions(const ensemble::DescentPlan& plan, std::size_t steps) {
  std::vector<Eigen::MatrixXd> out;
  for (std::size_t j = 0; j < steps; ++j) {
    const auto step = ensemble::descent_step(plan, j);
    for (const auto& f : ensemble::sample_files(step, step.points[0]))
      out.push_back(io::H5File::open_read(f).read_matrix("/final_state/position"));
  }
  return out;
}
}  // namespace

TEST(Descent, TwoRanksShareTheStepsAndWriteWhatOneProcessWrites) {
  Fixture fx;
  ensemble::JobsOptions one_thread;
  one_thread.threads = 1;
  const auto alone = ensemble::run_descent(fx.plan, fx.bed, one_thread, provenance_of,
                                           [](std::size_t, const auto&) { return true; });
  ASSERT_TRUE(alone.errors.empty()) << alone.errors.front();
  const auto expected = final_positions(fx.plan, 2);
  for (std::size_t j = 0; j < 2; ++j) {  // start again from the sweep's states
    const auto step = ensemble::descent_step(fx.plan, j);
    for (const auto& f : ensemble::sample_files(step, step.points[0])) std::filesystem::remove(f);
    std::filesystem::remove(ensemble::ensemble_file(step, step.points[0]));
  }
  ensemble::fake::ThreadRanks world(2);
  std::mutex m;
  std::vector<ensemble::DescentResult> results(2);
  std::vector<std::size_t> ran(2, 0);
  std::atomic<int> asked{0};
  world.run([&](ensemble::Communicator& comm) {
    ensemble::JobsOptions o = one_thread;
    std::size_t mine = 0;
    o.progress = [&mine](const ensemble::JobsProgress& p) { mine = std::max(mine, p.finished); };
    auto r = ensemble::run_descent(fx.plan, fx.bed, o, provenance_of,
                                   [&](std::size_t, const auto&) {
                                     ++asked;
                                     return true;
                                   },
                                   comm);
    std::lock_guard lock(m);
    results[static_cast<std::size_t>(comm.rank())] = std::move(r);
    ran[static_cast<std::size_t>(comm.rank())] = mine;
  });
  for (const auto& r : results) {
    ASSERT_TRUE(r.errors.empty()) << r.errors.front();
    EXPECT_EQ(r.steps_done, 2u);
    EXPECT_EQ(r.completed, 4u);  // the totals over both ranks, on each
  }
  EXPECT_EQ(ran[0], 1u);  // each rank ran one of the two samples of the last step
  EXPECT_EQ(ran[1], 1u);
  EXPECT_EQ(asked.load(), 2);  // rank 0 alone decides, once per step
  EXPECT_EQ(final_positions(fx.plan, 2), expected);  // bit for bit
  for (std::size_t j = 0; j < 2; ++j) {
    const auto step = ensemble::descent_step(fx.plan, j);
    EXPECT_TRUE(std::filesystem::exists(ensemble::ensemble_file(step, step.points[0])));
  }
}

TEST(Descent, RankZerosVerdictStopsEveryRank) {
  Fixture fx;
  ensemble::fake::ThreadRanks world(2);
  std::mutex m;
  std::vector<ensemble::DescentResult> results(2);
  world.run([&](ensemble::Communicator& comm) {
    ensemble::JobsOptions o;
    o.threads = 1;
    // Only rank 0 is asked; a rank that asked itself and said "yes" would run on alone.
    auto r = ensemble::run_descent(fx.plan, fx.bed, o, provenance_of,
                                   [&](std::size_t, const auto&) { return comm.rank() != 0; }, comm);
    std::lock_guard lock(m);
    results[static_cast<std::size_t>(comm.rank())] = std::move(r);
  });
  for (const auto& r : results) {
    EXPECT_TRUE(r.transport_died);
    EXPECT_EQ(r.steps_done, 1u);
  }
  const auto second = ensemble::descent_step(fx.plan, 1);
  EXPECT_FALSE(std::filesystem::exists(ensemble::sample_files(second, second.points[0])[0]));
}
