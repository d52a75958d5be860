#include "analysis/saturation_alternatives.hpp"

#include <cmath>
#include <limits>

namespace saltation::analysis {
namespace {
constexpr double nan = std::numeric_limits<double>::quiet_NaN();
}

SaturationFit fit_saturation_at_constant_velocity(const TransportSeries& averaged, double saturated_velocity,
                                                  const SaturationFitOptions& options) {
  const std::vector<double> v(averaged.time.size(), saturated_velocity);
  return fit_saturation(averaged.time, v, averaged.flux, options);
}

MassBalanceFit fit_mass_balance(const TransportSeries& averaged, double window_half_width, double tail_fraction,
                                int min_points) {
  MassBalanceFit out;
  out.length = out.saturated_flux = nan;
  const auto& t = averaged.time;
  const auto& m = averaged.mass;
  const auto& q = averaged.flux;
  const std::size_t n = t.size();
  if (n < 3 || m.size() != n || q.size() != n) return out;
  const auto tail = std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(tail_fraction * static_cast<double>(n))));
  double qs = 0.0;
  for (std::size_t i = n - tail; i < n; ++i) qs += q[i];
  qs /= static_cast<double>(tail);
  if (!(qs > 0.0)) return out;
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  int k = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!(std::abs(1.0 - q[i] / qs) < window_half_width)) continue;
    const std::size_t a = i == 0 ? 0 : i - 1, b = i + 1 == n ? n - 1 : i + 1;
    const double dmdt = (m[b] - m[a]) / (t[b] - t[a]);
    sx += q[i], sy += dmdt, sxx += q[i] * q[i], sxy += q[i] * dmdt;
    ++k;
  }
  out.points = k;
  if (k < min_points) return out;
  const double det = k * sxx - sx * sx;
  if (!(det > 0.0)) return out;
  const double slope = (k * sxy - sx * sy) / det;
  const double intercept = (sy - slope * sx) / k;
  if (!(slope < 0.0)) return out;
  out.ok = true;
  out.length = -1.0 / slope;
  out.saturated_flux = -intercept / slope;
  return out;
}

double window_share_above(const SaturationFit& fit, const std::vector<double>& velocity, double saturated_velocity,
                          double factor) {
  if (fit.window.empty() || !(saturated_velocity > 0.0)) return nan;
  int above = 0;
  for (const auto i : fit.window)
    if (i < velocity.size() && velocity[i] > factor * saturated_velocity) ++above;
  return static_cast<double>(above) / static_cast<double>(fit.window.size());
}

}  // namespace saltation::analysis
