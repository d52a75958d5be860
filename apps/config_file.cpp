#include "config_file.hpp"

#include <fmt/core.h>
#include <fmt/ranges.h>

#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <stdexcept>
#include <toml++/toml.h>

#include "sim/config_ranges.hpp"
#include <utility>
#include <vector>

namespace saltation::app {
namespace {

using sim::SimulationConfig;

// One configuration key: where it lives, what it means, how to read and write it.
struct Key {
  std::string section, name, doc;
  KeyKind kind = KeyKind::Real;
  std::function<std::string(const toml::node&, SimulationConfig&)> read;  // "" or an error
  std::function<std::string(const SimulationConfig&)> write;              // TOML literal
  [[nodiscard]] std::string path() const { return section + "." + name; }
};

std::string toml_double(double v) {
  std::string s = fmt::format("{}", v);  // shortest representation that round-trips
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
  return s;
}

const char* kind_text(KeyKind kind) {
  switch (kind) {
    case KeyKind::Real: return "a number";
    case KeyKind::Integer: return "an integer";
    case KeyKind::String: return "a string";
    case KeyKind::RealList: return "an array of numbers, e.g. [1.0, 5.0]";
  }
  return "?";
}

std::string type_error(const Key& k, const toml::node& node, const char* wanted) {
  std::ostringstream shown;
  node.visit([&shown](const auto& n) { shown << n; });
  return fmt::format("{} = {} has the wrong type: expected {}", k.path(), shown.str(), wanted);
}

template <class Get>
Key real(std::string section, std::string name, std::string doc, Get get) {
  Key k{std::move(section), std::move(name), std::move(doc), KeyKind::Real, {}, {}};
  k.read = [get, k](const toml::node& node, SimulationConfig& c) -> std::string {
    if (auto v = node.value<double>(); v && (node.is_floating_point() || node.is_integer())) {
      get(c) = *v;
      return "";
    }
    return type_error(k, node, "a number");
  };
  k.write = [get](const SimulationConfig& c) {
    SimulationConfig copy = c;
    return toml_double(get(copy));
  };
  return k;
}

template <class Get>
Key integer(std::string section, std::string name, std::string doc, Get get) {
  Key k{std::move(section), std::move(name), std::move(doc), KeyKind::Integer, {}, {}};
  k.read = [get, k](const toml::node& node, SimulationConfig& c) -> std::string {
    if (!node.is_integer()) return type_error(k, node, "an integer");
    const std::int64_t v = *node.value<std::int64_t>();
    using T = std::remove_reference_t<decltype(get(c))>;
    if constexpr (std::is_unsigned_v<T>) {
      if (v < 0) {
        const auto* range = sim::range_of(k.path());
        return fmt::format("{} = {} must not be negative{}", k.path(), v,
                           range ? ": allowed " + range->text() : std::string());
      }
    }
    // Before the cast: an int key given 4294967297 would otherwise become 1 and pass its range.
    if (!std::in_range<T>(v)) {
      const auto* range = sim::range_of(k.path());
      return fmt::format("{} = {} is out of range{}", k.path(), v, range ? ": allowed " + range->text() : std::string());
    }
    get(c) = static_cast<T>(v);
    return "";
  };
  k.write = [get](const SimulationConfig& c) {
    SimulationConfig copy = c;
    return fmt::format("{}", get(copy));
  };
  return k;
}

template <class E, class Get>
Key enumeration(std::string section, std::string name, std::string doc, Get get,
                std::vector<std::pair<std::string, E>> names) {
  std::vector<std::string> allowed;
  for (auto& [n, e] : names) allowed.push_back("\"" + n + "\"");
  Key k{std::move(section), std::move(name),
        std::move(doc) + fmt::format(" One of {}.", fmt::join(allowed, ", ")), KeyKind::String, {}, {}};
  k.read = [get, k, names, allowed](const toml::node& node, SimulationConfig& c) -> std::string {
    if (!node.is_string()) return type_error(k, node, "a string");
    const std::string v = *node.value<std::string>();
    for (auto& [n, e] : names)
      if (n == v) {
        get(c) = e;
        return "";
      }
    return fmt::format("{} = \"{}\" is not allowed: choose one of {}", k.path(), v, fmt::join(allowed, ", "));
  };
  k.write = [get, names](const SimulationConfig& c) {
    SimulationConfig copy = c;
    for (auto& [n, e] : names)
      if (e == get(copy)) return "\"" + n + "\"";
    return std::string("\"?\"");
  };
  return k;
}

template <class Get>
Key real_list(std::string section, std::string name, std::string doc, Get get) {
  Key k{std::move(section), std::move(name), std::move(doc), KeyKind::RealList, {}, {}};
  k.read = [get, k](const toml::node& node, SimulationConfig& c) -> std::string {
    const auto* arr = node.as_array();
    if (!arr) return type_error(k, node, "an array of numbers");
    std::vector<double> v;
    for (const auto& e : *arr) {
      auto x = e.value<double>();
      if (!x) return type_error(k, node, "an array of numbers");
      v.push_back(*x);
    }
    get(c) = std::move(v);
    return "";
  };
  k.write = [get](const SimulationConfig& c) {
    SimulationConfig copy = c;
    std::vector<std::string> parts;
    for (double x : get(copy)) parts.push_back(toml_double(x));
    return fmt::format("[{}]", fmt::join(parts, ", "));
  };
  return k;
}

#define FIELD(expr) [](SimulationConfig& c) -> auto& { return c.expr; }

const std::vector<Key>& keys() {
  using namespace saltation;
  static const std::vector<Key> table = [] {
    std::vector<Key> t;
    // [run]
    t.push_back(integer("run", "seed", "Base seed: the bed uses random stream 0, sample k stream 1 + k.", FIELD(run.seed)));
    t.push_back(integer("run", "sample", "Which sample of an ensemble this run is (selects its launch stream).", FIELD(run.sample)));
    t.push_back(enumeration<sim::BottomLayer>("run", "bottom_layer",
        "Hold the lowest grains fixed (model.md §2 option).", FIELD(run.bottom_layer),
        {{"free", sim::BottomLayer::Free}, {"fixed", sim::BottomLayer::Fixed}}));
    t.push_back(real("run", "fixed_layer_height_diameters", "With bottom_layer = \"fixed\": grains with centre below this [d] are held.", FIELD(run.fixed_layer_height_diameters)));
    // [grains]
    t.push_back(real("grains", "mean_diameter", "d, mean grain diameter [m].", FIELD(grains.sizes.mean_diameter)));
    t.push_back(real("grains", "relative_std", "Standard deviation of the diameters over d [-].", FIELD(grains.sizes.relative_std)));
    t.push_back(real("grains", "truncation_sigmas", "Diameters are truncated at +- this many standard deviations [-].", FIELD(grains.sizes.truncation_sigmas)));
    t.push_back(enumeration<core::SizeDistribution>("grains", "distribution",
        "How \"(1 +- 0.1) d\" is read (model.md §1): \"normal\" (relative_std is sigma/d, truncated at truncation_sigmas) or \"uniform\" on [(1 - relative_std) d, (1 + relative_std) d].",
        FIELD(grains.sizes.distribution),
        {{"normal", core::SizeDistribution::normal}, {"uniform", core::SizeDistribution::uniform}}));
    t.push_back(real("grains", "density", "rho_p, grain density [kg/m^3].", FIELD(grains.density)));
    t.push_back(real("grains", "gravity", "g [m/s^2].", FIELD(grains.gravity)));
    // [geometry]
    t.push_back(enumeration<sim::GeometryPreset>("geometry", "preset",
        "Box and bed (model.md §7): \"paper\" 50 d x 400 d x 7.5 d with 1400 bed grains; \"thick\" the same box with 5000; \"radius-reading\" 25 d x 200 d x 3.75 d with 1400; \"custom\" the values below.",
        FIELD(geometry.preset),
        {{"paper", sim::GeometryPreset::Paper}, {"thick", sim::GeometryPreset::Thick},
         {"radius-reading", sim::GeometryPreset::RadiusReading}, {"custom", sim::GeometryPreset::Custom}}));
    t.push_back(real("geometry", "length_x_diameters", "L/d, streamwise period (preset \"custom\" only) [-].", FIELD(geometry.length_x_diameters)));
    t.push_back(real("geometry", "height_diameters", "H/d, box height (preset \"custom\" only) [-].", FIELD(geometry.height_diameters)));
    t.push_back(real("geometry", "length_y_diameters", "W/d, lateral period (preset \"custom\" only) [-].", FIELD(geometry.length_y_diameters)));
    t.push_back(integer("geometry", "bed_grains", "Grains rained into the bed (preset \"custom\" only) [-].", FIELD(geometry.bed_grains)));
    // [contact]
    t.push_back(real("contact", "stiffness", "k, linear contact stiffness [N/m].", FIELD(contact.stiffness)));
    t.push_back(real("contact", "restitution", "e, grain-grain restitution, in (0, 1] [-].", FIELD(contact.restitution)));
    t.push_back(real("contact", "wall_stiffness", "k_w, bottom-wall stiffness [N/m] (not in the paper).", FIELD(contact.wall_stiffness)));
    t.push_back(real("contact", "wall_restitution", "e_w, grain-wall restitution, in (0, 1] [-].", FIELD(contact.wall_restitution)));
    t.push_back(enumeration<contact::DashpotDirection>("contact", "dashpot_direction",
        "What the dashpot acts on (model.md §2): the full relative velocity, or its normal part only (the bed can then slide).",
        FIELD(contact.dashpot_direction),
        {{"full-velocity", contact::DashpotDirection::FullVelocity}, {"normal-only", contact::DashpotDirection::NormalOnly}}));
    t.push_back(enumeration<contact::DampingScheme>("contact", "damping_scheme",
        "How each pair's damping follows from the restitution (model.md §2).", FIELD(contact.damping_scheme),
        {{"per-pair-restitution", contact::DampingScheme::PerPairRestitution},
         {"mass-proportional", contact::DampingScheme::MassProportional},
         {"constant", contact::DampingScheme::Constant}}));
    t.push_back(real("contact", "constant_damping", "gamma for damping_scheme = \"constant\" [kg/s]; 0 = calibrated for the mean pair.", FIELD(contact.constant_damping)));
    t.push_back(enumeration<contact::AttractiveForce>("contact", "attractive_force",
        "Keep or clip the attractive end-of-contact force (model.md §2).", FIELD(contact.attractive_force),
        {{"kept", contact::AttractiveForce::Kept}, {"clipped", contact::AttractiveForce::Clipped}}));
    t.push_back(enumeration<contact::Calibration>("contact", "calibration",
        "Damping from simulated collisions with the real integrator, or from the continuous closed form.",
        FIELD(contact.calibration),
        {{"numerical", contact::Calibration::Numerical}, {"closed-form", contact::Calibration::ClosedForm}}));
    // [wind]
    t.push_back(real("wind", "shear_velocity", "u*, wind shear velocity [m/s].", FIELD(wind.shear_velocity)));
    t.push_back(real("wind", "von_karman", "kappa, von Karman constant [-].", FIELD(wind.von_karman)));
    t.push_back(real("wind", "roughness_length", "z_0, bed roughness [m] (d/30).", FIELD(wind.roughness_length)));
    t.push_back(real("wind", "grid_spacing", "Cell height of the grid on which tau_p is held constant [m].", FIELD(wind.grid_spacing)));
    t.push_back(enumeration<wind::Coupling>("wind", "coupling",
        "How wind and drag are made consistent each step (model.md §5).", FIELD(wind.coupling),
        {{"root-find", wind::Coupling::RootFind}, {"time-relaxation", wind::Coupling::TimeRelaxation},
         {"explicit", wind::Coupling::Explicit}}));
    t.push_back(enumeration<wind::ImaginaryRoot>("wind", "imaginary_root",
        "Eq. (1) where tau_p > rho_f u*^2 (model.md §5).", FIELD(wind.imaginary_root),
        {{"negative-root", wind::ImaginaryRoot::NegativeRoot}, {"zero", wind::ImaginaryRoot::Zero}}));
    t.push_back(enumeration<wind::DragApplication>("wind", "drag_application",
        "Which grains feel the drag (model.md §5).", FIELD(wind.drag_application),
        {{"above-bed", wind::DragApplication::AboveBed}, {"all-grains", wind::DragApplication::AllGrains}}));
    t.push_back(real("wind", "update_interval", "Recompute the profile this often [s]; 0 = every step.", FIELD(wind.update_interval)));
    t.push_back(real("wind", "relaxation_weight", "w of coupling = \"time-relaxation\" (fluid response time dt/w) [-].", FIELD(wind.relaxation_weight)));
    t.push_back(real("wind", "tolerance", "Root find stops at |R| < tolerance * rho_f u*^2 [-].", FIELD(wind.tolerance)));
    t.push_back(integer("wind", "max_sweeps", "Sweeps per step before the root find reports non-convergence [-].", FIELD(wind.max_sweeps)));
    t.push_back(integer("wind", "instability_steps", "Explicit/time-relaxation: stop after this many steps of growing sign-alternating mismatch [-].", FIELD(wind.instability_steps)));
    t.push_back(real("wind", "instability_threshold", "...while the mismatch exceeds this fraction of rho_f u*^2 [-].", FIELD(wind.instability_threshold)));
    t.push_back(real("wind", "fluid_density", "rho_f, air density [kg/m^3].", FIELD(wind.drag.fluid_density)));
    t.push_back(real("wind", "kinematic_viscosity", "nu, air kinematic viscosity [m^2/s].", FIELD(wind.drag.kinematic_viscosity)));
    // [launch]
    t.push_back(integer("launch", "grains", "Grains launched to start transport [-].", FIELD(launch.grains)));
    t.push_back(real("launch", "min_height_diameters", "Lowest launch height above h [d].", FIELD(launch.min_height_diameters)));
    t.push_back(real("launch", "max_height_diameters", "Highest launch height above h [d].", FIELD(launch.max_height_diameters)));
    t.push_back(real("launch", "velocity_x", "Launch velocity, x [m/s].", FIELD(launch.velocity_x)));
    t.push_back(real("launch", "velocity_z", "Launch velocity, z [m/s].", FIELD(launch.velocity_z)));
    // [bed_preparation]
    t.push_back(real("bed_preparation", "rain_height_diameters", "Top of the region the bed grains are rained from [d].", FIELD(bed_preparation.rain_height_diameters)));
    t.push_back(real("bed_preparation", "settle_kinetic_energy", "Settled when KE / (N m_d g d) is below this [-].", FIELD(bed_preparation.settle_kinetic_energy)));
    t.push_back(real("bed_preparation", "min_settle_time", "Never stop settling before this [s].", FIELD(bed_preparation.min_settle_time)));
    t.push_back(real("bed_preparation", "max_settle_time", "Give up (error) after this [s].", FIELD(bed_preparation.max_settle_time)));
    // [time]
    t.push_back(integer("time", "steps_per_collision", "DEM steps per shortest collision time (>= 10; model.md §3) [-].", FIELD(time.steps_per_collision)));
    t.push_back(real("time", "end_time", "Simulated time of a run [s].", FIELD(time.end_time)));
    t.push_back(real("time", "sample_interval", "Time-series sampling, <= 5 ms, and a last sample at the end [s].", FIELD(time.sample_interval)));
    t.push_back(real("time", "profile_interval", "Vertical-profile sampling, rounded to a whole number of samples [s].", FIELD(time.profile_interval)));
    t.push_back(real("time", "snapshot_interval", "Particle snapshots, rounded to a whole number of samples [s]; 0 = none.", FIELD(time.snapshot_interval)));
    t.push_back(real("time", "checkpoint_interval", "Checkpoints, rounded to a whole number of samples (also written on Ctrl-C / SIGTERM) [s].", FIELD(time.checkpoint_interval)));
    t.push_back(real("time", "bed_height_interval", "How often h is recomputed for the dynamics [s].", FIELD(time.bed_height_interval)));
    // [bed_height]
    t.push_back(enumeration<wind::BedHeightDefinition>("bed_height", "definition",
        "Bed height h for the dynamics (model.md §6); every sample records all of them.", FIELD(bed_height.definition),
        {{"solid-fraction", wind::BedHeightDefinition::SolidFraction}, {"wind", wind::BedHeightDefinition::Wind},
         {"geometric", wind::BedHeightDefinition::Geometric}, {"transport-base", wind::BedHeightDefinition::TransportBase}}));
    t.push_back(real("bed_height", "transport_base_offset_diameters", "definition = \"transport-base\": h is the solid-fraction h plus this [d] (the measured transport base, docs/transport-base.md).", FIELD(bed_height.transport_base_offset_diameters)));
    // [measurement]
    t.push_back(real("measurement", "fast_grain_threshold", "\"Transported\" also means faster than this [m/s] (model.md §8).", FIELD(measurement.fast_grain_threshold)));
    t.push_back(real("measurement", "profile_bin_diameters", "Vertical profile bin height [d].", FIELD(measurement.profile_bin_diameters)));
    t.push_back(real("measurement", "profile_top_diameters", "Profiles cover z = 0 .. this height [d].", FIELD(measurement.profile_top_diameters)));
    t.push_back(real_list("measurement", "wind_probe_diameters", "Heights above h at which u is recorded [d].", FIELD(measurement.wind_probe_diameters)));
    t.push_back(real_list("measurement", "height_offsets_diameters", "Counting family (model.md §8.1): also record M, Q, V, ... for grains above h + each of these [d].", FIELD(measurement.height_offsets_diameters)));
    t.push_back(real_list("measurement", "speed_thresholds", "...and for grains above h faster than each of these [m/s].", FIELD(measurement.speed_thresholds)));
    // [space]
    t.push_back(real("space", "slab_length_diameters", "Saturation in space (model.md §11): streamwise slab length [d], each slab with its own Eq. (1) wind, u* and bed height; must divide geometry.length_x_diameters; 0 = one slab (the homogeneous wind).", FIELD(space.slab_length_diameters)));
    t.push_back(real("space", "shear_velocity_2", "u*_2, the shear velocity over the stretch [stretch_begin_diameters, stretch_end_diameters) of x; wind.shear_velocity blows elsewhere [m/s].", FIELD(space.shear_velocity_2)));
    t.push_back(real("space", "stretch_begin_diameters", "Where the stretch of u*_2 begins, on a slab boundary in [0, L] [d].", FIELD(space.stretch_begin_diameters)));
    t.push_back(real("space", "stretch_end_diameters", "Where it ends, on a slab boundary in [stretch_begin_diameters, L] [d]; equal to the begin: no stretch.", FIELD(space.stretch_end_diameters)));
    return t;
  }();
  return table;
}

#undef FIELD

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j)
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

std::string suggestion(const std::string& path) {
  std::string best;
  std::size_t best_distance = 4;  // suggest only near misses
  for (const auto& k : keys()) {
    const auto dist = edit_distance(path, k.path());
    if (dist < best_distance) best_distance = dist, best = k.path();
  }
  return best.empty() ? "" : fmt::format(" (did you mean '{}'?)", best);
}

}  // namespace

std::vector<ConfigKey> config_keys() {
  std::vector<ConfigKey> out;
  for (const auto& k : keys()) out.push_back({k.path(), k.kind});
  return out;
}

sim::SimulationConfig parse_config(std::string_view toml_text, std::string_view source) {
  return parse_config(toml_text, source, {});
}

sim::SimulationConfig parse_config(std::string_view toml_text, std::string_view source,
                                   const std::vector<std::string>& overrides) {
  toml::table root;
  try {
    root = toml::parse(toml_text, source);
  } catch (const toml::parse_error& e) {
    throw std::invalid_argument(fmt::format("{}:{}:{}: TOML syntax error: {}", source,
                                            e.source().begin.line, e.source().begin.column,
                                            e.description()));
  }
  std::map<std::string, const Key*> by_path;
  for (const auto& k : keys()) by_path[k.path()] = &k;

  SimulationConfig config;
  std::vector<std::string> errors;
  for (const auto& [section_name, section_node] : root) {
    const std::string section(section_name.str());
    const auto* table = section_node.as_table();
    if (!table) {
      errors.push_back(fmt::format("'{}' must be a [section]; keys live in sections such as [wind]"
                                   "{}", section, suggestion(section)));
      continue;
    }
    for (const auto& [name, node] : *table) {
      const std::string path = section + "." + std::string(name.str());
      const auto it = by_path.find(path);
      if (it == by_path.end()) {
        errors.push_back(fmt::format("unknown key '{}'{}", path, suggestion(path)));
        continue;
      }
      if (auto e = it->second->read(node, config); !e.empty()) errors.push_back(std::move(e));
    }
  }
  for (const auto& o : overrides) {
    const auto eq = o.find('=');
    const std::string path = o.substr(0, eq);
    const auto it = by_path.find(path);
    if (eq == std::string::npos || it == by_path.end()) {
      errors.push_back(eq == std::string::npos
                           ? fmt::format("override '{}' must have the form key=value", o)
                           : fmt::format("unknown key '{}' in override{}", path, suggestion(path)));
      continue;
    }
    const std::string text = o.substr(eq + 1);
    try {
      const toml::table value = toml::parse("v = " + text);
      if (auto e = it->second->read(*value.get("v"), config); !e.empty()) errors.push_back(std::move(e));
    } catch (const toml::parse_error& e) {
      // What people type: --set contact.dashpot_direction=normal-only. For a string key a
      // value that is not TOML is the string itself (the key's reader still checks it).
      if (it->second->kind == KeyKind::String) {
        if (auto err = it->second->read(toml::value<std::string>(text), config); !err.empty())
          errors.push_back(std::move(err));
      } else {
        errors.push_back(fmt::format("override '{}': '{}' is not a value for {} ({}); it takes {}", o, text,
                                     path, e.description(), kind_text(it->second->kind)));
      }
    }
  }
  // Range checks too, even after type errors: keys that failed to parse keep their defaults,
  // so what validate() reports is about the keys that did parse, and every problem shows at once.
  const auto problems = sim::validate(config);
  errors.insert(errors.end(), problems.begin(), problems.end());
  if (!errors.empty()) {
    std::string message = fmt::format("{}: invalid configuration ({} problem{}):", source, errors.size(),
                                      errors.size() == 1 ? "" : "s");
    for (const auto& e : errors) message += "\n  - " + e;
    throw std::invalid_argument(message);
  }
  return config;
}

sim::SimulationConfig load_config(const std::filesystem::path& path) { return load_config(path, {}); }

sim::SimulationConfig load_config(const std::filesystem::path& path, const std::vector<std::string>& overrides) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument(fmt::format("{}: cannot open the configuration file", path.string()));
  std::stringstream buffer;
  buffer << in.rdbuf();
  return parse_config(buffer.str(), path.string(), overrides);
}

sim::SimulationConfig config_from(const std::string& path, const std::vector<std::string>& overrides) {
  return path.empty() ? parse_config("", "defaults", overrides) : load_config(path, overrides);
}

std::string to_toml(const sim::SimulationConfig& config, bool with_comments) {
  std::string out;
  if (with_comments)
    out += "# saltation configuration. Every key is optional; the defaults are the paper's\n"
           "# Earth case (Pähtz et al., GRL 2015; see model.md). Units are SI.\n";
  std::string section;
  for (const auto& k : keys()) {
    if (k.section != section) {
      section = k.section;
      out += fmt::format("{}[{}]\n", out.empty() ? "" : "\n", section);
    }
    if (with_comments) {
      out += "# " + k.doc;
      if (const auto* r = sim::range_of(k.path())) out += fmt::format(" Allowed: {}.", r->text());
      out += "\n";
    }
    out += fmt::format("{} = {}\n", k.name, k.write(config));
  }
  return out;
}

}  // namespace saltation::app
