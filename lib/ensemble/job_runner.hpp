#pragma once
// Runs independent samples in parallel. Each sample is one single-threaded Simulation
// writing its own file, and every reduction happens afterwards in a fixed order, so the
// results are bit-identical whatever the number of threads.
#include <atomic>
#include <filesystem>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "sim/bed_preparation.hpp"
#include "sim/config.hpp"
#include "sim/run.hpp"
#include "sim/run_files.hpp"

namespace saltation::ensemble {

struct Job {
  sim::SimulationConfig config;   ///< with run.sample set for this job
  std::filesystem::path output;   ///< the sample's run file
  sim::Provenance provenance;     ///< config_toml must describe `config`
  /// Empty: start from the bed and launch grains (sim::run_sample). Otherwise a finished
  /// run's output whose final state this job continues from (sim::run_from_state); it must
  /// exist when the job starts.
  std::filesystem::path start_from;
};

struct JobsProgress {
  std::size_t finished = 0;        ///< jobs done (including those found done on disk)
  std::size_t total = 0;
  double fraction = 0.0;           ///< simulated time done over simulated time planned [-]
  double steps_per_second = 0.0;   ///< summed over the running jobs [1/s]
};

struct JobsOptions {
  int threads = 1;                          ///< worker threads (>= 1)
  const std::atomic<bool>* stop_requested = nullptr;
  std::function<void(const JobsProgress&)> progress;  ///< called from worker threads, serialised
  /// Tests only (issue 28 §3): the `signal_job`-th job this call starts (1-based; jobs start
  /// in a fixed order, whatever the threads) runs with sim::RunOptions::signal_at; 0: none.
  std::size_t signal_job = 0;
  sim::SignalAtTime signal_at;
  /// Called from the worker thread when a job's run has completed (its output in place),
  /// before it counts as completed: e.g. to reduce the sample at once. An exception fails
  /// the job with its message; its output stays, so a rerun skips the run. Not called for
  /// jobs found finished on disk.
  std::function<void(const Job&)> on_completed;
};

struct JobsResult {
  std::size_t skipped = 0;     ///< already finished on disk (kept, not rerun)
  std::size_t completed = 0;   ///< finished in this call
  bool interrupted = false;    ///< a stop was requested; unfinished jobs have checkpoints
  std::vector<std::string> errors;  ///< one message per failed job, naming its file
};

/// The existing files of these jobs made with another configuration than the job's
/// (`provenance.config_toml`; sim::file_config_conflict): finished outputs, and the
/// checkpoints a run would resume. One message per file, naming it and every differing
/// key; a finished output whose configuration cannot be read is listed too, a checkpoint
/// that cannot be read is not (its run reads it and fails naming it).
[[nodiscard]] std::vector<std::string> output_conflicts(const std::vector<Job>& jobs);

/// What run_jobs throws, before it runs anything, when output_conflicts finds files: a
/// folder holds one configuration, and a finished sample of another is never counted as
/// this one's.
class ConfigurationConflict : public std::runtime_error {
 public:
  explicit ConfigurationConflict(std::vector<std::string> conflicts);
  [[nodiscard]] const std::vector<std::string>& conflicts() const { return conflicts_; }
  /// The message of these conflicts: how many files, each on its own line.
  [[nodiscard]] static std::string describe(const std::vector<std::string>& conflicts);

 private:
  std::vector<std::string> conflicts_;
};

/// Runs every job whose output does not exist yet (resuming from its checkpoint if there
/// is one); jobs with an existing output are finished runs and are skipped. Throws
/// ConfigurationConflict, having run nothing, if an existing output or checkpoint was made
/// with another configuration (output_conflicts).
[[nodiscard]] JobsResult run_jobs(const std::vector<Job>& jobs, const sim::PreparedBed& bed,
                                  const JobsOptions& options);

}  // namespace saltation::ensemble
