#include "contact/restitution.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <fmt/core.h>

#include "core/constants.hpp"

namespace saltation::contact {
namespace {

void require_positive(const char* what, double v) {
  if (!(v > 0.0) || !std::isfinite(v))
    throw std::invalid_argument(fmt::format("{} = {}: must be finite and > 0", what, v));
}

}  // namespace

double damping_for_restitution_reduced_mass(double stiffness, double reduced_mass,
                                            double restitution) {
  require_positive("stiffness [N/m]", stiffness);
  require_positive("reduced_mass [kg]", reduced_mass);
  if (!(restitution > 0.0 && restitution <= 1.0))
    throw std::invalid_argument(fmt::format("restitution = {}: must be in (0, 1]", restitution));
  const double l = std::log(restitution);
  return 2.0 * std::sqrt(stiffness * reduced_mass) * std::abs(l) / std::sqrt(core::pi * core::pi + l * l);
}

double restitution_for_damping_reduced_mass(double stiffness, double reduced_mass, double damping) {
  require_positive("stiffness [N/m]", stiffness);
  require_positive("reduced_mass [kg]", reduced_mass);
  if (!(damping >= 0.0) || !std::isfinite(damping))
    throw std::invalid_argument(fmt::format("damping = {} kg/s: must be finite and >= 0", damping));
  const double zeta = damping / (2.0 * std::sqrt(stiffness * reduced_mass));
  if (zeta >= 1.0) return 0.0;
  return std::exp(-zeta * core::pi / std::sqrt(1.0 - zeta * zeta));
}

double collision_time_reduced_mass(double stiffness, double reduced_mass, double damping) {
  require_positive("stiffness [N/m]", stiffness);
  require_positive("reduced_mass [kg]", reduced_mass);
  if (!(damping >= 0.0) || !std::isfinite(damping))
    throw std::invalid_argument(fmt::format("damping = {} kg/s: must be finite and >= 0", damping));
  const double w2 = stiffness / reduced_mass - damping * damping / (4.0 * reduced_mass * reduced_mass);
  if (w2 <= 0.0) return std::numeric_limits<double>::infinity();
  return core::pi / std::sqrt(w2);
}

SimulatedCollision simulate_collision_reduced_mass(double stiffness, double reduced_mass,
                                                   double damping, double time_step,
                                                   AttractiveForce attractive, double entry_phase) {
  require_positive("stiffness [N/m]", stiffness);
  require_positive("reduced_mass [kg]", reduced_mass);
  require_positive("time_step [s]", time_step);
  if (!(entry_phase > 0.0 && entry_phase <= 1.0))
    throw std::invalid_argument(fmt::format("entry_phase = {}: must be in (0, 1]", entry_phase));
  // The same kick–drift–kick as integrate::kick/drift (kept in step with them by the
  // integrate tests, which compare this against a full 3-D collision). Contact cannot
  // call integrate: integrate depends on contact. overlap = delta, approach = -v_n.
  const double dt = time_step, h = 0.5 * time_step, inv_m = 1.0 / reduced_mass;
  const double approach0 = 1.0;  // [m/s]; the law is linear, so e does not depend on it
  double approach = approach0;
  double overlap = -entry_phase * approach0 * dt;
  double force = 0.0;  // repulsive normal force [N]
  SimulatedCollision out;
  // Generous cap: an underdamped contact lasts about pi/omega_0; overdamped ones may creep.
  const double omega0 = std::sqrt(stiffness * inv_m);
  const auto max_steps = static_cast<std::uint64_t>(200.0 * core::pi / (omega0 * dt)) + 1000;
  bool touched = false;
  for (std::uint64_t s = 0; s < max_steps + 2; ++s) {
    approach -= h * force * inv_m;
    overlap += dt * approach;
    if (overlap > 0.0) {
      // Force on the grains at the new overlap from the half-step velocity (model.md §3).
      force = stiffness * overlap + damping * approach;
      if (attractive == AttractiveForce::Clipped && force < 0.0) force = 0.0;
      touched = true;
      ++out.steps;
    } else {
      force = 0.0;
    }
    approach -= h * force * inv_m;
    if (touched && overlap <= 0.0) {
      out.separated = true;
      break;
    }
  }
  out.restitution = out.separated ? -approach / approach0 : 0.0;
  out.duration = static_cast<double>(out.steps) * dt;
  return out;
}

double restitution_for_damping_numerical_reduced_mass(double stiffness, double reduced_mass,
                                                      double damping, double time_step,
                                                      AttractiveForce attractive) {
  double sum = 0.0;
  for (int p = 0; p < calibration_phases; ++p) {
    const double phase = (p + 0.5) / calibration_phases;
    sum += simulate_collision_reduced_mass(stiffness, reduced_mass, damping, time_step, attractive,
                                           phase)
               .restitution;
  }
  return sum / calibration_phases;
}

double damping_for_restitution_numerical_reduced_mass(double stiffness, double reduced_mass,
                                                      double restitution, double time_step,
                                                      AttractiveForce attractive) {
  require_positive("stiffness [N/m]", stiffness);
  require_positive("reduced_mass [kg]", reduced_mass);
  require_positive("time_step [s]", time_step);
  if (!(restitution > 0.0 && restitution <= 1.0))
    throw std::invalid_argument(fmt::format("restitution = {}: must be in (0, 1]", restitution));
  const double omega_dt = std::sqrt(stiffness / reduced_mass) * time_step;
  if (omega_dt >= 1.0)
    throw std::invalid_argument(fmt::format(
        "time_step = {} s: omega_0 dt = {} for stiffness {} N/m and mass {} kg; the numerical "
        "calibration needs omega_0 dt < 1 (more than ~3 steps per collision)",
        time_step, omega_dt, stiffness, reduced_mass));
  auto e_of = [&](double g) {
    return restitution_for_damping_numerical_reduced_mass(stiffness, reduced_mass, g, time_step,
                                                          attractive);
  };
  if (e_of(0.0) <= restitution) return 0.0;
  // Bracket: the closed form is a good guess; widen until e(hi) < target.
  double lo = 0.0;
  const double critical = 2.0 * std::sqrt(stiffness * reduced_mass);
  double hi = std::max(
      2.0 * damping_for_restitution_reduced_mass(stiffness, reduced_mass, restitution),
      1e-3 * critical);
  while (e_of(hi) > restitution) {
    lo = hi;
    hi *= 2.0;
    if (hi > 64.0 * critical)
      throw std::runtime_error(fmt::format(
          "restitution calibration: no damping up to {} kg/s gives e = {}", hi, restitution));
  }
  // e(gamma) decreases monotonically; bisect until the bracket stops shrinking.
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    if (mid <= lo || mid >= hi) break;
    if (e_of(mid) > restitution) lo = mid; else hi = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace saltation::contact
