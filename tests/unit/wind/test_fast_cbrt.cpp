#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdio>
#include <cstdint>
#include <limits>

#include "core/random.hpp"
#include "wind/fast_cbrt.hpp"

using saltation::wind::fast_cbrt;

namespace {
// The error analysis in fast_cbrt.hpp: 0.5 ulp (the final addition) + < 2^-10 ulp (series
// truncation, roundings in the correction); the long double reference (cbrtl, 64-bit
// significand) adds at most ~2^-10 double ulp. Measured maximum: 0.5000.
// Tight on purpose: dropping the u^3 term of the series gives 2.3 ulp, t with 18 bits (t^3
// no longer exact) 0.63 ulp.
constexpr double kMaxUlpsFromExact = 0.5 + 1.0 / 256.0;
// Against the correctly rounded double: a result within 0.504 ulp of the exact root is at
// most the neighbouring double of the correctly rounded one.
constexpr std::int64_t kMaxUlpsFromRounded = 1;
constexpr std::uint64_t kSeed = 20261214;
constexpr double kInf = std::numeric_limits<double>::infinity();

// Distance in representable doubles between two finite non-negative doubles (the bit
// patterns of non-negative doubles are ordered like their values).
std::int64_t ulp_distance(double a, double b) {
  return std::abs(std::bit_cast<std::int64_t>(a) - std::bit_cast<std::int64_t>(b));
}

struct Error {
  double ulps_from_exact;          // signed, in ulps of the correctly rounded result
  std::int64_t ulps_from_rounded;  // to the reference rounded to double
};

Error error_of(double x) {
  const long double exact = cbrtl(static_cast<long double>(x));
  const double rounded = static_cast<double>(exact);
  const double ulp = std::nextafter(rounded, kInf) - rounded;
  const double got = fast_cbrt(x);
  return {static_cast<double>((static_cast<long double>(got) - exact) / ulp), ulp_distance(got, rounded)};
}

// Checks x and returns |error from exact| in ulps; reports the input on failure.
double check(double x) {
  const Error e = error_of(x);
  EXPECT_LE(std::abs(e.ulps_from_exact), kMaxUlpsFromExact) << "x = " << x << " seed " << kSeed;
  EXPECT_LE(e.ulps_from_rounded, kMaxUlpsFromRounded) << "x = " << x << " seed " << kSeed;
  return std::abs(e.ulps_from_exact);
}
}  // namespace

TEST(FastCbrt, WithinOneUlpOfTheCorrectlyRoundedRootOnRandomInputs) {
  // Half log-uniform over [1e-300, 1e300] (every binade and all three exponent residues mod 3),
  // half uniform over the drag law's range of squared speeds [0, 1e4) m^2/s^2.
  constexpr int kPerDistribution = 500000;  // 0.15 s in Release, 0.4 s under ASan+UBSan
  saltation::core::Rng rng(kSeed);
  const double log_lo = std::log(1e-300), log_hi = std::log(1e300);
  double max_ulps = 0.0;
  int failures = 0;
  for (int i = 0; i < kPerDistribution && failures < 10; ++i) {
    for (const double x : {std::exp(saltation::core::uniform(rng, log_lo, log_hi)),
                           saltation::core::uniform(rng, 0.0, 1e4)}) {
      const double e = check(x);
      max_ulps = std::max(max_ulps, e);
      if (e > kMaxUlpsFromExact) ++failures;
    }
  }
  // Printed so that the measured maximum can be quoted (0.5000 when written).
  std::printf("fast_cbrt: max error %.6f ulp from the exact root over %d inputs\n", max_ulps,
              2 * kPerDistribution);
}

TEST(FastCbrt, ExactCubesGiveTheirIntegerRoot) {
  // k^3 <= 1e15 < 2^53 is exact, so its cube root is exactly k and must be returned as such.
  for (std::int64_t k = 0; k <= 100000; ++k) {
    const double cube = static_cast<double>(k * k * k);
    ASSERT_EQ(fast_cbrt(cube), static_cast<double>(k)) << "k = " << k;
  }
  // Powers of two with exponents divisible by 3, over the whole range including subnormals.
  for (int e = -1074 / 3 * 3; e <= 1023; e += 3)
    ASSERT_EQ(fast_cbrt(std::ldexp(1.0, e)), std::ldexp(1.0, e / 3)) << "2^" << e;
}

TEST(FastCbrt, SpecialValues) {
  EXPECT_EQ(std::bit_cast<std::uint64_t>(fast_cbrt(0.0)), std::bit_cast<std::uint64_t>(0.0));
  EXPECT_EQ(std::bit_cast<std::uint64_t>(fast_cbrt(-0.0)), std::bit_cast<std::uint64_t>(-0.0));
  EXPECT_EQ(fast_cbrt(kInf), kInf);
  EXPECT_EQ(fast_cbrt(-kInf), -kInf);
  EXPECT_TRUE(std::isnan(fast_cbrt(std::numeric_limits<double>::quiet_NaN())));
  // Largest double, the normal/subnormal boundary and the edges of the unscaled range.
  check(std::numeric_limits<double>::max());
  check(std::numeric_limits<double>::min());
  for (const double edge : {0x1p-1020, 0x1p1020})
    for (const double x : {std::nextafter(edge, 0.0), edge, std::nextafter(edge, kInf)}) check(x);
  // Subnormals: the smallest, the largest and spread between (scaled path).
  const double denorm_min = std::numeric_limits<double>::denorm_min();
  check(denorm_min);
  check(std::nextafter(std::numeric_limits<double>::min(), 0.0));
  for (double x = denorm_min; x < std::numeric_limits<double>::min(); x = x * 1.37 + denorm_min) check(x);
  // Odd like std::cbrt.
  for (const double x : {1e-310, 3e-5, 2.0, 12345.678, 1e300})
    EXPECT_EQ(fast_cbrt(-x), -fast_cbrt(x)) << "x = " << x;
}

TEST(FastCbrt, MonotonicOverConsecutiveDoubles) {
  // Around binade edges (1, 2, 4, 8 cover the three exponent residues), exact cubes (27,
  // 1e6 = 100^3), the edges of the unscaled range, the subnormal boundary and typical
  // squared speeds.
  constexpr int kHalfWidth = 20000;  // consecutive doubles each side of every point
  for (const double centre : {1.0, 2.0, 4.0, 8.0, 27.0, 0.37, 42.0, 1e6, 0x1p-1020, 0x1p1020,
                              std::numeric_limits<double>::min()}) {
    double x = centre;
    for (int i = 0; i < kHalfWidth; ++i) x = std::nextafter(x, 0.0);
    double previous = fast_cbrt(x);
    for (int i = 0; i < 2 * kHalfWidth; ++i) {
      x = std::nextafter(x, kInf);
      const double root = fast_cbrt(x);
      ASSERT_GE(root, previous) << "x = " << x << " near " << centre;
      previous = root;
    }
    check(x);
  }
}
