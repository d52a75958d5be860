#pragma once
// The wind coupled to the grains (model.md §5): owns the current Eq. (1) profile and the
// per-step workspace, solves the drag <-> wind consistency and adds the drag to the forces.
//
// RootFind (default): with the grains frozen, the bed particle stress tau_b = tau_p(h + z_0)
// is the one unknown. A sweep from the bed upward (each occupied cell's S from the current
// tau_p, the wind across it, its grains' x-drag at that wind, tau_p reduced by that drag over
// L W) leaves R(tau_b) = tau_p above the highest grain. R = tau_b - D(tau_b)/A with the drag
// D non-increasing in tau_b, so R rises strictly (slope >= 1) and one sweep at the warm start
// tau_0 brackets the root between tau_0 and tau_0 - R(tau_0) exactly; Brent's method then
// finds it. Grains aloft are sorted by height once per step and the log-heights of cell
// faces and grains are computed once, so a sweep costs one sqrt per occupied cell and one
// cbrt + sqrt per grain aloft.
#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include "core/particle_state.hpp"
#include "core/periodic_box.hpp"
#include "wind/drag.hpp"
#include "wind/wind_params.hpp"
#include "wind/wind_profile.hpp"

namespace saltation::wind {

/// Drag factors per grain index with the radius each was made for: constants of the run,
/// shared by the slab winds of one box (SlabWind) so that memory stays one entry per grain.
struct GrainDragCache {
  std::vector<double> radius;        ///< [m]; 0 = not made yet
  std::vector<DragFactors> factors;
};

/// The grains one CoupledWind sees when the box is split into slabs (model.md §11): those of
/// slab `slab`. `members` lists them in increasing index order; `slab_of` gives every
/// grain's slab (wind/slab_partition.hpp).
struct GrainSubset {
  std::span<const Eigen::Index> members;
  std::span<const std::uint32_t> slab_of;
  std::uint32_t slab = 0;
  GrainDragCache* cache = nullptr;  ///< shared factors; nullptr: the wind's own
};

struct WindStepReport {
  int sweeps = 0;          ///< upward sweeps of the grains this step [-]
  /// RootFind: |R| < tolerance rho_f u*^2, or the bracket shrank to round-off in tau_b
  /// (root_at_round_off), within max_sweeps.
  bool converged = true;
  /// RootFind: the root was bracketed to adjacent doubles while |R| >= tolerance (R is
  /// near-discontinuous just below the branch point rho_f u*^2; see coupled_wind.cpp).
  bool root_at_round_off = false;
  bool profile_updated = false;  ///< false while update_interval holds the profile fixed
  std::size_t grains_aloft = 0;          ///< grains with centre above h + z_0 [-]
  std::size_t imaginary_root_cells = 0;  ///< cells with tau_p > rho_f u*^2 in the profile [-]
  double bed_particle_stress = 0.0;  ///< tau_b = tau_p(h + z_0) of the profile [Pa]
  double fluid_bed_stress = 0.0;     ///< rho_f u*^2 - tau_b: fluid shear stress at the bed [Pa]
  /// RootFind: R(tau_b) of the accepted sweep; Explicit/TimeRelaxation: the bed-stress
  /// mismatch (drag this step minus the stress the profile assumed) [Pa].
  double residual = 0.0;
  double total_x_drag = 0.0;  ///< sum of the x-drag added to the forces, all grains [N]
};

class CoupledWind {
 public:
  /// Throws std::invalid_argument listing every problem of `params` (and of the box).
  CoupledWind(const WindParams& params, const core::PeriodicBox& box);

  /// Solves the coupling for the frozen grains at bed height h [m] and time t [s] and ADDS
  /// each grain's drag (full 3-D relative velocity, from `half_step_velocity` [m/s]) to
  /// `force` [N]. Explicit/TimeRelaxation throw std::runtime_error when their instability
  /// is detected; RootFind reports non-convergence in the report instead.
  WindStepReport apply(const core::ParticleState& state, const Eigen::Matrix3Xd& half_step_velocity,
                       double bed_height, double time, Eigen::Matrix3Xd& force);
  /// As apply() above, for the grains of one slab only (model.md §11): the footprint given
  /// to the constructor is the slab's, and grains outside the subset get no drag from it.
  WindStepReport apply(const core::ParticleState& state, const Eigen::Matrix3Xd& half_step_velocity,
                       double bed_height, double time, Eigen::Matrix3Xd& force, const GrainSubset& subset);

  /// u(z) of the current profile [m/s] (the log law from z_0 before the first step).
  [[nodiscard]] double wind_speed(double z) const { return profile_.wind_speed(z); }
  /// u at `heights` [m] into `out` [m/s].
  void sample(std::span<const double> heights, std::span<double> out) const {
    profile_.sample(heights, out);
  }
  [[nodiscard]] const WindProfile& profile() const { return profile_; }
  [[nodiscard]] const WindStepReport& last_report() const { return report_; }
  [[nodiscard]] double total_x_drag() const { return report_.total_x_drag; }  ///< [N]
  [[nodiscard]] const WindParams& params() const { return params_; }

  /// R(tau_b) [Pa] of one sweep for the given frozen grains (exposed for tests).
  [[nodiscard]] double residual(const core::ParticleState& state,
                                const Eigen::Matrix3Xd& half_step_velocity, double bed_height,
                                double bed_particle_stress);

  /// R(tau_b) [Pa] and dR/dtau_b [-] of one sweep, as the root finder's first evaluation of a
  /// step computes them (exposed for tests).
  [[nodiscard]] std::pair<double, double> residual_and_slope(const core::ParticleState& state,
                                                             const Eigen::Matrix3Xd& half_step_velocity,
                                                             double bed_height, double bed_particle_stress);

  /// Forgets the warm start, the relaxed stress field and the instability history.
  void reset();

  /// The memory that carries from one step to the next (warm start, relaxed field,
  /// instability history), for checkpoints: a run restored with restore_state() continues
  /// bit-identically, a held profile (update_interval > 0) included.
  [[nodiscard]] std::vector<double> save_state() const;
  /// The layout save_state() writes; a checkpoint records it so that an older layout is
  /// refused by name rather than misread (2: the root finder's remembered slope added).
  static constexpr int kStateLayout = 2;
  /// Restores what save_state() returned; throws std::invalid_argument if it is malformed.
  void restore_state(std::span<const double> saved);

 private:
  void gather(const core::ParticleState& state, const Eigen::Matrix3Xd& v, double bed_height);
  template <class Grains>
  void gather_impl(const core::ParticleState& state, const Eigen::Matrix3Xd& v, double bed_height,
                   const Grains& grains);
  template <class Grains>
  WindStepReport apply_impl(const core::ParticleState& state, const Eigen::Matrix3Xd& half_step_velocity,
                            double bed_height, double time, Eigen::Matrix3Xd& force, const Grains& grains);
  [[nodiscard]] const DragFactors& grain_factors(const core::ParticleState& state, Eigen::Index i);
  [[nodiscard]] double log_top_of(std::size_t cell);
  [[nodiscard]] double sweep(double bed_particle_stress, std::vector<double>& speed) const;
  /// R as sweep(), and dR/dtau_b [-] of that sweep in `slope` (>= 1 where finite).
  [[nodiscard]] double sweep_with_slope(double bed_particle_stress, std::vector<double>& speed,
                                        double& slope) const;
  template <bool kWithSlope>
  [[nodiscard]] double sweep_impl(double bed_particle_stress, std::vector<double>& speed,
                                  double& slope) const;
  void solve_root(WindStepReport& report);
  void relax(WindStepReport& report, double time);
  void drag_from_profile();
  void add_forces(const core::ParticleState& state, const Eigen::Matrix3Xd& v,
                  Eigen::Matrix3Xd& force, WindStepReport& report);
  void rebuild_profile_from_drag(WindStepReport& report);
  void rebuild_profile_from_field();

  WindParams params_;
  double inv_area_ = 0.0, stress_scale_ = 0.0, prefactor_ = 0.0, bed_height_ = 0.0;
  WindProfile profile_;
  WindStepReport report_;
  std::size_t step_ = 0;
  double warm_start_ = 0.0;  // tau_b of the previous step [Pa]
  double slope_ = 1.0;       // dR/dtau_b near the previous step's root (secant; >= 1) [-]
  bool have_update_ = false;
  double last_update_time_ = 0.0;
  // RootFind: the segments the profile was last built from (end face, tau_p), for save_state.
  std::vector<std::size_t> profile_faces_;
  std::vector<double> profile_stresses_;
  // Explicit/TimeRelaxation: relaxed tau_p per cell above h + z_0, and instability history.
  std::vector<double> field_, fresh_field_;
  double last_mismatch_ = 0.0;
  int growing_alternations_ = 0;

  // Workspace for the grains aloft, sorted by height (index = sorted position).
  std::vector<std::pair<double, Eigen::Index>> order_;
  std::vector<char> listed_;  // gather(): grain i already placed in order_
  std::vector<Eigen::Index> grain_;
  std::vector<double> log_height_, vx_, vperp2_, x_drag_;
  std::vector<DragFactors> factors_;
  std::vector<std::size_t> cell_;
  // Occupied cells: grains [group_begin, group_end_[j]) lie in cell group_cell_[j], whose top
  // face has log-height group_log_top_[j] = ln((z_0 + (cell+1) dz)/z_0).
  std::vector<std::size_t> group_end_, group_cell_;
  std::vector<double> group_log_top_;
  std::vector<Eigen::Index> below_;  // AllGrains: grains at or below h + z_0 (still air)
  std::vector<double> speed_, best_speed_, group_tau_scratch_;
  // Caches of gather(): drag factors per grain index (its own, or a slab wind's shared one,
  // chosen at each gather) and ln((z_0 + (cell+1) dz)/z_0) per cell: constants of the run,
  // not state.
  GrainDragCache own_cache_;
  GrainDragCache* cache_ = &own_cache_;
  std::vector<double> log_top_;
};

}  // namespace saltation::wind
