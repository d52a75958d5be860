#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "wind/wind_profile.hpp"

using namespace saltation;
using wind::WindParams;

namespace {
// Closed-form logs compared with the same logs summed over a few hundred cells.
constexpr double kRoundOff = 1e-12;

double stress_scale(const WindParams& p) {
  return p.drag.fluid_density * p.shear_velocity * p.shear_velocity;
}
}  // namespace

TEST(WindProfile, ExactLogLawWithNoGrains) {
  WindParams p;
  const double h = 7e-4;
  wind::WindProfile profile;
  profile.reset(p, h);
  profile.close(0.0);
  const double c = p.shear_velocity / p.von_karman;
  EXPECT_EQ(profile.wind_speed(h), 0.0);
  EXPECT_EQ(profile.wind_speed(h + p.roughness_length), 0.0);
  EXPECT_EQ(profile.wind_speed(h - 1e-3), 0.0);
  for (double z : {h + 1.0001 * p.roughness_length, h + 1e-4, h + 3e-3, h + 0.08, 10.0})
    EXPECT_NEAR(profile.wind_speed(z), c * std::log((z - h) / p.roughness_length),
                kRoundOff * c * std::log((z - h) / p.roughness_length))
        << z;
  // The same through a grid of zero-stress cells: the logs telescope.
  const auto gridded = wind::prescribed_stress_profile(p, h, [](double) { return 0.0; }, h + 0.02);
  EXPECT_EQ(gridded.imaginary_root_cells(), 0u);
  for (double z : {h + 1e-4, h + 3e-3, h + 0.019, h + 0.08})
    EXPECT_NEAR(gridded.wind_speed(z), c * std::log((z - h) / p.roughness_length), kRoundOff * 20);
}

namespace {
// A step: tau_p = tau0 below h + step_height, zero above (a sheet of grains at that height).
double step_solution(const WindParams& p, double tau0, double step_height, double above) {
  const double c = p.shear_velocity / p.von_karman;
  const double s0 = std::sqrt(1.0 - tau0 / stress_scale(p));
  if (above <= step_height) return c * s0 * std::log(above / p.roughness_length);
  return c * s0 * std::log(step_height / p.roughness_length) + c * std::log(above / step_height);
}

// Linear decay tau_p = tau0 (1 - s/Zd) for s = z - h < Zd, zero above. With
// x = tau/(rho u*^2): u = c * [2q + sqrt(a) ln((q - sqrt a)/(q + sqrt a))] between z_0 and s,
// q = sqrt(a + b s), a = 1 - x0, b = x0/Zd (d/ds of the bracket is q/s).
double linear_solution(const WindParams& p, double tau0, double decay_height, double above) {
  const double c = p.shear_velocity / p.von_karman;
  const double x0 = tau0 / stress_scale(p), a = 1.0 - x0, b = x0 / decay_height, ra = std::sqrt(a);
  auto antiderivative = [&](double s) {
    const double q = std::sqrt(a + b * s);
    return 2.0 * q + ra * std::log((q - ra) / (q + ra));
  };
  const double top = std::min(above, decay_height);
  double u = c * (antiderivative(top) - antiderivative(p.roughness_length));
  if (above > decay_height) u += c * std::log(above / decay_height);
  return u;
}

double max_error(const wind::WindProfile& profile, const std::vector<double>& heights, double h,
                 const std::function<double(double)>& exact) {
  double e = 0.0;
  for (double s : heights) e = std::max(e, std::abs(profile.wind_speed(h + s) - exact(s)));
  return e;
}
}  // namespace

TEST(WindProfile, StepStressConvergesAtFirstOrder) {
  // The cell holding the step carries the stress below it (cell-bottom value), an error
  // c (1 - S0) ln((face)/(step)) ~ c (1 - S0) f dz / Z0 above the step, f the step's
  // fractional position in its cell. Refining by 3 keeps f = 1/2 at every level, so the
  // error ratio must tend to 3 (first order).
  WindParams p;
  const double h = 5e-4, tau0 = 0.6 * stress_scale(p);
  const double dz0 = 1e-4, step = p.roughness_length + 40.5 * dz0;
  const std::vector<double> heights{1.1 * step, 2.0 * step, 5e-2};
  std::vector<double> errors;
  for (int level = 0; level < 4; ++level) {
    p.grid_spacing = dz0 / std::pow(3.0, level);
    const auto profile = wind::prescribed_stress_profile(
        p, h, [&](double z) { return z - h < step ? tau0 : 0.0; }, h + 2.0 * step);
    errors.push_back(max_error(profile, heights, h, [&](double s) { return step_solution(p, tau0, step, s); }));
  }
  // Below the step the profile is exact (constant stress: the logs telescope).
  constexpr double kOrderTolerance = 0.02;  // asymptotic regime: dz/Z0 <= 1/40
  for (int level = 1; level < 4; ++level)
    EXPECT_NEAR(std::log(errors[level - 1] / errors[level]) / std::log(3.0), 1.0, kOrderTolerance)
        << "level " << level;
  EXPECT_GT(errors[0], 1e-3);  // the test would not detect a zero-order error otherwise
}

TEST(WindProfile, LinearStressConvergesAtFirstOrder) {
  WindParams p;
  const double h = 5e-4, tau0 = 0.8 * stress_scale(p);
  const double dz0 = 2e-4, decay = p.roughness_length + 50.0 * dz0;  // on a face at every level
  const std::vector<double> heights{3.0 * decay};  // carries the whole column's error
  std::vector<double> errors;
  for (int level = 0; level < 5; ++level) {
    p.grid_spacing = dz0 / std::pow(2.0, level);
    const auto profile = wind::prescribed_stress_profile(
        p, h, [&](double z) { return z - h < decay ? tau0 * (1.0 - (z - h) / decay) : 0.0; },
        h + 1.5 * decay);
    errors.push_back(max_error(profile, heights, h, [&](double s) { return linear_solution(p, tau0, decay, s); }));
  }
  // Leading error: holding S at its cell-bottom value errs by -c S'(s_k) * I_k per cell with
  // I_k = dz - s_k ln(s_k+1/s_k) (= dz^2/(2 s_k) far from the bed), i.e. first order with a
  // logarithm (sum of dz/s_k ~ ln(Zd/dz)) whose constant depends on z_0/dz. The sum is
  // evaluated directly; the neglected terms are O(dz/Zd) relative, so the ratio must
  // approach 1 by about a factor 2 per level.
  const double x0 = tau0 / stress_scale(p), c = p.shear_velocity / p.von_karman;
  auto leading = [&](int level) {
    const double dz = dz0 / std::pow(2.0, level);
    double e = 0.0;
    for (int k = 0;; ++k) {
      const double s0 = p.roughness_length + k * dz, s1 = s0 + dz;
      if (s1 > decay * (1.0 + 1e-12)) break;
      const double slope = 0.5 * (x0 / decay) / std::sqrt(1.0 - x0 * (1.0 - s0 / decay));
      e += c * slope * (dz - s0 * std::log(s1 / s0));
    }
    return e;
  };
  std::vector<double> mismatch;
  for (int level = 0; level < 5; ++level) mismatch.push_back(std::abs(errors[level] / leading(level) - 1.0));
  constexpr double kLeadingTermTolerance = 0.01;  // dz_4/Zd = 1/800, times O(1) constants
  EXPECT_LT(mismatch[4], kLeadingTermTolerance);
  for (int level = 2; level < 5; ++level) EXPECT_LT(mismatch[level], 0.7 * mismatch[level - 1]) << level;
  // The observed order rises towards 1 from below, as the log correction says.
  double previous_order = 0.0;
  for (int level = 1; level < 5; ++level) {
    const double order = std::log(errors[level - 1] / errors[level]) / std::log(2.0);
    EXPECT_GT(order, previous_order) << "level " << level;
    EXPECT_LT(order, 1.0) << "level " << level;
    previous_order = order;
  }
  EXPECT_GT(previous_order, 0.9);
}

TEST(WindProfile, IndependentOfWhereTheGridStopsAboveTheStress) {
  WindParams p;
  const double h = 6e-4, top_stress = 3e-3;
  auto stress = [&](double z) { return z - h < top_stress ? 0.4 * stress_scale(p) : 0.0; };
  const auto reference = wind::prescribed_stress_profile(p, h, stress, h + top_stress);
  for (double grid_top : {h + top_stress + p.grid_spacing, h + 0.01, h + 0.08}) {
    const auto other = wind::prescribed_stress_profile(p, h, stress, grid_top);
    for (double z : {h + 1e-4, h + 2.9e-3, h + 5e-3, h + 0.05, h + 0.2})
      EXPECT_NEAR(other.wind_speed(z), reference.wind_speed(z), kRoundOff * 10) << grid_top << " " << z;
  }
}

TEST(WindProfile, ImaginaryRootBranchesAreCountedAndApplied) {
  // tau_p = 1.5 rho u*^2 in the 10 cells above the bed, then 0.25 rho u*^2 for 10 cells.
  WindParams p;
  const double h = 0.0, c = p.shear_velocity / p.von_karman, dz = p.grid_spacing;
  auto face = [&](int e) { return p.roughness_length + e * dz; };
  auto stress = [&](double z) {
    return z < face(10) ? 1.5 * stress_scale(p) : z < face(20) ? 0.25 * stress_scale(p) : 0.0;
  };
  p.imaginary_root = wind::ImaginaryRoot::Zero;
  const auto zero = wind::prescribed_stress_profile(p, h, stress, face(20));
  EXPECT_EQ(zero.imaginary_root_cells(), 10u);
  EXPECT_EQ(zero.wind_speed(face(10)), 0.0);  // S = 0: no shear across those cells
  EXPECT_NEAR(zero.wind_speed(face(15)), c * std::sqrt(0.75) * std::log(face(15) / face(10)), kRoundOff);

  p.imaginary_root = wind::ImaginaryRoot::NegativeRoot;
  const auto negative = wind::prescribed_stress_profile(p, h, stress, face(20));
  EXPECT_EQ(negative.imaginary_root_cells(), 10u);
  // Starting from u = 0, S = -sqrt(0.5) < 0 and u is kept >= 0: zero throughout.
  EXPECT_EQ(negative.wind_speed(face(5)), 0.0);
  EXPECT_EQ(negative.wind_speed(face(10)), 0.0);

  // The negative root decelerates a wind that is already blowing: clear air for 10 cells,
  // then the over-stressed layer.
  auto stress2 = [&](double z) {
    return z < face(10) ? 0.0 : z < face(12) ? 1.5 * stress_scale(p) : 0.0;
  };
  const auto decel = wind::prescribed_stress_profile(p, h, stress2, face(12));
  EXPECT_EQ(decel.imaginary_root_cells(), 2u);
  const double u10 = c * std::log(face(10) / p.roughness_length);
  EXPECT_NEAR(decel.wind_speed(face(12)), u10 - c * std::sqrt(0.5) * std::log(face(12) / face(10)), kRoundOff * 10);
}

TEST(WindProfile, SampleAndStressAccessors) {
  WindParams p;
  const double h = 1e-3;
  const auto profile = wind::prescribed_stress_profile(p, h, [](double) { return 0.1; }, h + 1e-3);
  std::vector<double> z{h, h + 5e-4, h + 2e-3}, u(3);
  profile.sample(z, u);
  for (std::size_t i = 0; i < z.size(); ++i) EXPECT_EQ(u[i], profile.wind_speed(z[i]));
  EXPECT_EQ(profile.particle_stress(h + 5e-4), 0.1);
  EXPECT_EQ(profile.particle_stress(h - 1e-3), 0.0);
  EXPECT_THROW(profile.sample(z, std::span<double>(u.data(), 2)), std::invalid_argument);
}

// The derivative of S that the wind's Newton step uses, on both sides of the branch point.
TEST(StressFactor, SlopeIsTheDerivativeOnEveryBranch) {
  for (const auto option : {wind::ImaginaryRoot::NegativeRoot, wind::ImaginaryRoot::Zero})
    for (const double x : {-0.5, 0.2, 0.9, 1.1, 1.7}) {
      const double h = 1e-7;
      const double numeric =
          (wind::stress_factor(x + h, option) - wind::stress_factor(x - h, option)) / (2.0 * h);
      const double slope = wind::stress_factor_slope(x, option, wind::stress_factor(x, option));
      EXPECT_NEAR(slope, numeric, 1e-6 * std::abs(numeric) + 1e-12) << x;
    }
  EXPECT_TRUE(std::isinf(wind::stress_factor_slope(1.0, wind::ImaginaryRoot::NegativeRoot, 0.0)));
}
