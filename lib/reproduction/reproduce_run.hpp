#pragma once
// The stages of `saltation reproduce`, in their order: the folder check (a folder holds one
// configuration, issue 28), the bed, the u* sweep's samples with the time-step check of
// model.md §3 (u* = 1.2 m/s at half the step) and their ensemble files, the step response
// from the sweep's saturated states (issue 27 §3), the threshold's descent from them, and the analysis (fits.json, summary.csv/.md,
// threshold.csv). Collective over the ranks of `comm`; the analysis is rank 0's. The
// program parses its flags into a ReproductionRequest, prints through the hooks, draws the
// figures and the movie, and sets the exit status.
#include <atomic>
#include <cstddef>
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "ensemble/communicator.hpp"
#include "ensemble/descent.hpp"
#include "ensemble/job_runner.hpp"
#include "ensemble/sweep.hpp"
#include "reproduction/reproduction_plan.hpp"
#include "reproduction/results_folder.hpp"
#include "sim/bed_preparation.hpp"
#include "sim/config.hpp"

namespace saltation::reproduction {

struct ReproductionRequest {
  std::string preset_name = "full";       ///< recorded in fits.json (run_info) and checked
  Preset preset{};                        ///< preset_named(preset_name)
  sim::SimulationConfig base;             ///< time.end_time is the runs'
  std::vector<double> shear_velocities;   ///< the sweep's u* [m/s]
  std::size_t samples = 0;                ///< per u*
  std::filesystem::path folder;           ///< the results folder
  bool dt_check = true;                   ///< the half-time-step rerun at u* = 1.2 m/s
  bool descent = true;                    ///< the threshold's descent (when the sweep has its start)
  DescentOverrides descent_overrides;
  bool step_response = true;              ///< the step response (when the sweep has its targets)
  StepResponseOverrides step_overrides;
  double threshold_fit_max = 1.0;         ///< AnalysisInputs::threshold_fit_max_shear_velocity [m/s]
  bool analysis_only = false;             ///< refit the folder's ensemble files; rank 0 alone
  bool force = false;                     ///< move a folder of another configuration aside
  int threads = 1;                        ///< worker threads of this rank
  std::size_t signal_job = 0;             ///< tests only: ensemble::JobsOptions::signal_job of the sweep
  sim::SignalAtTime signal_at;
};

/// What a reproduction runs, planned from the request.
struct ReproductionPlan {
  std::filesystem::path bed_file;                ///< folder/bed.h5
  ensemble::SweepPlan sweep;                     ///< the sweep, with the movie's snapshots
  std::vector<ensemble::SweepPoint> dt_points;   ///< the time-step check (stream block after the sweep's)
  ensemble::SweepPlan all;                       ///< sweep and time-step check, run together
  std::optional<ensemble::DescentPlan> descent;  ///< empty: none asked for, or no u* to start from
  std::optional<ensemble::StepResponsePlan> step_response;  ///< empty: none asked for, or no target in the sweep
  std::vector<double> step_targets_skipped;      ///< [m/s] the preset's targets the sweep lacks
};

/// Throws std::invalid_argument for a u* whose configuration is invalid, or a descent that
/// cannot be planned (reproduction_plan.hpp).
[[nodiscard]] ReproductionPlan plan_reproduction(const ReproductionRequest& request);

/// How the stages report; every hook may be empty and is called on rank 0 only, from the
/// calling thread except for the jobs' progress (serialised, from worker threads).
struct ReproductionHooks {
  std::function<sim::Provenance(const sim::SimulationConfig&)> provenance_of;  ///< required, every rank
  /// Every rank, when the samples start: the flag a stop request sets (may return null).
  std::function<const std::atomic<bool>*()> stop_requested;
  std::function<void(double descent_start)> descent_skipped;  ///< the sweep lacks that u*
  std::function<void(const MovedAside&)> moved_aside;         ///< request.force moved the folder
  std::function<void(double time, double kinetic_energy_ratio)> bed_progress;
  std::function<void(const sim::PreparedBed&)> bed_done;
  std::function<void(const ensemble::JobsProgress&)> samples_progress;
  std::function<void(const ensemble::JobsResult&)> samples_done;  ///< interrupted too
  std::function<void(const std::vector<double>& targets)> step_targets_skipped;  ///< the sweep lacks them
  std::function<void(const ensemble::JobsProgress&)> step_progress;
  std::function<void(const ensemble::JobsResult&)> step_done;  ///< interrupted too
  std::function<void(const ensemble::JobsProgress&)> descent_progress;
  /// Interrupted too; `lowest` is the last finished step's u* [m/s] (0 if none).
  std::function<void(const ensemble::DescentResult&, double lowest)> descent_done;
  std::function<void(std::size_t done, std::size_t total, const std::string& what)> analysis_progress;
  std::function<void(std::size_t points_analysed)> analysis_done;
};

struct ReproductionOutcome {
  ReproductionPlan plan;
  /// A stop was requested: the finished samples are kept, the same request continues.
  bool interrupted = false;
  /// Rank 0 wrote the folder's analysis: fits.json (this), summary.csv, summary.md,
  /// threshold.csv. The other ranks return after the samples.
  bool analysed = false;
  nlohmann::json fits;
};

/// Runs the stages in order. Every rank calls it (rank 0 alone under analysis_only, the
/// others return at once). Before anything is written, rank 0 compares every file the run
/// would reuse with the configuration it must have (check_results_folder) and every rank
/// follows its verdict: a refusal throws ensemble::CollectiveError naming each file. Failed
/// samples throw ensemble::CollectiveError listing them, on every rank.
[[nodiscard]] ReproductionOutcome run_reproduction(const ReproductionRequest& request, const ReproductionHooks& hooks,
                                                   ensemble::Communicator& comm);

}  // namespace saltation::reproduction
