#pragma once
// Particle snapshots, and an XDMF file beside the HDF5 file so that ParaView opens them
// directly (issue 4): a temporal collection of Polyvertex grids, one per snapshot.
//
// Layout (docs/output-format.md): /snapshots/<index>/position (N×3) [m],
// velocity (N×3) [m/s], diameter (N) [m], and a "time" attribute [s] on the group.
// Any other N- or N×3-element dataset in a snapshot group becomes a ParaView attribute too.
#include <cstddef>
#include <filesystem>
#include <string>

#include "core/particle_state.hpp"
#include "io/h5_file.hpp"

namespace saltation::io {

/// "/snapshots/000012": zero-padded to six digits so that sorted names are in time order.
[[nodiscard]] std::string snapshot_group(std::size_t index);

/// Writes snapshot `index` of `state` at simulated time `time` [s]: positions, velocities
/// and diameters (2 × radius), N×3 and N, with units.
void write_snapshot(H5File& file, std::size_t index, const core::ParticleState& state, double time);

/// Writes `xdmf_path` describing every group under /snapshots of the HDF5 file `h5_path`
/// (which must be committed), in increasing numeric order of the group names. The HDF5 file
/// is referenced by its file name when both are in the same directory (so the pair can be
/// moved together), otherwise by its absolute path. Written atomically (temporary + rename).
/// Throws std::runtime_error naming the file and group if a snapshot lacks position or time.
void write_xdmf(const std::filesystem::path& h5_path, const std::filesystem::path& xdmf_path);

/// The usual place for the XDMF file: the HDF5 path with the extension ".xdmf".
[[nodiscard]] std::filesystem::path xdmf_path_for(const std::filesystem::path& h5_path);

}  // namespace saltation::io
