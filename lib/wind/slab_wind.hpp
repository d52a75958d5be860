#pragma once
// The wind of a box split into streamwise slabs (model.md §11): one CoupledWind per slab,
// each solving Eq. (1) with its own u*, its own bed height and the drag of the grains whose
// centre lies in it, over the slab's footprint. Local equilibrium: no streamwise momentum
// advection or pressure gradient couples the slabs. With one slab it is the homogeneous
// wind itself: apply() calls CoupledWind::apply on the whole state, the same code and the
// same bits as before slabs existed.
#include <Eigen/Core>
#include <cstddef>
#include <span>
#include <vector>

#include "core/particle_state.hpp"
#include "core/periodic_box.hpp"
#include "wind/coupled_wind.hpp"
#include "wind/slab_partition.hpp"
#include "wind/wind_params.hpp"

namespace saltation::wind {

class SlabWind {
 public:
  /// One slab per entry of `shear_velocities` [m/s] (each slab's u*; the other parameters
  /// from `params`), over equal lengths of `box` in x.
  SlabWind(const WindParams& params, std::span<const double> shear_velocities, const core::PeriodicBox& box);

  /// Solves every slab's coupling and ADDS the drag to `force` [N]. `bed_heights` [m] holds
  /// one h per slab; `partition` (several slabs only) the grains' slabs for this state.
  /// The report sums the slabs' sweeps, grains aloft, imaginary-root cells and drag; it is
  /// converged when every slab is; its stresses are the slabs' means (equal footprints).
  WindStepReport apply(const core::ParticleState& state, const Eigen::Matrix3Xd& half_step_velocity,
                       std::span<const double> bed_heights, const SlabPartition* partition, double time,
                       Eigen::Matrix3Xd& force);

  [[nodiscard]] std::size_t count() const { return slabs_.size(); }
  [[nodiscard]] const CoupledWind& slab(std::size_t j) const { return slabs_[j]; }
  /// The last step's report (one slab: that slab's own, also as restored from a checkpoint).
  [[nodiscard]] const WindStepReport& last_report() const {
    return slabs_.size() == 1 ? slabs_[0].last_report() : report_;
  }

  /// One slab: CoupledWind::save_state() as it is (the checkpoint layout of the homogeneous
  /// wind). Several: the slab count, then per slab its state's length and the state.
  [[nodiscard]] std::vector<double> save_state() const;
  /// Restores what save_state() returned; throws std::invalid_argument if it is malformed.
  void restore_state(std::span<const double> saved);

 private:
  std::vector<CoupledWind> slabs_;
  GrainDragCache cache_;  // shared by the slabs: one entry per grain, not per grain and slab
  WindStepReport report_;
};

}  // namespace saltation::wind
