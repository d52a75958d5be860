#pragma once
// Time series of the transport measurements of model.md §8 (M, Q and the second moment
// ∫ρ⟨v_x²⟩dz), per sample or averaged over the samples of one shear velocity.
#include <span>
#include <vector>

namespace saltation::analysis {

struct TransportSeries {
  std::vector<double> time;           ///< sampled times [s], strictly increasing
  std::vector<double> mass;           ///< M = ∫_h^∞ ρ dz [kg/m²]
  std::vector<double> flux;           ///< Q = ∫_h^∞ ρ⟨v_x⟩ dz [kg/(m s)]
  std::vector<double> momentum_flux;  ///< ∫_h^∞ ρ⟨v_x²⟩ dz [kg/s²]; may be empty (then no c_v)
};

/// V = Q/M point by point [m/s] (model.md §8: V from the averaged M and Q, not an average of
/// per-sample V). Points with M = 0 give NaN.
[[nodiscard]] std::vector<double> mean_velocity(const TransportSeries& series);

/// The sample average of M, Q (and momentum_flux when every sample has it) on the common time
/// grid. Throws std::invalid_argument naming the sample when grids or sizes differ.
[[nodiscard]] TransportSeries average_samples(std::span<const TransportSeries> samples);

/// The average of the samples picked by `indices` (repeats allowed: bootstrap resampling).
[[nodiscard]] TransportSeries average_samples(std::span<const TransportSeries> samples,
                                              std::span<const std::size_t> indices);

/// X(t) = ∫_{t_0}^t V dt' by the trapezoid rule, X(t_0) = 0 [m] (model.md §9). The origin
/// of X is arbitrary: the fit's x_0 absorbs it.
[[nodiscard]] std::vector<double> travelled_distance(std::span<const double> time,
                                                     std::span<const double> velocity);

}  // namespace saltation::analysis
