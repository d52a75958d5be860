// `saltation reproduce`: the one-command reproduction of Figures 1–2 of Pähtz et al.
// (GRL 2015): bed, u* sweep with samples, ensemble averages, every fit of model.md §9,
// the time-step check of §3, tables and figures, all in one results folder. The stages
// are lib/reproduction's (reproduce_run.hpp); this file parses the flags, prints the
// progress, draws the figures and the movie, and sets the exit status.
#include <fmt/core.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <chrono>
#include <optional>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>

#include "app_support.hpp"
#include "command_registry.hpp"
#include "config_file.hpp"
#include "ensemble/parallel_session.hpp"
#include "ensemble/rank_threads.hpp"
#include "movie.hpp"
#include "reproduction/movie_plan.hpp"
#include "reproduction/reproduce_run.hpp"
#include "sim/results_folder.hpp"

namespace {
using namespace saltation;

struct ReproduceArgs {
  std::string out;  // default: sim::default_reproduction_folder(preset)
  std::string preset = "full";
  std::string config;
  std::vector<std::string> overrides;
  std::vector<double> shear_velocities;
  int samples = 0;
  double end_time = 0.0;
  int threads = 0;
  double threshold_fit_max = 1.0;  // [m/s] see AnalysisInputs::threshold_fit_max_shear_velocity
  std::vector<double> descent_steps;  // [m/s] instead of the preset's
  double descent_step_time = 0.0;     // [s] instead of the preset's
  int descent_samples = 0;            // instead of the preset's
  bool no_descent = false;
  std::vector<double> step_targets;  // [m/s] instead of the preset's
  double step_time = 0.0;            // [s] instead of the preset's
  int step_samples = 0;              // instead of the preset's
  bool no_step_response = false;
  bool no_dt_check = false;
  bool no_plots = false;
  bool analysis_only = false;
  bool json = false;
  bool force = false;
  app::TestSignal test_signal;  // hidden, tests only: a sweep sample signals itself
};

// time.end_time from --config or --set would be replaced by the preset's or --end-time's: refuse
// unless it is that anyway. A configuration file holding the default (as `config --defaults`
// writes it) asks for nothing; a --set always asks.
void check_end_time(const ReproduceArgs& args, double asked, double preset_end_time) {
  const double used = args.end_time > 0 ? args.end_time : preset_end_time;
  const bool on_line = std::ranges::any_of(args.overrides, [](const std::string& o) { return o.starts_with("time.end_time="); });
  if (asked == used || !(on_line || asked != sim::SimulationConfig{}.time.end_time)) return;
  throw ensemble::CollectiveError(fmt::format(
      "time.end_time = {} s from {} is not what reproduce runs ({} s, {}); give --end-time {} to run that long, or "
      "leave time.end_time out of --config and --set",
      asked, on_line ? "--set" : "--config " + args.config, used,
      args.end_time > 0 ? "from --end-time" : fmt::format("the {} preset's", args.preset), asked));
}

// wind.shear_velocity is each sweep point's own: from --set, or from --config other than the
// default, it would be silently replaced, so refuse it and name the flag that sets it.
void check_shear_velocity(const ReproduceArgs& args, double asked) {
  const bool on_line =
      std::ranges::any_of(args.overrides, [](const std::string& o) { return o.starts_with("wind.shear_velocity="); });
  if (!on_line && asked == sim::SimulationConfig{}.wind.shear_velocity) return;
  throw ensemble::CollectiveError(fmt::format(
      "wind.shear_velocity = {} m/s from {} is not what reproduce runs: the sweep sets u* per point; give "
      "--shear-velocities {} instead, and leave wind.shear_velocity out of --config and --set",
      asked, on_line ? "--set" : "--config " + args.config, asked));
}

void reproduce(const ReproduceArgs& args) {
  const auto wall_start = std::chrono::steady_clock::now();
  reproduction::ReproductionRequest request;
  request.preset_name = args.preset;
  request.preset = reproduction::preset_named(args.preset);
  request.base = app::config_from(args.config, args.overrides);
  check_end_time(args, request.base.time.end_time, request.preset.end_time);
  check_shear_velocity(args, request.base.wind.shear_velocity);
  request.base.time.end_time = args.end_time > 0 ? args.end_time : request.preset.end_time;
  request.samples = static_cast<std::size_t>(args.samples > 0 ? args.samples : request.preset.samples);
  request.shear_velocities = args.shear_velocities.empty() ? request.preset.shear_velocities : args.shear_velocities;
  ensemble::Communicator& comm = ensemble::world();
  // Under mpirun every rank takes its share of its host's CPUs unless told otherwise.
  request.threads = app::rank_worker_threads(args.threads, comm);
  request.folder = args.out.empty() ? sim::default_reproduction_folder(args.preset) : std::filesystem::path(args.out);
  request.dt_check = !args.no_dt_check;
  request.descent = !args.no_descent;
  request.descent_overrides = {args.descent_steps, args.descent_step_time, args.descent_samples};
  request.step_response = !args.no_step_response;
  request.step_overrides = {args.step_targets, args.step_time, args.step_samples};
  request.threshold_fit_max = args.threshold_fit_max;
  request.analysis_only = args.analysis_only;
  request.force = args.force;
  if (args.test_signal.at.signal != 0) {
    request.signal_job = args.test_signal.job;
    request.signal_at = args.test_signal.at;
  }

  // Rank 0 speaks for the job; with several ranks its progress is its own share's.
  const auto label = [&](const char* stage) {
    return comm.size() > 1 ? fmt::format("{} (rank 0 of {})", stage, comm.size()) : std::string(stage);
  };
  app::ProgressPrinter bed_progress("bed"), samples_progress(label("reproduce")), descent_progress(label("descent")),
      step_progress(label("step response")),
      analysis_progress("analysis");
  const char* interrupted = "interrupted: finished samples are kept; run the same command again to continue";
  reproduction::ReproductionHooks hooks;
  hooks.provenance_of = app::make_provenance;
  hooks.stop_requested = [] { return &app::install_stop_handlers(); };
  hooks.descent_skipped = [](double start) {
    fmt::print("descent: skipped, the sweep has no u* = {} m/s to start from\n", start);
  };
  hooks.moved_aside = [&](const reproduction::MovedAside& m) {
    fmt::print(stderr, "reproduce: --force: moved {} aside to {} (nothing deleted), since {}\n",
               request.folder.string(), m.to.string(), m.reason);
  };
  hooks.bed_progress = [&](double t, double ke) {
    bed_progress.update(t / request.base.bed_preparation.max_settle_time,
                        fmt::format("t = {:.3f} s  KE/(N m g d) = {:.2e}", t, ke));
  };
  hooks.bed_done = [&](const sim::PreparedBed& bed) {
    bed_progress.finish(fmt::format("{} grains settled in {:.2f} s", bed.state.size(), bed.settle_time));
  };
  hooks.samples_progress = [&](const ensemble::JobsProgress& p) {
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
    samples_progress.update(p.fraction, fmt::format("{}/{} samples done, {:.0f} steps/s, {:.0f} s elapsed",
                                                    p.finished, p.total, p.steps_per_second, wall));
  };
  hooks.samples_done = [&](const ensemble::JobsResult& r) {
    samples_progress.finish(r.interrupted ? std::string(interrupted)
                                          : fmt::format("{} samples run, {} found finished{}", r.completed, r.skipped,
                                                        comm.size() > 1 ? fmt::format(" on {} ranks", comm.size()) : ""));
  };
  hooks.step_targets_skipped = [](const std::vector<double>& targets) {
    fmt::print("step response: skipped u* = {} m/s: not in the sweep, or its lowest u*\n", fmt::join(targets, ", "));
  };
  hooks.step_progress = [&](const ensemble::JobsProgress& p) {
    step_progress.update(p.fraction, fmt::format("{}/{} samples done", p.finished, p.total));
  };
  hooks.step_done = [&](const ensemble::JobsResult& r) {
    step_progress.finish(r.interrupted ? std::string(interrupted)
                                       : fmt::format("{} samples run, {} found finished", r.completed, r.skipped));
  };
  hooks.descent_progress = [&](const ensemble::JobsProgress& p) {
    descent_progress.update(p.fraction, fmt::format("{}/{} samples of this step done", p.finished, p.total));
  };
  hooks.descent_done = [&](const ensemble::DescentResult& r, double lowest) {
    descent_progress.finish(r.interrupted ? std::string(interrupted)
                                          : fmt::format("{} steps down to u* = {} m/s{}", r.steps_done, lowest,
                                                        r.transport_died ? ", where transport died" : ""));
  };
  hooks.analysis_progress = [&](std::size_t done, std::size_t total, const std::string& what) {
    analysis_progress.update(static_cast<double>(done) / static_cast<double>(total),
                             fmt::format("{}/{} points: {}", done, total, what));
  };
  hooks.analysis_done = [&](std::size_t analysed) {
    analysis_progress.finish(fmt::format("{} points (selections x u*, and the time-step check) fitted", analysed));
  };

  const reproduction::ReproductionOutcome outcome = reproduction::run_reproduction(request, hooks, comm);
  if (outcome.interrupted) throw CLI::RuntimeError(130);  // main() returns it, after MPI_Finalize
  if (!outcome.analysed) return;  // the analysis and its outputs are rank 0's
  const auto& folder = request.folder;
  if (!args.no_plots) app::run_plot_script("plot_figures.py", folder);
  if (!args.no_plots) {
    const auto movie = reproduction::reproduction_movie(outcome.plan.sweep, folder);
    if (movie.run.empty()) fmt::print(stderr, "reproduce: no movie: {}\n", movie.why_not);
    else app::render_movie(movie.run, movie.movie, movie.options);
  }
  if (args.json) {
    fmt::print("{}\n", outcome.fits.dump(2));
  } else {
    app::print_file(folder / "summary.md");
  }
}

void register_reproduce(CLI::App& parent) {
  auto* cmd = parent.add_subcommand("reproduce", "Reproduce Figures 1-2 of Pähtz et al. (GRL 2015) in one results folder");
  auto args = std::make_shared<ReproduceArgs>();
  cmd->add_option("-o,--out", args->out,
                  "Results folder (default: results/paper-reproduction for --preset full, results/<preset>-reproduction otherwise)");
  cmd->add_option("--preset", args->preset, "full (the paper's sweep, 15 samples, 3 s) or quick (pipeline check)")->capture_default_str();
  cmd->add_option("--config", args->config, "Base configuration (TOML); default: the paper's values");
  cmd->add_option("--set", args->overrides, "Override a key of the base configuration");
  cmd->add_option("--shear-velocities", args->shear_velocities, "u* values [m/s] instead of the preset's");
  cmd->add_option("--samples", args->samples, "Samples per u* instead of the preset's");
  cmd->add_option("--end-time", args->end_time,
                  "Simulated time per run [s] instead of the preset's (time.end_time in --config or --set "
                  "other than the preset's is refused: give it here)");
  cmd->add_option("--threads", args->threads,
                  "Worker threads (per rank under mpirun; default: all cores, shared among the host's ranks); "
                  "results do not depend on it");
  cmd->add_option("--threshold-fit-max", args->threshold_fit_max,
                  "u_t and mu are fitted to u* up to this [m/s] (near-threshold law; 'inf' for all points)")
      ->capture_default_str()
      ->check(CLI::Validator(
          [](std::string& text) {
            double v = 0.0;
            try { v = std::stod(text); } catch (const std::exception&) { v = -1.0; }
            return v > 0.0 ? std::string() : "must be > 0 m/s ('inf' for all points), got '" + text + "'";
          },
          "U*>0"));
  cmd->add_flag("--no-dt-check", args->no_dt_check, "Skip the half-time-step rerun at u* = 1.2 m/s");
  cmd->add_option("--descent-steps", args->descent_steps,
                  "u* steps [m/s, decreasing] of the threshold's descent from saturated states instead of the preset's");
  cmd->add_option("--descent-step-time", args->descent_step_time, "Simulated time per descent step [s] instead of the preset's");
  cmd->add_option("--descent-samples", args->descent_samples, "Samples that descend instead of the preset's");
  cmd->add_flag("--no-descent", args->no_descent, "Skip the threshold's descent from saturated states");
  cmd->add_option("--step-targets", args->step_targets,
                  "u* [m/s] of the sweep whose step response (from the sweep's next lower u*) is run instead of "
                  "the preset's");
  cmd->add_option("--step-time", args->step_time, "Simulated time per step response [s] instead of the preset's")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--step-samples", args->step_samples, "Samples per step response instead of the preset's")
      ->check(CLI::PositiveNumber);
  cmd->add_flag("--no-step-response", args->no_step_response,
                "Skip the step response from the sweep's saturated states (issue 27 §3)");
  cmd->add_flag("--no-plots", args->no_plots, "Do not draw the figures");
  auto* analysis_only = cmd->add_flag("--analysis-only", args->analysis_only,
                "Skip bed, simulation and reduction: refit the folder's existing ensemble files (give the same "
                "sweep options as the run that wrote them)");
  cmd->add_flag("--json", args->json, "Print fits.json instead of the summary");
  cmd->add_flag("--force", args->force,
                "When the folder holds results of another preset or configuration (any file of it made "
                "otherwise), move the whole folder aside to <folder>.replaced-<UTC time> and start afresh; "
                "nothing is deleted")
      ->excludes(analysis_only);
  app::add_test_signal_option(*cmd, args->test_signal, true);
  cmd->callback([args] { reproduce(*args); });
}
const saltation::app::CommandRegistration reg{"reproduce", register_reproduce};
}  // namespace
