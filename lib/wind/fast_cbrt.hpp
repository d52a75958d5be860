#pragma once
// A cube root for the drag law's hot loop (drag_rate, model.md §4), in place of std::cbrt.
//
// Why: perf on a strong-transport run showed glibc's cbrt, with the out-of-line frexp/scalbn
// it calls, at ~12 % of the total time; it runs once per grain aloft per wind sweep. Why this
// way: the result must be the same bits in every build (Debug+sanitizers and Release, any
// x86-64 libm), so only IEEE basic operations (+ - * /, each correctly rounded; the project
// builds with -ffp-contract=off and without fast-math) and integer bit manipulation are used.
//
// Method, for 2^-1020 <= x <= 2^1020 (the rest is rescaled by exact powers of two):
//  1. Split x = 2^(3k + j) (1 + s), j in {0, 1, 2}, s in [0, 1), from the bits; then
//     t0 = 2^k cbrt(2^j) p(s), p the degree-5 Chebyshev fit of cbrt(1 + s) on [0, 1]
//     (|p - cbrt(1 + s)| < 1.7e-6 = 2^-19.2, fitted with mpmath.chebyfit).
//  2. Round t0 to 17 significant bits (t), |t / x^(1/3) - 1| < 2^-17 + 2^-19.2 < 2^-16.7.
//     Then t^3 (51 bits) is exact and so is x - t^3 (Sterbenz: t^3 within a factor 2 of x),
//     and neither under- nor overflows in the range above.
//  3. x^(1/3) = t (1 + u)^(1/3) with u = (x - t^3)/t^3, |u| < 2^-15.1: the binomial series
//     t (1 + u/3 - u^2/9 + 5u^3/81) is exact to (10/243) u^4 < 2^-65; its correction term is
//     < 2^-16.7 t, so its roundings are negligible too. The one rounding that matters is the
//     final t + correction: error < 0.5 + 2^-10 ulp of the exact root, so the result is the
//     correctly rounded root except when the root lies within ~2^-10 ulp of a midpoint, and
//     never more than 1 ulp away from it. tests/unit/wind/test_fast_cbrt.cpp measures this.
#include <bit>
#include <cmath>
#include <cstdint>

namespace saltation::wind {

namespace detail {
/// Steps 1-3 above, for 2^-1020 <= x <= 2^1020.
[[nodiscard]] inline double fast_cbrt_in_range(double x) {
  const std::uint64_t bits = std::bit_cast<std::uint64_t>(x);
  // Biased exponent 1023 + 3k + j = 3 (k + 341) + j, because 1023 = 3 * 341.
  const std::uint64_t biased_exponent = bits >> 52;
  const std::uint64_t third = biased_exponent / 3, j = biased_exponent - 3 * third;
  constexpr std::uint64_t kMantissa = (std::uint64_t{1} << 52) - 1;
  constexpr std::uint64_t kOne = std::uint64_t{1023} << 52;
  const double s = std::bit_cast<double>((bits & kMantissa) | kOne) - 1.0;  // exact
  constexpr double kCbrtOfTwoTo[3] = {1.0, 1.2599210498948732, 1.5874010519681994};  // 2^(j/3)
  const double two_to_k = std::bit_cast<double>((third - 341 + 1023) << 52);
  // Estrin's scheme: shorter dependency chains than Horner's, which is what limits a loop of
  // independent roots.
  const double s2 = s * s;
  const double p = (1.0000017833744297 + 0.3332035656492344 * s) +
                   s2 * ((-0.1095137265660105 + 0.05411104753973114 * s) +
                         s2 * (-0.02295355405527368 + 0.005072953325277491 * s));
  const double t0 = p * kCbrtOfTwoTo[j] * two_to_k;
  // Round to nearest at 17 significant bits (16 stored): add half a unit of bit 36, clear
  // bits 0-35; a carry into the exponent gives the next power of two, also exact.
  constexpr std::uint64_t kLow36 = (std::uint64_t{1} << 36) - 1;
  constexpr std::uint64_t kHalfUnit = std::uint64_t{1} << 35;
  const double t = std::bit_cast<double>((std::bit_cast<std::uint64_t>(t0) + kHalfUnit) & ~kLow36);
  const double t3 = t * t * t;     // exact: 3 * 17 = 51 significant bits
  const double u = (x - t3) / t3;  // numerator exact; |u| < 2^-15.1
  return t + t * (u * ((1.0 / 3.0 - u * (1.0 / 9.0)) + (u * u) * (5.0 / 81.0)));
}
}  // namespace detail

/// Cube root of x [unit^3 -> unit], within 1 ulp of the correctly rounded value (error
/// < 0.5 + 2^-10 ulp of the exact root) for every double, and bit-identical in every build.
/// Special values as std::cbrt: +-0, +-inf and NaN are returned unchanged; negative x give
/// -fast_cbrt(-x) (odd, like std::cbrt), although the drag law passes only squared speeds.
[[nodiscard]] inline double fast_cbrt(double x) {
  constexpr double kLow = 0x1p-1020, kHigh = 0x1p1020;  // where t^3 stays normal and finite
  if (x >= kLow && x <= kHigh) [[likely]]
    return detail::fast_cbrt_in_range(x);
  if (std::isnan(x) || std::isinf(x) || x == 0.0) return x;
  if (x < 0.0) return -fast_cbrt(-x);
  // Rescale by 2^(+-54) into the range (exact, also for subnormals) and the root by 2^(-+18);
  // the scaled root is a normal double, so that is exact too.
  if (x < kLow) return detail::fast_cbrt_in_range(x * 0x1p54) * 0x1p-18;
  return detail::fast_cbrt_in_range(x * 0x1p-54) * 0x1p18;
}

}  // namespace saltation::wind
