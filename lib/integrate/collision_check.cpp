#include "integrate/collision_check.hpp"

#include <algorithm>
#include <stdexcept>

#include <fmt/core.h>

#include "contact/restitution.hpp"
#include "integrate/dem_step.hpp"
#include "integrate/verlet.hpp"

namespace saltation::integrate {
namespace {

// Steps until the contact counted by `counter` has begun and ended.
MeasuredCollision run_through_contact(core::ParticleState& s, const core::PeriodicBox& box,
                                      const contact::ContactLaw& law, double dt, double skin,
                                      std::uint64_t contact::ContactStats::*counter) {
  neighbor::VerletList neighbors(skin);
  const DemStepInput in{box, law, Eigen::Vector3d::Zero(), dt};
  contact::ContactStats stats;
  compute_dem_forces(s, neighbors, in, stats);
  bool touched = false;
  std::uint64_t steps_in_contact = 0;
  // Far beyond any underdamped contact at >= 3 steps per collision.
  const std::uint64_t max_steps = 10'000'000;
  for (std::uint64_t step = 0; step < max_steps; ++step) {
    const std::uint64_t before = stats.*counter;
    step_dem(s, neighbors, in, stats);
    const bool touching = stats.*counter > before;
    if (touched && !touching) {
      MeasuredCollision out;
      out.contact_time = static_cast<double>(steps_in_contact) * dt;
      out.max_overlap_ratio = stats.max_overlap_ratio;
      return out;
    }
    touched = touched || touching;
    steps_in_contact += touching ? 1 : 0;
  }
  throw std::runtime_error(fmt::format("collision did not end within {} steps of {} s (overdamped?)",
                                       max_steps, dt));
}

void check_phase(double phase, double speed) {
  if (!(phase > 0.0 && phase <= 1.0))
    throw std::invalid_argument(fmt::format("phase = {}: must be in (0, 1]", phase));
  if (!(speed > 0.0))
    throw std::invalid_argument(fmt::format("speed = {} m/s: must be > 0", speed));
}

}  // namespace

MeasuredCollision measure_binary_collision(const contact::ContactLaw& law, double time_step,
                                           double d0, double d1, double density,
                                           const Eigen::Vector3d& direction, double speed,
                                           double phase) {
  check_phase(phase, speed);
  const Eigen::Vector3d n = direction.normalized();
  const double d = std::max(d0, d1);
  const core::PeriodicBox box{.length_x = 20 * d, .length_y = 20 * d, .height = 40 * d};
  core::ParticleState s;
  const Eigen::Vector3d centre(10 * d, 10 * d, 20 * d);
  s.add_grain(centre, d0, density);
  s.add_grain(centre + n * (0.5 * (d0 + d1) + phase * speed * time_step), d1, density);
  s.velocity.col(0) = 0.5 * speed * n;
  s.velocity.col(1) = -0.5 * speed * n;
  MeasuredCollision out = run_through_contact(s, box, law, time_step, 0.2 * d,
                                              &contact::ContactStats::contacts);
  out.restitution = (s.velocity.col(1) - s.velocity.col(0)).dot(n) / speed;
  return out;
}

MeasuredCollision measure_wall_bounce(const contact::ContactLaw& law, double time_step,
                                      double diameter, double density, double speed, double phase) {
  check_phase(phase, speed);
  const double d = diameter;
  const core::PeriodicBox box{.length_x = 20 * d, .length_y = 20 * d, .height = 40 * d};
  core::ParticleState s;
  s.add_grain(Eigen::Vector3d(10 * d, 10 * d, 0.5 * d + phase * speed * time_step), d, density);
  s.velocity.col(0) = Eigen::Vector3d(0, 0, -speed);
  MeasuredCollision out = run_through_contact(s, box, law, time_step, 0.2 * d,
                                              &contact::ContactStats::wall_contacts);
  out.restitution = s.velocity(2, 0) / speed;
  return out;
}

namespace {
template <class Measure>
RestitutionSpread over_phases(int phases, Measure measure) {
  RestitutionSpread s;
  for (int k = 0; k < phases; ++k) {
    const MeasuredCollision c = measure((k + 0.5) / phases);
    s.mean += c.restitution / phases;
    s.contact_time += c.contact_time / phases;
    s.min = std::min(s.min, c.restitution);
    s.max = std::max(s.max, c.restitution);
    s.max_overlap = std::max(s.max_overlap, c.max_overlap_ratio);
  }
  return s;
}
}  // namespace

CalibrationCheck check_calibration(const CalibrationCheckInput& o) {
  CalibrationCheck out;
  out.mean_grain_mass = core::sphere_mass(o.mean_diameter, o.density);
  const double m_min = core::sphere_mass(o.min_diameter_ratio * o.mean_diameter, o.density);
  const double dt = o.time_step > 0.0 ? o.time_step : time_step_for(o.contact, m_min, o.steps_per_collision);
  out.time_step = dt;
  const contact::ContactLaw law = contact::make_contact_law(o.contact, dt, out.mean_grain_mass);
  out.law = law;
  const double m_pair = 0.5 * out.mean_grain_mass;
  out.collision_time_pair = contact::collision_time_reduced_mass(o.contact.stiffness, m_pair, law.mean_pair_damping);
  out.collision_time_wall =
      contact::collision_time_reduced_mass(o.contact.wall_stiffness, out.mean_grain_mass, law.mean_wall_damping);
  const double d = o.mean_diameter;
  out.mean_pair = over_phases(o.phases, [&](double phase) {
    return measure_binary_collision(law, dt, d, d, o.density, Eigen::Vector3d::UnitZ(), 1.0, phase);
  });
  out.wall = over_phases(o.phases, [&](double phase) {
    return measure_wall_bounce(law, dt, d, o.density, 1.0, phase);
  });
  out.small_large = over_phases(o.phases, [&](double phase) {
    return measure_binary_collision(law, dt, o.min_diameter_ratio * d, (2.0 - o.min_diameter_ratio) * d, o.density,
                                    Eigen::Vector3d::UnitZ(), 1.0, phase);
  });
  out.closed_form_pair_damping =
      contact::damping_for_restitution_reduced_mass(o.contact.stiffness, m_pair, o.contact.restitution);
  out.closed_form_wall_damping =
      contact::damping_for_restitution_reduced_mass(o.contact.wall_stiffness, out.mean_grain_mass,
                                                    o.contact.wall_restitution);
  return out;
}

}  // namespace saltation::integrate
