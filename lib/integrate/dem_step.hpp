#pragma once
// A complete granular step (gravity, contacts, wall; no wind), for tests, `saltation
// collide` and `saltation bench`. The Simulation calls kick/drift itself because it adds
// the wind between them; this is the same sequence without it.
#include <Eigen/Core>

#include "contact/contact_law.hpp"
#include "contact/contact_law.hpp"
#include "core/particle_state.hpp"
#include "core/periodic_box.hpp"
#include "neighbor/verlet_list.hpp"

namespace saltation::integrate {

struct DemStepInput {
  const core::PeriodicBox& box;
  const contact::ContactLaw& law;
  Eigen::Vector3d gravity;  ///< [m/s^2], e.g. (0, 0, -9.81)
  double time_step;         ///< dt [s]
};

/// Computes state.force for the current positions and (half-step) velocities from scratch:
/// gravity + contacts + wall. Rebuilds the Verlet list if needed.
void compute_dem_forces(core::ParticleState& state, neighbor::VerletList& neighbors,
                        const DemStepInput& in, contact::ContactStats& stats);

/// One kick–drift–kick step. state.force must hold the forces of the current positions
/// (call compute_dem_forces once before the first step); on return it holds the new ones.
/// Positions are wrapped into the periodic box after the drift.
void step_dem(core::ParticleState& state, neighbor::VerletList& neighbors,
              const DemStepInput& in, contact::ContactStats& stats);

}  // namespace saltation::integrate
