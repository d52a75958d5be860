#pragma once
// The production step as `saltation bench --state saturated` times it: the default
// configuration at one shear velocity, wind on and coupled, continuing a stored saturated
// state (a checkpoint of a run from the paper's bed), with the recorder sampling as in
// `saltation run`. A quiet bed or relaunched grains would not measure the job: in steady
// transport hundreds of grains are aloft and the wind's root find runs every step.
#include <cstdint>
#include <filesystem>
#include <string>

#include "sim/config.hpp"
#include "sim/run_files.hpp"

namespace saltation::bench {

struct SaturatedState {
  sim::SimulationConfig config;
  sim::Checkpoint checkpoint;
  std::filesystem::path file;
  bool generated = false;  ///< made now (the cache held none for this configuration)
};

/// Where the cache in `dir` keeps the state at u* [m/s] after `spin_up` [s].
[[nodiscard]] std::filesystem::path saturated_state_file(const std::filesystem::path& dir, double shear_velocity,
                                                         double spin_up);

/// The saturated state of `config` stored at `file`, or, if that file is missing or was
/// made with another configuration, a run of `spin_up` [s] from `bed` (launch as in
/// `saltation run`, sample 0), checkpointed to `file` (the cache) for the next bench.
[[nodiscard]] SaturatedState saturated_state(const sim::SimulationConfig& config,
                                             const std::filesystem::path& bed,
                                             const std::filesystem::path& file, double spin_up,
                                             const sim::Provenance& provenance);

struct SaturatedRun {
  double seconds = 0.0;      ///< wall time of the step loop [s]
  double cpu_seconds = 0.0;  ///< CPU time of the thread [s] (steadier on a shared machine)
  std::uint64_t steps = 0;
  std::size_t grains = 0;
  double mean_grains_aloft = 0.0;   ///< grains above the bed (default definition), mean of samples
  double mean_wind_sweeps = 0.0;    ///< wind sweeps per step
  double neighbor_rebuilds = 0.0;   ///< over the run
  double position_checksum = 0.0;   ///< sum of all coordinates at the end [m]
  double kinetic_energy = 0.0;      ///< at the end [J]
  /// grains x steps per wall second and per CPU second of the thread [1/s].
  [[nodiscard]] double particle_steps_per_second() const;
  [[nodiscard]] double particle_steps_per_cpu_second() const;
};

/// Continues a copy of `s` for `steps` steps (Simulation::step plus the recorder's samples
/// and profiles at their intervals, no files) and times the loop.
[[nodiscard]] SaturatedRun run_saturated_copy(const SaturatedState& s, std::uint64_t steps);

}  // namespace saltation::bench
