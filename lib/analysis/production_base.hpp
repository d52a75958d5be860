#pragma once
// A third argued base of the transport layer (issue 27 §4), beside the solid fraction's h and
// the transport base K* = 1/2 (docs/transport-base.md): in the model family of Pähtz & Durán
// (2018), as recalled (their text could not be read here), the bed surface z_r is where the
// production rate of cross-correlation fluctuation energy, −P_zx d⟨v_x⟩/dz, is largest. P_zx is
// the grains' shear stress; in the saturated state it balances the drag on the grains above z,
// so −P_zx = τ_p(z) = ρ_f u*² − τ_f(z), which Eq. (1) gives from the wind profile:
//   τ_p(z)/(ρ_f u*²) = 1 − (κ (z − h) u'(z)/u*)²
// (the square of S, so where the root was imaginary it reads S² as well). This is measured on
// the saturated mean profiles (ensemble-averaged u and ρ⟨v_x⟩ over the plateau): the mean of
// the square root is not the root of the mean, an approximation the report states.
#include <span>
#include <string>

namespace saltation::analysis {

struct ProductionPeak {
  bool found = false;
  double height = 0.0;     ///< z_r − h [m] (NaN unless found)
  double production = 0.0; ///< the peak τ_p/(ρ_f u*²) d⟨v_x⟩/dz [1/s] (NaN unless found)
  std::string message;
};

/// On profiles over bin centres `z_above_bed` = z − h [m] (increasing): the height above h
/// where τ_p(z) d⟨v_x⟩/dz is largest, τ_p from the wind (as above) and ⟨v_x⟩ = momentum/density
/// (bins without grains skipped), derivatives by central differences, among the bins above
/// h + roughness_length (where Eq. (1) holds). Not found without two neighbouring bins with
/// grains, or without a positive production.
[[nodiscard]] ProductionPeak production_peak(std::span<const double> z_above_bed, std::span<const double> density,
                                             std::span<const double> momentum, std::span<const double> wind,
                                             double shear_velocity, double von_karman, double roughness_length);

}  // namespace saltation::analysis
