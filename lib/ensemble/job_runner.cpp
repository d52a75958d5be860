#include "ensemble/job_runner.hpp"

#include <fmt/core.h>

#include <mutex>
#include <thread>

#include "sim/results_folder.hpp"
#include "sim/run.hpp"

namespace saltation::ensemble {

std::vector<std::string> output_conflicts(const std::vector<Job>& jobs) {
  std::vector<std::string> out;
  for (const Job& job : jobs) {
    sim::RunOptions run;
    run.output = job.output;
    // A finished output is read by nobody else before the reduction; its checkpoint, if any,
    // is never resumed. An unreadable checkpoint fails its run, which names it.
    const bool finished = std::filesystem::exists(job.output);
    const auto file = finished ? job.output : sim::checkpoint_path(run);
    if (!finished && !std::filesystem::exists(file)) continue;
    if (auto c = sim::file_config_conflict(file, job.provenance.config_toml, finished); !c.empty())
      out.push_back(std::move(c));
  }
  return out;
}

ConfigurationConflict::ConfigurationConflict(std::vector<std::string> conflicts)
    : std::runtime_error(describe(conflicts)), conflicts_(std::move(conflicts)) {}

std::string ConfigurationConflict::describe(const std::vector<std::string>& conflicts) {
  std::string msg = fmt::format("{} file(s) made with another configuration than this run's (a results folder "
                                "holds one configuration; move them away, or run with the configuration that "
                                "made them):", conflicts.size());
  for (const auto& c : conflicts) msg += "\n  - " + c;
  return msg;
}

JobsResult run_jobs(const std::vector<Job>& jobs, const sim::PreparedBed& bed, const JobsOptions& options) {
  if (auto conflicts = output_conflicts(jobs); !conflicts.empty()) throw ConfigurationConflict(std::move(conflicts));
  JobsResult result;
  std::vector<std::size_t> todo;
  for (std::size_t k = 0; k < jobs.size(); ++k) {
    if (!std::filesystem::exists(jobs[k].output)) {
      todo.push_back(k);
      continue;
    }
    ++result.skipped;
    // An output is renamed into place whole, and its run removes its checkpoint after: a
    // checkpoint beside a finished output is what a kill between the two left, never resumed.
    sim::RunOptions run;
    run.output = jobs[k].output;
    std::error_code ignored;  // another rank may remove it first
    std::filesystem::remove(sim::checkpoint_path(run), ignored);
  }
  std::mutex mutex;  // guards result, the progress state and the callback
  std::vector<double> done_fraction(jobs.size(), 0.0), rate(jobs.size(), 0.0);
  for (std::size_t k = 0; k < jobs.size(); ++k)
    if (std::filesystem::exists(jobs[k].output)) done_fraction[k] = 1.0;
  double planned = 0.0;
  for (const auto& j : jobs) planned += j.config.time.end_time;

  auto report = [&] {  // call with the mutex held
    if (!options.progress) return;
    JobsProgress p;
    p.total = jobs.size();
    p.finished = result.skipped + result.completed;
    double done = 0.0;
    for (std::size_t k = 0; k < jobs.size(); ++k) {
      done += done_fraction[k] * jobs[k].config.time.end_time;
      p.steps_per_second += rate[k];
    }
    p.fraction = planned > 0 ? done / planned : 1.0;
    options.progress(p);
  };

  std::atomic<std::size_t> next{0};
  auto worker = [&] {
    for (;;) {
      if (options.stop_requested && options.stop_requested->load()) return;
      const std::size_t t = next.fetch_add(1);
      if (t >= todo.size()) return;
      const std::size_t k = todo[t];
      const Job& job = jobs[k];
      sim::RunOptions run;
      run.output = job.output;
      run.resume = true;
      run.stop_requested = options.stop_requested;
      run.provenance = job.provenance;
      if (t + 1 == options.signal_job) run.signal_at = options.signal_at;
      run.progress = [&, k](const sim::RunProgress& p) {
        const std::lock_guard lock(mutex);
        done_fraction[k] = p.time / p.end_time;
        rate[k] = p.steps_per_second;
        report();
      };
      try {
        const auto outcome = job.start_from.empty()
                                 ? sim::run_sample(job.config, bed, run)
                                 : sim::run_from_state(job.config, sim::load_final_state(job.start_from), run);
        if (outcome == sim::RunOutcome::Completed && options.on_completed) options.on_completed(job);
        const std::lock_guard lock(mutex);
        rate[k] = 0.0;
        if (outcome == sim::RunOutcome::Completed) {
          done_fraction[k] = 1.0;
          ++result.completed;
        } else {
          result.interrupted = true;
        }
        report();
      } catch (const std::exception& e) {
        const std::lock_guard lock(mutex);
        rate[k] = 0.0;
        result.errors.push_back(fmt::format("{}: {}", job.output.string(), e.what()));
      }
    }
  };
  const int threads = std::max(1, std::min<int>(options.threads, static_cast<int>(todo.size())));
  std::vector<std::thread> pool;
  for (int i = 0; i < threads; ++i) pool.emplace_back(worker);
  for (auto& th : pool) th.join();
  if (options.stop_requested && options.stop_requested->load() &&
      result.skipped + result.completed < jobs.size())
    result.interrupted = true;
  return result;
}

}  // namespace saltation::ensemble
