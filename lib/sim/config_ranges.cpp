#include "sim/config_ranges.hpp"

#include <fmt/core.h>

namespace saltation::sim {

std::string KeyRange::text() const {
  return fmt::format("[{:g}, {:g}]{}{}", lo, hi, *unit ? " " : "", unit);
}

namespace {
// Seeds and sample numbers are stored as signed 64-bit integers (docs/output-format.md), but
// this table, saltation diff and JSON readers see them as doubles, which hold every integer
// exactly only up to 2^53: with a bound of 9.2e18, 9.2e18 + 1 compared equal to it and passed.
constexpr double kLargestStoredInteger = 9007199254740991.0;  // 2^53 - 1

#define VALUE(expr) [](const SimulationConfig& c) { return std::vector<double>{static_cast<double>(c.expr)}; }

}  // namespace

const std::vector<KeyRange>& key_ranges() {
  static const std::vector<KeyRange> table{
      {"run.seed", 0, kLargestStoredInteger, "", VALUE(run.seed)},
      {"run.sample", 0, kLargestStoredInteger, "", VALUE(run.sample)},
      {"run.fixed_layer_height_diameters", 0, 1000, "d", VALUE(run.fixed_layer_height_diameters)},
      // 1 um dust to 1 cm gravel; the time step it implies is checked separately.
      {"grains.mean_diameter", 1e-6, 0.01, "m", VALUE(grains.sizes.mean_diameter)},
      {"grains.relative_std", 0, 0.3, "", VALUE(grains.sizes.relative_std)},
      {"grains.truncation_sigmas", 0, 3.0 / 0.9, "", VALUE(grains.sizes.truncation_sigmas)},
      {"grains.density", 100, 20000, "kg/m^3", VALUE(grains.density)},
      // Pluto to Jupiter; g = 0 would never let the bed settle.
      {"grains.gravity", 0.1, 100, "m/s^2", VALUE(grains.gravity)},
      {"geometry.length_x_diameters", 2, 1e5, "", VALUE(geometry.length_x_diameters)},
      {"geometry.height_diameters", 10, 1e6, "", VALUE(geometry.height_diameters)},
      {"geometry.length_y_diameters", 2, 1e5, "", VALUE(geometry.length_y_diameters)},
      {"geometry.bed_grains", 1, 1e6, "", VALUE(geometry.bed_grains)},
      {"contact.stiffness", 1e-3, 1e6, "N/m", VALUE(contact.stiffness)},
      // e -> 0 needs an unbounded damping rate; below 0.01 the calibration has no solution
      // worth trusting.
      {"contact.restitution", 0.01, 1, "", VALUE(contact.restitution)},
      {"contact.wall_stiffness", 1e-3, 1e6, "N/m", VALUE(contact.wall_stiffness)},
      {"contact.wall_restitution", 0.01, 1, "", VALUE(contact.wall_restitution)},
      {"contact.constant_damping", 0, 1, "kg/s", VALUE(contact.constant_damping)},
      {"wind.shear_velocity", 0.01, 5, "m/s", VALUE(wind.shear_velocity)},
      {"wind.von_karman", 0.1, 1, "", VALUE(wind.von_karman)},
      {"wind.roughness_length", 1e-9, 1e-3, "m", VALUE(wind.roughness_length)},
      {"wind.grid_spacing", 1e-7, 0.01, "m", VALUE(wind.grid_spacing)},
      {"wind.update_interval", 0, 1, "s", VALUE(wind.update_interval)},
      {"wind.relaxation_weight", 1e-4, 1, "", VALUE(wind.relaxation_weight)},
      // Looser than 1e-3 of the wind's stress, the coupling no longer conserves momentum
      // to the precision the runs report; tighter than 1e-12 is below round-off.
      {"wind.tolerance", 1e-12, 1e-3, "", VALUE(wind.tolerance)},
      {"wind.max_sweeps", 3, 10000, "", VALUE(wind.max_sweeps)},
      {"wind.instability_steps", 2, 1e6, "", VALUE(wind.instability_steps)},
      {"wind.instability_threshold", 0, 10, "", VALUE(wind.instability_threshold)},
      {"wind.fluid_density", 1e-3, 100, "kg/m^3", VALUE(wind.drag.fluid_density)},
      {"wind.kinematic_viscosity", 1e-7, 0.01, "m^2/s", VALUE(wind.drag.kinematic_viscosity)},
      {"launch.grains", 0, 1e5, "", VALUE(launch.grains)},
      {"launch.min_height_diameters", 0.5, 1e5, "d", VALUE(launch.min_height_diameters)},
      {"launch.max_height_diameters", 0.5, 1e5, "d", VALUE(launch.max_height_diameters)},
      // About the fastest wind in the paper's box (u* = 1.8 m/s at its top).
      {"launch.velocity_x", -30, 30, "m/s", VALUE(launch.velocity_x)},
      {"launch.velocity_z", -30, 30, "m/s", VALUE(launch.velocity_z)},
      {"bed_preparation.rain_height_diameters", 2, 1e6, "d", VALUE(bed_preparation.rain_height_diameters)},
      {"bed_preparation.settle_kinetic_energy", 1e-12, 1, "", VALUE(bed_preparation.settle_kinetic_energy)},
      {"bed_preparation.min_settle_time", 0, 100, "s", VALUE(bed_preparation.min_settle_time)},
      {"bed_preparation.max_settle_time", 1e-3, 100, "s", VALUE(bed_preparation.max_settle_time)},
      {"time.steps_per_collision", 10, 10000, "", VALUE(time.steps_per_collision)},
      {"time.end_time", 1e-3, 1e4, "s", VALUE(time.end_time)},
      {"time.sample_interval", 1e-6, 0.005, "s", VALUE(time.sample_interval)},
      {"time.profile_interval", 1e-6, 1e4, "s", VALUE(time.profile_interval)},
      {"time.snapshot_interval", 0, 1e4, "s", VALUE(time.snapshot_interval)},
      {"time.checkpoint_interval", 1e-3, 1e6, "s", VALUE(time.checkpoint_interval)},
      {"time.bed_height_interval", 1e-7, 10, "s", VALUE(time.bed_height_interval)},
      {"measurement.fast_grain_threshold", 0, 100, "m/s", VALUE(measurement.fast_grain_threshold)},
      {"measurement.profile_bin_diameters", 0.01, 100, "d", VALUE(measurement.profile_bin_diameters)},
      {"measurement.profile_top_diameters", 1, 1e6, "d", VALUE(measurement.profile_top_diameters)},
      {"measurement.wind_probe_diameters", 0, 1e6, "d",
       [](const SimulationConfig& c) { return c.measurement.wind_probe_diameters; }},
      {"measurement.height_offsets_diameters", 0, 1e6, "d",
       [](const SimulationConfig& c) { return c.measurement.height_offsets_diameters; }},
      {"measurement.speed_thresholds", 1e-6, 100, "m/s",
       [](const SimulationConfig& c) { return c.measurement.speed_thresholds; }},
      {"bed_height.transport_base_offset_diameters", 0, 100, "d", VALUE(bed_height.transport_base_offset_diameters)},
      // Saturation in space (model.md §11): 0 = one slab; that the length divides the box and
      // that the stretch lies on slab boundaries inside it is checked by validate().
      {"space.slab_length_diameters", 0, 1e5, "d", VALUE(space.slab_length_diameters)},
      {"space.shear_velocity_2", 0.01, 5, "m/s", VALUE(space.shear_velocity_2)},
      {"space.stretch_begin_diameters", 0, 1e5, "d", VALUE(space.stretch_begin_diameters)},
      {"space.stretch_end_diameters", 0, 1e5, "d", VALUE(space.stretch_end_diameters)},
  };
  return table;
}

const KeyRange* range_of(std::string_view key) {
  for (const auto& r : key_ranges())
    if (key == r.key) return &r;
  return nullptr;
}

std::vector<std::string> range_problems(const SimulationConfig& config) {
  std::vector<std::string> out;
  for (const auto& r : key_ranges())
    for (const double v : r.values(config))
      if (!r.contains(v)) {
        out.push_back(fmt::format("{} = {}{}{} is out of range: allowed {}", r.key, v, *r.unit ? " " : "",
                                  r.unit, r.text()));
        break;  // one message per key, also for a list
      }
  return out;
}

}  // namespace saltation::sim
