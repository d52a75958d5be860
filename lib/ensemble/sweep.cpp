#include "ensemble/sweep.hpp"

#include <fmt/core.h>

#include "ensemble/reduction.hpp"
#include "sim/results_folder.hpp"

namespace saltation::ensemble {

std::string shear_label(double shear_velocity) { return fmt::format("ustar_{:.2f}", shear_velocity); }

std::vector<std::filesystem::path> sample_files(const SweepPlan& plan, const SweepPoint& point) {
  std::vector<std::filesystem::path> files;
  for (std::size_t k = 0; k < plan.samples; ++k)
    files.push_back(plan.folder / "runs" / point.label / fmt::format("sample_{:02d}.h5", k));
  return files;
}

std::filesystem::path ensemble_file(const SweepPlan& plan, const SweepPoint& point) {
  return plan.folder / "ensemble" / (point.label + ".h5");
}

std::vector<Job> planned_jobs(const SweepPlan& plan,
                           const std::function<sim::Provenance(const sim::SimulationConfig&)>& provenance_of) {
  std::vector<Job> jobs;
  // Interleave the shear velocities so that an interrupted sweep has some samples of each.
  for (std::size_t k = 0; k < plan.samples; ++k) {
    for (const auto& point : plan.points) {
      Job job;
      job.config = point.config;
      job.config.run.sample = point.shear_index * kSamplesPerShearVelocityStride + k;
      if (const auto o = point.sample_overrides.find(k); o != point.sample_overrides.end()) o->second(job.config);
      job.output = sample_files(plan, point)[k];
      job.provenance = provenance_of(job.config);
      jobs.push_back(std::move(job));
    }
  }
  return jobs;
}

std::vector<Job> sweep_jobs(const SweepPlan& plan,
                            const std::function<sim::Provenance(const sim::SimulationConfig&)>& provenance_of) {
  auto jobs = planned_jobs(plan, provenance_of);
  for (const auto& job : jobs) std::filesystem::create_directories(job.output.parent_path());
  return jobs;
}

std::vector<std::string> sweep_conflicts(
    const SweepPlan& plan, const std::function<sim::Provenance(const sim::SimulationConfig&)>& provenance_of) {
  std::vector<std::string> out = output_conflicts(planned_jobs(plan, provenance_of));
  for (const auto& point : plan.points) {
    const std::string wanted = provenance_of(point.config).config_toml;
    const auto ensemble = ensemble_file(plan, point);
    for (const auto& f : {ensemble, samples_file(ensemble)})
      if (std::filesystem::exists(f))
        if (auto c = sim::file_config_conflict(f, wanted); !c.empty()) out.push_back(std::move(c));
  }
  return out;
}

std::vector<std::filesystem::path> reduce_sweep(
    const SweepPlan& plan, const std::function<sim::Provenance(const sim::SimulationConfig&)>& provenance_of) {
  std::vector<std::filesystem::path> written;
  for (const auto& point : plan.points) {
    const auto files = sample_files(plan, point);
    bool all = true;
    for (const auto& f : files) all = all && std::filesystem::exists(f);
    if (!all) continue;
    const auto out = ensemble_file(plan, point);
    std::filesystem::create_directories(out.parent_path());
    reduce_samples(files, out, provenance_of(point.config));
    written.push_back(out);
  }
  return written;
}

}  // namespace saltation::ensemble
