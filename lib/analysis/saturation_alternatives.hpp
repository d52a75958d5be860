#pragma once
// How L_s is taken from Q(t) (issue 27 §3), measured beside the default fit of
// saturation_fit.hpp (Eq. 5 in X = ∫V dt, model.md §9), not instead of it:
//  - the same fit in X = V_s t: where V overshoots V_s early in the run (the launched grains
//    accelerated in clear air), ∫V dt runs ahead of V_s t and stretches the window;
//  - the mass balance itself: near saturation dM/dt = (Q_s − Q)/L_s (model.md §9), so a
//    straight line of dM/dt against Q over the window |1 − Q/Q_s| < w has slope −1/L_s; no X
//    enters, and so no assumption about which V maps time to space;
//  - the share of the default fit's window in which V/V_s > 1.1: how much of that window
//    lies in the velocity's overshoot rather than in the near-saturation regime whose
//    coefficient L_s is.
#include <vector>

#include "analysis/saturation_fit.hpp"
#include "analysis/transport_series.hpp"

namespace saltation::analysis {

/// Eq. (5) fitted with X = V_s t (velocity held at `saturated_velocity` [m/s]).
[[nodiscard]] SaturationFit fit_saturation_at_constant_velocity(const TransportSeries& averaged,
                                                                double saturated_velocity,
                                                                const SaturationFitOptions& options = {});

struct MassBalanceFit {
  bool ok = false;                ///< enough points, and a negative slope
  double length = 0.0;            ///< L_s = −1/slope [m] (NaN unless ok)
  double saturated_flux = 0.0;    ///< Q_s = −intercept/slope [kg/(m s)] (NaN unless ok)
  int points = 0;                 ///< [-] in the window
};

/// dM/dt (central differences of the averaged M; one-sided at the ends) against Q by least
/// squares over the points with |1 − Q/Q_s| < window_half_width, Q_s being the mean of the
/// late `tail_fraction` of Q. Fewer than `min_points` points or a slope ≥ 0: not ok.
[[nodiscard]] MassBalanceFit fit_mass_balance(const TransportSeries& averaged, double window_half_width = 0.2,
                                              double tail_fraction = 1.0 / 3.0, int min_points = 8);

/// [-] The share of `fit`'s window (its indices into the series) in which V/V_s > factor;
/// NaN for a fit without a window.
[[nodiscard]] double window_share_above(const SaturationFit& fit, const std::vector<double>& velocity,
                                        double saturated_velocity, double factor = 1.1);

}  // namespace saltation::analysis
