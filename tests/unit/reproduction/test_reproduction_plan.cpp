// What `saltation reproduce` runs (reproduction_plan): the presets, the descent planned from
// the sweep's samples with and without the command line's overrides, and which points the
// threshold report gets.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "reproduction/reproduction_plan.hpp"

using namespace saltation;

namespace {
ensemble::SweepPlan sweep_at(const std::vector<double>& shear, const std::filesystem::path& folder) {
  ensemble::SweepPlan s;
  s.folder = folder;
  s.samples = 4;
  for (std::size_t i = 0; i < shear.size(); ++i) {
    sim::SimulationConfig c;
    c.wind.shear_velocity = shear[i];
    s.points.push_back({ensemble::shear_label(shear[i]), c, i, {}});
  }
  return s;
}

bool mentions(const std::function<void()>& f, const std::string& text) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return std::string(e.what()).find(text) != std::string::npos;
  }
  return false;
}
}  // namespace

TEST(Preset, FullIsThePapersSweepAndItsDescentStartsInside) {
  const auto full = reproduction::preset_named("full");
  EXPECT_EQ(full.samples, 15);
  EXPECT_EQ(full.end_time, 3.0);
  ASSERT_EQ(full.shear_velocities.size(), 14u);
  EXPECT_EQ(full.shear_velocities.front(), 0.2);
  EXPECT_EQ(full.shear_velocities.back(), 1.8);
  for (const auto& p : {full, reproduction::preset_named("quick")}) {
    EXPECT_TRUE(std::is_sorted(p.shear_velocities.begin(), p.shear_velocities.end()));
    EXPECT_NE(std::find(p.shear_velocities.begin(), p.shear_velocities.end(), p.descent_start), p.shear_velocities.end());
    ASSERT_FALSE(p.descent_steps.empty());
    EXPECT_LT(p.descent_steps.front(), p.descent_start);
    EXPECT_TRUE(std::is_sorted(p.descent_steps.rbegin(), p.descent_steps.rend()));
    EXPECT_LE(p.descent_samples, p.samples);
  }
  EXPECT_TRUE(mentions([] { (void)reproduction::preset_named("paper"); }, "choose 'full' or 'quick'"));
}

TEST(DescentPlan, StartsFromTheSweepsSamplesAtTheStartAndTakesTheOverrides) {
  const auto preset = reproduction::preset_named("full");
  const auto sweep = sweep_at({0.3, 0.5, 1.0}, "out");
  sim::SimulationConfig base;
  const auto d = reproduction::descent_plan(sweep, base, preset, {}, 7);
  ASSERT_TRUE(d);
  EXPECT_EQ(d->stream_block, 7u);
  ASSERT_EQ(d->start_files.size(), 4u);  // all the sweep has, fewer than the preset's 15
  EXPECT_EQ(d->start_files[1], ensemble::sample_files(sweep, sweep.points[1])[1]);
  ASSERT_EQ(d->steps.size(), preset.descent_steps.size());
  EXPECT_EQ(d->steps[0].wind.shear_velocity, 0.45);
  EXPECT_EQ(d->steps[0].time.end_time, preset.descent_step_time);

  const auto o = reproduction::descent_plan(sweep, base, preset, {{0.4, 0.2}, 0.3, 2}, 7);
  ASSERT_TRUE(o);
  EXPECT_EQ(o->start_files.size(), 2u);
  ASSERT_EQ(o->steps.size(), 2u);
  EXPECT_EQ(o->steps[1].wind.shear_velocity, 0.2);
  EXPECT_EQ(o->steps[1].time.end_time, 0.3);
}

TEST(DescentPlan, WithoutItsStartUStarItIsSkippedOrRefusedWithTheReason) {
  const auto preset = reproduction::preset_named("full");
  const auto sweep = sweep_at({1.0, 1.2}, "out");
  sim::SimulationConfig base;
  EXPECT_FALSE(reproduction::descent_plan(sweep, base, preset, {}, 3));
  EXPECT_TRUE(mentions([&] { (void)reproduction::descent_plan(sweep, base, preset, {{0.4}, 0.0, 0}, 3); },
                       "add it to --shear-velocities"));
  const auto with_start = sweep_at({0.5, 1.0}, "out");
  EXPECT_TRUE(mentions([&] { (void)reproduction::descent_plan(with_start, base, preset, {{0.3, 0.4}, 0.0, 0}, 3); },
                       "--descent-steps"));
}

TEST(ThresholdPoints, OnlyPointsWithEverySampleOnDiskWithAbsolutePaths) {
  const auto dir = std::filesystem::temp_directory_path() / "saltation_test_threshold_points";
  std::filesystem::remove_all(dir);
  const auto sweep = sweep_at({0.3, 0.5}, dir);
  for (const auto& f : ensemble::sample_files(sweep, sweep.points[1])) {
    std::filesystem::create_directories(f.parent_path());
    std::ofstream(f) << "x";
  }
  std::filesystem::create_directories(ensemble::sample_files(sweep, sweep.points[0])[0].parent_path());
  std::ofstream(ensemble::sample_files(sweep, sweep.points[0])[0]) << "x";  // 1 of 4: not a point yet
  const auto points = reproduction::threshold_points(sweep);
  ASSERT_EQ(points.size(), 1u);
  EXPECT_EQ(points[0].label, "ustar_0.50");
  EXPECT_EQ(points[0].shear_velocity, 0.5);
  ASSERT_EQ(points[0].sample_files.size(), 4u);
  EXPECT_TRUE(points[0].sample_files[0].is_absolute());
  std::filesystem::remove_all(dir);
}
