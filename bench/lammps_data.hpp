#pragma once
// Reads a LAMMPS data file of atom style sphere (`id type diameter density x y z [ix iy iz]`
// and an optional `Velocities` section), as written by `write_data` for
// ../shared/bench/lammps/ (bench.data, bed.data). Only what the DEM state needs is kept.
#include <string>

#include "core/particle_state.hpp"
#include "core/periodic_box.hpp"

namespace saltation::bench {

struct LammpsData {
  core::PeriodicBox box;        ///< lengths from the xlo/xhi, ylo/yhi, zlo/zhi lines [m]
  core::ParticleState state;    ///< grains in id order, shifted so the box starts at 0, wrapped
  double mean_density = 0.0;    ///< [kg/m^3]
  bool has_velocities = false;
};

/// Throws std::runtime_error naming the file, the line and what was expected.
[[nodiscard]] LammpsData read_lammps_data(const std::string& path);

}  // namespace saltation::bench
