#pragma once
// The study file of `saltation study` (issue 27) into a study::StudySpec: the TOML face of a
// sensitivity study. Its keys (docs/study-file.md):
//
//   [study]
//   name = "unstated-choices"
//   config = ""                        # base configuration file (relative to this file); "": defaults
//   set = []                           # overrides of the base, key=value as `--set`
//   shear_velocities = [0.3, 0.5, 0.8, 1.2, 1.8]
//   samples = 6
//   end_time = 3.0
//
//   [[variation]]
//   name = "thick-bed"
//   reason = "model.md §7: twelve layers vs 1410 grains"
//   set = ['geometry.preset = "thick"']  # or: geometry_preset = "thick"
//   [[variation.at]]                     # optional: overrides at one u* only
//   shear_velocity = 0.3
//   set = ["bed_height.transport_base_offset_diameters = 1.1"]
//
// The base is variation "base" (no overrides), always first.
#include <filesystem>
#include <string_view>

#include "study/study_spec.hpp"

namespace saltation::app {

/// Parses a study; throws std::invalid_argument listing every problem at once: syntax,
/// unknown or mistyped keys (naming the allowed ones), every configuration error of every
/// variation (named), u* or end time set by a variation (the study sets them), an `at` u* not
/// in the study, and everything study::validate() finds. `base_dir` resolves `config`.
[[nodiscard]] study::StudySpec parse_study(std::string_view text, std::string_view source,
                                           const std::filesystem::path& base_dir);

/// Reads and parses a study file (a missing file is an error naming it).
[[nodiscard]] study::StudySpec load_study(const std::filesystem::path& file);

}  // namespace saltation::app
