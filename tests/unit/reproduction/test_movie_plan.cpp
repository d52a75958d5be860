#include <gtest/gtest.h>

#include <filesystem>

#include "ensemble/sweep.hpp"
#include "reproduction/movie_plan.hpp"

using namespace saltation;

// The movie's snapshots go to sample 0 at u* = 0.8 m/s only (issue 16), and change nothing
// else about the jobs: the same streams, files and configurations as without them.
TEST(MoviePlan, OnlySampleZeroAtTheMovieShearVelocityTakesSnapshots) {
  ensemble::SweepPlan plan;
  plan.samples = 3;
  plan.folder = std::filesystem::temp_directory_path() / "movie_plan";
  for (std::size_t i = 0; i < 3; ++i) {
    sim::SimulationConfig c;
    c.wind.shear_velocity = std::vector<double>{0.6, 0.8, 1.2}[i];
    plan.points.push_back({ensemble::shear_label(c.wind.shear_velocity), c, i, {}});
  }
  const auto provenance = [](const sim::SimulationConfig&) { return sim::Provenance{}; };
  const auto before = ensemble::sweep_jobs(plan, provenance);
  reproduction::add_movie_snapshots(plan);
  const auto after = ensemble::sweep_jobs(plan, provenance);
  ASSERT_EQ(after.size(), 9u);
  std::size_t with_snapshots = 0;
  for (std::size_t j = 0; j < after.size(); ++j) {
    EXPECT_EQ(after[j].output, before[j].output);
    EXPECT_EQ(after[j].config.run.sample, before[j].config.run.sample);
    if (after[j].config.time.snapshot_interval > 0.0) {
      ++with_snapshots;
      EXPECT_EQ(after[j].config.wind.shear_velocity, reproduction::kMovieShearVelocity);
      EXPECT_EQ(after[j].config.run.sample, 1 * ensemble::kSamplesPerShearVelocityStride + 0);
      EXPECT_EQ(after[j].config.time.snapshot_interval, reproduction::kMovieFrameInterval);
      EXPECT_EQ(after[j].output.filename(), "sample_00.h5");
    }
  }
  EXPECT_EQ(with_snapshots, 1u);
}
