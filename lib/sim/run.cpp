#include "sim/run.hpp"

#include <chrono>
#include <cmath>
#include <csignal>
#include <fmt/core.h>
#include <stdexcept>

#include "core/random.hpp"
#include "sim/launch.hpp"
#include "sim/run_schedule.hpp"

namespace saltation::sim {

std::filesystem::path checkpoint_path(const RunOptions& options) {
  if (!options.checkpoint.empty()) return options.checkpoint;
  return std::filesystem::path(options.output.string() + ".checkpoint.h5");
}

namespace {

// The run from a checkpoint if asked and present, else from `initial_state()`.
RunOutcome run_from(const SimulationConfig& config, const RunOptions& options,
                    const std::function<core::ParticleState()>& initial_state) {
  const auto checkpoint = checkpoint_path(options);
  // The run starts now, whenever its provenance was made (reproduce makes every sample's when
  // it plans the sweep): start_time and wall_time are this run's, not its wait in the queue.
  Provenance provenance = options.provenance;  // of the checkpoints and the output
  provenance.start_time = utc_now();
  provenance.started = std::chrono::steady_clock::now();
  provenance.resumed_from.clear();
  Recorder recorder(config);
  std::unique_ptr<Simulation> sim;
  if (options.resume && std::filesystem::exists(checkpoint)) {
    Checkpoint c = load_checkpoint(checkpoint);
    if (c.config_toml != options.provenance.config_toml) {
      throw std::runtime_error(fmt::format(
          "{}: the checkpoint was written with a different configuration; resume it with the "
          "same configuration file, or delete the checkpoint to start afresh",
          checkpoint.string()));
    }
    sim = std::make_unique<Simulation>(config, std::move(c.state), Forcing::Wind, c.resume);
    recorder.series() = std::move(c.series);
    recorder.profiles() = std::move(c.profiles);
    recorder.slabs() = std::move(c.slabs);
    recorder.snapshots() = std::move(c.snapshots);
    // Where this run starts, as the files record it (tests compare it with the checkpoint's).
    provenance.resumed_from = std::move(c.resumed_from);
    provenance.resumed_from.push_back(sim->time());
    if (options.resumed) options.resumed(sim->time());
  } else {
    sim = std::make_unique<Simulation>(config, initial_state(), Forcing::Wind);
    recorder.sample(*sim);
    recorder.sample_profiles(*sim);
    if (config.time.snapshot_interval > 0.0) recorder.sample_snapshot(*sim);
  }

  const auto& t = config.time;
  const RunSchedule schedule = make_run_schedule(t, sim->time_step());
  const std::uint64_t end_step = schedule.end_step;

  using clock = std::chrono::steady_clock;
  const auto wall_start = clock::now();
  auto last_report = wall_start;
  const std::uint64_t first_step = sim->step_count();

  // Raised in this thread, so that a handler has run (and set stop_requested) before the
  // next step: the stop is at the next sample whatever the other threads do.
  bool signal_due = options.signal_at.signal != 0;

  while (sim->step_count() < end_step) {
    if (signal_due && sim->time() >= options.signal_at.time) {  // after the step that reached it
      signal_due = false;
      std::raise(options.signal_at.signal);
    }
    sim->step();
    const std::uint64_t s = sim->step_count();
    if (!schedule.samples_at(s)) continue;
    recorder.sample(*sim);
    if (schedule.profiles_at(s)) recorder.sample_profiles(*sim);
    if (schedule.snapshots_at(s)) recorder.sample_snapshot(*sim);
    const bool stop = options.stop_requested && options.stop_requested->load();
    if (stop || schedule.checkpoints_at(s)) {
      save_checkpoint(checkpoint, *sim, recorder, provenance);
      if (options.checkpointed) options.checkpointed(sim->time());
    }
    if (stop) return RunOutcome::Interrupted;
    const auto now = clock::now();
    if (options.progress && now - last_report >= std::chrono::seconds(1)) {
      last_report = now;
      const double wall = std::chrono::duration<double>(now - wall_start).count();
      const double rate = static_cast<double>(s - first_step) / wall;
      options.progress(RunProgress{.time = sim->time(), .end_time = t.end_time,
                                   .steps_per_second = rate,
                                   .seconds_left = static_cast<double>(end_step - s) / rate,
                                   .grains = sim->state().size()});
    }
  }
  provenance.end_time = utc_now();
  write_run_output(options.output, *sim, recorder, provenance);
  std::filesystem::remove(checkpoint);
  return RunOutcome::Completed;
}

}  // namespace

RunOutcome run_sample(const SimulationConfig& config, const PreparedBed& bed, const RunOptions& options) {
  return run_from(config, options, [&] {
    core::ParticleState state = bed.state;
    core::Rng rng(core::derive_seed(config.run.seed, 1 + config.run.sample));
    launch_grains(state, config, bed.bed_height, rng);
    return state;
  });
}

RunOutcome run_from_state(const SimulationConfig& config, const core::ParticleState& start,
                          const RunOptions& options) {
  if (start.size() == 0) throw std::invalid_argument("run_from_state: the start state has no grains");
  return run_from(config, options, [&] { return start; });
}

}  // namespace saltation::sim
