#include "sim/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <fmt/core.h>
#include <stdexcept>

#include "contact/restitution.hpp"
#include "integrate/verlet.hpp"
#include "wind/bed_height.hpp"

namespace saltation::sim {

core::PeriodicBox make_box(const SimulationConfig& config) {
  const GeometryParams g = resolve_geometry(config.geometry);
  const double d = config.grains.sizes.mean_diameter;
  return core::PeriodicBox{.length_x = g.length_x_diameters * d,
                           .length_y = g.length_y_diameters * d,
                           .height = g.height_diameters * d};
}

double time_step_of(const SimulationConfig& config) {
  const auto& s = config.grains.sizes;
  const double d_min = s.mean_diameter * (1.0 - s.max_deviation());
  const double m_min = core::sphere_mass(d_min, config.grains.density);
  return integrate::time_step_for(config.contact, m_min, config.time.steps_per_collision);
}

namespace {
// Neighbour skin: large enough that the list is rebuilt rarely in the creeping bed, small
// enough that the candidate list stays short (a fifth of a diameter, as LAMMPS's bench).
constexpr double kSkinDiameters = 0.2;

wind::BedHeightParams bed_height_params(const SimulationConfig& config) {
  wind::BedHeightParams p = config.bed_height;
  p.mean_diameter = config.grains.sizes.mean_diameter;  // one d for the whole model
  return p;
}

wind::WindParams bottom_wind_params(const SimulationConfig& config) {
  wind::WindParams p = config.wind;
  p.drag_application = wind::DragApplication::AllGrains;
  p.coupling = wind::Coupling::RootFind;
  p.update_interval = 0.0;
  return p;
}

// Rebuild the neighbour list when more than a quarter of the grains are movers: measured at
// u* = 1.8 m/s (0.6 s from the paper's bed), 0.25 ran in 29 s, 0.05 in 44 s, 0.5 in 70 s.
constexpr double kMoverFraction = 0.25;

std::vector<double> slab_shear_velocities(const SimulationConfig& config) {
  return config.space.slab_shear_velocities(config.wind.shear_velocity,
                                            resolve_geometry(config.geometry).length_x_diameters);
}

core::PeriodicBox slab_box(const SimulationConfig& config) {
  core::PeriodicBox b = make_box(config);
  b.length_x /= static_cast<double>(config.space.slab_count(resolve_geometry(config.geometry).length_x_diameters));
  return b;
}

std::uint64_t steps_in(double interval, double dt) {
  return std::max<std::uint64_t>(1, static_cast<std::uint64_t>(std::llround(interval / dt)));
}
}  // namespace

Simulation::Simulation(const SimulationConfig& config, core::ParticleState state, Forcing forcing)
    : Simulation(config, std::move(state), forcing, NoInitialForces{}) {
  update_bed_height();
  compute_forces();
}

Simulation::Simulation(const SimulationConfig& config, core::ParticleState state, Forcing forcing,
                       NoInitialForces)
    : config_(config),
      box_(make_box(config)),
      state_(std::move(state)),
      forcing_(forcing),
      dt_(time_step_of(config)),
      law_(contact::make_contact_law(config.contact, dt_,
                                     core::sphere_mass(config.grains.sizes.mean_diameter,
                                                       config.grains.density))),
      neighbors_(kSkinDiameters * config.grains.sizes.mean_diameter, kMoverFraction),
      wind_(config.wind, slab_shear_velocities(config), box_),
      bed_(bed_height_params(config), box_),
      partition_(box_.length_x, wind_.count()),
      slab_bed_heights_(wind_.count() > 1 ? wind_.count() : 0, 0.0),
      slab_bed_(bed_height_params(config), slab_box(config)),
      bottom_wind_(bottom_wind_params(config), box_),
      bed_height_every_(steps_in(config.time.bed_height_interval, dt_)) {
  // Held from the start of a run, i.e. after bed preparation (sim_params.hpp): holding
  // grains while the bed is rained would pin them wherever they were placed.
  if (config.run.bottom_layer == BottomLayer::Fixed && forcing == Forcing::Wind) {
    const double z_fix = config.run.fixed_layer_height_diameters * config.grains.sizes.mean_diameter;
    for (std::uint32_t i = 0; i < state_.size(); ++i)
      if (state_.position(2, i) < z_fix) fixed_grains_.push_back(i);
  }
  if (slab_count() > 1) partition_.assign(state_);
}

Simulation::Simulation(const SimulationConfig& config, core::ParticleState state, Forcing forcing,
                       const ResumeState& resume)
    : Simulation(config, std::move(state), forcing, NoInitialForces{}) {
  time_ = resume.time;
  step_ = resume.step;
  bed_height_ = resume.bed_height;
  next_bed_height_step_ = resume.next_bed_height_step;
  wind_.restore_state(resume.wind_state);
  if (slab_count() > 1) {
    if (resume.slab_bed_heights.size() != slab_count())
      throw std::invalid_argument(fmt::format("resume: {} slab bed heights for {} slabs",
                                              resume.slab_bed_heights.size(), slab_count()));
    slab_bed_heights_ = resume.slab_bed_heights;
  }
  if (config.run.bottom_layer == BottomLayer::Fixed) {
    for (const auto i : resume.fixed_grains)
      if (i >= state_.size())
        throw std::invalid_argument(fmt::format("resume: fixed grain {} does not exist ({} grains)",
                                                i, state_.size()));
    fixed_grains_ = resume.fixed_grains;
  }
  // The neighbour list as the saved run had it, so that its pairs come in the same order.
  if (resume.neighbor_reference.cols() == state_.position.cols())
    neighbors_.rebuild_from(resume.neighbor_reference, resume.neighbor_query_work, state_, box_);
}

// The step of model.md §3 in kick–drift–kick form: the half-step velocity v + Δt a/2 is
// what the dashpot and the drag see.
void Simulation::step() {
  integrate::kick(state_.velocity, state_.force, state_.inv_mass, 0.5 * dt_);
  hold_fixed_grains();
  integrate::drift(state_.position, state_.velocity, dt_);
  for (Eigen::Index i = 0; i < state_.position.cols(); ++i) box_.wrap(state_.position.col(i));
  time_ += dt_;
  ++step_;
  if (slab_count() > 1) assign_slabs();
  if (step_ >= next_bed_height_step_) update_bed_height();
  compute_forces();
  integrate::kick(state_.velocity, state_.force, state_.inv_mass, 0.5 * dt_);
  hold_fixed_grains();
  ++diagnostics_.steps;
  check_sanity();
}

void Simulation::compute_forces() {
  if (neighbors_.update(state_, box_)) ++diagnostics_.neighbor_rebuilds;
  state_.force.setZero();
  state_.force.row(2) = -config_.grains.gravity * state_.mass.transpose();
  contact::ContactStats stats;
  contact::accumulate_contact_forces(state_, state_.velocity, neighbors_.pairs(), box_, law_,
                                     state_.force, stats);
  contact::accumulate_wall_forces(state_, state_.velocity, box_, law_, state_.force, stats);
  diagnostics_.max_overlap_ratio = std::max(diagnostics_.max_overlap_ratio, stats.max_overlap_ratio);
  diagnostics_.deep_overlaps += stats.deep_overlaps;
  if (forcing_ == Forcing::Wind) {
    const wind::WindStepReport report = wind_.apply(state_, state_.velocity, slab_bed_heights(),
                                                    slab_count() > 1 ? &partition_ : nullptr, time_, state_.force);
    diagnostics_.imaginary_root_cells += report.imaginary_root_cells;
    diagnostics_.wind_sweeps += report.sweeps;
    if (!report.converged) ++diagnostics_.wind_unconverged_steps;
    if (report.root_at_round_off) ++diagnostics_.wind_round_off_steps;
    diagnostics_.max_wind_sweeps =
        std::max<std::uint64_t>(diagnostics_.max_wind_sweeps, report.sweeps);
  }
}

void Simulation::update_bed_height() {
  // Bed preparation has no wind, so nothing depends on h there.
  if (forcing_ != Forcing::Wind) return;
  if (slab_count() == 1) {
    bed_height_ = bed_height_by(config_.bed_height.definition);
  } else {
    // Each slab's own h (model.md §11); the box's h is their mean (equal footprints).
    double sum = 0.0;
    for (std::size_t j = 0; j < slab_count(); ++j) {
      slab_bed_heights_[j] = slab_bed_.height(state_, partition_.members(j));
      sum += slab_bed_heights_[j];
    }
    bed_height_ = sum / static_cast<double>(slab_count());
  }
  next_bed_height_step_ = step_ + bed_height_every_;
}

double Simulation::bed_height_by(wind::BedHeightDefinition definition) {
  switch (definition) {
    case wind::BedHeightDefinition::SolidFraction:
      (void)bed_.solid_fraction(state_);
      return bed_.solid_fraction_height();
    case wind::BedHeightDefinition::Geometric:
      return bed_.geometric_height(state_);
    case wind::BedHeightDefinition::TransportBase:
      return bed_.height(state_);
    case wind::BedHeightDefinition::Wind:
      return wind_based_bed_height();
  }
  return 0.0;
}

double Simulation::wind_based_bed_height() {
  // Reset first: its warm start would otherwise carry history that checkpoints do not keep.
  bottom_wind_.reset();
  scratch_force_.setZero(3, state_.position.cols());
  wind_height_round_off_ = bottom_wind_.apply(state_, state_.velocity, 0.0, time_, scratch_force_).root_at_round_off;
  const double z_max = state_.position.row(2).maxCoeff() + config_.grains.sizes.mean_diameter;
  return bed_.wind_height([this](double z) { return bottom_wind_.wind_speed(z); },
                          config_.wind.shear_velocity, z_max);
}

std::array<double, 3> Simulation::bed_heights_all_definitions() {
  return {bed_height_by(wind::BedHeightDefinition::SolidFraction),
          bed_height_by(wind::BedHeightDefinition::Wind),
          bed_height_by(wind::BedHeightDefinition::Geometric)};
}

void Simulation::assign_slabs() {
  // The bed heights need every grain, as does drag on all grains; otherwise the winds use
  // only grains above their slab's h + z_0, so grains at or below the lowest of these need
  // no slab this step (the same grains, in the same order, reach each wind).
  const double z0 = config_.wind.roughness_length;
  if (step_ >= next_bed_height_step_ || config_.wind.drag_application == wind::DragApplication::AllGrains) {
    partition_.assign(state_);
    return;
  }
  double lowest = slab_bed_heights_[0] + z0;
  for (const double h : slab_bed_heights_) lowest = std::min(lowest, h + z0);
  partition_.assign_above(state_, lowest);
}

const wind::SlabPartition& Simulation::slab_partition() {
  if (!partition_.complete()) partition_.assign(state_);
  return partition_;
}

void Simulation::hold_fixed_grains() {
  for (const auto i : fixed_grains_) state_.velocity.col(i).setZero();
}

void Simulation::check_sanity() const {
  // A blow-up must stop the run with the grain, the time and the likely cause
  // (issue 4); checked every step because it costs one pass over the positions.
  // Grains in air are bounded by the wind speed (< 40 m/s here); far beyond that the
  // integration has run away, usually a time step too large for the contacts.
  constexpr double kRunawaySpeed = 100.0;  // [m/s]
  // First a branch-free pass that only asks whether any grain fails (2 % of a step as the
  // branchy loop below): each test is written so that NaN fails it, and it is a superset of
  // the loop's tests (an infinite velocity fails the speed test), so the loop, which names
  // the grain and the cause, runs only when it will throw.
  const double* x = state_.position.data();
  const double* v = state_.velocity.data();
  const auto n = static_cast<std::size_t>(state_.position.cols());
  const double top = box_.height, lowest = -std::numeric_limits<double>::max();
  // A hair below the limit, so that a sum rounded differently from squaredNorm() cannot pass
  // here and fail there.
  constexpr double speed2_margin = kRunawaySpeed * kRunawaySpeed * (1.0 - 1e-12);
  bool fine = true;
  for (std::size_t i = 0; i < n; ++i) {
    const double z = x[3 * i + 2];
    const double v2 = v[3 * i] * v[3 * i] + v[3 * i + 1] * v[3 * i + 1] + v[3 * i + 2] * v[3 * i + 2];
    fine &= (z <= top) & (z >= lowest) & (v2 <= speed2_margin);
  }
  if (fine) return;
  for (Eigen::Index i = 0; i < state_.position.cols(); ++i) {
    const double z = state_.position(2, i);
    if (!std::isfinite(z) || !state_.velocity.col(i).allFinite()) {
      throw std::runtime_error(fmt::format(
          "numerical blow-up: grain {} has a non-finite position or velocity at t = {:.6f} s "
          "(step {}); likely cause: a time step too large for the contact stiffness "
          "(time.steps_per_collision) or an unstable wind coupling (wind.coupling)",
          i, time_, step_));
    }
    if (state_.velocity.col(i).squaredNorm() > kRunawaySpeed * kRunawaySpeed) {
      throw std::runtime_error(fmt::format(
          "numerical blow-up: grain {} moves at {:.3g} m/s at t = {:.6f} s (step {}), far above any "
          "wind speed; likely cause: a time step too large for the contact stiffness "
          "(time.steps_per_collision) or an unstable wind coupling (wind.coupling)",
          i, state_.velocity.col(i).norm(), time_, step_));
    }
    if (z > box_.height) {
      throw std::runtime_error(fmt::format(
          "grain {} left the box through the top at t = {:.6f} s (z = {:.4g} m > H = {:.4g} m, "
          "v = ({:.3g}, {:.3g}, {:.3g}) m/s); likely cause: a numerical blow-up or a box too low "
          "for this shear velocity (geometry.height_diameters)",
          i, time_, z, box_.height, state_.velocity(0, i), state_.velocity(1, i),
          state_.velocity(2, i)));
    }
  }
}

StepDiagnostics Simulation::take_diagnostics() {
  StepDiagnostics d = diagnostics_;
  diagnostics_ = StepDiagnostics{};
  return d;
}

ResumeState Simulation::resume_state() const {
  return ResumeState{.time = time_, .step = step_, .bed_height = bed_height_,
                     .next_bed_height_step = next_bed_height_step_,
                     .wind_state = wind_.save_state(),
                     .neighbor_reference = neighbors_.reference_positions(),
                     .neighbor_query_work = neighbors_.query_work(),
                     .fixed_grains = fixed_grains_,
                     .slab_bed_heights = slab_bed_heights_};
}

}  // namespace saltation::sim
