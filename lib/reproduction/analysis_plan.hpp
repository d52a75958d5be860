#pragma once
// The analysis plan of `saltation reproduce`: reads the ensemble files of a sweep and fits
// everything of model.md §9 for every meaning of "above the bed" (§8). Its result is
// fits.json (read by scripts/plot_figures.py); reproduction/summaries.hpp turns it into
// summary.csv and summary.md.
#include <cstddef>
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace saltation::reproduction {

/// fits.json's "format_version". 2 (issue 29): a relaxation rate's intervals are named by
/// what they are, "fit_ci_low"/"fit_ci_high" (the fit's own) and "bootstrap_low"/"bootstrap_high"
/// (the bootstrap over samples, which the verdicts use; relaxation_report.hpp). 1, or no
/// "format_version": "ci_low"/"ci_high" and "low"/"high".
inline constexpr int kFitsFormatVersion = 2;

struct AnalysedPoint {
  std::string label;
  double shear_velocity = 0.0;           ///< [m/s]
  std::filesystem::path ensemble_file;   ///< relative to the results folder
  double from_shear_velocity = 0.0;      ///< [m/s] a step response's start u* (0: from rest)
};

struct AnalysisInputs {
  std::filesystem::path folder;          ///< results folder
  std::vector<AnalysedPoint> points;     ///< the sweep
  std::vector<AnalysedPoint> dt_check;   ///< the same u* at half the time step (may be empty)
  /// The step response from saturated states at a lower u* (issue 27 §3; may be empty):
  /// analysed like the sweep's points under each of fits.json's "figure_selections" (the
  /// default selection alone without a counting family), into that table's "step_response".
  std::vector<AnalysedPoint> step_response;
  double air_density = 1.174;            ///< rho_f [kg/m^3]
  double gravity = 9.81;                 ///< g [m/s^2]
  std::uint64_t bootstrap_seed = 1;
  int bootstrap_replicates = 1000;
  int threads = 1;                       ///< bootstrap worker threads; results do not depend on it
  /// u_t and mu are fitted to the points with u* <= this [m/s] (infinity: all points).
  /// model.md §9 does not say which points define "the u* at which the extrapolated Q_s
  /// vanishes"; Q_s = A (u*^2 - u_t^2) is a near-threshold law (Ungar & Haff 1987), so the
  /// default extrapolates from the lower half of the paper's sweep. The all-points fit is
  /// reported beside it (flux_threshold_all_points).
  double threshold_fit_max_shear_velocity = 1.0;
  /// ... and u* >= this [m/s]: the lowest u* at which every sample started from rest sustains
  /// transport (reproduction/threshold_report.hpp); below it the points are off the transport
  /// branch and would pull the extrapolation. 0: no lower bound.
  double threshold_fit_min_shear_velocity = 0.0;
  /// Called after each analysed point, with the points done and the total (every selection
  /// x every u*, the step response, then the time-step check) and what was just done; may be empty. The
  /// analysis of a full sweep takes minutes: this is what `reproduce` shows meanwhile.
  std::function<void(std::size_t done, std::size_t total, const std::string& what)> progress;
};

/// Fits every selection; returns the JSON written to fits.json (all selections, the
/// default first).
nlohmann::json analyse_sweep(const AnalysisInputs& inputs);

}  // namespace saltation::reproduction
