#pragma once
// What `saltation fit` makes of the samples of one shear velocity (model.md §9): the
// saturation fit of Eq. (5) on their average, the plateau values over the samples, and the
// bootstrap over samples of L_s.
#include <span>

#include "analysis/plateau.hpp"
#include "analysis/saturation_fit.hpp"
#include "analysis/transport_series.hpp"

namespace saltation::analysis {

struct PointFitOptions {
  SaturationFitOptions saturation;
  PlateauOptions plateau;
  BootstrapOptions bootstrap;  ///< replicates 0: no bootstrap
};

struct PointFit {
  SaturationFit saturation;  ///< of the samples' average
  PlateauEstimate plateau;
  /// Not run for fewer than 2 samples or 0 replicates: status too_few_samples, no message,
  /// NaN bounds and median, no replicates.
  BootstrapInterval bootstrap;
};

/// Throws std::invalid_argument naming the sample when the samples are not on one time grid.
[[nodiscard]] PointFit fit_point(std::span<const TransportSeries> samples, const PointFitOptions& options);

}  // namespace saltation::analysis
