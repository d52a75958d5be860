#pragma once
// The wind profile of the paper's Eq. (1) (model.md §5) as a piecewise-log function:
//   du/dz = u*/(kappa (z - h)) S(tau_p),  S = sqrt(1 - tau_p/(rho_f u*^2)),
// integrated upward from u(h + z_0) = 0 with tau_p constant inside each cell of a grid of
// spacing dz whose faces sit at z = h + z_0 + e dz (e = 0, 1, ...). Consecutive cells with
// the same tau_p form one segment, on which u = u_j + (u*/kappa) S_j ln((z - h)/(z_j - h))
// exactly, so no grid is needed where the stress does not change (e.g. above the highest
// grain, where the profile is the exact log law).
#include <cstddef>
#include <functional>
#include <span>
#include <vector>

#include "wind/wind_params.hpp"

namespace saltation::wind {

/// S of Eq. (1) for the stress ratio x = tau_p/(rho_f u*^2) [-]: sqrt(1 - x) for x <= 1, and
/// for x > 1 (imaginary root) -sqrt(x - 1) or 0 as chosen (model.md §5).
[[nodiscard]] inline double stress_factor(double stress_ratio, ImaginaryRoot option);
/// dS/dx [-] at x = stress_ratio, given S = stress_factor(x, option): -1/(2S) for x <= 1,
/// +1/(2S) on the negative root (both infinite at the branch point x = 1), 0 for the zero root.
[[nodiscard]] inline double stress_factor_slope(double stress_ratio, ImaginaryRoot option, double factor);

class WindProfile {
 public:
  WindProfile() = default;

  /// Empties the profile and starts it at u(h + z_0) = 0 (no allocation once warmed up).
  void reset(const WindParams& params, double bed_height);

  /// Appends a segment from the current top face up to face `end_face` (> current top
  /// face) across which the particle stress is `particle_stress` [Pa].
  void append(std::size_t end_face, double particle_stress);

  /// Ends the grid: above the top face the stress stays `particle_stress_above` [Pa]
  /// (zero above the highest grain, giving the log law) up to any height.
  void close(double particle_stress_above = 0.0);

  /// u(z) [m/s]; zero at and below h + z_0.
  [[nodiscard]] double wind_speed(double z) const;

  /// u at each of `heights` [m] into `out` [m/s] (same sizes).
  void sample(std::span<const double> heights, std::span<double> out) const;

  [[nodiscard]] double bed_height() const { return bed_height_; }                   ///< h [m]
  [[nodiscard]] std::size_t top_face() const { return top_face_; }                  ///< [-]
  [[nodiscard]] double face_height(std::size_t face) const;                         ///< [m]
  /// Grid cells in which tau_p > rho_f u*^2 (the imaginary-root branch was taken) [-].
  [[nodiscard]] std::size_t imaginary_root_cells() const { return imaginary_cells_; }
  /// Particle stress across the segment containing height z [Pa] (0 below the bed).
  [[nodiscard]] double particle_stress(double z) const;

 private:
  [[nodiscard]] std::size_t segment_of(double height_above_bed) const;

  double shear_velocity_ = 0.0, prefactor_ = 0.0, stress_scale_ = 1.0;  // u*, u*/kappa, rho u*^2
  double roughness_ = 0.0, spacing_ = 0.0, bed_height_ = 0.0;
  ImaginaryRoot imaginary_root_ = ImaginaryRoot::NegativeRoot;
  std::size_t top_face_ = 0, imaginary_cells_ = 0;
  bool closed_ = false;
  // Segment j starts at height above bed start_[j] with u = speed_[j], log-height
  // log_start_[j] = ln(start_[j]/z_0), and has constant S factor_[j] and stress stress_[j].
  std::vector<double> start_, log_start_, speed_, factor_, stress_;
};

/// Eq. (1) for a prescribed particle stress tau_p(z) [Pa] (no grains): the stress of cell
/// [z_e, z_e+1) is tau_p(z_e) at its bottom face, as the grains' sweep does (the stress there
/// includes the cell's own drag); so the scheme is first order in the grid spacing. The grid
/// runs from h + z_0 to the first face at or above grid_top; above it tau_p(grid_top face).
[[nodiscard]] WindProfile prescribed_stress_profile(const WindParams& params, double bed_height,
                                                    const std::function<double(double)>& stress,
                                                    double grid_top);

inline double stress_factor(double stress_ratio, ImaginaryRoot option) {
  if (stress_ratio <= 1.0) return std::sqrt(1.0 - stress_ratio);
  return option == ImaginaryRoot::NegativeRoot ? -std::sqrt(stress_ratio - 1.0) : 0.0;
}

inline double stress_factor_slope(double stress_ratio, ImaginaryRoot option, double factor) {
  if (stress_ratio <= 1.0) return -0.5 / factor;
  return option == ImaginaryRoot::NegativeRoot ? 0.5 / factor : 0.0;
}

}  // namespace saltation::wind
