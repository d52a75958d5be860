// An ensemble is the same bits for 1, 2 and 3 worker threads: every sample file and the
// reduced ensemble file (each sample is one single-threaded run; the reduction is ordered);
// the test hook that interrupts the n-th job does so at the same step for any threads; and the
// completion hook (JobsOptions::on_completed) sees each run once, with its output in place.
#include <gtest/gtest.h>

#include <atomic>
#include <csignal>
#include <filesystem>
#include <mutex>
#include <set>

#include "ensemble/job_runner.hpp"
#include "ensemble/reduction.hpp"
#include "small_run.hpp"

using namespace saltation;

namespace {
constexpr std::size_t kSamples = 3;

std::vector<ensemble::Job> jobs_in(const std::filesystem::path& folder) {
  auto c = test::small_config();
  c.time.end_time = 0.01;  // two samples after t = 0: enough for the launches to differ
  std::vector<ensemble::Job> jobs;
  for (std::size_t k = 0; k < kSamples; ++k) {
    ensemble::Job j;
    j.config = c;
    j.config.run.sample = k;
    j.output = folder / ("sample_" + std::to_string(k) + ".h5");
    j.provenance = test::provenance_for("sample " + std::to_string(k));
    jobs.push_back(j);
  }
  return jobs;
}
}  // namespace

TEST(EnsembleThreads, SampleAndEnsembleFilesAreBitIdenticalFor1To3Threads) {
  const auto dir = test::temp_dir();
  const auto bed = sim::prepare_bed(test::small_config());
  for (const int threads : {1, 2, 3}) {
    const auto folder = dir / std::to_string(threads);
    std::filesystem::create_directories(folder);
    const auto jobs = jobs_in(folder);
    ensemble::JobsOptions options;
    options.threads = threads;
    const auto result = ensemble::run_jobs(jobs, bed, options);
    ASSERT_TRUE(result.errors.empty()) << result.errors.front();
    ASSERT_EQ(result.completed, kSamples);
    std::vector<std::filesystem::path> files;
    for (const auto& j : jobs) files.push_back(j.output);
    ensemble::reduce_samples(files, folder / "ensemble.h5", test::provenance_for("ensemble"));
  }
  // The samples differ from each other (their own launch streams), so equality below is
  // not that of three copies of one run.
  EXPECT_FALSE(test::differing_datasets(dir / "1" / "sample_0.h5", dir / "1" / "sample_1.h5").empty());
  for (const char* threads : {"2", "3"}) {
    for (std::size_t k = 0; k < kSamples; ++k) {
      const std::string name = "sample_" + std::to_string(k) + ".h5";
      EXPECT_TRUE(test::differing_datasets(dir / threads / name, dir / "1" / name).empty())
          << threads << " threads: " << name;
    }
    EXPECT_TRUE(test::differing_datasets(dir / threads / "ensemble.h5", dir / "1" / "ensemble.h5").empty())
        << threads << " threads: ensemble.h5";
  }
  std::filesystem::remove_all(dir);
}

namespace {
std::atomic<bool> g_stop{false};
extern "C" void on_interrupt(int) { g_stop = true; }  // as the program's handler (apps/app_support.cpp)
}  // namespace

// The hook behind `reproduce --test-signal` (issue 28 §3): the second job started raises SIGINT
// after the step that reaches 2 ms, and the handler's stop takes it at its next sample (5 ms),
// whatever the threads. With one thread the first job has finished and the third never starts.
TEST(EnsembleThreads, TheSignalledJobStopsAtTheSameStepForAnyThreads) {
  const auto dir = test::temp_dir();
  const auto bed = sim::prepare_bed(test::small_config());
  std::vector<double> stopped_at;
  for (const int threads : {1, 2}) {
    const auto folder = dir / std::to_string(threads);
    std::filesystem::create_directories(folder);
    const auto jobs = jobs_in(folder);
    g_stop = false;
    const auto previous = std::signal(SIGINT, on_interrupt);
    ensemble::JobsOptions options;
    options.threads = threads;
    options.stop_requested = &g_stop;
    options.signal_job = 2;
    options.signal_at = {.signal = SIGINT, .time = 0.002};
    const auto result = ensemble::run_jobs(jobs, bed, options);
    std::signal(SIGINT, previous);
    ASSERT_TRUE(result.errors.empty()) << result.errors.front();
    EXPECT_TRUE(result.interrupted);
    EXPECT_FALSE(std::filesystem::exists(jobs[1].output));
    const auto checkpoint = std::filesystem::path(jobs[1].output.string() + ".checkpoint.h5");
    ASSERT_TRUE(std::filesystem::exists(checkpoint)) << threads << " threads";
    stopped_at.push_back(test::checkpoint_time(checkpoint));
    if (threads == 1) {
      EXPECT_EQ(result.completed, 1u);
      EXPECT_TRUE(std::filesystem::exists(jobs[0].output));
      EXPECT_FALSE(std::filesystem::exists(jobs[2].output));
      EXPECT_FALSE(std::filesystem::exists(jobs[2].output.string() + ".checkpoint.h5"));
    }
  }
  EXPECT_GT(stopped_at[0], 0.002);
  EXPECT_LT(stopped_at[0], 0.0051);  // the first sample after the signal
  EXPECT_EQ(stopped_at[1], stopped_at[0]);
  std::filesystem::remove_all(dir);
}

// A run's completion hook is called once per run this call completes, with the output in
// place, from any worker thread; never for a job found finished. An exception in it fails that
// job, naming its output, which stays, so that a rerun skips the run.
TEST(EnsembleThreads, TheCompletionHookSeesEachRunOnceAndItsFailureFailsTheJob) {
  const auto dir = test::temp_dir();
  const auto bed = sim::prepare_bed(test::small_config());
  const auto jobs = jobs_in(dir);
  std::filesystem::create_directories(dir);
  std::mutex m;
  std::multiset<std::filesystem::path> seen;
  ensemble::JobsOptions options;
  options.threads = 2;
  options.on_completed = [&](const ensemble::Job& j) {
    const std::lock_guard lock(m);
    EXPECT_TRUE(std::filesystem::exists(j.output)) << j.output;
    seen.insert(j.output);
    if (j.output == jobs[1].output) throw std::runtime_error("hook failed");
  };
  const auto first = ensemble::run_jobs(jobs, bed, options);
  EXPECT_EQ(seen, (std::multiset<std::filesystem::path>{jobs[0].output, jobs[1].output, jobs[2].output}));
  ASSERT_EQ(first.errors.size(), 1u);
  EXPECT_NE(first.errors[0].find(jobs[1].output.string()), std::string::npos) << first.errors[0];
  EXPECT_NE(first.errors[0].find("hook failed"), std::string::npos) << first.errors[0];
  EXPECT_EQ(first.completed, 2u);
  EXPECT_TRUE(std::filesystem::exists(jobs[1].output));
  seen.clear();
  const auto again = ensemble::run_jobs(jobs, bed, options);
  EXPECT_TRUE(again.errors.empty());
  EXPECT_EQ(again.skipped, kSamples);
  EXPECT_TRUE(seen.empty());
  std::filesystem::remove_all(dir);
}
