#pragma once
// How fast M, V and Q approach saturation (model.md §9, issue 12 §5): "which of M and V
// relaxes slower is the physics the paper's Figure 1 is about". For each curve of an
// ensemble average: the time from which it stays within ±10 % of its saturated value, and
// a relaxation rate λ fitted near saturation to
//   X(t) = X_s − B exp(−λ (t − t_w)),
// on the points from t_w, when the curve enters and stays within ±20 % of X_s (the window
// half width of the L_s fit, §9), to the end. B > 0 is an approach from below, B < 0 from
// above (V, at low u* also Q, come down to saturation). Both numbers get a percentile
// interval from resampling whole samples (the same bootstrap as L_s).
#include <span>
#include <string>
#include <vector>

#include "analysis/nonlinear_fit.hpp"
#include "analysis/saturation_fit.hpp"
#include "analysis/transport_series.hpp"

namespace saltation::analysis {

struct RelaxationOptions {
  double band = 0.10;      ///< [-] "enters and stays within 10 % of saturation" (issue 12 §5)
  double fit_band = 0.20;  ///< [-] the rate's window starts when the curve stays within this (§9)
  /// [-] the saturated value X_s is the mean of this late fraction of the points: the late
  /// part of the plateau averages M_s, V_s, Q_s (PlateauOptions::tail_fraction).
  double tail_fraction = 1.0 / 3.0;
  int min_fit_points = 8;  ///< [-] fewer points in the rate's window: no rate
  /// The least-squares settings (confidence level of the fit interval); Cholesky, as the
  /// saturation fit's (saturation_fit.hpp) and for the same reason.
  FitOptions fit = {.solver = LinearSolver::cholesky};

  [[nodiscard]] std::vector<std::string> validate() const;
};

enum class RelaxationStatus {
  ok,               ///< entry time and rate both determined
  never_settles,    ///< the curve's last point is outside the band: no entry time, no rate
  window_too_small, ///< fewer than min_fit_points in the rate's window: entry time only
  fit_failed,       ///< the rate's fit did not converge or gave λ ≤ 0: entry time only
  invalid_input,    ///< sizes, non-finite values, X_s = 0
};

[[nodiscard]] const char* to_string(RelaxationStatus status);

/// One curve's approach to saturation.
struct Relaxation {
  RelaxationStatus status = RelaxationStatus::invalid_input;
  std::string message;
  double saturated = 0.0;   ///< X_s, mean of the late part [X's unit]
  /// First sampled time from which |X/X_s − 1| ≤ band up to the end [s] (the first time if
  /// the curve never leaves the band; NaN if it does not stay in it at the end).
  double entry_time = 0.0;
  double window_begin_time = 0.0;  ///< t_w [s]
  int window_points = 0;           ///< [-]
  Estimate rate;                   ///< λ [1/s], with the fit's t-interval (NaN without a fit)
  double amplitude = 0.0;          ///< B [X's unit]: > 0 from below, < 0 from above
  [[nodiscard]] bool has_rate() const { return status == RelaxationStatus::ok; }
};

/// Non-finite values (V where M = 0) count as outside the band. Never throws for bad data:
/// see status.
[[nodiscard]] Relaxation relaxation_of(std::span<const double> time, std::span<const double> value,
                                       const RelaxationOptions& options = {});

/// A number's bootstrap percentile interval (replicates where it is undefined are failures).
struct PercentileInterval {
  BootstrapStatus status = BootstrapStatus::invalid_input;
  double lower = 0.0, median = 0.0, upper = 0.0;  ///< NaN unless ok [the number's unit]
  int replicates = 0, successful = 0;             ///< [-]
  /// [-] replicates computed: all, except for a rate whose fitting stopped once its failures
  /// left no interval possible (successful then counts among these)
  int fitted = 0;
  [[nodiscard]] bool ok() const { return status == BootstrapStatus::ok; }
};

/// Percentiles (Hyndman–Fan type 7) of the finite entries of `values` (NaN = the replicate
/// failed), or too_many_failures below options.min_success_fraction of them.
[[nodiscard]] PercentileInterval percentile_interval(std::vector<double> values, const BootstrapOptions& options);

struct QuantityRelaxation {
  Relaxation curve;               ///< of the ensemble average
  PercentileInterval entry_time;  ///< [s]
  PercentileInterval rate;        ///< [1/s]
};

/// M, V = ⟨Q⟩/⟨M⟩ and Q of one ensemble (one u*, one definition of "above the bed").
struct EnsembleRelaxation {
  QuantityRelaxation mass, velocity, flux;
  int samples = 0;
};

/// Relaxation of the averaged M, V and Q, with intervals from options.replicates resampled
/// ensembles (replicate r uses core::derive_seed(options.seed, r), so the result is the same
/// bits for every options.threads). One sample: the curves without intervals
/// (too_few_samples). Throws std::invalid_argument for invalid options or differing grids.
[[nodiscard]] EnsembleRelaxation relaxation_of_ensemble(std::span<const TransportSeries> samples,
                                                        const RelaxationOptions& options,
                                                        const BootstrapOptions& bootstrap);

}  // namespace saltation::analysis
