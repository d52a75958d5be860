// `saltation reproduce`: the one-command reproduction of Figures 1–2 of Pähtz et al.
// (GRL 2015): bed, u* sweep with samples, ensemble averages, every fit of model.md §9,
// the time-step check of §3, tables and figures, all in one results folder.
#include <fmt/core.h>

#include <algorithm>
#include <chrono>
#include <optional>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>

#include "app_support.hpp"
#include "command_registry.hpp"
#include "config_file.hpp"
#include "ensemble/descent.hpp"
#include "ensemble/parallel_session.hpp"
#include "ensemble/rank_threads.hpp"
#include "ensemble/ranked_jobs.hpp"
#include "ensemble/reduction.hpp"
#include "ensemble/sweep.hpp"
#include "movie.hpp"
#include "reproduce_folder.hpp"
#include "reproduction/analysis_plan.hpp"
#include "reproduction/reproduction_plan.hpp"
#include "reproduction/summaries.hpp"
#include "reproduction/threshold_report.hpp"
#include "sim/bed_preparation.hpp"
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
  bool no_dt_check = false;
  bool no_plots = false;
  bool analysis_only = false;
  bool json = false;
  bool force = false;
  app::TestSignal test_signal;  // hidden, tests only: a sweep sample signals itself
};

// 2b. Runs the samples still missing (resuming checkpoints), shared among the ranks, and
// writes the ensemble files (rank 0). Every rank returns the totals over all ranks.
ensemble::JobsResult simulate_and_reduce(const ensemble::SweepPlan& all, const std::filesystem::path& bed_file,
                                         int threads, std::chrono::steady_clock::time_point wall_start,
                                         ensemble::Communicator& comm, const app::TestSignal& test_signal) {
  const sim::PreparedBed bed = sim::load_bed(bed_file);
  const auto jobs = ensemble::sweep_jobs(all, app::make_provenance);

  // Rank 0 speaks for the job; with several ranks its progress is its own share's.
  const std::string label = comm.size() > 1 ? fmt::format("reproduce (rank 0 of {})", comm.size()) : "reproduce";
  app::ProgressPrinter progress(label);
  ensemble::JobsOptions options;
  options.threads = threads;
  options.stop_requested = &app::install_stop_handlers();
  if (test_signal.at.signal != 0) {
    options.signal_job = test_signal.job;
    options.signal_at = test_signal.at;
  }
  if (comm.rank() == 0)
    options.progress = [&](const ensemble::JobsProgress& p) {
      const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
      progress.update(p.fraction, fmt::format("{}/{} samples done, {:.0f} steps/s, {:.0f} s elapsed", p.finished,
                                              p.total, p.steps_per_second, wall));
    };
  const auto result = ensemble::run_jobs_on_ranks(jobs, bed, options, comm);
  if (!result.errors.empty()) {
    std::string msg = fmt::format("{} sample(s) failed:", result.errors.size());
    for (const auto& e : result.errors) msg += "\n  - " + e;
    throw ensemble::CollectiveError(msg);  // every rank has the same list
  }
  if (result.interrupted) {
    if (comm.rank() == 0)
      progress.finish("interrupted: finished samples are kept; run the same command again to continue");
    throw CLI::RuntimeError(130);  // main() returns it, after MPI_Finalize
  }
  if (comm.rank() != 0) return result;  // the shared outputs are rank 0's
  progress.finish(fmt::format("{} samples run, {} found finished{}", result.completed, result.skipped,
                              comm.size() > 1 ? fmt::format(" on {} ranks", comm.size()) : ""));
  (void)ensemble::reduce_sweep(all, app::make_provenance);
  return result;
}

// Collective: every rank runs its share of each step; rank 0 reports.
void run_descent_stage(const ensemble::DescentPlan& plan, const std::filesystem::path& bed_file, int threads,
                       const analysis::SustainOptions& sustain, ensemble::Communicator& comm) {
  const std::string label = comm.size() > 1 ? fmt::format("descent (rank 0 of {})", comm.size()) : "descent";
  app::ProgressPrinter progress(label);
  ensemble::JobsOptions options;
  options.threads = threads;
  options.stop_requested = &app::install_stop_handlers();
  if (comm.rank() == 0)
    options.progress = [&](const ensemble::JobsProgress& p) {
      progress.update(p.fraction, fmt::format("{}/{} samples of this step done", p.finished, p.total));
    };
  const auto r = ensemble::run_descent(plan, sim::load_bed(bed_file), options, app::make_provenance,
                                       [&](std::size_t, const std::vector<std::filesystem::path>& files) {
                                         return reproduction::any_sustains(files, sustain);
                                       },
                                       comm);
  if (!r.errors.empty()) {
    std::string msg = fmt::format("{} descent sample(s) failed:", r.errors.size());
    for (const auto& e : r.errors) msg += "\n  - " + e;
    throw ensemble::CollectiveError(msg);  // every rank has the same list
  }
  if (r.interrupted) {
    if (comm.rank() == 0)
      progress.finish("interrupted: finished samples are kept; run the same command again to continue");
    throw CLI::RuntimeError(130);  // main() returns it, after MPI_Finalize
  }
  if (comm.rank() == 0)
    progress.finish(fmt::format("{} steps down to u* = {} m/s{}", r.steps_done,
                                r.steps_done > 0 ? plan.steps[r.steps_done - 1].wind.shear_velocity : 0.0,
                                r.transport_died ? ", where transport died" : ""));
}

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

void reproduce(const ReproduceArgs& args) {
  const auto wall_start = std::chrono::steady_clock::now();
  const reproduction::Preset preset = reproduction::preset_named(args.preset);
  sim::SimulationConfig base = app::config_from(args.config, args.overrides);
  check_end_time(args, base.time.end_time, preset.end_time);
  base.time.end_time = args.end_time > 0 ? args.end_time : preset.end_time;
  const std::size_t samples = static_cast<std::size_t>(args.samples > 0 ? args.samples : preset.samples);
  const auto shear = args.shear_velocities.empty() ? preset.shear_velocities : args.shear_velocities;
  ensemble::Communicator& comm = ensemble::world();
  // Under mpirun every rank takes its share of its host's CPUs unless told otherwise.
  const int threads = args.threads > 0 || comm.size() == 1 ? app::worker_threads(args.threads)
                                                            : ensemble::default_rank_threads(comm);
  sim::require_valid(base);
  if (args.analysis_only && comm.rank() != 0) return;  // nothing to share: rank 0 refits
  const std::filesystem::path folder = args.out.empty() ? sim::default_reproduction_folder(args.preset) : std::filesystem::path(args.out);
  const auto bed_file = folder / "bed.h5";

  // The sweep, and the time-step check at u* = 1.2 m/s with half the step (model.md §3).
  ensemble::SweepPlan plan;
  plan.folder = folder;
  plan.samples = samples;
  for (std::size_t i = 0; i < shear.size(); ++i) {
    sim::SimulationConfig c = base;
    c.wind.shear_velocity = shear[i];
    sim::require_valid(c);
    plan.points.push_back({ensemble::shear_label(shear[i]), c, i, {}});
  }
  app::add_movie_snapshots(plan);
  std::vector<ensemble::SweepPoint> dt_points;
  if (!args.no_dt_check) {
    sim::SimulationConfig c = base;
    c.wind.shear_velocity = 1.2;
    c.time.steps_per_collision = 2 * base.time.steps_per_collision;
    // Its own stream block, after the sweep's, so that it never shares launches with them.
    dt_points.push_back({"halfstep_" + ensemble::shear_label(1.2), c, shear.size(), {}});
  }
  ensemble::SweepPlan all = plan;
  all.points.insert(all.points.end(), dt_points.begin(), dt_points.end());
  std::optional<ensemble::DescentPlan> descent;
  if (!args.no_descent) {
    // Its own stream block after the sweep's and the time-step check's (labels only: nothing is launched).
    descent = reproduction::descent_plan(plan, base, preset, {args.descent_steps, args.descent_step_time, args.descent_samples},
                                         shear.size() + 1);
    if (!descent && comm.rank() == 0)
      fmt::print("descent: skipped, the sweep has no u* = {} m/s to start from\n", preset.descent_start);
  }

  // 0. The folder holds one configuration (issue 28): rank 0 compares every file the run would
  // reuse with the configuration it must have, and refuses, or with --force moves the folder
  // aside; every rank follows its verdict, before anything is written.
  std::string refusal;
  if (comm.rank() == 0) {
    try {
      std::vector<std::string> conflicts;
      if (std::filesystem::exists(bed_file))
        if (auto c = sim::file_config_conflict(bed_file, app::to_toml(base, false)); !c.empty())
          conflicts.push_back(std::move(c));
      for (auto& c : ensemble::sweep_conflicts(all, app::make_provenance)) conflicts.push_back(std::move(c));
      if (descent)
        for (auto& c : ensemble::descent_conflicts(*descent, app::make_provenance)) conflicts.push_back(std::move(c));
      (void)app::check_results_folder(folder, {args.preset, sim::toml_key_values(app::to_toml(base, false)), shear, samples},
                                      conflicts, args.force);
    } catch (const std::exception& e) {
      refusal = e.what();
    }
  }
  if (!args.analysis_only) refusal = comm.broadcast(refusal);  // under --analysis-only rank 0 is alone
  if (!refusal.empty()) throw ensemble::CollectiveError(refusal);
  if (!args.analysis_only) std::filesystem::create_directories(folder);

  // 1. The bed, once (rank 0, the others wait for it); reused when the folder already has one
  // (of this configuration, checked above).
  if (!args.analysis_only && comm.rank() == 0 && !std::filesystem::exists(bed_file)) {
    app::ProgressPrinter progress("bed");
    sim::Provenance prov = app::make_provenance(base);
    const auto bed = sim::prepare_bed(base, [&](double t, double ke) {
      progress.update(t / base.bed_preparation.max_settle_time, fmt::format("t = {:.3f} s  KE/(N m g d) = {:.2e}", t, ke));
    });
    prov.end_time = sim::utc_now();
    sim::save_bed(bed_file, bed, prov);
    progress.finish(fmt::format("{} grains settled in {:.2f} s", bed.state.size(), bed.settle_time));
  }
  if (!args.analysis_only) comm.barrier();

  // 2. The sweep's samples and their ensemble files.
  ensemble::JobsResult result;
  if (args.analysis_only) {
    // Refit what is on disk (of this configuration, checked above): the ensemble files are
    // the analysis' only input.
    for (const auto& p : all.points) {
      const auto f = ensemble::ensemble_file(all, p);
      if (!std::filesystem::exists(f))
        throw std::runtime_error(fmt::format("--analysis-only: {} does not exist (run without --analysis-only, "
                                             "with the same sweep options, to simulate and reduce it)",
                                             f.string()));
      (void)ensemble::open_samples(f);  // names a missing companion before any fit runs
    }
  } else {
    result = simulate_and_reduce(all, bed_file, threads, wall_start, comm, args.test_signal);
  }
  const analysis::SustainOptions sustain;  // the documented default criterion
  if (descent && !args.analysis_only) run_descent_stage(*descent, bed_file, threads, sustain, comm);
  if (comm.rank() != 0) return;  // the analysis and its outputs are rank 0's
  const auto rest_points = reproduction::threshold_points(plan);

  // 3. Ensemble averages (above), fits, tables, figures.
  const auto analysis_start = std::chrono::steady_clock::now();
  reproduction::AnalysisInputs inputs;
  inputs.folder = folder;
  inputs.air_density = base.wind.drag.fluid_density;
  inputs.gravity = base.grains.gravity;
  inputs.bootstrap_seed = base.run.seed;
  inputs.threads = threads;
  inputs.threshold_fit_max_shear_velocity = args.threshold_fit_max;
  for (const auto& p : plan.points)
    inputs.points.push_back({p.label, p.config.wind.shear_velocity, std::filesystem::relative(ensemble::ensemble_file(all, p), folder)});
  for (const auto& p : dt_points)
    inputs.dt_check.push_back({p.label, p.config.wind.shear_velocity, std::filesystem::relative(ensemble::ensemble_file(all, p), folder)});
  if (const double lo = reproduction::lowest_all_sustained(reproduction::transport_table(folder, rest_points, sustain));
      std::isfinite(lo))
    inputs.threshold_fit_min_shear_velocity = lo;
  app::ProgressPrinter analysis_progress("analysis");
  std::size_t analysed = 0;
  inputs.progress = [&](std::size_t done, std::size_t total, const std::string& what) {
    analysed = done;
    analysis_progress.update(static_cast<double>(done) / static_cast<double>(total),
                             fmt::format("{}/{} points: {}", done, total, what));
  };
  nlohmann::json fits = reproduction::analyse_sweep(inputs);
  analysis_progress.finish(fmt::format("{} points (selections x u*, and the time-step check) fitted", analysed));
  reproduction::ThresholdFitRange range{0.0, args.threshold_fit_max};
  fits["threshold"] = reproduction::threshold_report(
      folder, rest_points, descent ? reproduction::descent_points(*descent) : std::vector<reproduction::ThresholdPoint>{},
      descent ? preset.descent_start : NAN, fits["points"], range,
      inputs.air_density, inputs.gravity, sustain);
  const auto now = std::chrono::steady_clock::now();
  const double wall = std::chrono::duration<double>(now - wall_start).count();
  const double analysis_wall = std::chrono::duration<double>(now - analysis_start).count();
  const nlohmann::json run_info{{"command", app::make_provenance(base).command_line},
                                {"git_commit", app::git_commit()},
                                {"finished", sim::utc_now()},
                                {"wall_seconds", wall},
                                {"analysis_seconds", analysis_wall},
                                {"analysis_only", args.analysis_only},
                                {"threads", threads},
                                {"ranks", comm.size()},
                                {"threshold_fit_max_shear_velocity", args.threshold_fit_max},
                                {"preset", args.preset},
                                {"samples_run_now", result.completed},
                                {"samples_found_finished", result.skipped}};
  fits["run_info"] = run_info;
  fits["config"] = app::to_toml(base, false);
  std::ofstream(folder / "fits.json") << fits.dump(2) << "\n";
  reproduction::write_summaries(folder, fits, run_info);
  {
    std::ofstream md(folder / "summary.md", std::ios::app);
    reproduction::write_threshold_markdown(md, fits["threshold"]);
    reproduction::write_threshold_csv(folder / "threshold.csv", fits["threshold"]);
  }
  if (!args.no_plots) app::run_plot_script("plot_figures.py", folder);
  if (!args.no_plots) app::render_reproduction_movie(plan, folder);
  if (args.json) {
    fmt::print("{}\n", fits.dump(2));
  } else {
    std::ifstream md(folder / "summary.md");
    std::string line;
    while (std::getline(md, line)) fmt::print("{}\n", line);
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
