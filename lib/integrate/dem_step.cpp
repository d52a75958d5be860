#include "integrate/dem_step.hpp"

#include "integrate/verlet.hpp"

namespace saltation::integrate {

void compute_dem_forces(core::ParticleState& state, neighbor::VerletList& neighbors,
                        const DemStepInput& in, contact::ContactStats& stats) {
  neighbors.update(state, in.box);
  // Gravity as m g per grain, then contacts and the wall are added on top.
  state.force = in.gravity * state.mass.transpose();
  contact::accumulate_contact_forces(state, state.velocity, neighbors.pairs(), in.box, in.law,
                                     state.force, stats);
  contact::accumulate_wall_forces(state, state.velocity, in.box, in.law, state.force, stats);
}

void step_dem(core::ParticleState& state, neighbor::VerletList& neighbors,
              const DemStepInput& in, contact::ContactStats& stats) {
  const double h = 0.5 * in.time_step;
  kick(state.velocity, state.force, state.inv_mass, h);
  drift(state.position, state.velocity, in.time_step);
  for (Eigen::Index i = 0; i < state.position.cols(); ++i) in.box.wrap(state.position.col(i));
  compute_dem_forces(state, neighbors, in, stats);
  kick(state.velocity, state.force, state.inv_mass, h);
}

}  // namespace saltation::integrate
