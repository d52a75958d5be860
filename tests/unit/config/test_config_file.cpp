#include <gtest/gtest.h>

#include <map>
#include <sstream>

#include "config_file.hpp"
#include "sim/results_folder.hpp"

using saltation::app::parse_config;
using saltation::app::to_toml;

namespace {
std::string error_of(const std::string& text, const std::vector<std::string>& overrides = {}) {
  try {
    (void)parse_config(text, "test.toml", overrides);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(ConfigFile, DefaultsRoundTripThroughTheirOwnText) {
  // The text recorded in every output must parse back to the same configuration.
  const auto defaults = parse_config("", "empty");
  const std::string text = to_toml(defaults, true);
  EXPECT_EQ(to_toml(parse_config(text, "defaults"), false), to_toml(defaults, false));
  EXPECT_NE(text.find("shear_velocity = 1.2"), std::string::npos);
  EXPECT_NE(text.find("stiffness = 1.0"), std::string::npos);
}

TEST(ConfigFile, ValuesAndOverridesAreRead) {
  const auto c = parse_config("[wind]\nshear_velocity = 0.8\ncoupling = \"time-relaxation\"\nrelaxation_weight = 1e-3\n", "t",
                              {"run.seed=7", "contact.dashpot_direction=\"normal-only\""});
  EXPECT_EQ(c.wind.shear_velocity, 0.8);
  EXPECT_EQ(c.wind.coupling, saltation::wind::Coupling::TimeRelaxation);
  EXPECT_EQ(c.run.seed, 7u);
  EXPECT_EQ(c.contact.dashpot_direction, saltation::contact::DashpotDirection::NormalOnly);
}

TEST(ConfigFile, EveryProblemIsListedAtOnceNamingTheKey) {
  const std::string e = error_of(
      "[wind]\nshear_velocty = 0.8\ncoupling = \"fast\"\n[contact]\nrestitution = 1.5\n"
      "stiffness = \"soft\"\n[time]\nsteps_per_collision = 5\n");
  EXPECT_NE(e.find("5 problems"), std::string::npos) << e;
  EXPECT_NE(e.find("did you mean 'wind.shear_velocity'"), std::string::npos) << e;
  EXPECT_NE(e.find("wind.coupling = \"fast\""), std::string::npos) << e;
  EXPECT_NE(e.find("contact.stiffness"), std::string::npos) << e;
  EXPECT_NE(e.find("restitution"), std::string::npos) << e;
  EXPECT_NE(e.find("time.steps_per_collision = 5"), std::string::npos) << e;
}

TEST(ConfigFile, SyntaxErrorsAndBadOverridesAreReported) {
  EXPECT_NE(error_of("[wind\nshear_velocity = 1").find("TOML syntax error"), std::string::npos);
  EXPECT_NE(error_of("", {"wind.shear_velocity"}).find("key=value"), std::string::npos);
  EXPECT_NE(error_of("", {"wind.nothing=1"}).find("unknown key 'wind.nothing'"), std::string::npos);
  EXPECT_NE(error_of("", {"run.seed=-3"}).find("must not be negative"), std::string::npos);
}

namespace {
// Every key of the configuration at a value other than its default (and valid together),
// so that a key that is ignored, read into the wrong field or not written back shows.
constexpr const char* kEveryKeyChanged = R"(
[run]
seed = 11
sample = 3
bottom_layer = "fixed"
fixed_layer_height_diameters = 1.5
[grains]
mean_diameter = 250e-6
relative_std = 0.05
truncation_sigmas = 2.5
distribution = "uniform"
density = 2500.0
gravity = 9.7
[geometry]
preset = "custom"
length_x_diameters = 40.0
height_diameters = 300.0
length_y_diameters = 6.0
bed_grains = 1000
[contact]
stiffness = 2.0
restitution = 0.7
wall_stiffness = 1.5
wall_restitution = 0.6
dashpot_direction = "normal-only"
damping_scheme = "constant"
constant_damping = 2e-5
attractive_force = "clipped"
calibration = "closed-form"
[wind]
shear_velocity = 0.9
von_karman = 0.41
roughness_length = 8e-6
grid_spacing = 4e-5
coupling = "explicit"
imaginary_root = "zero"
drag_application = "all-grains"
update_interval = 0.002
relaxation_weight = 0.05
tolerance = 1e-7
max_sweeps = 80
instability_steps = 7
instability_threshold = 0.02
fluid_density = 1.2
kinematic_viscosity = 1.6e-5
[launch]
grains = 5
min_height_diameters = 15.0
max_height_diameters = 30.0
velocity_x = 0.5
velocity_z = 1.5
[bed_preparation]
rain_height_diameters = 70.0
settle_kinetic_energy = 1e-5
min_settle_time = 0.1
max_settle_time = 2.0
[time]
steps_per_collision = 40
end_time = 1.5
sample_interval = 0.004
profile_interval = 0.04
snapshot_interval = 0.1
checkpoint_interval = 0.2
bed_height_interval = 0.002
[bed_height]
definition = "geometric"
transport_base_offset_diameters = 1.5
[measurement]
fast_grain_threshold = 0.2
profile_bin_diameters = 0.25
profile_top_diameters = 150.0
wind_probe_diameters = [2.0, 8.0]
height_offsets_diameters = [0.0, 1.0, 3.0]
speed_thresholds = [0.2]
[space]
slab_length_diameters = 40.0
shear_velocity_2 = 1.5
stretch_begin_diameters = 40.0
stretch_end_diameters = 40.0
)";

// "section.key" -> "value" of every assignment line of a TOML text written by to_toml.
std::map<std::string, std::string> assignments(const std::string& text) {
  std::map<std::string, std::string> out;
  std::istringstream in(text);
  std::string line, section;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (line[0] == '[') {
      section = line.substr(1, line.find(']') - 1);
      continue;
    }
    const auto eq = line.find(" = ");
    if (eq != std::string::npos) out[section + "." + line.substr(0, eq)] = line.substr(eq + 3);
  }
  return out;
}
}  // namespace

TEST(ConfigFile, EveryKeySetToANonDefaultValueIsReadBack) {
  using namespace saltation;
  const auto c = parse_config(kEveryKeyChanged, "every-key");
  EXPECT_EQ(c.run.seed, 11u);
  EXPECT_EQ(c.run.sample, 3u);
  EXPECT_EQ(c.run.bottom_layer, sim::BottomLayer::Fixed);
  EXPECT_EQ(c.run.fixed_layer_height_diameters, 1.5);
  EXPECT_EQ(c.grains.sizes.mean_diameter, 250e-6);
  EXPECT_EQ(c.grains.sizes.relative_std, 0.05);
  EXPECT_EQ(c.grains.sizes.truncation_sigmas, 2.5);
  EXPECT_EQ(c.grains.sizes.distribution, core::SizeDistribution::uniform);
  EXPECT_EQ(c.grains.density, 2500.0);
  EXPECT_EQ(c.grains.gravity, 9.7);
  EXPECT_EQ(c.geometry.preset, sim::GeometryPreset::Custom);
  EXPECT_EQ(c.geometry.length_x_diameters, 40.0);
  EXPECT_EQ(c.geometry.height_diameters, 300.0);
  EXPECT_EQ(c.geometry.length_y_diameters, 6.0);
  EXPECT_EQ(c.geometry.bed_grains, 1000);
  EXPECT_EQ(c.contact.stiffness, 2.0);
  EXPECT_EQ(c.contact.restitution, 0.7);
  EXPECT_EQ(c.contact.wall_stiffness, 1.5);
  EXPECT_EQ(c.contact.wall_restitution, 0.6);
  EXPECT_EQ(c.contact.dashpot_direction, contact::DashpotDirection::NormalOnly);
  EXPECT_EQ(c.contact.damping_scheme, contact::DampingScheme::Constant);
  EXPECT_EQ(c.contact.constant_damping, 2e-5);
  EXPECT_EQ(c.contact.attractive_force, contact::AttractiveForce::Clipped);
  EXPECT_EQ(c.contact.calibration, contact::Calibration::ClosedForm);
  EXPECT_EQ(c.wind.shear_velocity, 0.9);
  EXPECT_EQ(c.wind.von_karman, 0.41);
  EXPECT_EQ(c.wind.roughness_length, 8e-6);
  EXPECT_EQ(c.wind.grid_spacing, 4e-5);
  EXPECT_EQ(c.wind.coupling, wind::Coupling::Explicit);
  EXPECT_EQ(c.wind.imaginary_root, wind::ImaginaryRoot::Zero);
  EXPECT_EQ(c.wind.drag_application, wind::DragApplication::AllGrains);
  EXPECT_EQ(c.wind.update_interval, 0.002);
  EXPECT_EQ(c.wind.relaxation_weight, 0.05);
  EXPECT_EQ(c.wind.tolerance, 1e-7);
  EXPECT_EQ(c.wind.max_sweeps, 80);
  EXPECT_EQ(c.wind.instability_steps, 7);
  EXPECT_EQ(c.wind.instability_threshold, 0.02);
  EXPECT_EQ(c.wind.drag.fluid_density, 1.2);
  EXPECT_EQ(c.wind.drag.kinematic_viscosity, 1.6e-5);
  EXPECT_EQ(c.launch.grains, 5);
  EXPECT_EQ(c.launch.min_height_diameters, 15.0);
  EXPECT_EQ(c.launch.max_height_diameters, 30.0);
  EXPECT_EQ(c.launch.velocity_x, 0.5);
  EXPECT_EQ(c.launch.velocity_z, 1.5);
  EXPECT_EQ(c.bed_preparation.rain_height_diameters, 70.0);
  EXPECT_EQ(c.bed_preparation.settle_kinetic_energy, 1e-5);
  EXPECT_EQ(c.bed_preparation.min_settle_time, 0.1);
  EXPECT_EQ(c.bed_preparation.max_settle_time, 2.0);
  EXPECT_EQ(c.time.steps_per_collision, 40);
  EXPECT_EQ(c.time.end_time, 1.5);
  EXPECT_EQ(c.time.sample_interval, 0.004);
  EXPECT_EQ(c.time.profile_interval, 0.04);
  EXPECT_EQ(c.time.snapshot_interval, 0.1);
  EXPECT_EQ(c.time.checkpoint_interval, 0.2);
  EXPECT_EQ(c.time.bed_height_interval, 0.002);
  // One slab of the whole 40 d box and an empty stretch: the geometric h above has no
  // per-slab form, so several slabs would be refused with it.
  EXPECT_EQ(c.space.slab_length_diameters, 40.0);
  EXPECT_EQ(c.space.shear_velocity_2, 1.5);
  EXPECT_EQ(c.space.stretch_begin_diameters, 40.0);
  EXPECT_EQ(c.space.stretch_end_diameters, 40.0);
  EXPECT_EQ(c.bed_height.definition, wind::BedHeightDefinition::Geometric);
  EXPECT_EQ(c.measurement.fast_grain_threshold, 0.2);
  EXPECT_EQ(c.measurement.profile_bin_diameters, 0.25);
  EXPECT_EQ(c.measurement.profile_top_diameters, 150.0);
  EXPECT_EQ(c.measurement.wind_probe_diameters, (std::vector<double>{2.0, 8.0}));

  // The text written for it reads back to the same configuration, and shows every key
  // (including any added after this test was written) at a value other than the default's.
  const std::string text = to_toml(c, true);
  EXPECT_EQ(to_toml(parse_config(text, "written"), false), to_toml(c, false));
  const auto written = assignments(to_toml(c, false));
  const auto defaults = assignments(to_toml(parse_config("", "empty"), false));
  EXPECT_EQ(written.size(), defaults.size());
  // The text above sets every key the program knows (a new key must be added to it).
  EXPECT_EQ(assignments(kEveryKeyChanged).size(), defaults.size());
  for (const auto& [key, value] : defaults) {
    ASSERT_TRUE(written.count(key)) << key;
    EXPECT_NE(written.at(key), value) << key << " is written at its default value";
  }
}

// The configuration every output records is read back key by key by the library (the
// results-folder checks of lib/sim and lib/reproduction).
TEST(ConfigFile, TomlKeyValuesReadsWhatToTomlWrites) {
  using namespace saltation;
  const auto kv = sim::toml_key_values(app::to_toml(sim::SimulationConfig{}, true));
  EXPECT_EQ(kv.at("wind.shear_velocity"), "1.2");
  EXPECT_EQ(kv.at("contact.dashpot_direction"), "\"full-velocity\"");
  EXPECT_EQ(kv.size(), app::config_keys().size());
}
