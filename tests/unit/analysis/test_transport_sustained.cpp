// The "sustains transport" verdict (issue 13) on series with a known answer.
#include <gtest/gtest.h>

#include <cmath>

#include "analysis/transport_sustained.hpp"

using namespace saltation::analysis;

namespace {
constexpr double dt = 0.005;  // [s] the runs' sampling

// `grains(t)` sampled over [0, duration].
template <class F>
std::pair<std::vector<double>, std::vector<double>> series(double duration, F grains) {
  std::vector<double> t, g;
  for (int i = 0; i * dt <= duration + 1e-12; ++i) {
    t.push_back(i * dt);
    g.push_back(grains(i * dt));
  }
  return {t, g};
}
}  // namespace

TEST(TransportSustained, ALiveRunIsSustainedAndADyingOneIsNot) {
  // Saturated at 20 grains in motion throughout.
  auto [t, live] = series(3.0, [](double) { return 20.0; });
  const SustainVerdict a = sustains_transport(t, live);
  EXPECT_TRUE(a.sustained) << a.message;
  EXPECT_DOUBLE_EQ(a.mean_grains, 20.0);
  EXPECT_EQ(a.points, 51);  // 0.25 s at 5 ms, both ends
  EXPECT_NEAR(a.window_begin, 2.75, 1e-12);
  // Ten launched grains whose number decays with a 0.2 s time constant, rounded down to
  // whole grains: by t = 2.75 s none is left.
  auto [t2, dying] = series(3.0, [](double s) { return std::floor(10.0 * std::exp(-s / 0.2)); });
  const SustainVerdict b = sustains_transport(t2, dying);
  EXPECT_FALSE(b.sustained) << b.message;
  EXPECT_EQ(b.fraction_empty, 1.0);
}

TEST(TransportSustained, OneGrainHoppingIntermittentlyIsAtTheFloor) {
  // One grain in flight 60 % of each 0.05 s hop cycle: mean 0.6 < 1 grain, not sustained;
  // two such grains, mean 1.2: sustained.
  const auto hop = [](double s) { return std::lround(s / dt) % 10 < 6 ? 1.0 : 0.0; };  // 6 of 10 samples
  auto [t, one] = series(1.0, hop);
  const SustainVerdict a = sustains_transport(t, one);
  EXPECT_FALSE(a.sustained) << a.message;
  EXPECT_NEAR(a.mean_grains, 0.6, 0.02);  // 51 samples: 30 or 31 in flight
  auto [t2, two] = series(1.0, [&](double s) { return 2.0 * hop(s); });
  EXPECT_TRUE(sustains_transport(t2, two).sustained);
  SustainOptions lower;
  lower.floor_grains = 0.5;
  EXPECT_TRUE(sustains_transport(t, one, lower).sustained);
}

TEST(TransportSustained, AShortRunIsItsOwnWindowAndBadInputThrows) {
  auto [t, g] = series(0.1, [](double) { return 3.0; });
  const SustainVerdict v = sustains_transport(t, g);
  EXPECT_EQ(v.points, static_cast<int>(t.size()));
  EXPECT_TRUE(v.sustained);
  SustainOptions bad;
  bad.window = 0.0;
  EXPECT_THROW((void)sustains_transport(t, g, bad), std::invalid_argument);
  EXPECT_THROW((void)sustains_transport(t, std::vector<double>(3, 1.0)), std::invalid_argument);
}

TEST(TransportSustained, ThresholdsAreReadFromTheTopDown) {
  // 0.2: 0/15, 0.25: 3/15 (a lucky one at 0.3 below does not count for "all"), 0.3: 15/15 ...
  const std::vector<SustainCount> counts{{0.6, 15, 15}, {0.2, 15, 0}, {0.3, 15, 15}, {0.25, 15, 3},
                                         {0.4, 15, 15}, {0.35, 15, 14}, {0.5, 15, 15}};
  EXPECT_DOUBLE_EQ(lowest_all_sustained(counts), 0.4);   // 0.35 has a failure
  EXPECT_DOUBLE_EQ(lowest_any_sustained(counts), 0.25);  // 0.2 has none
  const std::vector<SustainCount> none{{0.6, 15, 0}};
  EXPECT_TRUE(std::isnan(lowest_all_sustained(none)));
  EXPECT_TRUE(std::isnan(lowest_any_sustained(none)));
}

namespace saltation::analysis {
namespace {

TEST(HalfSustained, WilsonIntervalMatchesTheClosedFormAndItsEdges) {
  // 3 of 6 at 95 %: centre 0.5, half-width z sqrt(1/24 + z²/144)/(1 + z²/6) = 0.31238.
  const auto [lo, hi] = wilson_interval(3, 6);
  EXPECT_NEAR(lo, 0.5 - 0.31238, 1e-5);
  EXPECT_NEAR(hi, 0.5 + 0.31238, 1e-5);
  EXPECT_NEAR(wilson_interval(0, 6).first, 0.0, 1e-12);
  EXPECT_EQ(wilson_interval(6, 6).second, 1.0);
  EXPECT_NEAR(wilson_interval(6, 6).first, 0.6097, 1e-4);  // n/(n + z²)
}

TEST(HalfSustained, TheThresholdAndItsIntervalAreReadFromTheTopDown) {
  // Descent of 6 samples: all sustain down to 0.40, then 4, 3, 1, 0 of 6; a lucky 0.20 below.
  const std::vector<SustainCount> c{{0.20, 6, 2}, {0.25, 6, 0}, {0.30, 6, 1}, {0.35, 6, 3},
                                    {0.40, 6, 4}, {0.45, 6, 6}, {0.50, 6, 6}};
  const auto t = half_sustained_threshold(c);
  EXPECT_DOUBLE_EQ(t.value, 0.35);  // 3/6 >= 1/2, 1/6 below it
  EXPECT_DOUBLE_EQ(t.high, 0.45);   // 4/6: the Wilson lower end 0.30 < 1/2
  EXPECT_DOUBLE_EQ(t.low, 0.30);    // 1/6: upper end 0.64 >= 1/2; 0/6: 0.39 < 1/2
  EXPECT_LE(t.low, t.value);
  EXPECT_LE(t.value, t.high);
  const std::vector<SustainCount> dead{{0.5, 6, 0}};
  EXPECT_TRUE(std::isnan(half_sustained_threshold(dead).value));
}

}  // namespace
}  // namespace saltation::analysis
