#include <gtest/gtest.h>

#include "core/grain_sizes.hpp"
#include "sim/placement.hpp"

using namespace saltation;

TEST(Placement, GrainsDoNotOverlapIncludingPeriodicImages) {
  const core::PeriodicBox box{.length_x = 0.002, .length_y = 0.001, .height = 0.08};
  core::Rng rng(17);
  const auto d = core::sample_diameters({}, 100, rng);
  core::ParticleState s;
  sim::place_without_overlap(s, box, d, 2650, 0.00013, 0.004, rng);
  ASSERT_EQ(s.size(), 100u);
  for (std::size_t i = 0; i < s.size(); ++i) {
    EXPECT_GE(s.position(2, i), 0.00013);
    EXPECT_LE(s.position(2, i), 0.004);
    for (std::size_t j = i + 1; j < s.size(); ++j) {
      const Eigen::Vector3d r = box.minimum_image(s.position.col(i) - s.position.col(j));
      EXPECT_GE(r.norm(), s.radius[i] + s.radius[j]) << i << " " << j;
    }
  }
}

TEST(Placement, FullRegionIsAnErrorNotAHang) {
  const core::PeriodicBox box{.length_x = 0.0005, .length_y = 0.0005, .height = 0.08};
  core::Rng rng(1);
  core::ParticleState s;
  const std::vector<double> d(50, 200e-6);  // far more than fit in a 0.5 mm cube
  EXPECT_THROW(sim::place_without_overlap(s, box, d, 2650, 0.0001, 0.0004, rng), std::runtime_error);
}
