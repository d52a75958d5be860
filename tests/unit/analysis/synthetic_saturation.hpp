#pragma once
// Synthetic saturation curves with a known answer, shared by the fast and slow tests.
#include <cmath>
#include <functional>

#include "analysis/transport_series.hpp"
#include "core/random.hpp"

namespace saltation::analysis::testing {
using saltation::analysis::TransportSeries;
namespace core = saltation::core;

// Known answer. V ramps linearly from 1 to 2.5 m/s over the first 0.5 s (a kink on a grid
// node), so the trapezoid X(t) is exact and the fit alone is under test.
inline constexpr double true_qs = 0.02;   // [kg/(m s)]
inline constexpr double true_ls = 1.0;    // [m]
inline constexpr double true_x0 = -0.1;   // [m]
inline constexpr double dt = 0.005;       // [s] model.md §8 sampling
inline constexpr double ramp_time = 0.5;  // [s]

inline double velocity_at(double t) { return t < ramp_time ? 1.0 + 3.0 * t : 2.5; }
inline double distance_at(double t) {
  return t < ramp_time ? t + 1.5 * t * t : ramp_time + 1.5 * ramp_time * ramp_time + 2.5 * (t - ramp_time);
}

using Shape = std::function<double(double xi)>;  // Q/Q_s as a function of ξ = (X − x0)/L_s
inline const Shape eq5 = [](double xi) { return 1.0 - std::exp(-xi); };

// One sample: M and Q with optional noise on Q (white, or AR(1) with correlation time tau).
inline TransportSeries make_sample(double duration, const Shape& shape, double noise, core::Rng* rng,
                            double tau = 0.0) {
  TransportSeries s;
  double ar = 0.0;
  const double phi = tau > 0 ? std::exp(-dt / tau) : 0.0;
  for (int i = 0;; ++i) {
    const double t = i * dt;
    if (t > duration + 1e-12) break;
    double q = true_qs * shape((distance_at(t) - true_x0) / true_ls);
    if (rng) {
      ar = phi * ar + std::sqrt(1 - phi * phi) * core::standard_normal(*rng);
      q += noise * true_qs * ar;
    }
    s.time.push_back(t);
    s.flux.push_back(q);
    s.mass.push_back(q / velocity_at(t));
  }
  return s;
}


}  // namespace saltation::analysis::testing
