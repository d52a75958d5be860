// What `saltation bench` reports: copies of one state run on concurrent threads end on the
// same bits as the lone run, and every rate is particle-steps over the time they took.
#include <gtest/gtest.h>

#include <algorithm>

#include "bench_saturated.hpp"
#include "bench_state.hpp"

using namespace saltation;

namespace {

constexpr std::uint64_t kSteps = 40;

TEST(GranularBench, ConcurrentCopiesEndOnTheLoneRunsBitsAndRatesCountParticleSteps) {
  bench::GranularSpec spec;
  spec.grains = 500;        // about a layer and a half in the bench's box: the grains touch
  spec.settle_time = 0.05;  // [s] still raining: contacts, the wall and rebuilds all act
  spec.launch = 20;
  const bench::BenchSetup setup = bench::make_granular_setup(spec);
  const bench::GranularBench ran = bench::run_granular_bench(setup, kSteps, 3);
  ASSERT_EQ(ran.copies.size(), 3u);
  EXPECT_TRUE(ran.copies_identical());
  for (const auto& copy : ran.copies) EXPECT_EQ(copy.kinetic_energy, ran.one.kinetic_energy);
  EXPECT_EQ(ran.grains, setup.state.size());
  const double particle_steps = static_cast<double>(ran.grains * kSteps);
  EXPECT_DOUBLE_EQ(ran.one_thread_rate(), particle_steps / ran.one.seconds);
  EXPECT_DOUBLE_EQ(ran.one_thread_cpu_rate(), particle_steps / ran.one.cpu_seconds);
  double slowest = 0.0;
  for (const auto& copy : ran.copies) slowest = std::max(slowest, copy.seconds);
  EXPECT_DOUBLE_EQ(ran.all_cores_rate(), 3.0 * particle_steps / slowest);
  EXPECT_DOUBLE_EQ(ran.contacts_per_step(), static_cast<double>(ran.one.stats.contacts) / kSteps);
  EXPECT_GT(ran.contacts_per_step(), 0.0);
  EXPECT_GT(ran.one.rebuilds, 0u);
  EXPECT_DOUBLE_EQ(ran.wall_contacts_per_step(), static_cast<double>(ran.one.stats.wall_contacts) / kSteps);
}

TEST(SaturatedRun, RatesAreGrainsTimesStepsPerSecond) {
  bench::SaturatedRun r;
  r.grains = 1410;
  r.steps = 2000;
  r.seconds = 0.5;
  r.cpu_seconds = 0.25;
  EXPECT_DOUBLE_EQ(r.particle_steps_per_second(), 1410.0 * 2000.0 / 0.5);
  EXPECT_DOUBLE_EQ(r.particle_steps_per_cpu_second(), 1410.0 * 2000.0 / 0.25);
}

}  // namespace
