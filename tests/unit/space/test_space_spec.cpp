// What `saltation space` runs (lib/space/space_spec.hpp): the long box's configurations, the
// checks naming the flag, and the folder record's identity.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "space/space_spec.hpp"

namespace saltation::space {
namespace {

bool mentions(const std::vector<std::string>& problems, const std::string& what) {
  return std::any_of(problems.begin(), problems.end(), [&](const std::string& p) { return p.find(what) != std::string::npos; });
}

TEST(SpaceSpec, TheLongBoxKeepsTheBedsDepthAndPutsUStar2OnItsSecondHalf) {
  const sim::SimulationConfig base;  // 50 d, 1400 bed grains, 10 launched
  SpaceSpec s;
  s.box_length_diameters = 400;
  s.slab_length_diameters = 25;
  const sim::SimulationConfig c = step_config(s, base, {1.6, 1.8});
  EXPECT_EQ(c.geometry.preset, sim::GeometryPreset::Custom);
  EXPECT_EQ(c.geometry.length_x_diameters, 400.0);
  EXPECT_EQ(c.geometry.bed_grains, 1400 * 8);
  EXPECT_EQ(c.launch.grains, 10 * 8);
  EXPECT_EQ(c.wind.shear_velocity, 1.6);
  EXPECT_EQ(c.space.slab_length_diameters, 25.0);
  const auto u = c.space.slab_shear_velocities(c.wind.shear_velocity, 400);
  ASSERT_EQ(u.size(), 16u);
  EXPECT_TRUE(std::all_of(u.begin(), u.begin() + 8, [](double v) { return v == 1.6; }));
  EXPECT_TRUE(std::all_of(u.begin() + 8, u.end(), [](double v) { return v == 1.8; }));
  EXPECT_EQ(c.time.end_time, s.end_time);
  EXPECT_TRUE(validate(s, base).empty()) << validate(s, base).front();
  // The bed is the same for every pair: no slabs, no step.
  EXPECT_EQ(bed_config(s, base).space.slab_length_diameters, 0.0);
}

TEST(SpaceSpec, BadOptionsAreRefusedNamingTheFlag) {
  const sim::SimulationConfig base;
  SpaceSpec s;
  s.slab_length_diameters = 30;  // does not divide L/2 = 1000 d
  EXPECT_TRUE(mentions(validate(s, base), "--slab-length 30"));
  s = SpaceSpec{};
  s.box_length_diameters = 60;  // shorter than twice the base box
  EXPECT_TRUE(mentions(validate(s, base), "--box-length 60"));
  s = SpaceSpec{};
  s.steps = {{1.0, 1.2}, {1.0, 1.2}};
  EXPECT_TRUE(mentions(validate(s, base), "given twice"));
  s = SpaceSpec{};
  s.steps = {{1.0, 0.0}};
  EXPECT_TRUE(mentions(validate(s, base), "--step 1:0"));
  s = SpaceSpec{};
  s.window_begin = 2.0;  // after the end
  EXPECT_TRUE(mentions(validate(s, base), "--window-begin 2"));
  s = SpaceSpec{};
  s.samples = 1;  // nothing to resample
  EXPECT_TRUE(mentions(validate(s, base), "--samples 1"));
}

TEST(SpaceSpec, KeysTheCommandSetsMustNotComeFromTheBase) {
  SpaceSpec s;
  sim::SimulationConfig base;
  base.time.end_time = 2.0;
  EXPECT_TRUE(mentions(validate(s, base), "time.end_time, which --end-time sets"));
  base = sim::SimulationConfig{};
  base.wind.shear_velocity = 0.9;
  EXPECT_TRUE(mentions(validate(s, base), "wind.shear_velocity, which --step sets"));
  base = sim::SimulationConfig{};
  base.space.slab_length_diameters = 25;
  EXPECT_TRUE(mentions(validate(s, base), "--slab-length"));
}

TEST(SpaceSpec, TheRecordHoldsTheIdentityAndAnotherOneConflicts) {
  SpaceSpec s;
  s.steps = {{1.0, 1.2}, {1.6, 1.8}};
  const std::string toml = "[wind]\nshear_velocity = 1.0\n[time]\nend_time = 1.5\n";
  const sim::ResultsIdentity id = space_identity(s, toml);
  EXPECT_EQ(id.shear_velocities, (std::vector<double>{1.0, 1.2, 1.6, 1.8}));
  EXPECT_FALSE(id.config.count("wind.shear_velocity")) << "the pairs' values are compared as the sweep's u*";
  const sim::ResultsIdentity back = identity_in(space_record(s, id), "space-record.json");
  EXPECT_EQ(sim::results_conflict(back, id), "");
  SpaceSpec more = s;
  more.samples = 6;
  const std::string conflict = sim::results_conflict(back, space_identity(more, toml));
  EXPECT_NE(conflict.find("samples"), std::string::npos) << conflict;
  EXPECT_THROW((void)identity_in(nlohmann::json{{"format_version", 99}}, "x.json"), std::runtime_error);
}

TEST(SpaceSpec, EachPairIsASweepPointWithItsOwnStreams) {
  SpaceSpec s;
  s.steps = {{1.0, 1.2}, {1.6, 1.8}};
  const auto plan = space_plan(s, sim::SimulationConfig{}, "folder");
  ASSERT_EQ(plan.points.size(), 2u);
  EXPECT_EQ(plan.points[1].label, "step_1.60_1.80");
  EXPECT_EQ(plan.points[1].shear_index, 1u);
  EXPECT_EQ(plan.samples, s.samples);
  EXPECT_EQ(plan.points[1].config.space.shear_velocity_2, 1.8);
}

}  // namespace
}  // namespace saltation::space
