#include <gtest/gtest.h>

#include "core/periodic_box.hpp"
#include "core/random.hpp"

using saltation::core::PeriodicBox;

namespace {
const PeriodicBox box{.length_x = 0.01, .length_y = 0.0015, .height = 0.08};
}

TEST(PeriodicBox, MinimumImageIsShortestOfAllImages) {
  saltation::core::Rng rng(7);
  for (int n = 0; n < 10000; ++n) {
    // Separations of points inside the box lie within one period.
    const double dx = saltation::core::uniform(rng, -box.length_x, box.length_x);
    const double mi = PeriodicBox::minimum_image_1d(dx, box.length_x);
    EXPECT_LE(std::abs(mi), 0.5 * box.length_x);
    for (int k = -2; k <= 2; ++k) EXPECT_LE(std::abs(mi), std::abs(dx + k * box.length_x) + 1e-18);
    // It is an image: differs from dx by a whole number of periods.
    const double periods = (dx - mi) / box.length_x;
    EXPECT_NEAR(periods, std::round(periods), 1e-12);
  }
}

TEST(PeriodicBox, MinimumImageLeavesZUntouched) {
  const Eigen::Vector3d d(0.009, -0.001, 0.05);
  const Eigen::Vector3d m = box.minimum_image(d);
  EXPECT_DOUBLE_EQ(m.z(), 0.05);
  EXPECT_NEAR(m.x(), -0.001, 1e-15);
  EXPECT_NEAR(m.y(), 0.0005, 1e-15);
}

TEST(PeriodicBox, WrapLandsInPrimaryCellAndPreservesImage) {
  saltation::core::Rng rng(11);
  for (int n = 0; n < 10000; ++n) {
    Eigen::Vector3d p(saltation::core::uniform(rng, -3 * box.length_x, 3 * box.length_x),
                      saltation::core::uniform(rng, -3 * box.length_y, 3 * box.length_y), 0.01);
    const Eigen::Vector3d before = p;
    box.wrap(p);
    EXPECT_GE(p.x(), 0.0);
    EXPECT_LT(p.x(), box.length_x);
    EXPECT_GE(p.y(), 0.0);
    EXPECT_LT(p.y(), box.length_y);
    EXPECT_EQ(p.z(), before.z());
    const double kx = (before.x() - p.x()) / box.length_x;
    EXPECT_NEAR(kx, std::round(kx), 1e-9);
  }
}

TEST(PeriodicBox, WrapHandlesEdgeValues) {
  EXPECT_EQ(PeriodicBox::wrap_1d(0.0, 1.0), 0.0);
  EXPECT_EQ(PeriodicBox::wrap_1d(1.0, 1.0), 0.0);
  // A tiny negative coordinate must not come back as exactly the period.
  const double w = PeriodicBox::wrap_1d(-1e-20, 1.0);
  EXPECT_GE(w, 0.0);
  EXPECT_LT(w, 1.0);
}
