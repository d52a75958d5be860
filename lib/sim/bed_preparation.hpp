#pragma once
// Preparing the bed once (model.md §7 step 1): rain the bed grains from random
// non-overlapping positions under gravity with no wind and relax until the kinetic energy
// is negligible. Every sample at every shear velocity starts from this identical bed.
#include <functional>

#include "core/particle_state.hpp"
#include "sim/config.hpp"

namespace saltation::sim {

struct PreparedBed {
  core::ParticleState state;      ///< settled grains (velocities as they are at the end)
  double settle_time = 0.0;       ///< simulated time it took [s]
  double kinetic_energy_ratio = 0.0;  ///< final KE / (N m_d g d) [-]
  double bed_height = 0.0;        ///< h by the configured definition [m]
};

/// Called now and then with (simulated time [s], KE / (N m_d g d)).
using SettleProgress = std::function<void(double time, double kinetic_energy_ratio)>;

/// Deterministic: the same configuration (run.seed included) gives the same bed bit for bit.
[[nodiscard]] PreparedBed prepare_bed(const SimulationConfig& config,
                                      const SettleProgress& progress = {});

/// Kinetic energy of the grains over N m_d g d, the settle criterion's measure [-].
[[nodiscard]] double kinetic_energy_ratio(const core::ParticleState& state,
                                          const SimulationConfig& config);

}  // namespace saltation::sim
