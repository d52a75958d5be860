// Restitution calibration: closed-form round trips, the numerical calibration against the
// closed form where that holds (dt -> 0, attractive force kept), and its own properties.
#include <gtest/gtest.h>

#include <cmath>

#include "contact/restitution.hpp"
#include "core/constants.hpp"
#include "core/particle_state.hpp"

namespace {
using namespace saltation::contact;
using saltation::core::pi;

const double mean_mass = saltation::core::sphere_mass(200e-6, 2650.0);  // [kg]
const double pair_mass = 0.5 * mean_mass;                               // [kg]
constexpr double k = 1.0;                                               // [N/m]

// log/exp/sqrt each round to an ulp; a round trip goes through a handful of them.
constexpr double kRoundTrip = 1e-13;

TEST(ClosedForm, RoundTripsBothWays) {
  for (double e : {0.02, 0.1, 0.3, 0.5, 0.65, 0.8, 0.95, 0.999, 1.0}) {
    const double g = damping_for_restitution_reduced_mass(k, pair_mass, e);
    EXPECT_NEAR(restitution_for_damping_reduced_mass(k, pair_mass, g), e, kRoundTrip) << e;
  }
  const double critical = 2.0 * std::sqrt(k * pair_mass);
  for (double zeta : {0.0, 0.01, 0.2, 0.5, 0.9}) {
    const double g = zeta * critical;
    const double e = restitution_for_damping_reduced_mass(k, pair_mass, g);
    EXPECT_NEAR(damping_for_restitution_reduced_mass(k, pair_mass, e), g, kRoundTrip * critical);
  }
  EXPECT_EQ(restitution_for_damping_reduced_mass(k, pair_mass, 1.5 * critical), 0.0);
}

TEST(ClosedForm, AgreesWithTheDampedOscillatorSolution) {
  // Independent form (LAMMPS params.lmp): e = exp(-gamma t_c / (2 m)), t_c = pi/omega_d.
  const double g = damping_for_restitution_reduced_mass(k, pair_mass, 0.65);
  const double tc = collision_time_reduced_mass(k, pair_mass, g);
  const double omega_d = std::sqrt(k / pair_mass - g * g / (4 * pair_mass * pair_mass));
  EXPECT_NEAR(tc, pi / omega_d, kRoundTrip * tc);
  EXPECT_NEAR(std::exp(-g * tc / (2 * pair_mass)), 0.65, kRoundTrip);
  EXPECT_NEAR(collision_time_reduced_mass(k, pair_mass, 0.0), pi * std::sqrt(pair_mass / k),
              kRoundTrip * tc);
  // model.md §3: about 1.4e-4 s for the smallest pair (0.7 d).
  const double m_small = 0.5 * saltation::core::sphere_mass(140e-6, 2650.0);
  const double tc_small = collision_time_reduced_mass(
      k, m_small, damping_for_restitution_reduced_mass(k, m_small, 0.65));
  EXPECT_NEAR(tc_small, 1.38e-4, 0.01e-4);
}

double time_step_for_steps(int steps_per_collision) {
  const double g = damping_for_restitution_reduced_mass(k, pair_mass, 0.65);
  return collision_time_reduced_mass(k, pair_mass, g) / steps_per_collision;
}

TEST(Numerical, ConvergesToTheClosedFormAsTheStepShrinks) {
  // The dashpot switches on and off inside a step, a first-order error in omega_0 dt.
  const double g_cf = damping_for_restitution_reduced_mass(k, pair_mass, 0.65);
  double previous_error = 0.0;
  for (int n : {30, 1000}) {
    const double dt = time_step_for_steps(n);
    const double omega_dt = std::sqrt(k / pair_mass) * dt;
    const double g = damping_for_restitution_numerical_reduced_mass(k, pair_mass, 0.65, dt,
                                                                    AttractiveForce::Kept);
    const double error = std::abs(g / g_cf - 1.0);
    EXPECT_LT(error, omega_dt) << n << " steps per collision";
    if (n == 1000) {
      EXPECT_LT(error, previous_error / 10.0) << "not converging at first order";
    }
    previous_error = error;
  }
}

TEST(Numerical, CalibratedDampingReturnsTheTargetAndIsMonotone) {
  const double dt = time_step_for_steps(30);
  for (AttractiveForce a : {AttractiveForce::Kept, AttractiveForce::Clipped})
    for (double e : {0.3, 0.5, 0.65, 0.9}) {
      const double g = damping_for_restitution_numerical_reduced_mass(k, pair_mass, e, dt, a);
      // Bisection to the last bit of gamma; e(gamma) has slope ~ 1/critical damping.
      EXPECT_NEAR(restitution_for_damping_numerical_reduced_mass(k, pair_mass, g, dt, a), e, 1e-12);
      EXPECT_GT(restitution_for_damping_numerical_reduced_mass(k, pair_mass, 0.9 * g, dt, a), e);
      EXPECT_LT(restitution_for_damping_numerical_reduced_mass(k, pair_mass, 1.1 * g, dt, a), e);
    }
}

TEST(Numerical, ClippingNeedsMoreDampingForTheSameRestitution) {
  // Without the attractive pull at the end of contact the grains leave faster.
  for (int n : {30, 1000}) {
    const double dt = time_step_for_steps(n);
    const double kept = damping_for_restitution_numerical_reduced_mass(k, pair_mass, 0.65, dt,
                                                                       AttractiveForce::Kept);
    const double clipped = damping_for_restitution_numerical_reduced_mass(
        k, pair_mass, 0.65, dt, AttractiveForce::Clipped);
    EXPECT_GT(clipped, 1.05 * kept) << n;
  }
}

TEST(Numerical, ElasticCollisionNeedsNoDamping) {
  const double dt = time_step_for_steps(30);
  // The undamped Verlet collision returns e = 1 to O((omega dt)^2) per phase.
  const double e0 = restitution_for_damping_numerical_reduced_mass(k, pair_mass, 0.0, dt,
                                                                   AttractiveForce::Kept);
  EXPECT_NEAR(e0, 1.0, std::pow(std::sqrt(k / pair_mass) * dt, 2));
  const double g = damping_for_restitution_numerical_reduced_mass(k, pair_mass, 1.0, dt,
                                                                  AttractiveForce::Kept);
  EXPECT_LT(g, 1e-6 * std::sqrt(k * pair_mass));
}

TEST(Numerical, SimulatedCollisionLastsTheCollisionTime) {
  const double g = damping_for_restitution_reduced_mass(k, pair_mass, 0.65);
  const double dt = time_step_for_steps(200);
  const SimulatedCollision c =
      simulate_collision_reduced_mass(k, pair_mass, g, dt, AttractiveForce::Kept, 0.5);
  ASSERT_TRUE(c.separated);
  // Contact is seen at whole steps: the duration is t_c to within one step.
  EXPECT_NEAR(c.duration, collision_time_reduced_mass(k, pair_mass, g), dt);
}

TEST(Numerical, RejectsAStepTooCoarseToCalibrate) {
  const double dt = 1.01 / std::sqrt(k / pair_mass);
  EXPECT_THROW((void)damping_for_restitution_numerical_reduced_mass(k, pair_mass, 0.65, dt,
                                                                    AttractiveForce::Kept),
               std::invalid_argument);
  EXPECT_THROW((void)damping_for_restitution_reduced_mass(k, pair_mass, 0.0), std::invalid_argument);
  EXPECT_THROW((void)damping_for_restitution_reduced_mass(k, -1.0, 0.5), std::invalid_argument);
}

}  // namespace
