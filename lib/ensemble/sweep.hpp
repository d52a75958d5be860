#pragma once
// A shear-velocity sweep: samples per u* from one saved bed, run in parallel and reduced
// to one ensemble file per u* (model.md §7–8).
//
// Random streams (documented scheme): the bed uses stream 0 of run.seed; sample k at the
// i-th shear velocity of the sweep has run.sample = i * kSamplesPerShearVelocityStride + k
// and launches from stream 1 + run.sample (core::derive_seed), so every sample of every
// u* has its own stream and adding samples or shear velocities never changes existing ones.
#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "ensemble/job_runner.hpp"

namespace saltation::ensemble {

inline constexpr std::uint64_t kSamplesPerShearVelocityStride = 1000;

struct SweepPoint {
  std::string label;               ///< folder/file name, e.g. "ustar_1.20"
  sim::SimulationConfig config;    ///< shear velocity (and anything else) set
  std::size_t shear_index = 0;     ///< i in the stream scheme
  /// Changes to single samples' configurations (k -> change), applied after run.sample is
  /// set: e.g. particle snapshots for one sample's movie, so the other files stay small.
  /// They must not change what the sample computes: the ensemble averages all alike.
  std::map<std::size_t, std::function<void(sim::SimulationConfig&)>> sample_overrides;
};

struct SweepPlan {
  std::vector<SweepPoint> points;
  std::size_t samples = 15;
  std::filesystem::path folder;    ///< runs/<label>/sample_<k>.h5, ensemble/<label>.h5
};

/// The default label of a shear velocity: "ustar_1.20".
[[nodiscard]] std::string shear_label(double shear_velocity);

/// The jobs of a plan, samples interleaved across the points (sample 0 of every point, then
/// sample 1, ...); `provenance_of` gives each job's provenance from its config. Writes nothing.
[[nodiscard]] std::vector<Job> planned_jobs(
    const SweepPlan& plan, const std::function<sim::Provenance(const sim::SimulationConfig&)>& provenance_of);

/// planned_jobs, and each output's folder made.
[[nodiscard]] std::vector<Job> sweep_jobs(
    const SweepPlan& plan, const std::function<sim::Provenance(const sim::SimulationConfig&)>& provenance_of);

[[nodiscard]] std::filesystem::path ensemble_file(const SweepPlan& plan, const SweepPoint& point);
[[nodiscard]] std::vector<std::filesystem::path> sample_files(const SweepPlan& plan, const SweepPoint& point);

/// The plan's existing files made with another configuration than the plan's: the samples
/// and their checkpoints (output_conflicts), each ensemble file and its companion (against
/// `provenance_of(point.config)`, what reduce_sweep records). One message per file, naming
/// it and each differing key; empty when the folder holds only this plan's configuration.
/// Writes nothing.
/// A file whose configuration cannot be read is listed too.
[[nodiscard]] std::vector<std::string> sweep_conflicts(
    const SweepPlan& plan, const std::function<sim::Provenance(const sim::SimulationConfig&)>& provenance_of);

/// Reduces every point whose samples are all finished; returns the ensemble files written.
std::vector<std::filesystem::path> reduce_sweep(
    const SweepPlan& plan, const std::function<sim::Provenance(const sim::SimulationConfig&)>& provenance_of);

}  // namespace saltation::ensemble
