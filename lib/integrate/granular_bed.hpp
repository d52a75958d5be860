#pragma once
// A small settled bed for tests, `saltation collide` and `saltation bench` (the
// Simulation has its own bed preparation, model.md §7): grains placed without overlap on a
// jittered lattice, rained under gravity with no wind, relaxed until nearly at rest.
#include <cstddef>

#include "contact/contact_law.hpp"
#include "core/grain_sizes.hpp"
#include "core/particle_state.hpp"
#include "core/periodic_box.hpp"
#include "core/random.hpp"

namespace saltation::integrate {

struct BedParams {
  std::size_t grains = 0;         ///< number of grains [-]
  core::GrainSizeParams sizes;    ///< diameters (model.md §1)
  double density = 2650.0;        ///< rho_p [kg/m^3]
  double gravity = 9.81;          ///< g, acting along -z [m/s^2]
  double skin = 0.2 * 200e-6;     ///< Verlet skin [m]
  double max_settle_time = 0.5;   ///< give up relaxing after this [s]
  /// Stop when the kinetic energy per grain falls below this fraction of m̄ g d [-].
  double rest_kinetic_energy = 1e-6;
};

struct SettledBed {
  core::ParticleState state;  ///< at rest (velocities as left by the relaxation)
  double settle_time = 0.0;   ///< simulated time used [s]
  double kinetic_energy_ratio = 0.0;  ///< final KE / (N m̄ g d) [-]
};

/// Rains and relaxes `params.grains` grains in `box` with contact law `law` and step dt [s].
[[nodiscard]] SettledBed rain_and_settle(const core::PeriodicBox& box, const contact::ContactLaw& law,
                                         double time_step, const BedParams& params, core::Rng& rng);

}  // namespace saltation::integrate
