#include "contact/contact_law.hpp"

#include <stdexcept>

#include <fmt/core.h>

#include "contact/restitution.hpp"

namespace saltation::contact {
namespace {

double calibrated_damping(const ContactParams& p, double stiffness, double mass, double e,
                          double dt) {
  return p.calibration == Calibration::ClosedForm
             ? damping_for_restitution_reduced_mass(stiffness, mass, e)
             : damping_for_restitution_numerical_reduced_mass(stiffness, mass, e, dt,
                                                              p.attractive_force);
}

double coefficient(DampingScheme scheme, double gamma, double mass) {
  switch (scheme) {
    case DampingScheme::PerPairRestitution: return gamma / std::sqrt(mass);
    case DampingScheme::MassProportional: return gamma / mass;
    case DampingScheme::Constant: return gamma;
  }
  return 0.0;
}

}  // namespace

ContactLaw make_contact_law(const ContactParams& params, double time_step, double mean_grain_mass) {
  std::vector<std::string> problems = params.validate();
  if (!(time_step > 0.0) || !std::isfinite(time_step))
    problems.push_back(fmt::format("time_step = {} s: must be finite and > 0", time_step));
  if (!(mean_grain_mass > 0.0) || !std::isfinite(mean_grain_mass))
    problems.push_back(fmt::format("mean_grain_mass = {} kg: must be finite and > 0", mean_grain_mass));
  if (!problems.empty()) {
    std::string msg = "invalid contact parameters:";
    for (const auto& s : problems) msg += "\n  " + s;
    throw std::invalid_argument(msg);
  }
  ContactLaw law;
  law.stiffness = params.stiffness;
  law.wall_stiffness = params.wall_stiffness;
  law.dashpot_direction = params.dashpot_direction;
  law.damping_scheme = params.damping_scheme;
  law.attractive_force = params.attractive_force;
  law.calibration = params.calibration;
  law.time_step = time_step;
  law.mean_grain_mass = mean_grain_mass;
  law.target_restitution = params.restitution;
  law.target_wall_restitution = params.wall_restitution;

  const double pair_mass = 0.5 * mean_grain_mass;  // reduced mass of two mean grains
  law.mean_pair_damping =
      (params.damping_scheme == DampingScheme::Constant && params.constant_damping > 0.0)
          ? params.constant_damping
          : calibrated_damping(params, params.stiffness, pair_mass, params.restitution, time_step);
  law.mean_wall_damping = calibrated_damping(params, params.wall_stiffness, mean_grain_mass,
                                             params.wall_restitution, time_step);
  law.pair_damping_coefficient = coefficient(law.damping_scheme, law.mean_pair_damping, pair_mass);
  law.wall_damping_coefficient =
      coefficient(law.damping_scheme, law.mean_wall_damping, mean_grain_mass);
  return law;
}

}  // namespace saltation::contact
