#pragma once
// The threshold's descent (issue 13): from saturated states at one u*, lower u* step by step,
// each step's samples starting from the previous step's final states, until transport dies.
// The lowest u* at which transport survives is the "impact" threshold, beside the
// start-from-rest one of the sweep.
//
// Layout, like a sweep's: runs/<label>/sample_<k>.h5 and ensemble/<label>.h5 with labels
// "descent_ustar_0.45". Sample k of step 0 continues start_files[k]; sample k of step j > 0
// continues sample k of step j − 1. Nothing is launched, so no random stream is drawn; the
// steps still get run.sample numbers of their own (stream block `stream_block` onwards) so
// that their files never claim a sweep sample's number.
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "ensemble/communicator.hpp"
#include "ensemble/job_runner.hpp"
#include "ensemble/sweep.hpp"

namespace saltation::ensemble {

struct DescentPlan {
  std::filesystem::path folder;                    ///< results folder
  std::vector<std::filesystem::path> start_files;  ///< the saturated runs, one per sample
  /// One config per step, in order of decreasing u* (time.end_time = the step's duration).
  std::vector<sim::SimulationConfig> steps;
  std::size_t stream_block = 0;  ///< shear index of the first step in the stream scheme

  [[nodiscard]] std::vector<std::string> validate() const;
};

/// "descent_ustar_0.45".
[[nodiscard]] std::string descent_label(double shear_velocity);

/// Step j as a one-point sweep (its files: sample_files / ensemble_file of the result).
[[nodiscard]] SweepPlan descent_step(const DescentPlan& plan, std::size_t step);

/// The jobs of step j, each continuing its sample's previous state.
[[nodiscard]] std::vector<Job> descent_jobs(
    const DescentPlan& plan, std::size_t step,
    const std::function<sim::Provenance(const sim::SimulationConfig&)>& provenance_of);

/// The descent's existing files made with another configuration than their step's: every
/// step's samples, checkpoints, ensemble file and companion (sweep_conflicts of each step).
[[nodiscard]] std::vector<std::string> descent_conflicts(
    const DescentPlan& plan, const std::function<sim::Provenance(const sim::SimulationConfig&)>& provenance_of);

struct DescentResult {
  std::size_t steps_done = 0;      ///< steps whose samples are all finished and reduced
  bool transport_died = false;     ///< stopped after a step where no sample sustained transport
  bool interrupted = false;        ///< a stop was requested
  std::size_t completed = 0;       ///< samples run in this call
  std::size_t skipped = 0;         ///< samples found finished on disk
  std::vector<std::string> errors;
};

/// Runs the steps in order (the samples of one step in parallel, shared among the ranks as
/// the sweep's: run_jobs_on_ranks), reduces each finished step to its ensemble file (rank 0)
/// and asks `transport_left(step, sample files)` (rank 0, its answer broadcast) whether any
/// sample still sustains transport; the first step where none does is the last one run.
/// Steps already on disk are skipped, so a rerun continues an interrupted descent; before
/// the first step, every step's files are checked (descent_conflicts) and any made with
/// another configuration make every rank throw CollectiveError, having run nothing. Collective:
/// every rank calls it, and every rank returns the same result. The ranks share a filesystem
/// (as the sweep's): each step starts from files other ranks wrote. The results do not depend
/// on the number of ranks or threads.
[[nodiscard]] DescentResult run_descent(
    const DescentPlan& plan, const sim::PreparedBed& bed, const JobsOptions& options,
    const std::function<sim::Provenance(const sim::SimulationConfig&)>& provenance_of,
    const std::function<bool(std::size_t, const std::vector<std::filesystem::path>&)>& transport_left,
    Communicator& comm);

/// The same in this process alone.
[[nodiscard]] DescentResult run_descent(
    const DescentPlan& plan, const sim::PreparedBed& bed, const JobsOptions& options,
    const std::function<sim::Provenance(const sim::SimulationConfig&)>& provenance_of,
    const std::function<bool(std::size_t, const std::vector<std::filesystem::path>&)>& transport_left);

}  // namespace saltation::ensemble
