#include "wind/wind_params.hpp"

#include <fmt/core.h>

#include <cmath>

namespace saltation::wind {

namespace {
void require_positive(std::vector<std::string>& problems, const char* field, double value,
                      const char* unit) {
  if (!(value > 0.0) || !std::isfinite(value))
    problems.push_back(fmt::format("wind.{} = {} {}: must be finite and > 0", field, value, unit));
}
}  // namespace

std::vector<std::string> WindParams::validate() const {
  std::vector<std::string> problems;
  require_positive(problems, "shear_velocity", shear_velocity, "m/s");
  require_positive(problems, "von_karman", von_karman, "");
  require_positive(problems, "roughness_length", roughness_length, "m");
  require_positive(problems, "grid_spacing", grid_spacing, "m");
  require_positive(problems, "tolerance", tolerance, "");
  if (!(update_interval >= 0.0) || !std::isfinite(update_interval))
    problems.push_back(
        fmt::format("wind.update_interval = {} s: must be finite and >= 0", update_interval));
  if (!(relaxation_weight > 0.0 && relaxation_weight <= 1.0))
    problems.push_back(
        fmt::format("wind.relaxation_weight = {}: must be in (0, 1]", relaxation_weight));
  if (max_sweeps < 3)
    problems.push_back(fmt::format("wind.max_sweeps = {}: must be >= 3 (the bracket alone "
                                   "takes two sweeps)", max_sweeps));
  if (instability_steps < 2)
    problems.push_back(
        fmt::format("wind.instability_steps = {}: must be >= 2", instability_steps));
  if (!(instability_threshold >= 0.0) || !std::isfinite(instability_threshold))
    problems.push_back(fmt::format("wind.instability_threshold = {}: must be finite and >= 0",
                                   instability_threshold));
  for (auto& p : drag.validate()) problems.push_back("wind." + p);
  return problems;
}

const char* to_string(Coupling c) {
  switch (c) {
    case Coupling::RootFind: return "root-find";
    case Coupling::TimeRelaxation: return "time-relaxation";
    case Coupling::Explicit: return "explicit";
  }
  return "?";
}
const char* to_string(ImaginaryRoot r) {
  return r == ImaginaryRoot::NegativeRoot ? "negative-root" : "zero";
}
const char* to_string(DragApplication a) {
  return a == DragApplication::AboveBed ? "above-bed" : "all-grains";
}

}  // namespace saltation::wind
