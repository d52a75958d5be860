// A folder holds one configuration (issue 28): run_jobs, run_jobs_on_ranks and run_descent
// refuse, before running anything, when a finished output, a checkpoint, an ensemble file or
// its companion was made with another configuration; keys on one side only do not count.
#include <gtest/gtest.h>

#include <filesystem>
#include <fmt/core.h>
#include <fstream>

#include "ensemble/descent.hpp"
#include "ensemble/ranked_jobs.hpp"
#include "ensemble/reduction.hpp"
#include "ensemble/sweep.hpp"
#include "io/h5_file.hpp"
#include "sim/bed_preparation.hpp"
#include "sim/run.hpp"
#include "thread_ranks.hpp"
#include "../small_box.hpp"

using namespace saltation;
using namespace saltation::ensemble;

namespace {
std::filesystem::path temp_dir() {
  auto d = std::filesystem::temp_directory_path() /
           ("saltation_test_conflicts_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

// What a job's recorded configuration would say, in the TOML layout of /provenance/config.
std::string toml_of(const sim::SimulationConfig& c) {
  return fmt::format("[contact]\nrestitution = {}\n\n[run]\nsample = {}\n\n[wind]\nshear_velocity = {}\n",
                     c.contact.restitution, c.run.sample, c.wind.shear_velocity);
}

sim::Provenance provenance_of(const sim::SimulationConfig& c) {
  sim::Provenance p;
  p.config_toml = toml_of(c);
  return p;
}

sim::SimulationConfig small_config() {
  auto c = testing_support::small_box_config();
  c.time.end_time = 0.01;
  return c;
}

// One u*, three samples.
SweepPlan small_plan(const std::filesystem::path& folder) {
  SweepPlan plan;
  plan.folder = folder;
  plan.samples = 3;
  const auto c = small_config();
  plan.points.push_back({shear_label(c.wind.shear_velocity), c, 0, {}});
  return plan;
}

// A file recording `toml` as its configuration (all the checks read).
void plant(const std::filesystem::path& path, const std::string& toml) {
  std::filesystem::create_directories(path.parent_path());
  auto f = io::H5File::create(path);
  f.write_string("/provenance/config", toml);
  f.commit();
}

// The job's configuration with another restitution: what a run of another --set left.
std::string other_toml(const Job& job) {
  auto c = job.config;
  c.contact.restitution = 0.8;
  return toml_of(c);
}

std::size_t h5_files_in(const std::filesystem::path& dir) {
  std::size_t n = 0;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir)) n += e.path().extension() == ".h5";
  return n;
}
}  // namespace

TEST(OutputConflicts, RunJobsRefusesAFinishedSampleOfAnotherConfigurationBeforeRunningAnything) {
  const auto dir = temp_dir();
  const auto jobs = sweep_jobs(small_plan(dir), provenance_of);
  ASSERT_EQ(jobs.size(), 3u);
  plant(jobs[2].output, other_toml(jobs[2]));
  const auto bed = sim::prepare_bed(small_config());
  JobsOptions options;
  try {
    (void)run_jobs(jobs, bed, options);
    FAIL() << "run_jobs counted a sample of another configuration as finished";
  } catch (const ConfigurationConflict& e) {
    ASSERT_EQ(e.conflicts().size(), 1u);
    const std::string m = e.what();
    EXPECT_NE(m.find(jobs[2].output.string() + ": made with contact.restitution = 0.8 (this run: 0.65)"),
              std::string::npos) << m;
  }
  EXPECT_EQ(h5_files_in(dir), 1u) << "a sample ran although the call was refused";
  std::filesystem::remove_all(dir);
}

TEST(OutputConflicts, ACheckpointOfAnotherConfigurationIsRefusedAndAnUnreadableOneLeftToItsRun) {
  const auto dir = temp_dir();
  const auto jobs = sweep_jobs(small_plan(dir), provenance_of);
  sim::RunOptions run;
  run.output = jobs[1].output;
  const auto checkpoint = sim::checkpoint_path(run);
  plant(checkpoint, other_toml(jobs[1]));
  const auto conflicts = output_conflicts(jobs);
  ASSERT_EQ(conflicts.size(), 1u);
  EXPECT_NE(conflicts[0].find(checkpoint.string() + ": made with contact.restitution = 0.8"), std::string::npos)
      << conflicts[0];
  EXPECT_THROW((void)run_jobs(jobs, sim::prepare_bed(small_config()), JobsOptions{}), ConfigurationConflict);
  EXPECT_EQ(h5_files_in(dir), 1u);

  std::filesystem::remove(checkpoint);
  std::ofstream(checkpoint) << "not a checkpoint";  // the run fails naming it, as before
  EXPECT_TRUE(output_conflicts(jobs).empty());
  std::ofstream(jobs[0].output) << "not a run file";  // finished, and nobody else would read it
  const auto unreadable = output_conflicts(jobs);
  ASSERT_EQ(unreadable.size(), 1u);
  EXPECT_NE(unreadable[0].find(jobs[0].output.string() + ": cannot read"), std::string::npos) << unreadable[0];
  std::filesystem::remove_all(dir);
}

TEST(OutputConflicts, FilesOfThisConfigurationAreReusedAndKeysOfANewerBuildIgnored) {
  const auto dir = temp_dir();
  const auto jobs = sweep_jobs(small_plan(dir), provenance_of);
  plant(jobs[0].output, jobs[0].provenance.config_toml + "\n[recorder]\nnew_key = 1\n");
  EXPECT_TRUE(output_conflicts(jobs).empty());
  const auto r = run_jobs(jobs, sim::prepare_bed(small_config()), JobsOptions{});
  EXPECT_EQ(r.skipped, 1u);
  EXPECT_EQ(r.completed, 2u);
  EXPECT_TRUE(r.errors.empty());
  std::filesystem::remove_all(dir);
}

TEST(OutputConflicts, EveryRankRefusesTogetherHavingRunNothing) {
  const auto dir = temp_dir();
  const auto jobs = sweep_jobs(small_plan(dir), provenance_of);
  plant(jobs[0].output, other_toml(jobs[0]));
  const auto bed = sim::prepare_bed(small_config());
  std::vector<std::string> messages(2);
  fake::ThreadRanks world(2);
  world.run([&](Communicator& comm) {
    try {
      (void)run_jobs_on_ranks(jobs, bed, JobsOptions{}, comm);
    } catch (const CollectiveError& e) {
      messages[static_cast<std::size_t>(comm.rank())] = e.what();
    }
  });
  for (const auto& m : messages) EXPECT_NE(m.find(jobs[0].output.string() + ": made with"), std::string::npos) << m;
  EXPECT_EQ(messages[0], messages[1]);
  EXPECT_EQ(h5_files_in(dir), 1u);
  std::filesystem::remove_all(dir);
}

TEST(OutputConflicts, SweepConflictsListEnsembleFilesAndCompanionsOfAnotherConfiguration) {
  const auto dir = temp_dir();
  const auto plan = small_plan(dir);
  const auto& point = plan.points[0];
  const auto ensemble = ensemble_file(plan, point);
  EXPECT_TRUE(sweep_conflicts(plan, provenance_of).empty());
  plant(ensemble, provenance_of(point.config).config_toml);
  EXPECT_TRUE(sweep_conflicts(plan, provenance_of).empty());
  auto other = point.config;
  other.contact.restitution = 0.8;
  plant(samples_file(ensemble), toml_of(other));
  const auto c = sweep_conflicts(plan, provenance_of);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_NE(c[0].find(samples_file(ensemble).string() + ": made with contact.restitution = 0.8 (this run: 0.65)"),
            std::string::npos) << c[0];
  std::filesystem::remove_all(dir);
}

TEST(OutputConflicts, TheDescentRefusesAStepsEnsembleOfAnotherConfigurationBeforeItsFirstStep) {
  const auto dir = temp_dir();
  const auto bed = sim::prepare_bed(small_config());
  DescentPlan plan;
  plan.folder = dir;
  auto start = small_config();
  for (int k = 0; k < 2; ++k) {
    start.run.sample = static_cast<std::uint64_t>(k);
    sim::RunOptions o;
    o.output = dir / fmt::format("start_{}.h5", k);
    o.provenance = provenance_of(start);
    ASSERT_EQ(sim::run_sample(start, bed, o), sim::RunOutcome::Completed);
    plan.start_files.push_back(o.output);
  }
  for (double u : {0.6, 0.4}) {
    auto c = small_config();
    c.wind.shear_velocity = u;
    plan.steps.push_back(c);
  }
  plan.stream_block = 10;
  // The second step's ensemble, left by a descent of another configuration.
  const auto step = descent_step(plan, 1);
  auto other = step.points[0].config;
  other.contact.restitution = 0.8;
  plant(ensemble_file(step, step.points[0]), toml_of(other));
  try {
    (void)run_descent(plan, bed, JobsOptions{}, provenance_of,
                      [](std::size_t, const std::vector<std::filesystem::path>&) { return true; });
    FAIL() << "the descent ran beside a step of another configuration";
  } catch (const CollectiveError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(ensemble_file(step, step.points[0]).string() + ": made with contact.restitution = 0.8"),
              std::string::npos) << m;
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "runs")) << "a descent step ran although the call was refused";
  std::filesystem::remove_all(dir);
}

TEST(OutputConflicts, AStaleCheckpointBesideAFinishedSampleIsRemovedAndTheSampleKept) {
  // A run killed between renaming its output into place and removing its checkpoint.
  const auto dir = temp_dir();
  const auto jobs = sweep_jobs(small_plan(dir), provenance_of);
  const auto bed = sim::prepare_bed(small_config());
  ASSERT_EQ(run_jobs(jobs, bed, JobsOptions{}).completed, 3u);
  sim::RunOptions run;
  run.output = jobs[1].output;
  const auto checkpoint = sim::checkpoint_path(run);
  std::filesystem::copy_file(jobs[1].output, checkpoint);  // of the same configuration
  const auto before = io::H5File::open_read(jobs[1].output).read_matrix("/final_state/position");
  const auto again = run_jobs(jobs, bed, JobsOptions{});
  EXPECT_EQ(again.skipped, 3u);
  EXPECT_EQ(again.completed, 0u);
  EXPECT_FALSE(std::filesystem::exists(checkpoint));
  EXPECT_EQ(io::H5File::open_read(jobs[1].output).read_matrix("/final_state/position"), before);
  std::filesystem::remove_all(dir);
}
