#pragma once
// The grains that start transport (model.md §7 step 2): launched at random x, y and
// heights h + [20 d, 40 d], not overlapping, with v = (1, 0, 1) m/s. Each sample draws
// them from its own random stream.
#include "core/particle_state.hpp"
#include "core/random.hpp"
#include "sim/config.hpp"

namespace saltation::sim {

/// Appends config.launch.grains grains (diameters from the size distribution) to `state`.
void launch_grains(core::ParticleState& state, const SimulationConfig& config, double bed_height,
                   core::Rng& rng);

}  // namespace saltation::sim
