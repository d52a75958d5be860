// The bootstrap of L_s is the same, bit for bit, whatever the number of threads fitting its
// replicates, and each replicate follows the documented stream core::derive_seed(seed, r).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "analysis/saturation_fit.hpp"
#include "core/random.hpp"
#include "synthetic_saturation.hpp"

using namespace saltation::analysis;
using namespace saltation::analysis::testing;

namespace {

std::vector<TransportSeries> noisy_ensemble(std::uint64_t seed, int count) {
  core::Rng rng(seed);
  std::vector<TransportSeries> samples;
  for (int k = 0; k < count; ++k) samples.push_back(make_sample(3.0, eq5, 0.05, &rng, 0.05));
  return samples;
}

}  // namespace

TEST(BootstrapThreads, IdenticalForOneTwoAndThreeThreads) {
  const auto samples = noisy_ensemble(15, 6);
  BootstrapOptions bo;
  bo.replicates = 41;  // not a multiple of 2 or 3: threads finish unevenly
  bo.seed = 9;
  bo.threads = 1;
  const BootstrapInterval one = bootstrap_saturation_length(samples, {}, bo);
  ASSERT_TRUE(one.ok()) << one.message;
  // The replicates differ from each other (otherwise equality below would prove nothing).
  EXPECT_LT(one.lengths.front(), one.lengths.back());
  for (int threads : {2, 3}) {
    bo.threads = threads;
    const BootstrapInterval b = bootstrap_saturation_length(samples, {}, bo);
    ASSERT_TRUE(b.ok()) << b.message;
    EXPECT_EQ(b.lower, one.lower) << threads << " threads";
    EXPECT_EQ(b.upper, one.upper) << threads << " threads";
    EXPECT_EQ(b.median, one.median) << threads << " threads";
    EXPECT_EQ(b.standard_deviation, one.standard_deviation) << threads << " threads";
    EXPECT_EQ(b.successful, one.successful) << threads << " threads";
    ASSERT_EQ(b.lengths.size(), one.lengths.size());
    for (std::size_t i = 0; i < b.lengths.size(); ++i) EXPECT_EQ(b.lengths[i], one.lengths[i]) << i;
  }
}

TEST(BootstrapThreads, EachReplicateUsesItsOwnDerivedStream) {
  // Replicate r resamples with core::Rng(core::derive_seed(seed, r)); recompute two of them
  // by hand and find their L_s among the bootstrap's.
  const auto samples = noisy_ensemble(16, 5);
  BootstrapOptions bo;
  bo.replicates = 12;
  bo.seed = 3;
  bo.threads = 2;
  const BootstrapInterval b = bootstrap_saturation_length(samples, {}, bo);
  ASSERT_TRUE(b.ok()) << b.message;
  for (std::uint64_t r : {0u, 11u}) {
    core::Rng rng(core::derive_seed(bo.seed, r));
    std::vector<std::size_t> pick(samples.size());
    for (auto& k : pick)
      k = std::min(samples.size() - 1,
                   static_cast<std::size_t>(core::uniform01(rng) * static_cast<double>(samples.size())));
    const SaturationFit f = fit_saturation(average_samples(samples, pick));
    ASSERT_TRUE(f.ok()) << "replicate " << r << ": " << f.message;
    EXPECT_NE(std::find(b.lengths.begin(), b.lengths.end(), f.saturation_length.value), b.lengths.end())
        << "replicate " << r << ": L_s = " << f.saturation_length.value;
  }
}

TEST(BootstrapThreads, MoreThreadsThanReplicatesAndZeroThreads) {
  const auto samples = noisy_ensemble(17, 4);
  BootstrapOptions bo;
  bo.replicates = 3;
  bo.min_success_fraction = 0.0;
  bo.threads = 1;
  const BootstrapInterval one = bootstrap_saturation_length(samples, {}, bo);
  bo.threads = 8;
  const BootstrapInterval many = bootstrap_saturation_length(samples, {}, bo);
  EXPECT_EQ(many.status, one.status);
  EXPECT_EQ(many.lengths, one.lengths);
  bo.threads = 0;
  EXPECT_THROW((void)bootstrap_saturation_length(samples, {}, bo), std::invalid_argument);
}

// A bootstrap stops fitting once its failures leave fewer possible successes than
// min_success_fraction needs, and reports the same prefix of replicates for every thread
// count: the one ending at the failure that decided it.
TEST(BootstrapThreads, AHopelessBootstrapStopsAtTheDecidingFailureWhateverTheThreads) {
  // Noise as large as the signal in half of the samples: a resampled average of mostly
  // noisy samples has no window to fit, one of mostly clean samples does.
  core::Rng rng(23);
  std::vector<TransportSeries> samples;
  for (int k = 0; k < 6; ++k) samples.push_back(make_sample(3.0, eq5, k % 2 == 0 ? 0.05 : 1.0, &rng, 0.05));
  BootstrapOptions bo;
  bo.replicates = 200;
  bo.seed = 4;
  bo.min_success_fraction = 0.9;  // no interval once 21 of the 200 have failed
  bo.threads = 1;
  const BootstrapInterval one = bootstrap_saturation_length(samples, {}, bo);
  ASSERT_EQ(one.status, BootstrapStatus::too_many_failures) << one.message;
  EXPECT_EQ(one.replicates, 200);
  EXPECT_EQ(one.fitted - one.successful, 21) << one.message;
  EXPECT_LT(one.fitted, one.replicates);
  EXPECT_GT(one.successful, 0) << "a mixed prefix, or the test proves little: " << one.message;
  for (int threads : {2, 3}) {
    bo.threads = threads;
    const BootstrapInterval b = bootstrap_saturation_length(samples, {}, bo);
    EXPECT_EQ(b.status, one.status) << threads << " threads";
    EXPECT_EQ(b.fitted, one.fitted) << threads << " threads";
    EXPECT_EQ(b.successful, one.successful) << threads << " threads";
    EXPECT_EQ(b.lengths, one.lengths) << threads << " threads";
    EXPECT_EQ(b.message, one.message) << threads << " threads";
  }
  // Fitting all 200 (no early stop possible with min_success_fraction = 0) gives the same
  // replicates over that prefix: stopping changes how many are fitted, not what they give.
  bo.min_success_fraction = 0.0;
  bo.threads = 2;
  const BootstrapInterval all = bootstrap_saturation_length(samples, {}, bo);
  EXPECT_EQ(all.fitted, 200);
  EXPECT_GT(all.fitted - all.successful, 21);
}
