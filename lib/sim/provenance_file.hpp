#pragma once
// Writes a Provenance under /provenance of an HDF5 file: the one layout every file of the
// project uses (docs/output-format.md), shared by runs, beds, checkpoints, ensembles and
// regression results.
#include "io/h5_file.hpp"
#include "sim/run_files.hpp"

namespace saltation::sim {

/// /provenance/config (the TOML text) and the attributes of /provenance; wall_time is the
/// wall-clock seconds from Provenance::started to this call (NaN without started).
void write_provenance(io::H5File& file, const Provenance& provenance);

}  // namespace saltation::sim
