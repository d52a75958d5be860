#pragma once
// Ensemble averages over the samples of one shear velocity (model.md §8): means and
// sample-to-sample spread of every time series, V = <Q>/<M> from the averaged M and Q,
// mean profiles, and the per-sample M, Q, V curves that the bootstrap of model.md §9
// resamples. One HDF5 file per shear velocity (docs/output-format.md).
#include <filesystem>
#include <vector>

#include "sim/run_files.hpp"

namespace saltation::ensemble {

/// Reads the sample files (in the given order: the order fixes the summation) and writes
/// the ensemble file. Throws std::runtime_error if the files' time grids differ.
void reduce_samples(const std::vector<std::filesystem::path>& sample_files,
                    const std::filesystem::path& output, const sim::Provenance& provenance);

}  // namespace saltation::ensemble
