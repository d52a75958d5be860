// Q, M and V per stretch and the window's drift (lib/space/stretch_state.hpp), against hand
// sums of synthetic slab records.
#include <gtest/gtest.h>

#include <cmath>

#include "space/stretch_state.hpp"

namespace saltation::space {
namespace {

// Four slabs of 1 m; the first two are stretch 1. Q grows linearly in time by `rate` per
// second in every slab, M is constant; the sample's `offset` shifts Q.
SlabRecord record(double offset, double rate) {
  SlabRecord r;
  r.x = {0.5, 1.5, 2.5, 3.5};
  r.slab_length = 1.0;
  for (int k = 0; k <= 8; ++k) {
    const double t = 0.125 * k;  // exact in binary: a row lies exactly at a window's middle
    r.times.push_back(t);
    r.flux.push_back({offset + 1.0 + rate * t, offset + 2.0 + rate * t, offset + 3.0 + rate * t, offset + 4.0 + rate * t});
    r.mass.push_back({1.0, 1.0, 2.0, 2.0});
    r.bed_height.push_back({0.0, 0.0, 0.0, 0.0});
  }
  return r;
}

TEST(StretchState, MeansOverTheStretchsSlabsAndTheWindowThenOverSamples) {
  const std::vector<SlabRecord> samples{record(0.0, 0.0), record(1.0, 0.0)};
  const StretchState second = stretch_state(samples, 0.5, 1.0, 2.0, 4.0);
  // Sample 0: Q = 3.5, M = 2, V = 1.75; sample 1: Q = 4.5, V = 2.25.
  EXPECT_DOUBLE_EQ(second.flux.mean, 4.0);
  EXPECT_DOUBLE_EQ(second.mass.mean, 2.0);
  EXPECT_DOUBLE_EQ(second.velocity.mean, 2.0);
  EXPECT_DOUBLE_EQ(second.flux.standard_error, 0.5);  // sd √0.5 over √2
  EXPECT_DOUBLE_EQ(second.mass.standard_error, 0.0);
  const StretchState first = stretch_state(samples, 0.5, 1.0, 0.0, 2.0);
  EXPECT_DOUBLE_EQ(first.flux.mean, 2.0);
  EXPECT_DOUBLE_EQ(first.velocity.mean, 2.0);
  EXPECT_TRUE(std::isnan(stretch_state({record(0.0, 0.0)}, 0.5, 1.0, 0.0, 2.0).flux.standard_error));
}

TEST(StretchState, TheWindowDriftIsTheSecondHalfMinusTheFirst) {
  // Q rises by 0.4 per second in every slab. Over [0.25, 1] the halves hold the rows 0.25–0.625
  // and 0.625–1 (the middle row in both), centred at 0.4375 and 0.8125: 0.15 apart. M stays,
  // so V rises by 0.15/1.5.
  const WindowDrift d = window_drift({record(0.0, 0.4), record(1.0, 0.4)}, 0.25, 1.0);
  EXPECT_NEAR(d.flux.mean, 0.15, 1e-12);
  EXPECT_NEAR(d.flux.standard_error, 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(d.mass.mean, 0.0);
  // V = Q/M of the box means: M = 1.5; its change is the mean of the two samples' changes.
  EXPECT_NEAR(d.velocity.mean, 0.15 / 1.5, 1e-12);
}

}  // namespace
}  // namespace saltation::space
