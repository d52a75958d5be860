// The paired bootstrap of a difference (issue 27) against a synthetic case with a known
// shift: samples whose launch noise is large and shared between base and variant, and a
// variant that adds a small known shift. Paired, the interval is narrow around the shift;
// resampled independently (another seed for the variant) it would be as wide as the launch
// noise and hold zero.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "analysis/resampling.hpp"
#include "study/study_analysis.hpp"

namespace saltation::study {
namespace {

std::vector<double> replicate_means(const std::vector<double>& x, std::uint64_t seed, int replicates) {
  std::vector<double> out;
  for (int r = 0; r < replicates; ++r) {
    double s = 0.0;
    for (const auto k : analysis::resample_indices(seed, static_cast<std::size_t>(r), x.size())) s += x[k];
    out.push_back(s / static_cast<double>(x.size()));
  }
  return out;
}

struct Synthetic {
  std::vector<double> base, variant;
};

Synthetic synthetic(double shift, double own_noise) {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> launch(10.0, 1.0), own(0.0, own_noise);
  Synthetic s;
  for (int k = 0; k < 6; ++k) {
    const double l = launch(rng);
    s.base.push_back(l);
    s.variant.push_back(l + shift + own(rng));
  }
  return s;
}

TEST(PairedInterval, RecoversAKnownShiftThatTheLaunchNoiseWouldHide) {
  const double shift = 0.05;
  const auto s = synthetic(shift, 0.005);
  const auto b = replicate_means(s.base, 11, 1000), v = replicate_means(s.variant, 11, 1000);
  const auto paired = paired_interval(v, b, 0.95);
  ASSERT_TRUE(paired.ok());
  EXPECT_LT(paired.low, shift);
  EXPECT_GT(paired.high, shift);
  EXPECT_LT(paired.high - paired.low, 0.02);  // own noise 0.005/√6 per mean: far below the launch's 1/√6
  EXPECT_STREQ(verdict(paired), "moves");
  EXPECT_EQ(paired.successes, 1000);
  // The same data resampled without pairing: the launch noise swamps the shift.
  const auto unpaired = paired_interval(replicate_means(s.variant, 12, 1000), b, 0.95);
  EXPECT_GT(unpaired.high - unpaired.low, 1.0);
  EXPECT_STREQ(verdict(unpaired), "within noise");
}

TEST(PairedInterval, ANoOpVariationIsWithinNoise) {
  const auto s = synthetic(0.0, 0.0);
  const auto b = replicate_means(s.base, 3, 500);
  const auto interval = paired_interval(b, b, 0.95);
  ASSERT_TRUE(interval.ok());
  EXPECT_EQ(interval.low, 0.0);
  EXPECT_EQ(interval.high, 0.0);
  EXPECT_STREQ(verdict(interval), "within noise");
}

TEST(PairedInterval, TooManyUndefinedReplicatesGiveNoInterval) {
  std::vector<double> b(100, 1.0), v(100, 2.0);
  for (int r = 0; r < 11; ++r) v[static_cast<std::size_t>(r)] = NAN;  // 89 left: below 90 %
  const auto interval = paired_interval(v, b, 0.95);
  EXPECT_FALSE(interval.ok());
  EXPECT_STREQ(verdict(interval), "no interval");
  v[10] = 2.0;  // 90 defined: enough
  EXPECT_TRUE(paired_interval(v, b, 0.95).ok());
  EXPECT_THROW((void)paired_interval(v, std::vector<double>(99, 1.0), 0.95), std::invalid_argument);
}

}  // namespace
}  // namespace saltation::study
