#pragma once
// The homogeneous runs a space experiment is compared with (issue 30): a reproduction
// folder's fits.json, read for its saturated flux Q_s (the anchors of the periodic fit,
// analysis/periodic_relaxation.hpp) and its time-fit L_s at the space pairs' u*, under the
// counting the space analysis uses, and the step responses it holds (a `reproduce` with step
// targets: the same step as the space box's, in time). Nothing is mixed silently: its configuration is compared
// with the space run's, key by key, except the keys a long box changes by construction.
#include <filesystem>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "analysis/nonlinear_fit.hpp"

namespace saltation::space {

/// The fits.json table that counts as the space analysis does: "" (above each slab's h, the
/// solid-fraction h of the default configuration) -> "solid_fraction", a counting suffix
/// ("above_2d") -> itself.
[[nodiscard]] std::string homogeneous_table(const std::string& selection);

/// The keys that differ between a homogeneous box and a long box by construction: the
/// geometry, the launched grains (scaled with the length), the end time, the sweep's u* and
/// the space.* keys. Every other key must agree.
[[nodiscard]] bool differs_by_construction(const std::string& key);

struct HomogeneousPoint {
  double shear_velocity = 0.0;  ///< [m/s]
  /// A step response's start: the saturated state it steps from [m/s]; NaN for a launch
  double from_shear_velocity = std::numeric_limits<double>::quiet_NaN();
  analysis::Estimate saturated_flux;  ///< Q_s [kg/(m s)] with fits.json's ci_low/ci_high
  analysis::Estimate saturated_mass;  ///< M_s [kg/m²]
  analysis::Estimate saturated_velocity;  ///< V_s [m/s]
  nlohmann::json saturation_fit;      ///< fits.json's saturation_fit (L_s, window, bootstrap), as it is
};

struct HomogeneousReference {
  std::filesystem::path file;  ///< <folder>/fits.json
  std::string table;
  std::vector<HomogeneousPoint> points;  ///< the launches from rest (the table's points)
  std::vector<HomogeneousPoint> steps;   ///< its step responses (the table's step_response), if any
  [[nodiscard]] const HomogeneousPoint* at(double shear_velocity) const;
  /// The step response to `shear_velocity` from `from`, or nullptr.
  [[nodiscard]] const HomogeneousPoint* step(double from, double shear_velocity) const;
};

/// Reads `folder`/fits.json. Throws std::runtime_error naming the file and what is missing (no
/// file, no table of that selection, no config), or every key on which its configuration and
/// `space_config_toml` differ beyond differs_by_construction (another model is no reference).
[[nodiscard]] HomogeneousReference read_homogeneous_reference(const std::filesystem::path& folder,
                                                              const std::string& selection,
                                                              const std::string& space_config_toml);

}  // namespace saltation::space
