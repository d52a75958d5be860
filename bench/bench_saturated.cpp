#include "bench_saturated.hpp"

#include <fmt/core.h>

#include <chrono>
#include <cmath>
#include <numeric>

#include "bench_state.hpp"
#include "core/random.hpp"
#include "sim/launch.hpp"
#include "sim/recorder.hpp"
#include "sim/simulation.hpp"

namespace saltation::bench {
namespace {

std::uint64_t steps_in(double interval, double dt) {
  return std::max<std::uint64_t>(1, static_cast<std::uint64_t>(std::llround(interval / dt)));
}

// A stored state of another configuration or of an older checkpoint layout is made afresh.
bool cache_matches(const std::filesystem::path& file, const std::string& config_toml) {
  if (!std::filesystem::exists(file)) return false;
  try {
    return sim::load_checkpoint(file).config_toml == config_toml;
  } catch (const std::runtime_error&) {
    return false;
  }
}

double column_mean(const sim::TimeSeries& s, const std::string& name) {
  const auto& c = s.columns.at(name);
  return c.empty() ? 0.0 : std::accumulate(c.begin(), c.end(), 0.0) / static_cast<double>(c.size());
}

}  // namespace

std::filesystem::path saturated_state_file(const std::filesystem::path& dir, double shear_velocity, double spin_up) {
  return dir / fmt::format("saturated_u{:.2f}_spinup{:g}s.h5", shear_velocity, spin_up);
}

SaturatedState saturated_state(const sim::SimulationConfig& config, const std::filesystem::path& bed,
                               const std::filesystem::path& file, double spin_up,
                               const sim::Provenance& provenance) {
  SaturatedState out{.config = config, .checkpoint = {}, .file = file, .generated = false};
  if (!cache_matches(file, provenance.config_toml)) {
    const sim::PreparedBed prepared = sim::load_bed(bed);
    core::ParticleState state = prepared.state;
    core::Rng rng(core::derive_seed(config.run.seed, 1 + config.run.sample));
    sim::launch_grains(state, config, prepared.bed_height, rng);
    sim::Simulation simulation(config, std::move(state), sim::Forcing::Wind);
    sim::Recorder recorder(config);
    const std::uint64_t end = static_cast<std::uint64_t>(std::llround(spin_up / simulation.time_step()));
    // Ends on a sample step, as a run's checkpoints do.
    const std::uint64_t every = steps_in(config.time.sample_interval, simulation.time_step());
    while (simulation.step_count() < end || simulation.step_count() % every != 0) {
      simulation.step();
      if (simulation.step_count() % every == 0) recorder.sample(simulation);
    }
    if (!file.parent_path().empty()) std::filesystem::create_directories(file.parent_path());
    sim::save_checkpoint(file, simulation, recorder, provenance);
    out.generated = true;
  }
  out.checkpoint = sim::load_checkpoint(file);
  return out;
}

double SaturatedRun::particle_steps_per_second() const {
  return static_cast<double>(grains) * static_cast<double>(steps) / seconds;
}

double SaturatedRun::particle_steps_per_cpu_second() const {
  return static_cast<double>(grains) * static_cast<double>(steps) / cpu_seconds;
}

SaturatedRun run_saturated_copy(const SaturatedState& s, std::uint64_t steps) {
  sim::Simulation simulation(s.config, s.checkpoint.state, sim::Forcing::Wind, s.checkpoint.resume);
  sim::Recorder recorder(s.config);
  const double dt = simulation.time_step();
  const std::uint64_t sample_every = steps_in(s.config.time.sample_interval, dt);
  const std::uint64_t profile_every = steps_in(s.config.time.profile_interval, dt);
  const double c0 = thread_cpu_seconds();
  const auto t0 = std::chrono::steady_clock::now();
  for (std::uint64_t k = 0; k < steps; ++k) {
    simulation.step();
    const std::uint64_t at = simulation.step_count();
    if (at % sample_every != 0) continue;
    recorder.sample(simulation);
    if (at % profile_every == 0) recorder.sample_profiles(simulation);
  }
  const auto t1 = std::chrono::steady_clock::now();
  SaturatedRun r;
  r.cpu_seconds = thread_cpu_seconds() - c0;
  r.seconds = std::chrono::duration<double>(t1 - t0).count();
  r.steps = steps;
  const core::ParticleState& state = simulation.state();
  r.grains = state.size();
  const sim::TimeSeries& series = recorder.series();
  if (series.length() > 0) {
    r.mean_grains_aloft = column_mean(series, "grains_above_bed");
    r.mean_wind_sweeps = column_mean(series, "wind_sweeps_mean");
    r.neighbor_rebuilds = column_mean(series, "neighbor_rebuilds") * static_cast<double>(series.length());
  }
  r.position_checksum = state.position.sum();
  r.kinetic_energy = 0.5 * state.velocity.colwise().squaredNorm().dot(state.mass.transpose());
  return r;
}

}  // namespace saltation::bench
