#include <gtest/gtest.h>

#include <cmath>

#include "core/constants.hpp"
#include "wind/drag.hpp"

using namespace saltation;
using wind::DragParams;

namespace {
// Asymptotic limits: the relative correction of Cheng's law is (3/2)(Re/32)^(2/3) at small
// Re and (3/2)(32/Re)^(2/3) at large Re, so at Re = 1e-9 and 1e12 it is below 1e-6.
constexpr double kLimitTolerance = 1e-6;
// Two algebraically identical forms of the same formula: a few ulps apart.
constexpr double kRoundOff = 1e-14;
}  // namespace

TEST(Drag, StokesLimitAtSmallReynolds) {
  for (double re : {1e-9, 1e-11}) EXPECT_NEAR(wind::drag_coefficient(re) * re / 32.0, 1.0, kLimitTolerance);
}

TEST(Drag, NewtonLimitAtLargeReynolds) {
  for (double re : {1e12, 1e15}) EXPECT_NEAR(wind::drag_coefficient(re), 1.0, kLimitTolerance);
}

TEST(Drag, CoefficientRejectsNonPositiveReynolds) {
  EXPECT_THROW((void)wind::drag_coefficient(0.0), std::invalid_argument);
  EXPECT_THROW((void)wind::drag_coefficient(-1.0), std::invalid_argument);
}

TEST(Drag, ForceMatchesTheTextbookFormWithCd) {
  const DragParams p;
  const double d = 200e-6;
  for (const Eigen::Vector3d& ur : {Eigen::Vector3d(19.0, 0.0, -1.0), Eigen::Vector3d(-0.3, 0.2, 0.1),
                                   Eigen::Vector3d(1e-4, 0.0, 0.0)}) {
    const double re = ur.norm() * d / p.kinematic_viscosity;
    const Eigen::Vector3d expected =
        core::pi / 8.0 * p.fluid_density * d * d * wind::drag_coefficient(re) * ur.norm() * ur;
    const Eigen::Vector3d f = wind::drag_force(d, ur, p);
    EXPECT_LT((f - expected).norm(), kRoundOff * expected.norm()) << ur.transpose();
  }
}

TEST(Drag, AntiparallelToGrainMotionThroughStillAirAndZeroAtRest) {
  const DragParams p;
  const Eigen::Vector3d v(0.7, -0.4, 1.3);  // grain velocity; still air: u_r = -v
  const Eigen::Vector3d f = wind::drag_force(180e-6, -v, p);
  EXPECT_NEAR(f.normalized().dot(v.normalized()), -1.0, kRoundOff);
  EXPECT_EQ(wind::drag_force(180e-6, Eigen::Vector3d::Zero(), p), Eigen::Vector3d::Zero());
}

TEST(Drag, ParamsValidateListsEveryProblem) {
  DragParams p;
  EXPECT_TRUE(p.validate().empty());
  p.fluid_density = -1.0;
  p.kinematic_viscosity = 0.0;
  const auto problems = p.validate();
  ASSERT_EQ(problems.size(), 2u);
  EXPECT_NE(problems[0].find("fluid_density = -1"), std::string::npos);
  EXPECT_NE(problems[1].find("kinematic_viscosity = 0"), std::string::npos);
}

TEST(Drag, SettlingVelocityOf200MicronGrainIsAbout115) {
  // model.md §4: "about 1.15 m/s"; the spec gives two digits after the point.
  const double w = wind::settling_velocity(200e-6, 2650.0, 9.81, DragParams{});
  EXPECT_NEAR(w, 1.15, 0.01);
  // At the root the drag balances the weight to the bisection's precision.
  const double weight = 2650.0 * core::pi / 6.0 * std::pow(200e-6, 3) * 9.81;
  EXPECT_NEAR(wind::drag_force(200e-6, Eigen::Vector3d(0, 0, w), DragParams{}).z() / weight, 1.0,
              kRoundOff);
}

TEST(Drag, GrainReleasedInStillAirReachesTheSettlingVelocity) {
  // Independent check of the root: integrate dv/dt = -g + F_d/m from rest with velocity
  // Verlet (the drag taken at the half-step velocity, as the DEM does, model.md §3).
  const double d = 200e-6, rho_p = 2650.0, g = 9.81;
  const DragParams p;
  const double m = rho_p * core::pi / 6.0 * d * d * d;
  const double dt = 1e-5;  // the response time w/g ~ 0.12 s is 1e4 steps
  double v = 0.0;
  auto accel = [&](double vh) { return -g + wind::drag_force(d, Eigen::Vector3d(0, 0, -vh), p).z() / m; };
  double a = accel(v);
  for (int i = 0; i < 200000; ++i) {  // 2 s = 17 response times
    const double vh = v + 0.5 * dt * a;
    const double a_new = accel(vh);
    v += 0.5 * dt * (a + a_new);
    a = a_new;
  }
  // After 17 e-folds the transient is ~e^-17 ~ 4e-8 of w; the half-step velocity lag is O(dt).
  constexpr double kTransientAndStepError = 1e-6;
  const double w = wind::settling_velocity(d, rho_p, g, p);
  EXPECT_NEAR(-v / w, 1.0, kTransientAndStepError);
}

// The Newton step of the coupled wind differentiates the drag: the rate must be drag_rate's
// bits and the slope d rate/d rx its derivative (central differences), for slow and fast,
// forward and backward relative velocities, with and without a perpendicular part.
TEST(Drag, RateAndSlopeAreTheRateAndItsDerivative) {
  const wind::DragFactors f = wind::drag_factors(2.1e-4, DragParams{});
  for (const double perp2 : {0.0, 0.04, 2.0})
    for (const double rx : {-7.0, -0.3, 0.01, 0.2, 1.5, 12.0}) {
      const wind::DragRateSlope d = wind::drag_rate_and_slope(f, rx, rx * rx + perp2);
      EXPECT_EQ(d.rate, wind::drag_rate(f, rx * rx + perp2));
      const double h = 1e-6 * std::abs(rx);
      const double numeric = (wind::drag_rate(f, (rx + h) * (rx + h) + perp2) -
                              wind::drag_rate(f, (rx - h) * (rx - h) + perp2)) / (2.0 * h);
      // Truncation ~h^2, plus the difference quotient's round-off, ~eps rate / h.
      EXPECT_NEAR(d.d_rate_dx, numeric, 1e-6 * std::abs(numeric) + 4e-16 * d.rate / h) << rx << " " << perp2;
    }
  EXPECT_EQ(wind::drag_rate_and_slope(f, 0.0, 0.0).d_rate_dx, 0.0);  // at rest in the air
}
