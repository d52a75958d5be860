#pragma once
// The saturation length of the paper's Eq. (5) (model.md §9): with X(t) = ∫V dt, fit
//   Q = Q_s (1 − exp(−(X − x_0)/L_s))
// on the points with |1 − Q/Q_s| < 0.2, iterating the window with the fitted Q_s until the
// set of points stops changing. Where Q comes down to Q_s from above (at low u* the ten
// launched grains make Q overshoot), the same relaxation law dQ/dX = (Q_s − Q)/L_s has the
// opposite-sign solution Q = Q_s (1 + exp(−(X − x_0)/L_s)), fitted over the same window
// restricted to the points after Q last left it upwards (status converged_from_above). Beside the fit's t-interval, bootstrap_saturation_length()
// gives a percentile interval from resampling whole samples: successive points of one curve
// are correlated, so the fit's interval is optimistic (model.md §9: 5–10× too narrow in an
// independent implementation).
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "analysis/nonlinear_fit.hpp"
#include "analysis/transport_series.hpp"

namespace saltation::analysis {

/// Which points make up the window |1 − Q/Q_s| < half width.
enum class WindowSelection {
  /// The measured Q of each point (the paper's reading, the default). Selecting on the noisy
  /// dependent variable biases L_s upward: points near the lower edge enter only with upward
  /// noise (measured: +2 % at 1 % white noise per point, +12 % at 3 %; see the tests).
  measured_flux,
  /// The fitted curve: X ≥ x_0 + L_s ln(1/half width), a window in the independent variable,
  /// free of that selection bias.
  fitted_curve,
};

/// Which side Q approaches Q_s from (model.md §9, "relaxation from both sides").
enum class Approach {
  /// From below (Eq. 5); if that fit overshoots (more than max_points_above points above the
  /// window), from above on the points after the last one above the window. The default.
  automatic,
  from_below,  ///< Eq. (5) only: an overshooting curve stays `overshoots`
  from_above,  ///< Q/Q_s = 1 + exp(−(X − x_0)/L_s) only
};
[[nodiscard]] const char* to_string(Approach approach);

struct SaturationFitOptions {
  Approach approach = Approach::automatic;
  WindowSelection selection = WindowSelection::measured_flux;
  double window_half_width = 0.2;  ///< [-] points with |1 − Q/Q_s| < this are fitted (§9)
  int max_window_iterations = 50;  ///< [-] window updates before giving up
  int min_window_points = 8;       ///< [-] fewer points in the window: no fit
  /// [-] late fraction of the run whose mean Q is the first guess of Q_s.
  double initial_tail_fraction = 1.0 / 3.0;
  /// [-] the data must reach X − x_0 ≥ this × L_s (1 − Q/Q_s ≤ e⁻³ ≈ 5 % for 3), otherwise
  /// the run is too short to call its end saturated.
  double min_saturated_lengths = 3.0;
  /// [-] model-free check before fitting: if the mean Q of the second half of the late part
  /// (initial_tail_fraction) exceeds that of its first half by more than this fraction of
  /// their mean, the flux is still rising at the end of the run: too_short.
  double max_tail_rise = 0.05;
  /// [-] more points than this with Q > (1 + window_half_width) Q_s: overshoots. Eq. (5) never
  /// exceeds Q_s, so such points mean Q came down to Q_s from above for part of the run (in
  /// the default set-up at u* ≤ 1 m/s: the ten launched grains' flight), and the window then
  /// holds a rise that is not the approach to saturation.
  int max_points_above = 0;
  /// [-] from above only: the fitted Q/Q_s − 1 at the window's first point must be at least
  /// this × window_half_width (0.5: the window holds at least the last half of the entry
  /// excess, e^{-ξ} from 0.1 down). Otherwise the exponential is fitted to a flat series
  /// after a lone spike above the window: status never_saturates.
  double min_start_excess = 0.5;
  /// The nonlinear least-squares settings (confidence level included). The step's linear
  /// solver is Cholesky, not QR: these fits run thousands of times in each bootstrap. On the
  /// interim sweep's 1.2 and 1.8 m/s analysis, Cholesky here and in the relaxation fits took
  /// 299 s of CPU instead of 407 s, with the same status for every fit and every number within
  /// 2e-7 (relative) of QR's; this 3-parameter model's JᵀJ is well conditioned, and the NIST
  /// StRD problems pass with it too.
  FitOptions fit = {.solver = LinearSolver::cholesky};

  [[nodiscard]] std::vector<std::string> validate() const;
};

enum class SaturationStatus {
  converged,             ///< window stable, fit converged, run long enough
  invalid_input,         ///< sizes, non-finite values, non-increasing time, too few points
  never_saturates,       ///< no transport (late Q ≤ 0) or no approach from below (L_s ≤ 0)
  too_short,             ///< the data never reach the fitted saturation (see options)
  window_too_small,      ///< fewer than min_window_points inside the window
  window_not_converged,  ///< the window kept changing for max_window_iterations
  fit_failed,            ///< the least-squares fit did not converge (see fit.message)
  overshoots,            ///< converged, but Q exceeds the window from above (estimates kept, not ok)
  /// Q/Q_s = 1 + exp(−(X − x_0)/L_s) converged on the points after Q last exceeded the
  /// window (the approach from above), window stable, run long enough, and no more than
  /// max_points_above of those points fell below the window.
  converged_from_above,
};

[[nodiscard]] const char* to_string(SaturationStatus status);

struct SaturationFit {
  SaturationStatus status = SaturationStatus::invalid_input;
  std::string message;
  // NaN unless status is converged or overshoots: a failed fit gives no number, an
  // overshooting one keeps its numbers for diagnosis but is not ok().
  Estimate saturated_flux;     ///< Q_s [kg/(m s)]
  Estimate offset;             ///< x_0 [m]
  Estimate saturation_length;  ///< L_s [m]
  int window_iterations = 0;   ///< [-] window updates made
  int window_points = 0;       ///< [-] points in the final window
  /// [-] points with Q > (1 + half width) Q_s: an overshoot, which Eq. (5) (an approach from
  /// below) cannot describe; with more than max_points_above of them the status is overshoots.
  int points_above_window = 0;
  /// [-] for a fit from above: points after the window's start with Q < (1 − half width) Q_s,
  /// an undershoot the approach from above cannot describe (more than max_points_above: the
  /// status is overshoots, the from-below reading kept).
  int points_below_window = 0;
  bool from_above = false;  ///< the estimates are those of the fit from above
  double window_begin_time = 0.0;  ///< first time in the window [s]
  double window_end_time = 0.0;    ///< last time in the window [s]
  double window_begin_distance = 0.0;  ///< X at window_begin_time [m]
  double window_end_distance = 0.0;    ///< X at window_end_time [m]
  std::vector<std::size_t> window;     ///< indices of the fitted points (Figure 1's crosses)
  std::vector<double> distance;        ///< X(t) for every input point [m]
  FitSummary fit;                      ///< the last least-squares fit, for diagnostics

  /// A usable L_s from either side (Figure 2 marks the two differently).
  [[nodiscard]] bool ok() const {
    return status == SaturationStatus::converged || status == SaturationStatus::converged_from_above;
  }
  /// The estimates are numbers (converged, or converged but overshooting).
  [[nodiscard]] bool has_estimates() const { return ok() || status == SaturationStatus::overshoots; }
};

/// Eq. (5) as a FitModel of X with parameters (Q_s [kg/(m s)], x_0 [m], L_s [m]) and its
/// analytic gradient (exact, so the trust region and the covariance need no finite
/// differences: one model evaluation per point instead of seven). With from_above, the
/// opposite-sign solution Q_s (1 + exp(−(X − x_0)/L_s)).
[[nodiscard]] FitModel saturation_model(bool from_above = false);

/// Fits Eq. (5) to an (ensemble-averaged) series. Never throws for bad data: see status.
[[nodiscard]] SaturationFit fit_saturation(std::span<const double> time,
                                           std::span<const double> velocity,
                                           std::span<const double> flux,
                                           const SaturationFitOptions& options = {});

/// Convenience: V = Q/M of the series, then fit_saturation.
[[nodiscard]] SaturationFit fit_saturation(const TransportSeries& averaged,
                                           const SaturationFitOptions& options = {});

struct BootstrapOptions {
  int replicates = 1000;           ///< [-] resampled ensembles
  double confidence_level = 0.95;  ///< [-] of the percentile interval
  /// Base of the resampling streams: replicate r draws its samples from
  /// core::Rng(core::derive_seed(seed, r)), so each replicate is the same whichever thread
  /// fits it.
  std::uint64_t seed = 1;
  /// [-] below this fraction of replicates with a converged fit, no interval is given.
  double min_success_fraction = 0.9;
  /// [-] worker threads fitting replicates (>= 1). The result is bit-identical for every
  /// value: replicates have their own streams and are reduced in replicate order.
  int threads = 1;

  /// [-] successes an interval over `of` replicates needs: max(2, min_success_fraction × of).
  [[nodiscard]] double needed_successes(std::size_t of) const {
    return std::max(2.0, min_success_fraction * static_cast<double>(of));
  }
  [[nodiscard]] std::vector<std::string> validate() const;
};

enum class BootstrapStatus { ok, too_few_samples, too_many_failures, invalid_input };
[[nodiscard]] const char* to_string(BootstrapStatus status);

struct BootstrapInterval {
  BootstrapStatus status = BootstrapStatus::invalid_input;
  std::string message;
  double lower = 0.0;   ///< percentile (1 − level)/2 of the replicates' L_s [m]
  double upper = 0.0;   ///< percentile (1 + level)/2 [m]
  double median = 0.0;  ///< [m]
  double standard_deviation = 0.0;  ///< spread of the replicates' L_s [m]
  double confidence_level = 0.95;   ///< [-]
  int replicates = 0;               ///< [-] asked for
  /// [-] fitted: all of them, except with too_many_failures, where the fitting stopped at the
  /// replicate whose failure left fewer possible successes than min_success_fraction needs
  int fitted = 0;
  int successful = 0;               ///< [-] of the fitted, with a converged saturation fit
  int samples = 0;                  ///< [-] per replicate (= input samples)
  std::vector<double> lengths;      ///< every converged replicate's L_s, sorted [m]

  [[nodiscard]] bool ok() const { return status == BootstrapStatus::ok; }
};

/// Resamples the samples with replacement (uniform indices from core::uniform01), averages
/// M and Q, refits Eq. (5) (from the side fit_options.approach names: pass from_above for a
/// point whose ensemble fit was converged_from_above, so that every replicate is that fit), and returns the percentile interval of L_s (Efron's percentile
/// method; quantiles by linear interpolation between order statistics, Hyndman–Fan type 7).
/// Deterministic for a given seed, whatever options.threads. Needs at least 2 samples on one
/// time grid.
[[nodiscard]] BootstrapInterval bootstrap_saturation_length(std::span<const TransportSeries> samples,
                                                            const SaturationFitOptions& fit_options,
                                                            const BootstrapOptions& options);

/// Quantile q ∈ [0, 1] of sorted values by linear interpolation (Hyndman–Fan type 7).
[[nodiscard]] double sorted_quantile(std::span<const double> sorted, double q);

}  // namespace saltation::analysis
