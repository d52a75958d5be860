#include "space/space_spec.hpp"

#include <fmt/core.h>

#include <cmath>
#include <stdexcept>

namespace saltation::space {

namespace {
constexpr int kRecordFormat = 1;

double base_length(const sim::SimulationConfig& base) { return sim::resolve_geometry(base.geometry).length_x_diameters; }
}  // namespace

std::vector<std::string> validate(const SpaceSpec& s, const sim::SimulationConfig& base) {
  std::vector<std::string> p;
  if (!(s.box_length_diameters >= 2 * base_length(base) && s.box_length_diameters <= 1e5))
    p.push_back(fmt::format("--box-length {} d: allowed [{}, 1e5] d (at least twice the base box, {} d)",
                            s.box_length_diameters, 2 * base_length(base), base_length(base)));
  const double half = 0.5 * s.box_length_diameters, q = half / s.slab_length_diameters;
  if (!(s.slab_length_diameters > 0.0) || !(q >= 2.0) || std::abs(q - std::round(q)) > 1e-9 * q)
    p.push_back(fmt::format("--slab-length {} d must divide half the box ({} d) into at least 2 slabs, so that both "
                            "steps lie on slab boundaries", s.slab_length_diameters, half));
  if (s.steps.empty()) p.push_back("--step: give at least one pair U1:U2");
  for (const auto& w : s.steps)
    for (const double u : {w.shear_velocity_1, w.shear_velocity_2})
      if (!(u >= 0.01 && u <= 5.0))
        p.push_back(fmt::format("--step {}:{}: each shear velocity must lie in [0.01, 5] m/s", w.shear_velocity_1,
                                w.shear_velocity_2));
  for (std::size_t a = 0; a < s.steps.size(); ++a)
    for (std::size_t b = a + 1; b < s.steps.size(); ++b)
      if (step_label(s.steps[a]) == step_label(s.steps[b]))
        p.push_back(fmt::format("--step {} is given twice", step_label(s.steps[a])));
  if (s.samples < 2 || s.samples > 1000)
    p.push_back(fmt::format("--samples {}: allowed [2, 1000] (the intervals resample samples)", s.samples));
  if (!(s.end_time > 0.0 && s.end_time <= 1e4)) p.push_back(fmt::format("--end-time {} s: allowed (0, 1e4] s", s.end_time));
  if (!(s.window_begin >= 0.0 && s.window_begin < s.end_time))
    p.push_back(fmt::format("--window-begin {} s: allowed [0, --end-time = {} s)", s.window_begin, s.end_time));
  if (s.replicates < 100 || s.replicates > 100000)
    p.push_back(fmt::format("--replicates {}: allowed [100, 100000]", s.replicates));
  // Keys the command sets from its own options: a base that sets them would be overridden.
  const sim::SimulationConfig defaults;
  const auto set_by = [&](bool differs, const char* key, const char* option) {
    if (differs)
      p.push_back(fmt::format("the base configuration sets {}, which {} sets here: leave it out of --config and --set",
                              key, option));
  };
  set_by(base.wind.shear_velocity != defaults.wind.shear_velocity, "wind.shear_velocity", "--step");
  set_by(base.space.shear_velocity_2 != defaults.space.shear_velocity_2, "space.shear_velocity_2", "--step");
  set_by(base.space.slab_length_diameters != defaults.space.slab_length_diameters, "space.slab_length_diameters",
         "--slab-length");
  set_by(base.space.stretch_begin_diameters != defaults.space.stretch_begin_diameters ||
             base.space.stretch_end_diameters != defaults.space.stretch_end_diameters,
         "space.stretch_*_diameters", "--box-length (the stretch is [L/2, L))");
  set_by(base.time.end_time != defaults.time.end_time, "time.end_time", "--end-time");
  if (p.empty()) {
    // The configurations themselves (ranges and cross-field checks), named by their keys.
    for (const auto& w : s.steps)
      for (const auto& e : sim::validate(step_config(s, base, w))) p.push_back(step_label(w) + ": " + e);
  }
  return p;
}

sim::SimulationConfig bed_config(const SpaceSpec& s, const sim::SimulationConfig& base) {
  sim::SimulationConfig c = base;
  const sim::GeometryParams g = sim::resolve_geometry(base.geometry);
  const double scale = s.box_length_diameters / g.length_x_diameters;
  c.geometry = g;
  c.geometry.preset = sim::GeometryPreset::Custom;
  c.geometry.length_x_diameters = s.box_length_diameters;
  c.geometry.bed_grains = static_cast<int>(std::lround(g.bed_grains * scale));
  c.launch.grains = static_cast<int>(std::lround(base.launch.grains * scale));
  return c;
}

sim::SimulationConfig step_config(const SpaceSpec& s, const sim::SimulationConfig& base, const WindStep& w) {
  sim::SimulationConfig c = bed_config(s, base);
  c.wind.shear_velocity = w.shear_velocity_1;
  c.space.slab_length_diameters = s.slab_length_diameters;
  c.space.shear_velocity_2 = w.shear_velocity_2;
  c.space.stretch_begin_diameters = 0.5 * s.box_length_diameters;
  c.space.stretch_end_diameters = s.box_length_diameters;
  c.time.end_time = s.end_time;
  return c;
}

std::string step_label(const WindStep& w) { return fmt::format("step_{:.2f}_{:.2f}", w.shear_velocity_1, w.shear_velocity_2); }

ensemble::SweepPlan space_plan(const SpaceSpec& s, const sim::SimulationConfig& base, const std::filesystem::path& folder) {
  ensemble::SweepPlan plan;
  plan.samples = s.samples;
  plan.folder = folder;
  for (std::size_t i = 0; i < s.steps.size(); ++i)
    plan.points.push_back({.label = step_label(s.steps[i]), .config = step_config(s, base, s.steps[i]),
                           .shear_index = i, .sample_overrides = {}});
  return plan;
}

sim::ResultsIdentity space_identity(const SpaceSpec& s, const std::string& config_toml) {
  sim::ResultsIdentity id;
  id.preset = "space";
  id.config = sim::toml_key_values(config_toml);
  // The pairs' values are the sweep's shear velocities; the keys they set are not compared.
  id.config.erase("wind.shear_velocity");
  id.config.erase("space.shear_velocity_2");
  for (const auto& w : s.steps) {
    id.shear_velocities.push_back(w.shear_velocity_1);
    id.shear_velocities.push_back(w.shear_velocity_2);
  }
  id.samples = s.samples;
  return id;
}

std::filesystem::path record_file(const std::filesystem::path& folder) { return folder / "space-record.json"; }

nlohmann::json space_record(const SpaceSpec& s, const sim::ResultsIdentity& id) {
  nlohmann::json config = nlohmann::json::object();
  for (const auto& [k, v] : id.config) config[k] = v;
  nlohmann::json steps = nlohmann::json::array();
  for (const auto& w : s.steps) steps.push_back({w.shear_velocity_1, w.shear_velocity_2});
  return {{"format_version", kRecordFormat},
          {"preset", id.preset},
          {"config", config},
          {"steps", steps},
          {"samples", s.samples},
          {"box_length_diameters", s.box_length_diameters},
          {"slab_length_diameters", s.slab_length_diameters},
          {"end_time", s.end_time}};
}

sim::ResultsIdentity identity_in(const nlohmann::json& r, const std::filesystem::path& file) {
  if (!r.is_object() || r.value("format_version", 0) != kRecordFormat || !r.contains("config") || !r.contains("steps"))
    throw std::runtime_error(fmt::format("{}: not a space record of format {}; move it away or give --force",
                                         file.string(), kRecordFormat));
  sim::ResultsIdentity id;
  id.preset = r.value("preset", "");
  for (const auto& [k, v] : r["config"].items()) id.config[k] = v.get<std::string>();
  for (const auto& w : r["steps"])
    for (const auto& u : w) id.shear_velocities.push_back(u.get<double>());
  id.samples = r.value("samples", std::size_t{0});
  return id;
}

}  // namespace saltation::space
