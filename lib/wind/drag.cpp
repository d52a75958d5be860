#include "wind/drag.hpp"

#include <fmt/core.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/constants.hpp"

namespace saltation::wind {

std::vector<std::string> DragParams::validate() const {
  std::vector<std::string> problems;
  if (!(fluid_density > 0.0) || !std::isfinite(fluid_density))
    problems.push_back(fmt::format("drag.fluid_density = {} kg/m^3: must be finite and > 0",
                                   fluid_density));
  if (!(kinematic_viscosity > 0.0) || !std::isfinite(kinematic_viscosity))
    problems.push_back(fmt::format(
        "drag.kinematic_viscosity = {} m^2/s: must be finite and > 0", kinematic_viscosity));
  return problems;
}

double drag_coefficient(double reynolds) {
  if (!(reynolds > 0.0))
    throw std::invalid_argument(
        fmt::format("drag_coefficient: reynolds = {}: must be > 0", reynolds));
  return std::pow(std::pow(32.0 / reynolds, 2.0 / 3.0) + 1.0, 1.5);
}

DragFactors drag_factors(double diameter, const DragParams& params) {
  const double a = 32.0 * params.kinematic_viscosity / diameter;
  return {core::pi / 8.0 * params.fluid_density * diameter * diameter, std::cbrt(a * a)};
}

Eigen::Vector3d drag_force(double diameter, const Eigen::Vector3d& relative_velocity,
                           const DragParams& params) {
  return drag_rate(drag_factors(diameter, params), relative_velocity.squaredNorm()) *
         relative_velocity;
}

double settling_velocity(double diameter, double grain_density, double gravity,
                         const DragParams& params) {
  const double weight = grain_density * core::pi / 6.0 * diameter * diameter * diameter * gravity;
  const DragFactors f = drag_factors(diameter, params);
  const auto excess = [&](double w) { return drag_rate(f, w * w) * w - weight; };
  // The drag grows without bound in w, so doubling finds an upper bracket.
  double lo = 0.0, hi = 1.0;
  while (excess(hi) < 0.0) hi *= 2.0;
  for (int i = 0; i < 200 && hi - lo > 4.0 * std::numeric_limits<double>::epsilon() * hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    (excess(mid) < 0.0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace saltation::wind
