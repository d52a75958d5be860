// Conservation and dissipation through the full step: momentum in a periodic box, kinetic
// energy never rising under damping, bounded energy for elastic contacts.
#include <gtest/gtest.h>

#include <cmath>

#include "core/random.hpp"
#include "integrate/dem_step.hpp"
#include "integrate/verlet.hpp"

namespace {
using namespace saltation;

constexpr double d = 200e-6;  // [m]
const double m_mean = core::sphere_mass(d, 2650.0);

core::ParticleState random_gas(core::Rng& rng, std::size_t n, const core::PeriodicBox& box,
                               double z0, double z1, double speed) {
  core::ParticleState s;
  for (std::size_t i = 0; i < n; ++i) {
    s.add_grain({core::uniform(rng, 0, box.length_x), core::uniform(rng, 0, box.length_y),
                 core::uniform(rng, z0, z1)},
                core::uniform(rng, 0.7 * d, 1.3 * d), 2650.0);
    s.velocity.col(static_cast<Eigen::Index>(i)) =
        speed * Eigen::Vector3d(core::uniform(rng, -1, 1), core::uniform(rng, -1, 1),
                                core::uniform(rng, -1, 1));
  }
  return s;
}

// Gravity-free stepping of one state with one set of contact options.
struct GasRun {
  GasRun(const core::PeriodicBox& box, const contact::ContactParams& p, core::ParticleState initial)
      : state(std::move(initial)),
        dt(integrate::time_step_for(p, state.mass.minCoeff())),
        law(contact::make_contact_law(p, dt, state.mass.mean())),
        in{box, law, Eigen::Vector3d::Zero(), dt} {
    integrate::compute_dem_forces(state, neighbors, in, stats);
  }
  void step() { integrate::step_dem(state, neighbors, in, stats); }

  core::ParticleState state;
  double dt;
  contact::ContactLaw law;
  neighbor::VerletList neighbors{0.2 * d};
  integrate::DemStepInput in;
  contact::ContactStats stats;
};

double kinetic_energy(const core::ParticleState& s) {
  return 0.5 * s.velocity.colwise().squaredNorm().dot(s.mass.transpose());
}

TEST(Conservation, MomentumIsConservedInAPeriodicBox) {
  const std::uint64_t seed = 1234;
  core::Rng rng(seed);
  const core::PeriodicBox box{.length_x = 15 * d, .length_y = 5 * d, .height = 200 * d};
  core::ParticleState s = random_gas(rng, 150, box, 90 * d, 100 * d, 0.5);  // dense, overlapping
  for (auto dir : {contact::DashpotDirection::FullVelocity, contact::DashpotDirection::NormalOnly}) {
    contact::ContactParams p;
    p.dashpot_direction = dir;
    GasRun run(box, p, s);
    const Eigen::Vector3d p0 = run.state.velocity * run.state.mass;
    const double scale = (run.state.velocity.colwise().norm().transpose().cwiseProduct(run.state.mass)).sum();
    for (int step = 0; step < 1000; ++step) run.step();
    ASSERT_GT(run.stats.contacts, 10000u) << "seed " << seed;
    ASSERT_EQ(run.stats.wall_contacts, 0u);
    // Pair forces cancel exactly in each kick up to rounding, ~1e-16 of the momenta per step.
    constexpr double kRoundingPerStep = 1e-15;
    EXPECT_LT((run.state.velocity * run.state.mass - p0).norm(), 1000 * kRoundingPerStep * scale)
        << "seed " << seed << " " << contact::to_string(dir);
  }
}

TEST(Conservation, KineticEnergyNeverRisesUnderDamping) {
  // Between instants with no contact the energy is all kinetic, and damped collisions
  // (e = 0.65 loses 58 % of the normal energy) can only lower it; the integrator's elastic
  // error per collision is ~(omega dt)^2 ~ 1 % of the normal energy, far smaller.
  const std::uint64_t seed = 99;
  core::Rng rng(seed);
  const core::PeriodicBox box{.length_x = 20 * d, .length_y = 8 * d, .height = 400 * d};
  const core::ParticleState gas = random_gas(rng, 100, box, 195 * d, 205 * d, 1.0);
  // Each option once (two runs, not four: the sanitizer build runs this ~20x slower).
  const std::pair<contact::DashpotDirection, contact::AttractiveForce> options[] = {
      {contact::DashpotDirection::FullVelocity, contact::AttractiveForce::Kept},
      {contact::DashpotDirection::NormalOnly, contact::AttractiveForce::Clipped}};
  for (const auto& [dir, att] : options) {
      contact::ContactParams p;
      p.dashpot_direction = dir;
      p.attractive_force = att;
      GasRun run(box, p, gas);
      const core::ParticleState& s = run.state;
      const contact::ContactStats& stats = run.stats;
      const double ke0 = kinetic_energy(s);
      double last_free = -1.0;
      int free_instants = 0;
      for (int step = 0; step < 5000; ++step) {
        const std::uint64_t before = stats.contacts + stats.wall_contacts;
        run.step();
        if (stats.contacts + stats.wall_contacts != before) continue;
        const double ke = kinetic_energy(s);
        if (last_free >= 0.0) {
          // Free flight between contacts changes KE only by rounding.
          ASSERT_LE(ke, last_free * (1.0 + 1e-12)) << "seed " << seed << " step " << step << " "
                                                   << contact::to_string(dir) << " "
                                                   << contact::to_string(att);
        }
        last_free = ke;
        ++free_instants;
      }
      EXPECT_GT(free_instants, 100);
      // Not a tolerance: a check that the run had many collisions to test.
      EXPECT_LT(last_free, 0.8 * ke0) << "the gas should have cooled: too few collisions";
      std::printf("%s, %s: KE fell to %.3f of its start over %d contact-free instants\n",
                  contact::to_string(dir), contact::to_string(att), last_free / ke0, free_instants);
    }
}

TEST(Conservation, EnergyStaysBoundedForAnElasticContact) {
  // Two grains in a short periodic box collide elastically ~100 times. Störmer–Verlet
  // conserves a shadow energy: E oscillates by O((omega dt)^2) without drifting.
  const core::PeriodicBox box{.length_x = 3 * d, .length_y = 5 * d, .height = 200 * d};
  contact::ContactParams p;
  p.restitution = 1.0;
  p.calibration = contact::Calibration::ClosedForm;  // gamma = 0 exactly
  const double dt = integrate::time_step_for(p, m_mean);
  const contact::ContactLaw law = contact::make_contact_law(p, dt, m_mean);
  ASSERT_EQ(law.pair_damping_coefficient, 0.0);
  core::ParticleState s;
  s.add_grain({0.5 * d, 2.5 * d, 100 * d}, d, 2650.0);
  s.add_grain({2.0 * d, 2.5 * d, 100 * d}, d, 2650.0);
  s.velocity.col(0) = Eigen::Vector3d(0.5, 0, 0);
  s.velocity.col(1) = Eigen::Vector3d(-0.5, 0, 0);
  neighbor::VerletList neighbors(0.2 * d);
  const integrate::DemStepInput in{box, law, Eigen::Vector3d::Zero(), dt};
  contact::ContactStats stats;
  integrate::compute_dem_forces(s, neighbors, in, stats);
  auto energy = [&] {
    const double dx = core::PeriodicBox::minimum_image_1d(s.position(0, 0) - s.position(0, 1), box.length_x);
    const double delta = std::max(0.0, d - std::abs(dx));
    return kinetic_energy(s) + 0.5 * p.stiffness * delta * delta;
  };
  const double e0 = energy();
  const double omega_dt = std::sqrt(p.stiffness / (0.5 * m_mean)) * dt;
  const int steps = 20000;
  double max_dev_early = 0.0, max_dev_late = 0.0;
  for (int step = 0; step < steps; ++step) {
    integrate::step_dem(s, neighbors, in, stats);
    const double dev = std::abs(energy() / e0 - 1.0);
    (step < steps / 10 ? max_dev_early : max_dev_late) =
        std::max(step < steps / 10 ? max_dev_early : max_dev_late, dev);
  }
  ASSERT_GT(stats.contacts, 5000u);
  EXPECT_LT(max_dev_late, omega_dt * omega_dt);  // bounded at O((omega dt)^2)
  EXPECT_LT(max_dev_late, 1.5 * max_dev_early);  // and not drifting
}

}  // namespace
