#pragma once
// What `saltation space` runs (model.md §11, issue 30): a long periodic box with u*_1 on its
// first half and u*_2 on its second, per pair of shear velocities, a number of samples from
// one bed, for a time; and the window over which the slabs are averaged. The configurations
// are a base configuration with the long box (the bed grains and the launched grains scaled
// with the length, so the bed keeps its depth) and the space.* keys set.
#include <cstddef>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "ensemble/sweep.hpp"
#include "sim/config.hpp"
#include "sim/results_folder.hpp"

namespace saltation::space {

struct WindStep {
  double shear_velocity_1 = 1.0;  ///< u*_1 on x in [0, L/2) [m/s]
  double shear_velocity_2 = 1.2;  ///< u*_2 on x in [L/2, L) [m/s]
};

struct SpaceSpec {
  double box_length_diameters = 2000.0;   ///< L [d]
  double slab_length_diameters = 50.0;    ///< [d]; divides L/2, so that both steps lie on slab boundaries
  std::vector<WindStep> steps{{1.0, 1.2}};
  std::size_t samples = 4;
  double end_time = 1.5;       ///< [s] simulated time of each sample
  double window_begin = 0.5;   ///< [s] the quasi-steady window is [window_begin, end_time]
  /// Which "above the bed" the flux is counted with: "" = above each slab's h, or a counting
  /// suffix of the run files ("above_2d", "faster_0.1mps"; model.md §8.1).
  std::string selection;
  int replicates = 1000;       ///< bootstrap replicates of every interval [-]
  /// A `saltation reproduce` folder of the same model (homogeneous_reference.hpp): its Q_s at
  /// the pairs' u* anchor the whole-box fit, and its time-fit L_s is reported beside the
  /// spatial ones. Empty: no anchored fit. An analysis input: not part of the folder's identity.
  std::filesystem::path homogeneous;
  /// A `saltation reproduce` folder of the same model with step responses (--step-targets):
  /// its step from u*_1 to u*_2, in time, is reported beside the spatial readings. Empty: none.
  std::filesystem::path step_reference;
};

/// Every problem of `spec` with `base`, each naming the option and its allowed range.
[[nodiscard]] std::vector<std::string> validate(const SpaceSpec& spec, const sim::SimulationConfig& base);

/// The bed's configuration: `base` in the long box (custom geometry, bed and launched grains
/// scaled by L / the base's length).
[[nodiscard]] sim::SimulationConfig bed_config(const SpaceSpec& spec, const sim::SimulationConfig& base);
/// A step's configuration: the bed's with the slabs, u*_1 = wind.shear_velocity, u*_2 over
/// [L/2, L) and time.end_time.
[[nodiscard]] sim::SimulationConfig step_config(const SpaceSpec& spec, const sim::SimulationConfig& base,
                                                const WindStep& step);
/// "step_1.00_1.20"
[[nodiscard]] std::string step_label(const WindStep& step);

/// One sweep point per step, `spec.samples` each, in `folder` (runs/<label>/sample_<k>.h5,
/// reduced/<label>/sample_<k>.h5): the sweep machinery's streams, so adding a step or samples never
/// changes existing ones.
[[nodiscard]] ensemble::SweepPlan space_plan(const SpaceSpec& spec, const sim::SimulationConfig& base,
                                             const std::filesystem::path& folder);

/// What a space folder holds, for sim::results_conflict: preset "space", the bed's
/// configuration with the slab keys, every step's two u* in order, the samples.
[[nodiscard]] sim::ResultsIdentity space_identity(const SpaceSpec& spec, const std::string& config_toml);

/// <folder>/space-record.json: the identity and the spec, written before anything runs.
[[nodiscard]] std::filesystem::path record_file(const std::filesystem::path& folder);
[[nodiscard]] nlohmann::json space_record(const SpaceSpec& spec, const sim::ResultsIdentity& identity);
/// The identity a record holds; throws std::runtime_error naming the file if it is not one.
[[nodiscard]] sim::ResultsIdentity identity_in(const nlohmann::json& record, const std::filesystem::path& file);

}  // namespace saltation::space
