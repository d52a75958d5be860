#pragma once
// Grain-size sampling (model.md §1): "(1 ± 0.1) d". The paper does not say which
// distribution the ± describes; the default reads it as a normal with mean d and standard
// deviation sigma = 0.1 d, truncated at +-truncation sigma by rejection (the truncation is
// our choice); the alternative reads it as the bounds of a uniform distribution on
// [(1 − 0.1) d, (1 + 0.1) d] (issue 27: a variation of the sensitivity study).
#include <vector>

#include "core/random.hpp"

namespace saltation::core {

enum class SizeDistribution {
  normal,   ///< mean d, standard deviation relative_std d, truncated at truncation_sigmas
  uniform,  ///< uniform on [(1 − relative_std) d, (1 + relative_std) d] (truncation unused)
};

struct GrainSizeParams {
  double mean_diameter = 200e-6;   ///< d [m]
  double relative_std = 0.1;       ///< normal: sigma/d; uniform: the half-width over d [-]
  double truncation_sigmas = 3.0;  ///< normal: reject beyond this many sigma [-]
  SizeDistribution distribution = SizeDistribution::normal;

  /// The largest |D/d − 1| a diameter D can have [-] (the box, cell and time-step checks).
  [[nodiscard]] double max_deviation() const {
    return distribution == SizeDistribution::uniform ? relative_std : truncation_sigmas * relative_std;
  }
};

/// Draws one diameter [m].
[[nodiscard]] double sample_diameter(const GrainSizeParams& params, Rng& rng);

/// Draws n diameters [m].
[[nodiscard]] std::vector<double> sample_diameters(const GrainSizeParams& params, std::size_t n,
                                                   Rng& rng);

}  // namespace saltation::core
