#include "sim/config.hpp"

#include <cmath>
#include <fmt/core.h>
#include <stdexcept>

#include "core/constants.hpp"
#include "core/particle_state.hpp"
#include "sim/config_ranges.hpp"
#include "sim/measurements.hpp"
#include "sim/simulation.hpp"

namespace saltation::sim {

GeometryParams resolve_geometry(GeometryParams g) {
  switch (g.preset) {
    case GeometryPreset::Paper:
      g.length_x_diameters = 50.0, g.height_diameters = 400.0, g.length_y_diameters = 7.5;
      g.bed_grains = 1400;
      break;
    case GeometryPreset::Thick:
      // About twelve layers in the stated footprint (model.md §7).
      g.length_x_diameters = 50.0, g.height_diameters = 400.0, g.length_y_diameters = 7.5;
      g.bed_grains = 5000;
      break;
    case GeometryPreset::RadiusReading:
      g.length_x_diameters = 25.0, g.height_diameters = 200.0, g.length_y_diameters = 3.75;
      g.bed_grains = 1400;
      break;
    case GeometryPreset::Custom:
      break;
  }
  return g;
}

namespace {

// A counting-family list (model.md §8.1): each value's range is in config_ranges' table; here
// the offsets must also lie below the profile top, no two values may give the same series name
// (they would write the same datasets), and there are at most kMaxCountingEntries of them.
constexpr std::size_t kMaxCountingEntries = 64;  // keeps the run file's series bounded
void check_counting_list(std::vector<std::string>& errors, const char* key, const std::vector<double>& values,
                         double lo, double hi, const char* range_text, std::string (*name)(double)) {
  if (values.size() > kMaxCountingEntries)
    errors.push_back(fmt::format("{} has {} entries: allowed at most {}", key, values.size(), kMaxCountingEntries));
  std::vector<std::string> names;
  for (const double v : values) {
    if (!(v >= lo && v <= hi)) {
      errors.push_back(fmt::format("{} = {} is out of range: allowed {}", key, v, range_text));
      continue;
    }
    const std::string n = name(v);
    for (const auto& other : names)
      if (other == n) errors.push_back(fmt::format("{} lists {} twice", key, v));
    names.push_back(n);
  }
}

void append_unreported(std::vector<std::string>& errors, const std::vector<std::string>& more) {
  // The components check their own parameters too (for callers that build them directly);
  // a key already reported out of its documented range is not reported twice.
  for (const auto& m : more) {
    bool reported = false;
    for (const auto& e : errors) {
      const auto key_end = e.find(" = ");
      reported = reported || (key_end != std::string::npos && m.rfind(e.substr(0, key_end + 3), 0) == 0);
    }
    if (!reported) errors.push_back(m);
  }
}

// coupling = "time-relaxation": near the consistent state the relaxed field's error obeys
// e -> (1 - w R') e per step, R' = dR/dtau_b the slope of the root find's residual, so it is
// stable only while w R' < 2. Launched grains put tau_b within 1 % of rho_f u*^2, where
// R' = 132-138 on the small test bed (tests/unit/sim/test_relaxation_feedback.cpp: w = 0.1
// aborts after 61 steps), and R' grows without bound as tau_b nears rho_f u*^2. Weights above
// 2/140 are unstable from the launch on; 1e-3 gives dt/w ~ 5 ms, the response time of the
// log layer over the saltation layer (~10 d/(kappa u*)), stable up to R' = 2000.
constexpr double kMaxRelaxationWeight = 0.01;

// Random close packing of spheres: a bed cannot be denser than this, and a rain region
// must be far looser than it for random sequential placement to succeed quickly.
constexpr double kRandomClosePacking = 0.64;
constexpr double kMaxRainFraction = 0.3;
// The shortest time step worth running: 1e9 steps per simulated second already take days.
constexpr double kMinTimeStep = 1e-9;  // [s]
// Explicit damping is stable only while gamma dt / m stays below 2 for the lightest grain;
// below 1 the damped velocity also never reverses within one step.
constexpr double kMaxDampingPerStep = 1.0;
// The wind grid: enough cells to resolve the profile, few enough to hold in memory.
constexpr double kMinWindCells = 10.0;
constexpr double kMaxWindCells = 1e7;
// The keys that set the collision time and hence the time step (model.md §3).
constexpr const char* kTimeStepKeys =
    "grains.mean_diameter, grains.relative_std, grains.truncation_sigmas, grains.density, "
    "contact.stiffness, contact.wall_stiffness, contact.restitution, contact.wall_restitution, "
    "time.steps_per_collision";

}  // namespace

std::vector<std::string> validate(const SimulationConfig& c) {
  std::vector<std::string> errors = range_problems(c);
  const auto& s = c.grains.sizes;
  if (s.relative_std * s.truncation_sigmas >= 0.95)
    errors.push_back(fmt::format("grains.relative_std * grains.truncation_sigmas = {} must be below "
                                 "0.95 so that every diameter is positive: lower either key",
                                 s.relative_std * s.truncation_sigmas));
  const GeometryParams g = resolve_geometry(c.geometry);

  append_unreported(errors, c.contact.validate());
  append_unreported(errors, c.wind.validate());
  if (c.wind.coupling == wind::Coupling::TimeRelaxation && c.wind.relaxation_weight > kMaxRelaxationWeight)
    errors.push_back(fmt::format(
        "wind.relaxation_weight = {} is unstable with wind.coupling = \"time-relaxation\": the "
        "relaxation is stable only while w R' < 2, and R' = dR/dtau_b is about 140 once the launched "
        "grains take the bed stress near rho_f u*^2; allowed (0, {}] (e.g. 1e-3: a fluid response "
        "time dt/w of about 5 ms)",
        c.wind.relaxation_weight, kMaxRelaxationWeight));
  append_unreported(errors, c.bed_height.validate());
  append_unreported(errors, c.space.validate(g.length_x_diameters));
  if (c.space.slab_count(g.length_x_diameters) > 1) {
    // Per slab, h comes from the slab's own solid fraction; the geometric h needs the whole
    // bed's flood fill and the wind-based h a bottom-up wind, neither defined per slab here.
    using wind::BedHeightDefinition;
    if (c.bed_height.definition != BedHeightDefinition::SolidFraction &&
        c.bed_height.definition != BedHeightDefinition::TransportBase)
      errors.push_back(fmt::format("bed_height.definition = \"{}\" has no per-slab form: with "
                                   "space.slab_length_diameters = {} (several slabs) allowed \"solid-fraction\" "
                                   "or \"transport-base\"", wind::to_string(c.bed_height.definition),
                                   c.space.slab_length_diameters));
  }

  const auto& l = c.launch;
  if (!(l.max_height_diameters > l.min_height_diameters))
    errors.push_back(fmt::format("launch.max_height_diameters = {} must exceed "
                                 "launch.min_height_diameters = {}",
                                 l.max_height_diameters, l.min_height_diameters));
  if (l.max_height_diameters + 2.0 >= g.height_diameters)
    errors.push_back(fmt::format("launch.max_height_diameters = {} does not fit under the box top "
                                 "(geometry.height_diameters = {})",
                                 l.max_height_diameters, g.height_diameters));

  const auto& b = c.bed_preparation;
  if (!(b.max_settle_time > b.min_settle_time))
    errors.push_back(fmt::format("bed_preparation.max_settle_time = {} s must exceed "
                                 "bed_preparation.min_settle_time = {} s",
                                 b.max_settle_time, b.min_settle_time));
  if (b.rain_height_diameters >= g.height_diameters)
    errors.push_back(fmt::format("bed_preparation.rain_height_diameters = {} must be below "
                                 "geometry.height_diameters = {}",
                                 b.rain_height_diameters, g.height_diameters));

  // More grains than fit: the rain slab must stay loose, and the settled bed (at random
  // close packing) must fit far below the top.
  if (s.mean_diameter > 0 && g.bed_grains > 0) {
    const double grain_volume = core::pi / 6.0;  // in d^3
    const double footprint = g.length_x_diameters * g.length_y_diameters;
    const double rain = static_cast<double>(g.bed_grains) * grain_volume /
                        (footprint * std::max(1e-9, b.rain_height_diameters - 1.3));
    if (rain > kMaxRainFraction)
      errors.push_back(fmt::format(
          "{} bed grains do not fit: raining them into {} d would fill {:.0f} % of that region "
          "(at most {:.0f} %); raise bed_preparation.rain_height_diameters or lower "
          "geometry.bed_grains",
          g.bed_grains, b.rain_height_diameters, 100 * rain, 100 * kMaxRainFraction));
    const double bed_depth = static_cast<double>(g.bed_grains) * grain_volume / (footprint * kRandomClosePacking);
    if (bed_depth + l.max_height_diameters + 2.0 > g.height_diameters)
      errors.push_back(fmt::format("the settled bed (about {:.1f} d deep) and launch heights up to "
                                   "{} d above it do not fit in geometry.height_diameters = {}",
                                   bed_depth, l.max_height_diameters, g.height_diameters));
    // The launched grains are placed without overlap in the slab between the launch heights.
    const double slab = footprint * std::max(0.0, l.max_height_diameters - l.min_height_diameters);
    const double launch = static_cast<double>(l.grains) * grain_volume / std::max(1e-9, slab);
    if (l.grains > 0 && launch > kMaxRainFraction)
      errors.push_back(fmt::format(
          "launch.grains = {} do not fit between launch.min_height_diameters = {} and "
          "launch.max_height_diameters = {}: they would fill {:.0f} % of that slab (at most {:.0f} %); "
          "widen the launch heights or lower launch.grains",
          l.grains, l.min_height_diameters, l.max_height_diameters, 100 * launch, 100 * kMaxRainFraction));
  }

  const auto& t = c.time;
  if (!(t.end_time >= t.sample_interval))
    errors.push_back(fmt::format("time.end_time = {} s is shorter than time.sample_interval = {} s: "
                                 "the run would record nothing", t.end_time, t.sample_interval));
  // Profiles, snapshots and checkpoints are taken at sample steps (run_schedule.hpp): each
  // interval becomes the nearest whole number of samples, so none may be shorter than one.
  const auto at_least_one_sample = [&](const char* field, double interval) {
    if (interval > 0.0 && interval < t.sample_interval)
      errors.push_back(fmt::format("{} = {} s is shorter than time.sample_interval = {} s; it is "
                                   "taken at sample steps, so it must be at least one sample interval",
                                   field, interval, t.sample_interval));
  };
  at_least_one_sample("time.profile_interval", t.profile_interval);
  at_least_one_sample("time.snapshot_interval", t.snapshot_interval);
  at_least_one_sample("time.checkpoint_interval", t.checkpoint_interval);

  const auto& m = c.measurement;
  check_counting_list(errors, "measurement.height_offsets_diameters", m.height_offsets_diameters, 0.0,
                      m.profile_top_diameters, "each in [0, measurement.profile_top_diameters]", offset_selection_name);
  check_counting_list(errors, "measurement.speed_thresholds", m.speed_thresholds, 1e-6, 100.0,
                      "each in [1e-6, 100] m/s", speed_selection_name);

  // Cross-field checks that need the derived time step and box: only when the parts they
  // are derived from are valid, so that one mistake is not reported three times.
  if (errors.empty()) {
    const core::PeriodicBox box = make_box(c);
    const double d_max = s.mean_diameter * (1.0 + s.max_deviation());
    const double cell = d_max + 0.2 * s.mean_diameter;  // contact distance + neighbour skin
    if (box.length_x < 2.0 * cell || box.length_y < 2.0 * cell)
      errors.push_back(fmt::format("the box ({:.3g} m x {:.3g} m) must be at least two neighbour "
                                   "cells ({:.3g} m) wide in x and y for the minimum image to hold",
                                   box.length_x, box.length_y, cell));
    const double wind_cells = box.height / c.wind.grid_spacing;
    if (!(wind_cells >= kMinWindCells && wind_cells <= kMaxWindCells))
      errors.push_back(fmt::format("the wind grid would have {:.3g} cells (box height {:.3g} m = "
                                   "geometry.height_diameters x grains.mean_diameter, over wind.grid_spacing "
                                   "= {} m); allowed [{}, {}]: change wind.grid_spacing with "
                                   "grains.mean_diameter (the default is d/4)", wind_cells, box.height,
                                   c.wind.grid_spacing, kMinWindCells, kMaxWindCells));
    const double dt = time_step_of(c);
    if (!(dt >= kMinTimeStep))
      errors.push_back(fmt::format("the time step {:.3g} s (the shortest collision time / "
                                   "time.steps_per_collision) is below {} s: the run would never end. "
                                   "It is set by {}; raise grains.mean_diameter or grains.density, or "
                                   "lower contact.stiffness or time.steps_per_collision",
                                   dt, kMinTimeStep, kTimeStepKeys));
    if (!(t.sample_interval >= dt))
      errors.push_back(fmt::format("time.sample_interval = {} s is shorter than the time step {:.3g} s "
                                   "(set by {}): raise time.sample_interval, or shorten the collision "
                                   "time (raise contact.stiffness, lower grains.mean_diameter or "
                                   "grains.density) or raise time.steps_per_collision",
                                   t.sample_interval, dt, kTimeStepKeys));
    if (c.wind.update_interval > 0.0 && c.wind.update_interval < dt)
      errors.push_back(fmt::format("wind.update_interval = {} s is shorter than the time step {:.3g} s "
                                   "(use 0 for every step)", c.wind.update_interval, dt));
    if (c.contact.damping_scheme == contact::DampingScheme::Constant && c.contact.constant_damping > 0.0) {
      const double d_min = s.mean_diameter * (1.0 - s.max_deviation());
      const double per_step = c.contact.constant_damping * dt / core::sphere_mass(d_min, c.grains.density);
      if (per_step > kMaxDampingPerStep)
        errors.push_back(fmt::format("contact.constant_damping = {} kg/s damps the lightest grain by "
                                     "gamma dt / m = {:.3g} per time step (at most {}): the explicit "
                                     "integrator would be unstable; lower contact.constant_damping or "
                                     "raise time.steps_per_collision",
                                     c.contact.constant_damping, per_step, kMaxDampingPerStep));
    }
  }
  return errors;
}

void require_valid(const SimulationConfig& config) {
  const auto errors = validate(config);
  if (errors.empty()) return;
  std::string message = fmt::format("invalid configuration ({} problem{}):", errors.size(),
                                    errors.size() == 1 ? "" : "s");
  for (const auto& e : errors) message += "\n  - " + e;
  throw std::invalid_argument(message);
}

}  // namespace saltation::sim
