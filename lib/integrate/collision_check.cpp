#include "integrate/collision_check.hpp"

#include <stdexcept>

#include <fmt/core.h>

#include "integrate/dem_step.hpp"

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

}  // namespace saltation::integrate
