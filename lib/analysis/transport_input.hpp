#pragma once
// A transport time series as `saltation fit` reads it: from a CSV file or an HDF5 run or
// ensemble file (datasets /timeseries/time, /timeseries/M, /timeseries/Q, /timeseries/V).
#include <filesystem>
#include <string>
#include <vector>

#include "analysis/transport_series.hpp"

namespace saltation::analysis {

/// CSV: '#' lines are comments; the first other line names the columns (comma separated):
/// t|time [s], M|mass [kg/m²], Q|flux [kg/(m s)], optional V|velocity [m/s] (checked against
/// Q/M where M > 0) and P|momentum_flux [kg/s²]. Throws std::runtime_error naming file, line and column.
[[nodiscard]] TransportSeries read_transport_csv(const std::filesystem::path& path);

/// HDF5 through lib/io. Throws std::runtime_error naming the file and the missing dataset.
[[nodiscard]] TransportSeries read_transport_hdf5(const std::filesystem::path& path);

/// By extension: .h5/.hdf5 → HDF5, anything else → CSV.
[[nodiscard]] TransportSeries read_transport_series(const std::filesystem::path& path);

/// What drop_rows_without_mass() removed.
struct DroppedRows {
  std::size_t count = 0;     ///< rows removed from every sample
  double first_time = 0.0;   ///< time of the first and last removed row [s]
  double last_time = 0.0;
};

/// Removes the rows where some sample has M = 0 (there V = Q/M is undefined; a run's first
/// rows before any grain is above the bed). The same rows go from every sample, so that
/// samples on one time grid stay on one grid; samples of different lengths are left alone
/// (average_samples() reports them).
DroppedRows drop_rows_without_mass(std::vector<TransportSeries>& samples);

}  // namespace saltation::analysis
