#pragma once
// Random non-overlapping placement of grains in a slab of the periodic box, used to rain
// the bed (model.md §7 step 1) and to launch the grains that start transport (step 2).
#include <vector>

#include "core/particle_state.hpp"
#include "core/periodic_box.hpp"
#include "core/random.hpp"

namespace saltation::sim {

/// Adds grains of the given diameters at uniformly random x, y and centre heights in
/// [z_min, z_max], each overlapping no grain already in `state` (minimum image), at rest.
/// Throws std::runtime_error naming the grain if no free spot is found (the slab is full).
void place_without_overlap(core::ParticleState& state, const core::PeriodicBox& box,
                           const std::vector<double>& diameters, double density, double z_min,
                           double z_max, core::Rng& rng);

}  // namespace saltation::sim
