#include "core/grain_sizes.hpp"

#include <cmath>

namespace saltation::core {

double sample_diameter(const GrainSizeParams& params, Rng& rng) {
  if (params.distribution == SizeDistribution::uniform)
    return params.mean_diameter * (1.0 + params.relative_std * (2.0 * uniform01(rng) - 1.0));
  for (;;) {
    const double z = standard_normal(rng);
    if (std::abs(z) <= params.truncation_sigmas)
      return params.mean_diameter * (1.0 + params.relative_std * z);
  }
}

std::vector<double> sample_diameters(const GrainSizeParams& params, std::size_t n, Rng& rng) {
  std::vector<double> d(n);
  for (auto& x : d) x = sample_diameter(params, rng);
  return d;
}

}  // namespace saltation::core
