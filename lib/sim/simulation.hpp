#pragma once
// The Simulation owns one run: the grains, the box, the neighbour list and the wind.
// step() is the method section of the paper in code (see simulation.cpp).
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "contact/contact_law.hpp"
#include "core/particle_state.hpp"
#include "core/periodic_box.hpp"
#include "neighbor/mover_aware_list.hpp"
#include "sim/config.hpp"
#include "wind/bed_height.hpp"
#include "wind/coupled_wind.hpp"
#include "wind/slab_partition.hpp"
#include "wind/slab_wind.hpp"

namespace saltation::sim {

enum class Forcing {
  GravityOnly,  ///< bed preparation: no wind
  Wind,         ///< a saltation run at the configured shear velocity
};

/// What the diagnostics accumulate between two samples (reset by take_diagnostics()).
struct StepDiagnostics {
  std::uint64_t steps = 0;
  double max_overlap_ratio = 0.0;          ///< largest overlap / pair mean diameter [-]
  std::uint64_t deep_overlaps = 0;         ///< contacts deeper than the smaller diameter [-]
  std::uint64_t imaginary_root_cells = 0;  ///< wind cells where tau_p > rho_f u*^2 [-]
  std::uint64_t wind_sweeps = 0;           ///< upward sweeps of the coupling solve [-]
  std::uint64_t max_wind_sweeps = 0;       ///< most sweeps in one step [-]
  std::uint64_t wind_unconverged_steps = 0;  ///< steps whose root find missed its tolerance [-]
  /// Steps whose root find ended with the bracket at round-off while |R| >= tolerance (counted
  /// as converged: the branch point of coupled_wind.cpp) [-].
  std::uint64_t wind_round_off_steps = 0;
  std::uint64_t neighbor_rebuilds = 0;     ///< Verlet-list rebuilds [-]
};

/// The part of a run's state that is not in ParticleState but must be saved for a
/// resumed run to be bit-identical to an uninterrupted one.
struct ResumeState {
  double time = 0.0;           ///< [s]
  std::uint64_t step = 0;      ///< steps taken [-]
  double bed_height = 0.0;     ///< h used by the dynamics [m]
  std::uint64_t next_bed_height_step = 0;
  std::vector<double> wind_state;  ///< the wind's warm start / relaxation memory
  Eigen::Matrix3Xd neighbor_reference;  ///< positions of the last neighbour-list build [m]
  std::uint64_t neighbor_query_work = 0;  ///< the list's query work since that build [-]
  /// run.bottom_layer = "fixed": the held grains, chosen once from the start of the run
  /// (choosing them again from a later state can pick a different set).
  std::vector<std::uint32_t> fixed_grains;
  /// Several slabs (model.md §11): each slab's h used by the dynamics [m]; empty for one.
  std::vector<double> slab_bed_heights;
};

class Simulation {
 public:
  /// Takes ownership of the grains and computes h and the forces of the given state.
  Simulation(const SimulationConfig& config, core::ParticleState state, Forcing forcing);

  /// Continues a checkpointed run: `state.force` must be the checkpoint's stored forces,
  /// which are used as they are (recomputing them would not be bit-identical, because the
  /// wind's root finder starts from its warm start).
  Simulation(const SimulationConfig& config, core::ParticleState state, Forcing forcing,
             const ResumeState& resume);

  /// One velocity Störmer–Verlet step of length time_step().
  void step();

  [[nodiscard]] const core::ParticleState& state() const { return state_; }
  [[nodiscard]] const core::PeriodicBox& box() const { return box_; }
  [[nodiscard]] const SimulationConfig& config() const { return config_; }
  /// The wind of slab 0: with one slab (the default) the box's homogeneous wind.
  [[nodiscard]] const wind::CoupledWind& wind() const { return wind_.slab(0); }
  /// Every slab's wind (model.md §11).
  [[nodiscard]] const wind::SlabWind& slab_wind() const { return wind_; }
  [[nodiscard]] std::size_t slab_count() const { return wind_.count(); }
  /// Several slabs: which slab holds each grain, every grain, for the current state (the
  /// steps sort only the grains that can be aloft; this completes the sort when needed).
  [[nodiscard]] const wind::SlabPartition& slab_partition();
  /// h of each slab used by the dynamics [m]; with one slab, bed_height().
  [[nodiscard]] std::span<const double> slab_bed_heights() const {
    return slab_count() == 1 ? std::span<const double>(&bed_height_, 1) : std::span<const double>(slab_bed_heights_);
  }
  [[nodiscard]] double time() const { return time_; }
  [[nodiscard]] std::uint64_t step_count() const { return step_; }
  [[nodiscard]] double time_step() const { return dt_; }
  [[nodiscard]] double bed_height() const { return bed_height_; }
  [[nodiscard]] Forcing forcing() const { return forcing_; }
  [[nodiscard]] const contact::ContactLaw& contact_law() const { return law_; }

  /// Diagnostics accumulated since the last call; resets them.
  StepDiagnostics take_diagnostics();

  [[nodiscard]] ResumeState resume_state() const;

  /// run.bottom_layer = "fixed": the grains whose velocity is held at zero (empty otherwise).
  [[nodiscard]] const std::vector<std::uint32_t>& fixed_grains() const { return fixed_grains_; }

  /// h by every definition of model.md §6 for the current state, in the order
  /// SolidFraction, Wind, Geometric (for the measurements; costs a few sweeps).
  [[nodiscard]] std::array<double, 3> bed_heights_all_definitions();

  /// Whether the last wind-based h came from a bottom-up solve that ended at round-off with
  /// |R| >= tolerance (then that h is unreliable: see results/thick-bed-check/README.md).
  [[nodiscard]] bool wind_height_at_round_off() const { return wind_height_round_off_; }

 private:
  struct NoInitialForces {};
  Simulation(const SimulationConfig& config, core::ParticleState state, Forcing forcing,
             NoInitialForces);
  void compute_forces();
  void update_bed_height();
  [[nodiscard]] double bed_height_by(wind::BedHeightDefinition definition);
  [[nodiscard]] double wind_based_bed_height();
  void hold_fixed_grains();
  void assign_slabs();
  void check_sanity() const;

  SimulationConfig config_;
  core::PeriodicBox box_;
  core::ParticleState state_;
  Forcing forcing_;
  double dt_;
  contact::ContactLaw law_;
  neighbor::MoverAwareVerletList neighbors_;
  wind::SlabWind wind_;
  wind::BedHeight bed_;
  // Several slabs (model.md §11): the grains' slabs (assigned after each drift), each slab's
  // h and the bed-height workspace over one slab's footprint.
  wind::SlabPartition partition_;
  std::vector<double> slab_bed_heights_;
  wind::BedHeight slab_bed_;
  // The Wind definition of h needs a profile computed from z = 0 with drag on all grains;
  // this second wind and its scratch forces exist only for it.
  wind::CoupledWind bottom_wind_;
  Eigen::Matrix3Xd scratch_force_;
  bool wind_height_round_off_ = false;
  std::vector<std::uint32_t> fixed_grains_;
  double time_ = 0.0;
  std::uint64_t step_ = 0;
  double bed_height_ = 0.0;
  std::uint64_t next_bed_height_step_ = 0;
  std::uint64_t bed_height_every_ = 1;
  StepDiagnostics diagnostics_;
};

/// The box of a configuration (lengths in metres from the geometry in mean diameters).
[[nodiscard]] core::PeriodicBox make_box(const SimulationConfig& config);

/// The DEM time step of a configuration: the shortest collision time (smallest grains
/// the size distribution allows) divided by steps_per_collision (model.md §3) [s].
[[nodiscard]] double time_step_of(const SimulationConfig& config);

}  // namespace saltation::sim
