#pragma once
// Reading and writing what a run leaves on disk: the prepared bed, the checkpoint and the
// run's output (layout: docs/output-format.md). Every file is written to a temporary and
// renamed into place (io::H5File), so a crash never leaves a half-written file.
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/particle_state.hpp"
#include "sim/bed_preparation.hpp"
#include "sim/recorder.hpp"
#include "sim/simulation.hpp"

namespace saltation::sim {

/// Who made a file and with what; written under /provenance of every file.
struct Provenance {
  std::string config_toml;   ///< the complete configuration the run used
  std::string version;
  std::string git_commit;
  std::string compiler;
  std::string build_type;
  std::string compile_flags;
  std::string command_line;
  // seed, hostname and started have default member initializers, so that a designated
  // initializer may leave them out without -Wmissing-field-initializers.
  std::uint64_t seed = 0;    ///< run.seed of config_toml (every random stream derives from it)
  std::string hostname{};    ///< the machine that wrote the file (host_name())
  /// When start_time was taken. /provenance@wall_time is measured from it to the writing of
  /// the file; without it (a Provenance made by hand) wall_time is NaN.
  std::optional<std::chrono::steady_clock::time_point> started{};
  std::string start_time;    ///< ISO 8601, UTC
  std::string end_time;      ///< ISO 8601, UTC (empty while running)
  /// A run's and its checkpoint's: the simulated times [s] the run was resumed from, one
  /// per resume, in order (/provenance/resumed_from; empty, and not written, for a run that
  /// was never resumed).
  std::vector<double> resumed_from;
};

/// Current UTC time as ISO 8601.
[[nodiscard]] std::string utc_now();

/// This machine's host name (gethostname; "" if it has none).
[[nodiscard]] std::string host_name();

void save_bed(const std::filesystem::path& path, const PreparedBed& bed, const Provenance& provenance);
/// Throws std::runtime_error naming the file and what is missing or malformed.
[[nodiscard]] PreparedBed load_bed(const std::filesystem::path& path);

/// Prepares the bed of `config` into `path` unless that file exists (a folder's bed, made
/// once): written to "<path>.partial-write" and renamed, `provenance` ended now. Creates the
/// folder.
void prepare_bed_file(const std::filesystem::path& path, const SimulationConfig& config, Provenance provenance,
                      const SettleProgress& progress = {});

/// A checkpoint: everything a resumed run needs to continue bit-identically.
struct Checkpoint {
  core::ParticleState state;
  ResumeState resume;
  TimeSeries series;
  ProfileSeries profiles;
  SlabSeries slabs;
  std::vector<Snapshot> snapshots;
  std::string config_toml;
  std::vector<double> resumed_from;  ///< the resumes before it (Provenance::resumed_from)
};

void save_checkpoint(const std::filesystem::path& path, const Simulation& sim, const Recorder& recorder,
                     const Provenance& provenance);
[[nodiscard]] Checkpoint load_checkpoint(const std::filesystem::path& path);

/// The grains at the end of a run (its output's /final_state), to continue from
/// (run_from_state). Throws std::runtime_error naming the file when it is not a run output.
[[nodiscard]] core::ParticleState load_final_state(const std::filesystem::path& path);

/// The run's output: time series, profiles, final state, diagnostics and provenance, and
/// the particle snapshots if any (then also an XDMF file beside it for ParaView).
void write_run_output(const std::filesystem::path& path, const Simulation& sim,
                      const Recorder& recorder, const Provenance& provenance);

}  // namespace saltation::sim
