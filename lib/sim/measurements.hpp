#pragma once
// What a run measures (model.md §8): mass, flux and the second moment of the grains
// "above the bed" for every meaning of that phrase at once, and vertical profiles.
#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/particle_state.hpp"
#include "core/periodic_box.hpp"

namespace saltation::sim {

/// The meanings of "transported" that every sample records (model.md §8): above the bed
/// for each bed-height definition of §6, and faster than a threshold.
enum class Selection : int { SolidFraction = 0, Wind = 1, Geometric = 2, Fast = 3 };
inline constexpr int kSelectionCount = 4;
inline constexpr std::array<std::string_view, kSelectionCount> kSelectionNames{
    "solid_fraction", "wind", "geometric", "fast"};

/// Per unit footprint area, over the selected grains.
struct Transport {
  double mass = 0.0;         ///< M = sum m / (L W) [kg/m^2]
  double flux = 0.0;         ///< Q = sum m v_x / (L W) [kg/(m s)]
  double second_moment = 0.0;  ///< sum m v_x^2 / (L W), for c_v [kg/s^2]
  /// sum m v_z^2 / (L W): the grains' kinetic (transport) share of the vertical particle
  /// stress, integrated over the selection's heights [kg/s^2] (docs/transport-base.md).
  double vertical_second_moment = 0.0;
  /// sum m (z - height) / (L W) = the integral over z' > height of the mass above z': g
  /// times it is the integrated weight the selection's grains load the layer with [kg/m].
  double height_moment = 0.0;
  std::int64_t grains = 0;   ///< how many grains were selected [-]
};

/// Sums over the grains whose centre is above `height` (and, if min_speed > 0, whose
/// speed exceeds it).
[[nodiscard]] Transport measure_transport(const core::ParticleState& state,
                                          const core::PeriodicBox& box, double height,
                                          double min_speed);

/// The counting family of model.md §8.1 in one pass over the grains: the transport above
/// h + offset for every offset (any order, each >= 0) [m], and above h faster than every
/// threshold [m/s]. Entry k of each result belongs to entry k of its list; each equals
/// what measure_transport(state, box, h + offset_k, 0) or (state, box, h, threshold_k)
/// gives, up to the summation order.
struct CountingFamily {
  std::vector<Transport> above;   ///< per height offset
  std::vector<Transport> faster;  ///< per speed threshold
};
[[nodiscard]] CountingFamily measure_counting_family(const core::ParticleState& state,
                                                     const core::PeriodicBox& box, double height,
                                                     const std::vector<double>& offsets,
                                                     const std::vector<double>& speed_thresholds);

/// The same for the grains `members` only (one slab, model.md §11; increasing index order),
/// per unit of the footprint `area` [m^2] (the slab's).
[[nodiscard]] CountingFamily measure_counting_family(const core::ParticleState& state,
                                                     std::span<const Eigen::Index> members, double area,
                                                     double height, const std::vector<double>& offsets,
                                                     const std::vector<double>& speed_thresholds);

/// Series-name suffixes of the family (docs/output-format.md): "above_<k>d" for an offset of
/// k mean diameters and "faster_<v>mps" for a threshold of v m/s, k and v in their shortest
/// round-trip decimal form ("above_0.5d", "faster_0.1mps").
[[nodiscard]] std::string offset_selection_name(double offset_diameters);
[[nodiscard]] std::string speed_selection_name(double threshold);

/// Vertical profiles on bins of height dz from z = 0, laterally averaged; each grain's
/// mass is put in the bin of its centre.
struct Profiles {
  double bin_height = 0.0;            ///< dz [m]
  std::vector<double> density;        ///< rho(z) [kg/m^3]
  std::vector<double> momentum;       ///< rho <v_x> (z) [kg/(m^2 s)]
  std::vector<double> second_moment;  ///< rho <v_x^2> (z) [kg/(m s^2)]
  std::vector<double> wind;           ///< u(z) at the bin centres [m/s]
};

/// Profiles of the grains; `wind` is left for the caller to fill (it needs the wind).
[[nodiscard]] Profiles measure_profiles(const core::ParticleState& state,
                                        const core::PeriodicBox& box, double bin_height,
                                        std::size_t bins);

}  // namespace saltation::sim
