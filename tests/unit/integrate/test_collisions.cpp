// Simulated binary collisions and wall bounces through the real kernels and integrator
// return the calibrated restitution (model.md §2).
//
// Tolerance, derived from the step: the dashpot force jumps on (at gamma v_in) and off (at
// gamma e v_in) inside a step, and the integrator can misplace up to one step's worth of
// that impulse at entry and at exit, so one collision's e may differ from the
// phase-averaged calibration by up to (gamma dt/m)(1 + e)/2 = zeta omega_0 dt (1 + e).
// The average over many entry phases differs from the 16-phase calibration by the
// midpoint rule's error, at most the per-collision bound / 16.
#include <gtest/gtest.h>

#include <cmath>

#include "contact/restitution.hpp"
#include "integrate/collision_check.hpp"
#include "integrate/verlet.hpp"

namespace {
using namespace saltation;
using contact::AttractiveForce;
using contact::ContactParams;

constexpr double d = 200e-6;  // [m]
const double m_mean = core::sphere_mass(d, 2650.0);
// The 3-D kernels and the 1-D calibration do the same arithmetic on different absolute
// positions; rounding of ~1e-18 m on overlaps of ~1e-5 m, amplified over ~30 steps.
constexpr double kSameArithmetic = 1e-9;

double phase_bound(double restitution, double gamma, double mass, double stiffness, double dt) {
  const double omega = std::sqrt(stiffness / mass);
  const double zeta = gamma / (2.0 * std::sqrt(stiffness * mass));
  return zeta * omega * dt * (1.0 + restitution);
}

double binary_collision(const contact::ContactLaw& law, double dt, double d0, double d1,
                        const Eigen::Vector3d& dir, double phase) {
  return integrate::measure_binary_collision(law, dt, d0, d1, 2650.0, dir, 1.0, phase).restitution;
}

double wall_bounce(const contact::ContactLaw& law, double dt, double phase) {
  return integrate::measure_wall_bounce(law, dt, d, 2650.0, 1.0, phase).restitution;
}

struct Case {
  AttractiveForce attractive;
  double restitution;
};

class Collisions : public ::testing::TestWithParam<Case> {};

TEST_P(Collisions, BinaryCollisionReturnsTheTargetRestitution) {
  ContactParams p;
  p.attractive_force = GetParam().attractive;
  p.restitution = GetParam().restitution;
  const double dt = integrate::time_step_for(p, m_mean);  // 30 steps for the mean pair
  const contact::ContactLaw law = contact::make_contact_law(p, dt, m_mean);
  const double e = p.restitution;
  const double bound = phase_bound(e, law.mean_pair_damping, 0.5 * m_mean, p.stiffness, dt);
  const Eigen::Vector3d dir = Eigen::Vector3d(0.3, -0.2, 0.9).normalized();
  const int phases = 64;
  double sum = 0.0;
  for (int k = 0; k < phases; ++k) {
    const double phase = (k + 0.5) / phases;
    const double measured = binary_collision(law, dt, d, d, dir, phase);
    EXPECT_NEAR(measured, e, bound) << "phase " << phase;
    sum += measured;
    // The 3-D step is the calibration's 1-D step, operation for operation.
    const double one_d = contact::simulate_collision_reduced_mass(
                             p.stiffness, 0.5 * m_mean, law.mean_pair_damping, dt,
                             p.attractive_force, phase)
                             .restitution;
    EXPECT_NEAR(measured, one_d, kSameArithmetic) << "phase " << phase;
  }
  EXPECT_NEAR(sum / phases, e, bound / 16.0);
}

TEST_P(Collisions, UnequalPairGetsTheTargetRestitutionToo) {
  ContactParams p;
  p.attractive_force = GetParam().attractive;
  p.restitution = GetParam().restitution;
  const double dt = integrate::time_step_for(p, m_mean);
  const contact::ContactLaw law = contact::make_contact_law(p, dt, m_mean);
  const double m0 = core::sphere_mass(0.75 * d, 2650.0), m1 = core::sphere_mass(1.25 * d, 2650.0);
  const double mij = m0 * m1 / (m0 + m1);
  const double g = contact::pair_damping(law, mij);
  const double bound = phase_bound(p.restitution, g, mij, p.stiffness, dt);
  double sum = 0.0;
  for (int k = 0; k < 16; ++k)
    sum += binary_collision(law, dt, 0.75 * d, 1.25 * d, Eigen::Vector3d::UnitX(), (k + 0.5) / 16);
  // gamma_ij keeps the mean pair's damping ratio; the pair's own omega_0 dt differs, which
  // moves e by less than the phase bound (the calibration's dt-dependence is first order).
  EXPECT_NEAR(sum / 16, p.restitution, bound);
}

TEST_P(Collisions, WallBounceReturnsTheWallRestitution) {
  ContactParams p;
  p.attractive_force = GetParam().attractive;
  p.wall_restitution = GetParam().restitution;
  const double dt = integrate::time_step_for(p, m_mean);
  const contact::ContactLaw law = contact::make_contact_law(p, dt, m_mean);
  const double e = p.wall_restitution;
  const double bound = phase_bound(e, law.mean_wall_damping, m_mean, p.wall_stiffness, dt);
  double sum = 0.0;
  const int phases = 64;
  for (int k = 0; k < phases; ++k) {
    const double phase = (k + 0.5) / phases;
    const double measured = wall_bounce(law, dt, phase);
    EXPECT_NEAR(measured, e, bound) << "phase " << phase;
    sum += measured;
  }
  EXPECT_NEAR(sum / phases, e, bound / 16.0);
}

INSTANTIATE_TEST_SUITE_P(Options, Collisions,
                         ::testing::Values(Case{AttractiveForce::Kept, 0.65},
                                           Case{AttractiveForce::Clipped, 0.65},
                                           Case{AttractiveForce::Kept, 0.5},
                                           Case{AttractiveForce::Kept, 0.9}));

}  // namespace
