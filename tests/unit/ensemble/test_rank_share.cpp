// Which rank runs which sample (rank_share.hpp), the default threads of a rank
// (rank_threads.hpp), and the ranks' outcomes as text (ranked_jobs.hpp).
#include <gtest/gtest.h>
#include <sched.h>

#include <algorithm>
#include <numeric>

#include "ensemble/rank_share.hpp"
#include "ensemble/rank_threads.hpp"
#include "ensemble/ranked_jobs.hpp"
#include "sim/simulation.hpp"

using namespace saltation;
using namespace saltation::ensemble;

TEST(AssignRanks, EqualJobsGoRoundRobin) {
  const auto owner = assign_ranks(std::vector<double>(7, 1.0), 3);
  EXPECT_EQ(owner, (std::vector<int>{0, 1, 2, 0, 1, 2, 0}));
}

TEST(AssignRanks, HeavyJobsFirstAndBalanced) {
  // Three sweep samples of cost 1 per rank-round and three half-step ones of cost 2 on
  // 3 ranks: the heavy ones take one rank each, the light ones fill up evenly.
  const std::vector<double> costs{1, 1, 1, 1, 1, 1, 2, 2, 2};
  const auto owner = assign_ranks(costs, 3);
  std::vector<double> load(3, 0.0);
  for (std::size_t k = 0; k < costs.size(); ++k) load[static_cast<std::size_t>(owner[k])] += costs[k];
  EXPECT_EQ(load, (std::vector<double>{4, 4, 4}));
  EXPECT_EQ(owner[6], 0);
  EXPECT_EQ(owner[7], 1);
  EXPECT_EQ(owner[8], 2);
}

TEST(AssignRanks, TheHeaviestRankCarriesAtMostOneJobAboveTheAverage) {
  std::vector<double> costs;
  for (int k = 0; k < 37; ++k) costs.push_back(1.0 + (k * 7919 % 13) / 13.0);  // uneven, in (1, 2)
  for (int ranks : {1, 2, 3, 5, 8, 64}) {
    const auto owner = assign_ranks(costs, ranks);
    std::vector<double> load(static_cast<std::size_t>(ranks), 0.0);
    for (std::size_t k = 0; k < costs.size(); ++k) {
      ASSERT_GE(owner[k], 0);
      ASSERT_LT(owner[k], ranks);
      load[static_cast<std::size_t>(owner[k])] += costs[k];
    }
    const double average = std::accumulate(costs.begin(), costs.end(), 0.0) / ranks;
    EXPECT_LE(*std::max_element(load.begin(), load.end()), average + *std::max_element(costs.begin(), costs.end()))
        << ranks << " ranks";
  }
}

TEST(AssignRanks, MoreRanksThanJobsLeavesRanksIdle) {
  EXPECT_EQ(assign_ranks({3.0, 1.0}, 4), (std::vector<int>{0, 1}));
  EXPECT_TRUE(assign_ranks({}, 4).empty());
}

TEST(AssignRanks, RefusesBadInput) {
  EXPECT_THROW((void)assign_ranks({1.0}, 0), std::invalid_argument);
  EXPECT_THROW((void)assign_ranks({1.0, -1.0}, 2), std::invalid_argument);
  EXPECT_THROW((void)assign_ranks({std::nan("")}, 2), std::invalid_argument);
}

TEST(ExpectedSteps, IsSimulatedTimeOverTheTimeStep) {
  Job job;
  job.config.time.end_time = 0.25;
  const double steps = expected_steps(job);
  EXPECT_DOUBLE_EQ(steps, 0.25 / sim::time_step_of(job.config));
  job.config.time.steps_per_collision *= 2;  // the half-step check
  EXPECT_NEAR(expected_steps(job) / steps, 2.0, 1e-12);  // tolerance: round-off of one division
}

TEST(ShareOfRank, EveryUnfinishedJobRunsOnExactlyOneRank) {
  std::vector<Job> jobs(10);
  for (std::size_t k = 0; k < jobs.size(); ++k) jobs[k].config.time.end_time = 0.1 * static_cast<double>(1 + k % 3);
  std::vector<bool> finished(jobs.size(), false);
  finished[2] = finished[7] = true;
  for (int ranks : {1, 2, 3, 4, 12}) {
    std::vector<int> runs(jobs.size(), 0);
    for (int r = 0; r < ranks; ++r)
      for (const auto k : share_of_rank(jobs, finished, r, ranks)) ++runs[k];
    for (std::size_t k = 0; k < jobs.size(); ++k) EXPECT_EQ(runs[k], finished[k] ? 0 : 1) << k << ", " << ranks;
  }
  EXPECT_THROW((void)share_of_rank(jobs, std::vector<bool>(3), 0, 2), std::invalid_argument);
  // One rank takes them all, longest first (end times 0.3: jobs 5, 8; 0.2: 1, 4; 0.1: 0, 3, 6, 9).
  EXPECT_EQ(share_of_rank(jobs, finished, 0, 1), (std::vector<std::size_t>{5, 8, 1, 4, 0, 3, 6, 9}));
}

TEST(RankResult, RoundTripsThroughText) {
  JobsResult r;
  r.skipped = 4;
  r.completed = 11;
  r.interrupted = true;
  r.errors = {"runs/ustar_0.60/sample_01.h5: cannot open\nsecond line", ""};
  const auto back = decode_result(encode_result(r));
  EXPECT_EQ(back.skipped, 4u);
  EXPECT_EQ(back.completed, 11u);
  EXPECT_TRUE(back.interrupted);
  EXPECT_EQ(back.errors, r.errors);
  EXPECT_FALSE(decode_result(encode_result(JobsResult{})).interrupted);
  EXPECT_THROW((void)decode_result("1"), std::runtime_error);
  EXPECT_THROW((void)decode_result(std::string("1\0x\0" "0\0" "0", 7)), std::runtime_error);
}

TEST(RankResult, CombinedTotalsNameTheRank) {
  JobsResult a, b;
  a.skipped = 2;
  a.completed = 3;
  b.completed = 1;
  b.errors = {"sample_02.h5: boom"};
  const auto t = combine_results({a, b});
  EXPECT_EQ(t.skipped, 2u);
  EXPECT_EQ(t.completed, 4u);
  EXPECT_FALSE(t.interrupted);
  EXPECT_EQ(t.errors, (std::vector<std::string>{"rank 1: sample_02.h5: boom"}));
  b.interrupted = true;
  EXPECT_TRUE(combine_results({a, b}).interrupted);
}

TEST(RankThreads, RanksWithTheSameMaskOnOneHostShareItsCpus) {
  // Two ranks unbound on host a (same mask), two bound to one core each on host b.
  const std::vector<std::string> keys{"a|1111", "a|1111", "b|1000", "b|0100"};
  EXPECT_EQ(threads_for_rank(keys, 0, 4), 2);
  EXPECT_EQ(threads_for_rank(keys, 1, 4), 2);
  EXPECT_EQ(threads_for_rank(keys, 2, 1), 1);
  EXPECT_EQ(threads_for_rank({"a|1", "a|1", "a|1"}, 2, 2), 1);  // never 0
  EXPECT_EQ(threads_for_rank({"a|11"}, 0, 2), 2);
  EXPECT_THROW((void)threads_for_rank(keys, 4, 1), std::invalid_argument);
}

TEST(RankThreads, OneProcessUsesItsWholeMask) {
  // Alone on its host a process takes every CPU of its affinity mask: the whole mask it runs
  // with, and each smaller mask it is given (set on this thread, which is what
  // sched_getaffinity(0) reads; restored at the end).
  cpu_set_t whole;
  CPU_ZERO(&whole);
  ASSERT_EQ(sched_getaffinity(0, sizeof whole, &whole), 0);
  struct Restore {
    cpu_set_t& mask;
    ~Restore() { (void)sched_setaffinity(0, sizeof mask, &mask); }
  } restore{whole};
  SingleProcess one;
  EXPECT_EQ(default_rank_threads(one), CPU_COUNT(&whole));
  std::vector<int> cpus;
  for (int c = 0; c < CPU_SETSIZE; ++c)
    if (CPU_ISSET(c, &whole)) cpus.push_back(c);
  cpu_set_t part;
  CPU_ZERO(&part);
  for (std::size_t n = 1; n < cpus.size() && n <= 3; ++n) {
    CPU_SET(cpus[n - 1], &part);
    ASSERT_EQ(sched_setaffinity(0, sizeof part, &part), 0);
    EXPECT_EQ(default_rank_threads(one), static_cast<int>(n)) << "a mask of " << n << " CPUs";
  }
}
