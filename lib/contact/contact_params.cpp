#include "contact/contact_params.hpp"

#include <cmath>

#include <fmt/core.h>

namespace saltation::contact {
namespace {
void check_positive(std::vector<std::string>& out, const char* name, double v, const char* unit) {
  if (!(v > 0.0) || !std::isfinite(v))
    out.push_back(fmt::format("contact.{} = {} {}: must be finite and > 0", name, v, unit));
}
void check_restitution(std::vector<std::string>& out, const char* name, double v) {
  if (!(v > 0.0 && v <= 1.0))
    out.push_back(fmt::format("contact.{} = {}: must be in (0, 1]", name, v));
}
}  // namespace

std::vector<std::string> ContactParams::validate() const {
  std::vector<std::string> out;
  check_positive(out, "stiffness", stiffness, "N/m");
  check_positive(out, "wall_stiffness", wall_stiffness, "N/m");
  check_restitution(out, "restitution", restitution);
  check_restitution(out, "wall_restitution", wall_restitution);
  if (!(constant_damping >= 0.0) || !std::isfinite(constant_damping))
    out.push_back(fmt::format("contact.constant_damping = {} kg/s: must be finite and >= 0",
                              constant_damping));
  return out;
}

std::vector<std::string> ContactParams::warnings() const {
  std::vector<std::string> out;
  if (dashpot_direction == DashpotDirection::NormalOnly)
    out.emplace_back(
        "contact.dashpot_direction = normal-only: nothing takes streamwise momentum out of the "
        "bed, which can slide downwind under the wind's stress (model.md §2)");
  return out;
}

const char* to_string(DashpotDirection v) {
  return v == DashpotDirection::FullVelocity ? "full-velocity" : "normal-only";
}
const char* to_string(DampingScheme v) {
  switch (v) {
    case DampingScheme::PerPairRestitution: return "per-pair-restitution";
    case DampingScheme::MassProportional: return "mass-proportional";
    case DampingScheme::Constant: return "constant";
  }
  return "?";
}
const char* to_string(AttractiveForce v) { return v == AttractiveForce::Kept ? "kept" : "clipped"; }
const char* to_string(Calibration v) {
  return v == Calibration::Numerical ? "numerical" : "closed-form";
}

}  // namespace saltation::contact
