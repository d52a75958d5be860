// Slow: the root find over 0.5 s of a saltating cloud at u* = 1.2 m/s (the issue's "every
// step of a 0.5 s run", emulated without contacts until lib/sim exists).
#include <gtest/gtest.h>

#include "cloud_run.hpp"

using namespace saltation::wind;

TEST(CouplingLong, RootFindConvergesAtEveryStepOfHalfASecond) {
  const double dt = 2e-5;  // [s]: 25000 steps
  for (int extra : {0, 190}) {
    const auto stats = test::run_cloud(WindParams{}, 10, extra, dt, 25000, 31);
    EXPECT_EQ(stats.unconverged_steps, 0) << extra;
    std::printf("0.5 s, %d aloft: %.2f sweeps/step (max %d), max tau_b %.4f rho u*^2, %zu imaginary cells\n",
                10 + extra, double(stats.total_sweeps) / stats.steps, stats.max_sweeps,
                stats.max_bed_stress_ratio, stats.imaginary_cells);
  }
}
