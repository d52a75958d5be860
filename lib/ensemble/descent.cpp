#include "ensemble/descent.hpp"

#include <fmt/core.h>

#include <stdexcept>

#include "ensemble/ranked_jobs.hpp"
#include "ensemble/reduction.hpp"

namespace saltation::ensemble {

std::vector<std::string> DescentPlan::validate() const {
  std::vector<std::string> problems;
  if (start_files.empty()) problems.emplace_back("start_files is empty (need one saturated run per sample)");
  if (steps.empty()) problems.emplace_back("steps is empty (need at least one lower u*)");
  for (std::size_t j = 1; j < steps.size(); ++j)
    if (!(steps[j].wind.shear_velocity < steps[j - 1].wind.shear_velocity))
      problems.push_back(fmt::format("steps[{}] u* = {} m/s is not below steps[{}] u* = {} m/s (the descent "
                                     "lowers u*)",
                                     j, steps[j].wind.shear_velocity, j - 1, steps[j - 1].wind.shear_velocity));
  return problems;
}

std::string descent_label(double shear_velocity) { return "descent_" + shear_label(shear_velocity); }

SweepPlan descent_step(const DescentPlan& plan, std::size_t step) {
  SweepPlan s;
  s.folder = plan.folder;
  s.samples = plan.start_files.size();
  const auto& c = plan.steps.at(step);
  s.points.push_back({descent_label(c.wind.shear_velocity), c, plan.stream_block + step, {}});
  return s;
}

std::vector<Job> descent_jobs(const DescentPlan& plan, std::size_t step,
                              const std::function<sim::Provenance(const sim::SimulationConfig&)>& provenance_of) {
  std::vector<Job> jobs = sweep_jobs(descent_step(plan, step), provenance_of);
  const std::vector<std::filesystem::path> from =
      step == 0 ? plan.start_files : sample_files(descent_step(plan, step - 1), descent_step(plan, step - 1).points[0]);
  for (std::size_t k = 0; k < jobs.size(); ++k) jobs[k].start_from = from[k];
  return jobs;
}

std::vector<std::string> descent_conflicts(
    const DescentPlan& plan, const std::function<sim::Provenance(const sim::SimulationConfig&)>& provenance_of) {
  std::vector<std::string> out;
  for (std::size_t j = 0; j < plan.steps.size(); ++j)
    for (auto& c : sweep_conflicts(descent_step(plan, j), provenance_of)) out.push_back(std::move(c));
  return out;
}

DescentResult run_descent(
    const DescentPlan& plan, const sim::PreparedBed& bed, const JobsOptions& options,
    const std::function<sim::Provenance(const sim::SimulationConfig&)>& provenance_of,
    const std::function<bool(std::size_t, const std::vector<std::filesystem::path>&)>& transport_left,
    Communicator& comm) {
  if (const auto p = plan.validate(); !p.empty()) throw std::invalid_argument("invalid DescentPlan: " + p.front());
  // Rank 0's look at the disk, for everyone (as run_jobs_on_ranks): every rank throws alike.
  // Every step's files are checked before the first runs: a finished step's ensemble file
  // is reused as it is.
  std::string problem;
  if (comm.rank() == 0) {
    for (const auto& f : plan.start_files)
      if (!std::filesystem::exists(f)) {
        problem = fmt::format("descent: the start state {} does not exist (run the sweep first)", f.string());
        break;
      }
    if (problem.empty())
      if (const auto conflicts = descent_conflicts(plan, provenance_of); !conflicts.empty())
        problem = "descent: " + ConfigurationConflict::describe(conflicts);
  }
  problem = comm.broadcast(problem);
  if (!problem.empty()) throw CollectiveError(problem);
  DescentResult out;
  for (std::size_t j = 0; j < plan.steps.size(); ++j) {
    // The totals over all ranks, the same on every rank: they all return here together.
    const JobsResult r = run_jobs_on_ranks(descent_jobs(plan, j, provenance_of), bed, options, comm);
    out.completed += r.completed;
    out.skipped += r.skipped;
    out.errors.insert(out.errors.end(), r.errors.begin(), r.errors.end());
    if (!r.errors.empty()) return out;
    if (r.interrupted) {
      out.interrupted = true;
      return out;
    }
    const SweepPlan step = descent_step(plan, j);
    const auto files = sample_files(step, step.points[0]);
    std::string left(1, '0');
    if (comm.rank() == 0) {
      const auto ensemble = ensemble_file(step, step.points[0]);
      std::filesystem::create_directories(ensemble.parent_path());
      if (!std::filesystem::exists(ensemble)) reduce_samples(files, ensemble, provenance_of(step.points[0].config));
      if (transport_left(j, files)) left[0] = '1';
    }
    // Also the barrier after rank 0's reduction: the next step's samples start from these files.
    left = comm.broadcast(left);
    out.steps_done = j + 1;
    if (left[0] != '1') {
      out.transport_died = true;
      break;
    }
  }
  return out;
}

DescentResult run_descent(
    const DescentPlan& plan, const sim::PreparedBed& bed, const JobsOptions& options,
    const std::function<sim::Provenance(const sim::SimulationConfig&)>& provenance_of,
    const std::function<bool(std::size_t, const std::vector<std::filesystem::path>&)>& transport_left) {
  SingleProcess alone;
  return run_descent(plan, bed, options, provenance_of, transport_left, alone);
}

}  // namespace saltation::ensemble
