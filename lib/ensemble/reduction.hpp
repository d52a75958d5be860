#pragma once
// Ensemble averages over the samples of one shear velocity (model.md §8): means and
// sample-to-sample spread of every time series, V = <Q>/<M> from the averaged M and Q,
// mean profiles, and the per-sample M, Q, V curves that the bootstrap of model.md §9
// resamples. Two HDF5 files per shear velocity (docs/output-format.md): the ensemble file
// (means, spreads, saturated profiles: small, what a results folder commits) and its
// companion `<name>.samples.h5` (the per-sample curves and the time-resolved profiles:
// about six times larger at 15 samples, what the analysis' bootstrap reads).
#include <filesystem>
#include <vector>

#include "io/h5_file.hpp"
#include "sim/run_files.hpp"

namespace saltation::ensemble {

/// The ensemble file's format: 2 since the per-sample curves moved to the companion.
inline constexpr std::int64_t kEnsembleFormatVersion = 2;

/// The companion beside an ensemble file: ".../ustar_1.20.h5" -> ".../ustar_1.20.samples.h5".
[[nodiscard]] std::filesystem::path samples_file(const std::filesystem::path& ensemble_file);

/// Opens the file holding an ensemble's /samples: its companion, or the ensemble file itself
/// when it was written before the split (format 1 kept everything in one file). Throws
/// std::runtime_error naming the missing companion otherwise.
[[nodiscard]] io::H5File open_samples(const std::filesystem::path& ensemble_file);

/// Reads the sample files (in the given order: the order fixes the summation) and writes
/// the ensemble file and its companion. Throws std::runtime_error if the files' time grids
/// differ.
void reduce_samples(const std::vector<std::filesystem::path>& sample_files,
                    const std::filesystem::path& output, const sim::Provenance& provenance);

}  // namespace saltation::ensemble
