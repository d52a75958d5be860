#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "core/grain_sizes.hpp"
#include "core/random.hpp"

using namespace saltation::core;

TEST(Random, SameSeedSameStream) {
  Rng a(42), b(42);
  for (int i = 0; i < 100; ++i) EXPECT_EQ(standard_normal(a), standard_normal(b));
}

TEST(Random, DerivedSeedsAreDistinct) {
  std::set<std::uint64_t> seen;
  for (std::uint64_t i = 0; i < 1000; ++i) seen.insert(derive_seed(1, i));
  EXPECT_EQ(seen.size(), 1000u);
  EXPECT_NE(derive_seed(1, 0), derive_seed(2, 0));
}

TEST(Random, Uniform01InUnitInterval) {
  Rng rng(3);
  double sum = 0;
  const int n = 100000;
  for (int i = 0; i < n; ++i) {
    const double u = uniform01(rng);
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
  }
  // Mean 1/2 with standard error 1/sqrt(12 n); 5 standard errors.
  EXPECT_NEAR(sum / n, 0.5, 5.0 / std::sqrt(12.0 * n));
}

TEST(Random, StandardNormalMoments) {
  Rng rng(5);
  const int n = 200000;
  double s1 = 0, s2 = 0;
  for (int i = 0; i < n; ++i) {
    const double z = standard_normal(rng);
    s1 += z;
    s2 += z * z;
  }
  // Five standard errors: SE(mean) = 1/sqrt(n), SE(variance) = sqrt(2/n).
  EXPECT_NEAR(s1 / n, 0.0, 5.0 / std::sqrt(n));
  EXPECT_NEAR(s2 / n, 1.0, 5.0 * std::sqrt(2.0 / n));
}

TEST(GrainSizes, TruncatedNormalStaysInRangeWithExpectedSpread) {
  const GrainSizeParams p;  // 200 um, 10 %, +-3 sigma
  Rng rng(9);
  const auto d = sample_diameters(p, 100000, rng);
  double s1 = 0, s2 = 0;
  for (double x : d) {
    ASSERT_GE(x, p.mean_diameter * (1 - 3 * p.relative_std));
    ASSERT_LE(x, p.mean_diameter * (1 + 3 * p.relative_std));
    s1 += x;
    s2 += x * x;
  }
  const double n = static_cast<double>(d.size());
  const double mean = s1 / n, sd = std::sqrt(s2 / n - mean * mean);
  // Truncation at 3 sigma shrinks the std by a factor 0.9866 (truncated-normal variance).
  const double expected_sd = 0.98657 * p.relative_std * p.mean_diameter;
  EXPECT_NEAR(mean, p.mean_diameter, 5.0 * expected_sd / std::sqrt(n));
  EXPECT_NEAR(sd, expected_sd, 0.01 * expected_sd);
}

TEST(GrainSizes, UniformReadingFillsTheBoundsOfOnePlusMinusATenth) {
  GrainSizeParams p;  // "(1 +- 0.1) d" read as the bounds of a uniform distribution
  p.distribution = SizeDistribution::uniform;
  Rng rng(9);
  const auto d = sample_diameters(p, 100000, rng);
  double s1 = 0, s2 = 0, lo = 1e9, hi = 0;
  for (double x : d) {
    s1 += x, s2 += x * x;
    lo = std::min(lo, x), hi = std::max(hi, x);
  }
  const double n = static_cast<double>(d.size());
  const double mean = s1 / n, sd = std::sqrt(s2 / n - mean * mean);
  const double expected_sd = p.relative_std * p.mean_diameter / std::sqrt(3.0);  // half-width/sqrt(3)
  EXPECT_GE(lo, 0.9 * p.mean_diameter);
  EXPECT_LE(hi, 1.1 * p.mean_diameter);
  EXPECT_LT(lo, 0.9001 * p.mean_diameter);  // the bounds are reached, not a narrower range
  EXPECT_GT(hi, 1.0999 * p.mean_diameter);
  EXPECT_NEAR(mean, p.mean_diameter, 5.0 * expected_sd / std::sqrt(n));
  EXPECT_NEAR(sd, expected_sd, 0.01 * expected_sd);
  EXPECT_DOUBLE_EQ(p.max_deviation(), 0.1);
  p.distribution = SizeDistribution::normal;
  EXPECT_DOUBLE_EQ(p.max_deviation(), 0.3);  // 3 sigma of 10 %
}
