#pragma once
// Saturated values M_s, V_s, Q_s and c_v (model.md §8–9): averages over the late part of the
// run, with standard errors from the sample-to-sample spread, and a check that the late part
// is a plateau.
#include <span>
#include <string>
#include <vector>

#include "analysis/nonlinear_fit.hpp"
#include "analysis/transport_series.hpp"

namespace saltation::analysis {

struct PlateauOptions {
  double tail_fraction = 1.0 / 3.0;  ///< [-] late fraction of the run averaged (by points)
  /// [-] plateau check: a half-to-half change counts as zero within this many standard errors…
  double significance = 3.0;
  /// [-] …or when smaller than this fraction of the plateau value (noise-free data have
  /// standard errors of zero, and a 1 % residual trend is not a missing plateau).
  double relative_tolerance = 0.02;

  [[nodiscard]] std::vector<std::string> validate() const;
};

enum class PlateauVerdict {
  plateau,         ///< both M and Q: second half − first half consistent with zero
  still_changing,  ///< M or Q changes between the halves of the late part: run too short
};

[[nodiscard]] const char* to_string(PlateauVerdict verdict);

struct PlateauEstimate {
  // value ± standard error (jackknife over samples; for M_s and Q_s it equals sd/√n), with a
  // t-interval on n − 1 dof. NaN errors with a single sample.
  Estimate mass;            ///< M_s [kg/m²]
  Estimate velocity;        ///< V_s = Q_s/M_s [m/s]
  Estimate flux;            ///< Q_s [kg/(m s)]
  Estimate velocity_shape;  ///< c_v = ∫ρ⟨v_x²⟩dz/(M V²) [-] (NaN without momentum_flux)
  double begin_time = 0.0;  ///< first time averaged [s]
  double end_time = 0.0;    ///< last time averaged [s]
  int samples = 0;          ///< [-]
  int points = 0;           ///< [-] per sample in the late part

  // The check (model-free): per sample, mean of the second half of the late part minus the
  // mean of its first half; averaged over samples with its standard error.
  Estimate flux_change;  ///< [kg/(m s)]
  Estimate mass_change;  ///< [kg/m²]
  PlateauVerdict verdict = PlateauVerdict::still_changing;
  std::string message;
};

/// Throws std::invalid_argument (naming the field) for no samples, mismatched grids or a
/// late part of fewer than 2 points.
[[nodiscard]] PlateauEstimate estimate_plateau(std::span<const TransportSeries> samples,
                                               const PlateauOptions& options = {});

}  // namespace saltation::analysis
