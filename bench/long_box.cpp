// The production step of a long box against the short one (issue 30: is a long box slower
// per particle-step?). A saturated state of the default box (bench/states, made by
// `saltation bench --state saturated`) is tiled `copies` times along x into a box as many
// times longer, with the bed and launched grains scaled, split into slabs of the given
// length at one u* (the homogeneous physics, the slab machinery's cost); then `steps` steps.
// Run it under callgrind with --toggle-collect='saltation::sim::Simulation::step*' and divide
// the instructions by steps x grains: wall time on a loaded machine says nothing.
//   saltation_long_box <state.h5> <copies> <slab length [d], 0 = one slab> <steps>
#include <fmt/core.h>

#include <cstdlib>
#include <string>

#include "sim/run_files.hpp"
#include "sim/simulation.hpp"

int main(int argc, char** argv) {
  using namespace saltation;
  if (argc != 5) {
    fmt::print(stderr, "usage: {} <saturated state.h5> <copies> <slab length [d], 0 = one slab> <steps>\n", argv[0]);
    return 2;
  }
  const sim::Checkpoint c = sim::load_checkpoint(argv[1]);
  const int copies = std::atoi(argv[2]);
  const double slab = std::atof(argv[3]);
  const long steps = std::atol(argv[4]);
  sim::SimulationConfig config;  // the default configuration, which the bench's states are of
  const double length = config.geometry.length_x_diameters * config.grains.sizes.mean_diameter;
  config.geometry.preset = sim::GeometryPreset::Custom;
  config.geometry.length_x_diameters *= copies;
  config.geometry.bed_grains *= copies;
  config.launch.grains *= copies;
  config.space.slab_length_diameters = slab;
  sim::require_valid(config);
  core::ParticleState tiled;
  const auto n = static_cast<Eigen::Index>(c.state.size());
  tiled.resize(static_cast<std::size_t>(n * copies));
  for (int k = 0; k < copies; ++k)
    for (Eigen::Index i = 0; i < n; ++i) {
      const Eigen::Index j = k * n + i;
      tiled.position.col(j) = c.state.position.col(i);
      tiled.position(0, j) += k * length;
      tiled.velocity.col(j) = c.state.velocity.col(i);
      tiled.radius[j] = c.state.radius[i];
      tiled.mass[j] = c.state.mass[i];
      tiled.inv_mass[j] = c.state.inv_mass[i];
    }
  sim::Simulation simulation(config, std::move(tiled), sim::Forcing::Wind);
  for (long s = 0; s < steps; ++s) simulation.step();
  fmt::print("{} grains, {} slabs, {} steps, position checksum {:.15g} m\n", simulation.state().size(),
             simulation.slab_count(), steps, simulation.state().position.sum());
  return 0;
}
