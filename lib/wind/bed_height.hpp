#pragma once
// The bed height h (model.md §6), which the paper does not define. Three definitions:
//  - SolidFraction (default): the highest z at which the laterally averaged solid fraction
//    phi(z) (exact sphere-slab volumes on a grid of ~d/20) is at least threshold_fraction
//    times the bulk value phi_b, linearly interpolated between bin centres;
//  - Wind: the top of the region, from the bottom up, where a given wind profile stays below
//    wind_threshold u*;
//  - Geometric: the mean over lateral columns of the top z + r of the highest bed grain
//    whose centre lies in the column; bed grains are those connected to the wall through
//    touching grains (gaps up to contact_gap_fraction d), so grains aloft do not count.
#include <cstddef>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "core/particle_state.hpp"
#include "core/periodic_box.hpp"

namespace saltation::wind {

/// TransportBase: the SolidFraction h raised by transport_base_offset_diameters d, the base
/// of the transport layer (docs/transport-base.md) as measured at the run's u* in runs with
/// the default h. The measurement finds that base from time- and sample-averaged stresses,
/// which a single step cannot (one impacting grain dominates them), so for the dynamics it is
/// a configured offset.
enum class BedHeightDefinition { SolidFraction, Wind, Geometric, TransportBase };

[[nodiscard]] const char* to_string(BedHeightDefinition d);

struct BedHeightParams {
  BedHeightDefinition definition = BedHeightDefinition::SolidFraction;
  double mean_diameter = 200e-6;         ///< d [m]: the grids are fractions of it
  double grid_spacing_fraction = 1.0 / 20;  ///< phi bin height / d [-] (model.md §6: ~d/20)
  double threshold_fraction = 0.5;       ///< h: phi(h) = this * phi_b [-]
  /// phi_b is the largest average of phi over a window this many d tall [-]; one diameter
  /// averages out the layering of a packed bed (exact for a lattice of period d).
  double bulk_window_fraction = 1.0;
  double wind_threshold = 0.1;           ///< Wind definition: u < this * u* below h [-]
  double column_width_fraction = 1.0;    ///< Geometric: lateral column width / d [-]
  double contact_gap_fraction = 0.05;    ///< Geometric: gap / d still counted as touching [-]
  /// TransportBase: the offset above the SolidFraction h [d]; 2 d is the dense layer's
  /// thickness measured at u* = 1.2 m/s (model.md §8.1); set it from the measured base.
  double transport_base_offset_diameters = 2.0;

  [[nodiscard]] std::vector<std::string> validate() const;
};

/// phi in bins [k dz, (k+1) dz), k = 0 .. from z = 0 up to the highest grain top.
struct SolidFractionProfile {
  double bin_height = 0.0;        ///< dz [m]
  std::vector<double> fraction;   ///< phi of each bin [-]
  double bulk = 0.0;              ///< phi_b [-]
};

/// Owns the workspaces so that repeated calls allocate nothing once warmed up.
class BedHeight {
 public:
  /// Throws std::invalid_argument listing every problem of params (and of the box).
  BedHeight(const BedHeightParams& params, const core::PeriodicBox& box);

  /// phi(z) with exact sphere-slab volumes and phi_b; O(grains * d/dz + bins).
  const SolidFractionProfile& solid_fraction(const core::ParticleState& state);
  /// phi(z) of the grains `members` only (one slab, model.md §11), over the footprint of the
  /// box given to the constructor (the slab's).
  const SolidFractionProfile& solid_fraction(const core::ParticleState& state,
                                             std::span<const Eigen::Index> members);

  /// h of the SolidFraction definition from the last solid_fraction() [m].
  [[nodiscard]] double solid_fraction_height() const;

  /// h of the Geometric definition [m].
  [[nodiscard]] double geometric_height(const core::ParticleState& state);

  /// h of the Wind definition [m] from any profile u(z) computed from the bottom (e.g. a
  /// CoupledWind solved with bed_height = 0 and DragApplication::AllGrains), scanned
  /// upward from z = 0 in steps of the phi bin height up to z_max [m]. Returns z_max if the
  /// wind never reaches the threshold below it.
  [[nodiscard]] double wind_height(const std::function<double(double)>& wind_speed,
                                   double shear_velocity, double z_max) const;

  /// The configured definition for the dynamics (Wind needs `wind_speed`, u* and z_max).
  [[nodiscard]] double height(const core::ParticleState& state,
                              const std::function<double(double)>& wind_speed = {},
                              double shear_velocity = 0.0, double z_max = 0.0);

  /// The configured definition for the grains `members` of one slab (model.md §11):
  /// SolidFraction or TransportBase (throws std::invalid_argument for the others, which
  /// need a whole-box flood fill or a bottom-up wind).
  [[nodiscard]] double height(const core::ParticleState& state, std::span<const Eigen::Index> members);

  [[nodiscard]] const BedHeightParams& params() const { return params_; }

 private:
  template <class Each>
  const SolidFractionProfile& solid_fraction_of(const core::ParticleState& state, const Each& each);

  BedHeightParams params_;
  core::PeriodicBox box_;
  SolidFractionProfile profile_;
  std::vector<int> cell_head_, next_, stack_;
  std::vector<char> in_bed_;
  std::vector<double> column_top_;
};

}  // namespace saltation::wind
