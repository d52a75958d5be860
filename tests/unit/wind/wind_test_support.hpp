#pragma once
// Synthetic grain configurations for the wind tests: a bed below h and clouds above it.
#include <Eigen/Core>

#include "core/particle_state.hpp"
#include "core/periodic_box.hpp"
#include "core/random.hpp"

namespace saltation::wind::test {

inline constexpr double kDiameter = 200e-6;  ///< d [m]
inline constexpr double kGrainDensity = 2650.0;  ///< [kg/m^3]

/// The paper's box: 50 d x 7.5 d footprint, 400 d tall.
inline core::PeriodicBox paper_box() { return {50 * kDiameter, 7.5 * kDiameter, 400 * kDiameter}; }

/// Adds `n` grains of diameter d (1 +- 0.1) uniformly in the box at heights [z_lo, z_hi)
/// with velocities v_x in [vx_lo, vx_hi), v_y, v_z in [-vyz, vyz).
inline void add_cloud(core::ParticleState& s, const core::PeriodicBox& box, core::Rng& rng, int n,
                      double z_lo, double z_hi, double vx_lo, double vx_hi, double vyz) {
  for (int k = 0; k < n; ++k) {
    const Eigen::Vector3d at(core::uniform(rng, 0, box.length_x), core::uniform(rng, 0, box.length_y),
                             core::uniform(rng, z_lo, z_hi));
    s.add_grain(at, kDiameter * core::uniform(rng, 0.9, 1.1), kGrainDensity);
    const auto i = static_cast<Eigen::Index>(s.size() - 1);
    s.velocity.col(i) = Eigen::Vector3d(core::uniform(rng, vx_lo, vx_hi), core::uniform(rng, -vyz, vyz),
                                        core::uniform(rng, -vyz, vyz));
  }
}

}  // namespace saltation::wind::test
