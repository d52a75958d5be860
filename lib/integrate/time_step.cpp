#include "integrate/verlet.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/core.h>

#include "contact/restitution.hpp"

namespace saltation::integrate {

double time_step_for(const contact::ContactParams& params, double smallest_grain_mass,
                     int steps_per_collision) {
  std::vector<std::string> problems = params.validate();
  if (steps_per_collision < min_steps_per_collision)
    problems.push_back(fmt::format("steps_per_collision = {}: must be >= {} (model.md §3)",
                                   steps_per_collision, min_steps_per_collision));
  if (!(smallest_grain_mass > 0.0) || !std::isfinite(smallest_grain_mass))
    problems.push_back(
        fmt::format("smallest_grain_mass = {} kg: must be finite and > 0", smallest_grain_mass));
  if (!problems.empty()) {
    std::string msg = "cannot derive the time step:";
    for (const auto& s : problems) msg += "\n  " + s;
    throw std::invalid_argument(msg);
  }
  using namespace contact;
  const double m_pair = 0.5 * smallest_grain_mass;
  const double t_pair = collision_time_reduced_mass(
      params.stiffness, m_pair,
      damping_for_restitution_reduced_mass(params.stiffness, m_pair, params.restitution));
  const double t_wall = collision_time_reduced_mass(
      params.wall_stiffness, smallest_grain_mass,
      damping_for_restitution_reduced_mass(params.wall_stiffness, smallest_grain_mass,
                                           params.wall_restitution));
  return std::min(t_pair, t_wall) / steps_per_collision;
}

}  // namespace saltation::integrate
