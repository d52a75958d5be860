#include "study/study_run.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <stdexcept>

#include "analysis/transport_sustained.hpp"
#include "ensemble/ranked_jobs.hpp"
#include "ensemble/reduction.hpp"
#include "reproduction/reproduction_plan.hpp"
#include "reproduction/threshold_report.hpp"
#include "sim/bed_preparation.hpp"
#include "sim/run_files.hpp"
#include "study/study_analysis.hpp"
#include "study/study_record.hpp"

namespace saltation::study {
namespace {

void prepare_bed_once(const Variation& var, const std::filesystem::path& folder, const StudyRunOptions& options) {
  // An existing bed's configuration is checked by the record.
  sim::prepare_bed_file(folder / "bed.h5", var.bed_config, options.provenance_of(var.bed_config), [&](double t, double ke) {
    if (options.bed_progress) options.bed_progress(var.name, t, ke);
  });
}

// A point is finished when its ensemble files are there (they are written only once every
// sample is) or its analysed point is (a study committed in pieces keeps only that).
bool point_finished(const ensemble::SweepPlan& plan, const ensemble::SweepPoint& p) {
  const auto e = ensemble::ensemble_file(plan, p);
  return std::filesystem::exists(point_file(e)) ||
         (std::filesystem::exists(e) && std::filesystem::exists(ensemble::samples_file(e)) &&
          std::filesystem::exists(sustained_file(e)));
}

// Per sample of each point whose run files are all there: does it sustain transport.
void write_sustained(const ensemble::SweepPlan& plan) {
  const analysis::SustainOptions sustain;
  for (const auto& p : reproduction::threshold_points(plan)) {
    nlohmann::json per = nlohmann::json::array();
    for (const auto& v : reproduction::sample_verdicts(plan.folder, p, sustain))
      per.push_back({{"sustained", v.sustained}, {"mean_grains", v.mean_grains}});
    const nlohmann::json j{{"label", p.label},
                           {"shear_velocity", p.shear_velocity},
                           {"criterion", {{"floor_grains", sustain.floor_grains}, {"window", sustain.window}}},
                           {"samples", per}};
    const auto ens = plan.folder / "ensemble" / (p.label + ".h5");
    write_text_atomically(sustained_file(ens), j.dump(2) + "\n");
  }
}

}  // namespace

std::filesystem::path sustained_file(const std::filesystem::path& ensemble_file) {
  auto f = ensemble_file;
  return f.replace_extension(".sustained.json");
}

StudyRunResult run_study(const StudySpec& spec, const std::filesystem::path& study_folder,
                         const StudyRunOptions& options, ensemble::Communicator& comm) {
  if (!options.provenance_of) throw std::invalid_argument("run_study: provenance_of is required");
  StudyRunResult result;
  for (std::size_t v = 0; v < spec.variations.size(); ++v) {
    const Variation& var = spec.variations[v];
    if (!options.only.empty() && std::find(options.only.begin(), options.only.end(), var.name) == options.only.end())
      continue;
    if (options.stop_requested && options.stop_requested->load()) {
      result.interrupted = true;
      break;
    }
    const ensemble::SweepPlan plan = variation_plan(spec, study_folder, v);
    // Rank 0 decides what is finished, so that all ranks see one file system.
    std::string finished(plan.points.size(), '0');
    if (comm.rank() == 0)
      for (std::size_t i = 0; i < plan.points.size(); ++i) finished[i] = point_finished(plan, plan.points[i]) ? '1' : '0';
    finished = comm.broadcast(finished);
    ensemble::SweepPlan todo = plan;
    todo.points.clear();
    for (std::size_t i = 0; i < plan.points.size(); ++i)
      if (finished[i] == '0') todo.points.push_back(plan.points[i]);
    const std::size_t found = (plan.points.size() - todo.points.size()) * plan.samples;
    result.skipped += found;
    if (todo.points.empty()) {
      if (comm.rank() == 0 && options.after_variation) options.after_variation(v);
      if (comm.rank() == 0 && options.variation_done) options.variation_done(var.name, 0, found);
      result.finished_variations.push_back(var.name);
      continue;
    }
    if (comm.rank() == 0) prepare_bed_once(var, plan.folder, options);
    comm.barrier();
    const sim::PreparedBed bed = sim::load_bed(plan.folder / "bed.h5");
    ensemble::JobsOptions jobs_options;
    jobs_options.threads = options.threads;
    jobs_options.stop_requested = options.stop_requested;
    jobs_options.signal_job = options.signal_job;
    jobs_options.signal_at = options.signal_at;
    if (comm.rank() == 0 && options.jobs_progress)
      jobs_options.progress = [&](const ensemble::JobsProgress& p) { options.jobs_progress(var.name, p); };
    const auto r = ensemble::run_jobs_on_ranks(ensemble::sweep_jobs(todo, options.provenance_of), bed, jobs_options, comm);
    result.completed += r.completed;
    result.skipped += r.skipped;
    if (!r.errors.empty()) {
      result.errors = r.errors;
      break;
    }
    if (r.interrupted) {
      result.interrupted = true;
      break;
    }
    if (comm.rank() == 0) {
      (void)ensemble::reduce_sweep(todo, options.provenance_of);
      write_sustained(todo);
      if (options.after_variation) options.after_variation(v);
      if (options.variation_done) options.variation_done(var.name, r.completed, found + r.skipped);
    }
    comm.barrier();
    result.finished_variations.push_back(var.name);
  }
  return result;
}

}  // namespace saltation::study
