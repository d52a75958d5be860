#pragma once
// Grain-size sampling (model.md §1): diameters normal with mean d and standard deviation
// sigma, truncated at +-truncation sigma by rejection (the truncation is our choice).
#include <vector>

#include "core/random.hpp"

namespace saltation::core {

struct GrainSizeParams {
  double mean_diameter = 200e-6;   ///< d [m]
  double relative_std = 0.1;       ///< sigma/d [-]
  double truncation_sigmas = 3.0;  ///< reject beyond this many sigma [-]
};

/// Draws one diameter [m].
[[nodiscard]] double sample_diameter(const GrainSizeParams& params, Rng& rng);

/// Draws n diameters [m].
[[nodiscard]] std::vector<double> sample_diameters(const GrainSizeParams& params, std::size_t n,
                                                   Rng& rng);

}  // namespace saltation::core
