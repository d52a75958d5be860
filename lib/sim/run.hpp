#pragma once
// One saltation sample from a prepared bed to the configured end time, with checkpoints,
// resumption and progress. The library never prints: progress goes to a callback.
#include <atomic>
#include <filesystem>
#include <functional>

#include "sim/run_files.hpp"

namespace saltation::sim {

struct RunProgress {
  double time = 0.0;             ///< simulated time reached [s]
  double end_time = 0.0;         ///< [s]
  double steps_per_second = 0.0; ///< wall-clock rate since the (re)start [1/s]
  double seconds_left = 0.0;     ///< estimated wall time to the end [s]
  std::size_t grains = 0;        ///< [-]
};

/// A test's interruption at a fixed step, whatever the machine's speed (issue 28 §3): once
/// the first step that reaches `time` has been taken (with its sample, profile, snapshot and
/// checkpoint, if due), and before the next, the run raises `signal` in its own thread, as a
/// user, Slurm or a lost node would send it (a run that starts at or past `time` raises it at
/// once). SIGINT and SIGTERM reach the program's handlers, which set `stop_requested`: the run
/// then stops at its next sample; SIGKILL ends the process there and then, leaving the
/// checkpoints taken so far. The step is fixed by the configuration alone.
struct SignalAtTime {
  int signal = 0;     ///< 0: none
  double time = 0.0;  ///< simulated time [s]
};

struct RunOptions {
  std::filesystem::path output;      ///< the run's HDF5 output (written at the end)
  std::filesystem::path checkpoint;  ///< empty: output with ".checkpoint.h5" appended
  bool resume = false;               ///< continue from the checkpoint if there is one
  const std::atomic<bool>* stop_requested = nullptr;  ///< e.g. set by SIGINT/SIGTERM
  std::function<void(const RunProgress&)> progress;   ///< called about once a wall second
  std::function<void(double time)> resumed;       ///< called once with the checkpoint's time [s]
  std::function<void(double time)> checkpointed;  ///< called after each checkpoint is on disk [s]
  SignalAtTime signal_at;                         ///< tests only
  /// The run's own; its `resumed_from` is ignored (a resumed run takes the checkpoint's and
  /// adds the time it resumed from). The run stamps its own start (start_time, started) and
  /// end_time.
  Provenance provenance;
};

enum class RunOutcome {
  Completed,    ///< output written, checkpoint removed
  Interrupted,  ///< stop requested: checkpoint written at the last sample, no output
};

/// The checkpoint path a run with these options uses.
[[nodiscard]] std::filesystem::path checkpoint_path(const RunOptions& options);

/// Runs sample config.run.sample from `bed`: launches the grains (random stream
/// derive_seed(run.seed, 1 + run.sample)) and steps to time.end_time on the schedule of
/// make_run_schedule: a sample every time.sample_interval and at the end, profiles,
/// snapshots and checkpoints every whole number of samples nearest their intervals.
/// Checkpoints fall on sample steps, so that a resumed run is bit-identical to an
/// uninterrupted one. On a numerical blow-up the exception
/// propagates and the last good checkpoint stays in place.
RunOutcome run_sample(const SimulationConfig& config, const PreparedBed& bed, const RunOptions& options);

/// Continues from `start`, the final state of an earlier run (load_final_state), at this
/// config's shear velocity: no grains are launched and time restarts at 0, so the output is
/// a run of its own (the threshold's descent from saturated states, issue 13). Checkpoints,
/// resumption and output as run_sample; the forces are recomputed for the new wind.
RunOutcome run_from_state(const SimulationConfig& config, const core::ParticleState& start,
                          const RunOptions& options);

}  // namespace saltation::sim
