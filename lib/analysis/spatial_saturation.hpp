#pragma once
// Saturation in space (model.md §11): slab averages over a quasi-steady window and over the
// samples, and the spatial relaxation of the flux behind a step in the wind,
//   Q(x) = Q_s − (Q_s − Q_0) exp(−(x − x_0)/L_s),
// with x_0 the step's position (x_0 and Q_0 are one degree of freedom; fixing x_0 at the step
// makes Q_0 the flux there). The same law fits the step up (Q rises to Q_s) and the step
// down (Q decays to Q_s). A slab measures the average of Q(x) over its length ℓ, so the model
// fitted to slab centres ξ is the slab average,
//   Q_s − (Q_s − Q_0) exp(−ξ/L_s) · sinh(ℓ/(2 L_s)) / (ℓ/(2 L_s)),
// which leaves Q_0 the flux at the step rather than at the first slab's centre.
//
// The interval of L_s is a bootstrap over whole samples (analysis/resampling.hpp's streams),
// beside the fit's t-interval, which, as in time, treats neighbouring slabs as independent.
// Whether there is anything to fit is decided first and without the model: the change of
// the flux along the stretch (the mean of its last third minus that of its first third) must
// differ from zero in its bootstrap interval; otherwise the status is no_adaptation (u*_1 =
// u*_2 gives that) and no L_s is reported.
#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "analysis/nonlinear_fit.hpp"
#include "analysis/relaxation.hpp"
#include "analysis/saturation_fit.hpp"

namespace saltation::analysis {

/// sinh(a)/a for a = ℓ/(2 L_s): the average of exp(−ξ/L_s) over a slab of length ℓ centred at ξ,
/// relative to its value at the centre (its series below a = 1e-4, where sinh(a)/a − 1 < 2e-9).
[[nodiscard]] double slab_average_factor(double slab_length, double length);

/// Mean over the rows whose time lies in [begin, end] [s] of each column: one sample's
/// quantity per slab over a quasi-steady window. Throws std::invalid_argument when rows and
/// times disagree or no time lies in the window.
[[nodiscard]] std::vector<double> window_mean(std::span<const double> times,
                                              const std::vector<std::vector<double>>& rows, double begin,
                                              double end);

/// Mean over samples of per-slab values (all of one length).
[[nodiscard]] std::vector<double> sample_mean(std::span<const std::vector<double>> per_sample);

/// The slabs downstream of a step at `step` [m] in a periodic box of length `box_length` [m],
/// up to the next step `stretch` [m] further on: each slab's index and the distance of its
/// centre from the step [m], nearest first.
struct DownstreamSlabs {
  std::vector<std::size_t> slabs;
  std::vector<double> distance;  ///< ξ = x_c − x_0 wrapped into [0, box_length) [m]
};
[[nodiscard]] DownstreamSlabs downstream_of(std::span<const double> centres, double box_length, double step,
                                            double stretch);

struct SpatialFitOptions {
  double slab_length = 0.0;  ///< ℓ [m] of the slab average; 0: point values
  FitOptions fit;            ///< its confidence_level gives the t-interval
  BootstrapOptions bootstrap;
};

enum class SpatialFitStatus {
  adapting,       ///< the flux changes along the stretch; L_s fitted (with intervals)
  no_adaptation,  ///< the change along the stretch is within its bootstrap interval of zero
  /// the flux changes but the fit did not converge to L_s in (0, stretch], or too few
  /// resampled means did (BootstrapOptions::min_success_fraction)
  fit_failed,
  invalid_input,  ///< sizes, fewer than 4 slabs or 2 samples
};
[[nodiscard]] const char* to_string(SpatialFitStatus s);

struct SpatialFit {
  SpatialFitStatus status = SpatialFitStatus::invalid_input;
  std::string message;
  Estimate saturated_flux;     ///< Q_s [kg/(m s)], fit's t-interval
  Estimate step_flux;          ///< Q_0 at the step [kg/(m s)]
  Estimate saturation_length;  ///< L_s [m], fit's t-interval
  PercentileInterval bootstrap_length;  ///< L_s over resampled samples [m]
  PercentileInterval change;   ///< last-third minus first-third mean flux, resampled [kg/(m s)]
  std::vector<double> distance, flux;  ///< what was fitted: ξ [m] and the sample mean [kg/(m s)]
  FitSummary fit;
  [[nodiscard]] bool adapting() const { return status == SpatialFitStatus::adapting; }
};

/// Fits the slab-averaged law above to the sample mean of `per_sample` (each sample's flux at
/// the `distance`s [m] downstream of a step, nearest first) and bootstraps L_s and the change
/// over the samples. Bit-identical for any options.bootstrap.threads (replicates are fitted
/// in order here). Never throws for bad data: see status.
[[nodiscard]] SpatialFit fit_spatial_relaxation(std::span<const double> distance,
                                                std::span<const std::vector<double>> per_sample,
                                                const SpatialFitOptions& options);

}  // namespace saltation::analysis
