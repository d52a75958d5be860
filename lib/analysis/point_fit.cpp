#include "analysis/point_fit.hpp"

#include <cmath>

namespace saltation::analysis {

PointFit fit_point(std::span<const TransportSeries> samples, const PointFitOptions& options) {
  PointFit out;
  out.saturation = fit_saturation(average_samples(samples), options.saturation);
  out.plateau = estimate_plateau(samples, options.plateau);
  out.bootstrap.status = BootstrapStatus::too_few_samples;
  out.bootstrap.lower = out.bootstrap.upper = out.bootstrap.median = std::nan("");
  if (samples.size() >= 2 && options.bootstrap.replicates > 0)
    out.bootstrap = bootstrap_saturation_length(samples, options.saturation, options.bootstrap);
  return out;
}

}  // namespace saltation::analysis
