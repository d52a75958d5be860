#include "sim/bed_preparation.hpp"

#include <cmath>
#include <fmt/core.h>
#include <stdexcept>

#include "core/grain_sizes.hpp"
#include "core/random.hpp"
#include "sim/placement.hpp"
#include "sim/simulation.hpp"

namespace saltation::sim {
namespace {
// Seed stream reserved for bed preparation; launches use streams 1, 2, ... (ensemble).
constexpr std::uint64_t kBedStream = 0;
// Check the settle criterion every millisecond of simulated time.
constexpr double kCheckInterval = 1e-3;
}  // namespace

double kinetic_energy_ratio(const core::ParticleState& state, const SimulationConfig& config) {
  double ke = 0.0;
  for (Eigen::Index i = 0; i < state.position.cols(); ++i)
    ke += 0.5 * state.mass[i] * state.velocity.col(i).squaredNorm();
  const double d = config.grains.sizes.mean_diameter;
  const double m_d = core::sphere_mass(d, config.grains.density);
  return ke / (static_cast<double>(state.size()) * m_d * config.grains.gravity * d);
}

PreparedBed prepare_bed(const SimulationConfig& config, const SettleProgress& progress) {
  const GeometryParams geometry = resolve_geometry(config.geometry);
  const core::PeriodicBox box = make_box(config);
  const double d = config.grains.sizes.mean_diameter;
  core::Rng rng(core::derive_seed(config.run.seed, kBedStream));
  const auto diameters = core::sample_diameters(
      config.grains.sizes, static_cast<std::size_t>(geometry.bed_grains), rng);
  const double r_max = 0.5 * d * (1.0 + config.grains.sizes.max_deviation());
  core::ParticleState state;
  place_without_overlap(state, box, diameters, config.grains.density, r_max,
                        config.bed_preparation.rain_height_diameters * d, rng);

  Simulation sim(config, std::move(state), Forcing::GravityOnly);
  const auto steps_per_check =
      std::max<std::uint64_t>(1, static_cast<std::uint64_t>(kCheckInterval / sim.time_step()));
  const auto& prep = config.bed_preparation;
  double ratio = kinetic_energy_ratio(sim.state(), config);
  for (;;) {
    for (std::uint64_t s = 0; s < steps_per_check; ++s) sim.step();
    ratio = kinetic_energy_ratio(sim.state(), config);
    if (progress) progress(sim.time(), ratio);
    if (sim.time() >= prep.min_settle_time && ratio < prep.settle_kinetic_energy) break;
    if (sim.time() >= prep.max_settle_time) {
      throw std::runtime_error(fmt::format(
          "the bed did not settle: after {:.3g} s (bed_preparation.max_settle_time) its kinetic "
          "energy is {:.3g} N m_d g d, above bed_preparation.settle_kinetic_energy = {:.3g}",
          sim.time(), ratio, prep.settle_kinetic_energy));
    }
  }
  PreparedBed bed;
  bed.settle_time = sim.time();
  bed.kinetic_energy_ratio = ratio;
  bed.state = sim.state();
  // h of the settled bed by the configured definition, for the launch heights.
  Simulation windy(config, bed.state, Forcing::Wind);
  bed.bed_height = windy.bed_height();
  return bed;
}

}  // namespace saltation::sim
