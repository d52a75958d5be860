#include "analysis/production_base.hpp"

#include <fmt/core.h>

#include <cmath>
#include <limits>
#include <vector>

namespace saltation::analysis {

ProductionPeak production_peak(std::span<const double> z, std::span<const double> density,
                               std::span<const double> momentum, std::span<const double> wind, double shear_velocity,
                               double von_karman, double roughness_length) {
  ProductionPeak out;
  out.height = out.production = std::numeric_limits<double>::quiet_NaN();
  const std::size_t n = z.size();
  if (density.size() != n || momentum.size() != n || wind.size() != n || n < 3 || !(shear_velocity > 0.0)) {
    out.message = "profiles of different sizes, fewer than 3 bins or u* <= 0";
    return out;
  }
  for (std::size_t i = 1; i + 1 < n; ++i) {
    if (!(z[i - 1] > roughness_length)) continue;  // Eq. (1) holds above h + z_0
    if (!(density[i - 1] > 0.0 && density[i + 1] > 0.0)) continue;
    const double dz = z[i + 1] - z[i - 1];
    const double dv = momentum[i + 1] / density[i + 1] - momentum[i - 1] / density[i - 1];
    const double du = wind[i + 1] - wind[i - 1];
    const double s = von_karman * z[i] * (du / dz) / shear_velocity;  // S of Eq. (1)
    const double tau_share = 1.0 - s * s;                                // τ_p/(ρ_f u*²)
    const double production = tau_share * dv / dz;                        // per ρ_f u*²
    if (production > 0.0 && (!out.found || production > out.production)) {
      out.production = production;
      out.height = z[i];
      out.found = true;
    }
  }
  if (!out.found) out.message = "no bin with grains on both sides and a positive production";
  return out;
}

}  // namespace saltation::analysis
