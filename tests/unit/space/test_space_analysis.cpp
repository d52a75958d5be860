// The slab sums of one pair's samples (lib/space/space_analysis.hpp).
#include <gtest/gtest.h>

#include "space/space_analysis.hpp"

namespace saltation::space {
namespace {

SlabRecord record(double offset, double erosion_per_second) {
  SlabRecord r;
  r.x = {0.5, 1.5, 2.5};
  r.slab_length = 1.0;
  for (int k = 0; k <= 10; ++k) {
    const double t = 0.1 * k;
    r.times.push_back(t);
    r.flux.push_back({offset + 1.0, offset + 2.0, offset + 3.0});
    r.mass.push_back({1.0, 1.0, 2.0});
    // Slab 1 erodes at the given rate, the others stay.
    r.bed_height.push_back({0.01, 0.01 - erosion_per_second * t, 0.01});
  }
  return r;
}

TEST(StepSlabs, MeansOverTheWindowAndTheSamplesAndTheLargestBedChangeInTheWindow) {
  const StepSlabs s = step_slabs({record(0.0, 1e-3), record(1.0, 2e-3)}, 0.5, 1.0);
  EXPECT_EQ(s.flux.size(), 2u);
  EXPECT_DOUBLE_EQ(s.mean_flux[0], 1.5);
  EXPECT_DOUBLE_EQ(s.mean_flux[2], 3.5);
  EXPECT_DOUBLE_EQ(s.mean_velocity[2], 3.5 / 2.0);
  // Over [0.5, 1] s the second sample's slab 1 falls by 2e-3 m/s x 0.5 s; the first's by half.
  EXPECT_NEAR(s.largest_bed_change, 1e-3, 1e-15);
}

}  // namespace
}  // namespace saltation::space
