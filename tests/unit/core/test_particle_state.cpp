#include <gtest/gtest.h>

#include "core/constants.hpp"
#include "core/particle_state.hpp"

using namespace saltation::core;

TEST(ParticleState, AddGrainSetsMassFromDiameter) {
  ParticleState s;
  s.add_grain(Eigen::Vector3d(1, 2, 3), 200e-6, 2650);
  s.add_grain(Eigen::Vector3d(4, 5, 6), 100e-6, 2650);
  ASSERT_EQ(s.size(), 2u);
  EXPECT_DOUBLE_EQ(s.radius[0], 100e-6);
  EXPECT_DOUBLE_EQ(s.mass[0], 2650 * pi / 6 * 8e-12);
  EXPECT_NEAR(s.mass[0] / s.mass[1], 8.0, 1e-12);  // mass scales as d^3
  EXPECT_DOUBLE_EQ(s.mass[1] * s.inv_mass[1], 1.0);
  EXPECT_EQ(s.position.col(1), Eigen::Vector3d(4, 5, 6));
  EXPECT_TRUE(s.velocity.isZero());
}

TEST(ParticleState, ResizeKeepsExistingAndZeroesNew) {
  ParticleState s;
  s.add_grain(Eigen::Vector3d(1, 2, 3), 200e-6, 2650);
  s.velocity.col(0) << 1, 0, 1;
  s.resize(3);
  EXPECT_EQ(s.velocity.col(0), Eigen::Vector3d(1, 0, 1));
  EXPECT_TRUE(s.velocity.col(2).isZero());
  EXPECT_EQ(s.radius[2], 0.0);
}
