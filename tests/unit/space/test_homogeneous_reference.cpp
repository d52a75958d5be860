// The homogeneous reference of a space experiment (lib/space/homogeneous_reference.hpp): what
// it reads from a reproduction's fits.json, and that another model is refused, naming the key.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <stdexcept>
#include <string>

#include "space/homogeneous_reference.hpp"
#include "temp_dir.hpp"

namespace saltation::space {
namespace {

// Two sections of a recorded configuration: the model keys and the keys a long box changes.
std::string config(const std::string& restitution = "0.65", const std::string& length = "50.0") {
  return "[contact]\nrestitution = " + restitution + "\nstiffness = 1.0\n\n[geometry]\nlength_x_diameters = " + length +
         "\n\n[launch]\ngrains = 10\n\n[time]\nend_time = 3.0\n\n[wind]\nshear_velocity = 1.2\n";
}

nlohmann::json point(double u, double qs) {
  return {{"shear_velocity", u},
          {"Q_s", {{"value", qs}, {"se", 0.001}, {"ci_low", qs - 0.002}, {"ci_high", qs + 0.002}}},
          {"saturation_fit", {{"L_s", {{"value", 0.044}}}, {"status", "converged"}}}};
}

nlohmann::json step_point(double from, double u, double qs) {
  nlohmann::json p = point(u, qs);
  p["from_shear_velocity"] = from;
  p["saturation_fit"]["L_s"]["value"] = 0.072;
  return p;
}

void write_fits(const std::filesystem::path& folder, const std::string& config_text) {
  const nlohmann::json fits{
      {"config", config_text},
      {"tables",
       {{{"selection", "transport_base"}, {"points", {point(1.0, 0.0864), point(1.2, 0.1619)}}},
        {{"selection", "solid_fraction"},
         {"points", {point(1.0, 0.0883), point(1.2, 0.1655)}},
         {"step_response", {step_point(1.0, 1.2, 0.1651)}}}}}};
  std::ofstream(folder / "fits.json") << fits.dump();
}

TEST(HomogeneousReference, ReadsTheSelectionsQsAndTimeFitAtEachShearVelocity) {
  const io::testing::TempDir dir;
  write_fits(dir.path(), config());
  // The space run's configuration differs only where a long box differs by construction.
  const auto r = read_homogeneous_reference(dir.path(), "", config("0.65", "4000.0") + "\n[space]\nslab_length_diameters = 50.0\n");
  EXPECT_EQ(r.table, "solid_fraction");
  ASSERT_NE(r.at(1.2), nullptr);
  EXPECT_DOUBLE_EQ(r.at(1.2)->saturated_flux.value, 0.1655);
  EXPECT_DOUBLE_EQ(r.at(1.2)->saturated_flux.lower, 0.1635);
  EXPECT_DOUBLE_EQ(r.at(1.0)->saturated_flux.upper, 0.0903);
  EXPECT_DOUBLE_EQ(r.at(1.2)->saturation_fit["L_s"]["value"].get<double>(), 0.044);
  EXPECT_EQ(r.at(1.3), nullptr);
  // The step responses, by where they start and where they go.
  ASSERT_NE(r.step(1.0, 1.2), nullptr);
  EXPECT_DOUBLE_EQ(r.step(1.0, 1.2)->saturation_fit["L_s"]["value"].get<double>(), 0.072);
  EXPECT_EQ(r.step(0.8, 1.2), nullptr);
  EXPECT_TRUE(std::isnan(r.at(1.2)->from_shear_velocity));
  EXPECT_TRUE(read_homogeneous_reference(dir.path(), "transport_base", config()).steps.empty());
  EXPECT_DOUBLE_EQ(read_homogeneous_reference(dir.path(), "transport_base", config()).at(1.0)->saturated_flux.value, 0.0864);
}

TEST(HomogeneousReference, TheKeysALongBoxChangesAreTheOnlyOnesNotCompared) {
  for (const char* k : {"geometry.length_x_diameters", "geometry.bed_grains", "launch.grains", "time.end_time",
                        "wind.shear_velocity", "space.shear_velocity_2", "measurement.speed_thresholds"})
    EXPECT_TRUE(differs_by_construction(k)) << k;
  for (const char* k : {"contact.restitution", "wind.roughness_length", "grains.relative_std", "bed_height.definition",
                        "time.steps_per_collision", "launch.velocity_x", "bed_preparation.rain_height_diameters"})
    EXPECT_FALSE(differs_by_construction(k)) << k;
}

TEST(HomogeneousReference, AnotherModelOrAMissingTableOrFileIsRefusedNamingIt) {
  const io::testing::TempDir dir;
  write_fits(dir.path(), config("0.8"));
  try {
    (void)read_homogeneous_reference(dir.path(), "", config());
    FAIL() << "another model was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("contact.restitution = 0.8 (this run: 0.65)"), std::string::npos) << e.what();
  }
  try {
    (void)read_homogeneous_reference(dir.path(), "above_7d", config("0.8"));
    FAIL() << "a missing table was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("no table of the selection \"above_7d\" (it has: transport_base, solid_fraction)"),
              std::string::npos) << e.what();
  }
  EXPECT_THROW((void)read_homogeneous_reference(dir.path() / "nowhere", "", config()), std::runtime_error);
}

}  // namespace
}  // namespace saltation::space
