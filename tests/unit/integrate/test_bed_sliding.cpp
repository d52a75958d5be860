// model.md §2's reason for the full-velocity dashpot: a settled bed under a steady
// horizontal body force of the wind's size (rho_f u*^2 per unit footprint at u* = 1.2 m/s,
// spread over the top grains) stays nearly at rest with the default contacts and slides
// with the normal-only dashpot.
#include <gtest/gtest.h>

#include <cmath>

#include "integrate/dem_step.hpp"
#include "integrate/granular_bed.hpp"
#include "integrate/verlet.hpp"

namespace {
using namespace saltation;

constexpr double d = 200e-6;            // [m]
constexpr double air_density = 1.174;   // rho_f [kg/m^3]
constexpr double shear_velocity = 1.2;  // u* [m/s]
constexpr double push_time = 0.2;       // [s]

struct Outcome {
  double mean_vx;       ///< [m/s]
  double momentum_x;    ///< [kg m/s]
  double impulse;       ///< applied F t [N s]
};

Outcome push(core::ParticleState s, const core::PeriodicBox& box, contact::DashpotDirection dir,
             double dt) {
  contact::ContactParams p;
  p.dashpot_direction = dir;
  const contact::ContactLaw law = contact::make_contact_law(p, dt, s.mass.mean());
  // Top grains: centres within one mean diameter of the highest centre.
  const double z_top = s.position.row(2).maxCoeff();
  std::vector<Eigen::Index> top;
  for (Eigen::Index i = 0; i < s.position.cols(); ++i)
    if (s.position(2, i) > z_top - d) top.push_back(i);
  const double total = air_density * shear_velocity * shear_velocity * box.footprint();  // [N]
  const double per_grain = total / static_cast<double>(top.size());
  neighbor::VerletList neighbors(0.2 * d);
  const integrate::DemStepInput in{box, law, Eigen::Vector3d(0, 0, -9.81), dt};
  contact::ContactStats stats;
  auto forces = [&] {
    integrate::compute_dem_forces(s, neighbors, in, stats);
    for (Eigen::Index i : top) s.force(0, i) += per_grain;
  };
  forces();
  const double p0 = s.velocity.row(0).dot(s.mass.transpose());
  const auto steps = static_cast<int>(push_time / dt);
  for (int step = 0; step < steps; ++step) {
    integrate::kick(s.velocity, s.force, s.inv_mass, 0.5 * dt);
    integrate::drift(s.position, s.velocity, dt);
    for (Eigen::Index i = 0; i < s.position.cols(); ++i) box.wrap(s.position.col(i));
    forces();
    integrate::kick(s.velocity, s.force, s.inv_mass, 0.5 * dt);
  }
  return {s.velocity.row(0).mean(), s.velocity.row(0).dot(s.mass.transpose()) - p0,
          total * steps * dt};
}

TEST(BedSliding, FullVelocityDashpotHoldsTheBedNormalOnlyLetsItSlide) {
  const std::uint64_t seed = 2015;
  core::Rng rng(seed);
  const core::PeriodicBox box{.length_x = 10 * d, .length_y = 5 * d, .height = 60 * d};
  integrate::BedParams bed;
  bed.grains = 200;
  bed.max_settle_time = 2.0;
  contact::ContactParams defaults;
  const double d_min = d * (1.0 - bed.sizes.truncation_sigmas * bed.sizes.relative_std);
  const double dt = integrate::time_step_for(defaults, core::sphere_mass(d_min, bed.density));
  const contact::ContactLaw law = contact::make_contact_law(defaults, dt, core::sphere_mass(d, bed.density));
  const integrate::SettledBed settled = integrate::rain_and_settle(box, law, dt, bed, rng);
  std::printf("settled in %.3f s, KE/(N m g d) = %.3g\n", settled.settle_time, settled.kinetic_energy_ratio);
  ASSERT_LT(settled.kinetic_energy_ratio, bed.rest_kinetic_energy) << "seed " << seed;

  const Outcome full = push(settled.state, box, contact::DashpotDirection::FullVelocity, dt);
  const Outcome normal = push(settled.state, box, contact::DashpotDirection::NormalOnly, dt);
  std::printf("mean v_x after %.2f s: full-velocity %.3g m/s, normal-only %.3g m/s\n", push_time,
              full.mean_vx, normal.mean_vx);
  // Normal-only: the wall exerts no x force and the pair forces cancel, so the bed's
  // x-momentum grows by exactly the applied impulse (model.md §2: "growing at ~rho_f u*^2").
  EXPECT_NEAR(normal.momentum_x, normal.impulse, 1e-9 * normal.impulse);
  // ...and the whole bed slides: the impulse over the bed's mass.
  EXPECT_GT(normal.mean_vx, 0.1);
  // Full velocity: the wall's viscous drag on the bottom layer (~N_bottom gamma_w v)
  // balances the force at a creep of mm/s (model.md §2).
  EXPECT_LT(std::abs(full.mean_vx), 0.01);
  EXPECT_LT(std::abs(full.mean_vx), 0.05 * normal.mean_vx);
}

}  // namespace
