// The spatial saturation fit (model.md §11) against synthetic Q(x) with a known answer.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "analysis/spatial_saturation.hpp"
#include "core/random.hpp"

namespace saltation::analysis {
namespace {

// A long box's stretch behind a step: 40 slabs of 25 d (5 mm), L_s = 40 mm.
constexpr double kSlab = 5e-3;       // [m]
constexpr int kSlabs = 40;
constexpr double kLength = 0.04;     // true L_s [m]
constexpr double kQs = 0.16;         // Q_s2 [kg/(m s)]
constexpr double kQ0 = 0.12;         // Q at the step [kg/(m s)]
// Per-sample noise on each slab's window mean: about what 4 samples of a 0.5 s window give
// (a few per cent of Q); the samples' spread sets the bootstrap's width.
constexpr double kNoise = 0.004;     // [kg/(m s)]
constexpr int kSamples = 8;
constexpr std::uint64_t kSeed = 20261222;

std::vector<double> centres() {
  std::vector<double> xi;
  for (int j = 0; j < kSlabs; ++j) xi.push_back((j + 0.5) * kSlab);
  return xi;
}

// The slab average of Q over [ξ − ℓ/2, ξ + ℓ/2], exactly.
double slab_average(double xi, double qs, double q0, double ls) {
  const double a = 0.5 * kSlab / ls;
  return qs - (qs - q0) * std::exp(-xi / ls) * std::sinh(a) / a;
}

std::vector<std::vector<double>> samples(double qs, double q0, double ls, double noise, std::uint64_t seed) {
  core::Rng rng(seed);
  std::vector<std::vector<double>> out;
  for (int s = 0; s < kSamples; ++s) {
    std::vector<double> q;
    for (const double xi : centres()) q.push_back(slab_average(xi, qs, q0, ls) + noise * core::standard_normal(rng));
    out.push_back(q);
  }
  return out;
}

SpatialFitOptions options() {
  SpatialFitOptions o;
  o.slab_length = kSlab;
  o.bootstrap.replicates = 400;
  o.bootstrap.seed = 3;
  return o;
}

TEST(SpatialFit, RecoversAKnownSaturationLengthWithinItsIntervalsBehindAStepUp) {
  const auto per_sample = samples(kQs, kQ0, kLength, kNoise, kSeed);
  const SpatialFit f = fit_spatial_relaxation(centres(), per_sample, options());
  ASSERT_TRUE(f.adapting()) << to_string(f.status) << ": " << f.message << " (seed " << kSeed << ")";
  ASSERT_TRUE(f.bootstrap_length.ok());
  EXPECT_LE(f.bootstrap_length.lower, kLength) << "seed " << kSeed;
  EXPECT_GE(f.bootstrap_length.upper, kLength) << "seed " << kSeed;
  EXPECT_LE(f.saturation_length.lower, kLength);
  EXPECT_GE(f.saturation_length.upper, kLength);
  // Informative: the interval is narrower than the answer itself.
  EXPECT_LT(f.bootstrap_length.upper - f.bootstrap_length.lower, kLength);
  EXPECT_GT(f.change.lower, 0.0);
}

TEST(SpatialFit, RecoversTheDecayBehindAStepDown) {
  const auto per_sample = samples(kQ0, kQs, kLength, kNoise, kSeed + 1);  // from 0.16 down to 0.12
  const SpatialFit f = fit_spatial_relaxation(centres(), per_sample, options());
  ASSERT_TRUE(f.adapting()) << f.message;
  EXPECT_LE(f.bootstrap_length.lower, kLength);
  EXPECT_GE(f.bootstrap_length.upper, kLength);
  EXPECT_LT(f.change.upper, 0.0);
  EXPECT_LE(f.saturated_flux.lower, kQ0);
  EXPECT_GE(f.saturated_flux.upper, kQ0);
}

TEST(SpatialFit, EqualWindsOnBothSidesReportNoAdaptation) {
  // u*_1 = u*_2: the flux is flat along the stretch, with the same noise.
  const auto per_sample = samples(kQs, kQs, kLength, kNoise, kSeed + 2);
  const SpatialFit f = fit_spatial_relaxation(centres(), per_sample, options());
  EXPECT_EQ(f.status, SpatialFitStatus::no_adaptation) << f.message;
  EXPECT_FALSE(std::isfinite(f.saturation_length.value));
  EXPECT_LE(f.change.lower, 0.0);
  EXPECT_GE(f.change.upper, 0.0);
}

TEST(SpatialFit, TheSlabAverageLeavesTheStepsFluxAtTheStep) {
  // Noise-free data from slabs as long as half of L_s: the slab-averaged model returns Q_0 and
  // L_s to the fit's precision; a point model gets L_s too but misreads Q_0 by sinh(a)/a.
  constexpr double kShort = 0.01;  // L_s = 2 slabs
  const auto per_sample = samples(kQs, kQ0, kShort, 0.0, 1);
  // Noise-free samples are identical, so the change's bootstrap interval is a point.
  const SpatialFit f = fit_spatial_relaxation(centres(), per_sample, options());
  ASSERT_TRUE(f.adapting()) << f.message;
  constexpr double kFitPrecision = 1e-7;  // relative; noise-free data, converged to 1e-12 steps
  EXPECT_NEAR(f.saturation_length.value, kShort, kFitPrecision * kShort);
  EXPECT_NEAR(f.step_flux.value, kQ0, kFitPrecision * kQ0);
  auto point = options();
  point.slab_length = 0.0;
  const SpatialFit p = fit_spatial_relaxation(centres(), per_sample, point);
  ASSERT_TRUE(p.adapting()) << p.message;
  EXPECT_NEAR(p.saturation_length.value, kShort, kFitPrecision * kShort);
  const double a = 0.5 * kSlab / kShort;
  EXPECT_NEAR(kQs - p.step_flux.value, (kQs - kQ0) * std::sinh(a) / a, kFitPrecision * kQs);
}

TEST(SpatialFit, TooFewSlabsOrSamplesAreInvalidInput) {
  const auto per_sample = samples(kQs, kQ0, kLength, kNoise, 1);
  const std::vector<double> three{0.1, 0.2, 0.3};
  EXPECT_EQ(fit_spatial_relaxation(three, per_sample, options()).status, SpatialFitStatus::invalid_input);
  EXPECT_EQ(fit_spatial_relaxation(centres(), std::span(per_sample).first(1), options()).status,
            SpatialFitStatus::invalid_input);
}

TEST(SlabAverages, TheWindowMeanTakesTheRowsInsideTheWindowOnly) {
  const std::vector<double> t{0.0, 0.1, 0.2, 0.3};
  const std::vector<std::vector<double>> rows{{1, 10}, {2, 20}, {3, 30}, {100, 1000}};
  EXPECT_EQ(window_mean(t, rows, 0.1, 0.2), (std::vector<double>{2.5, 25}));
  EXPECT_THROW((void)window_mean(t, rows, 0.5, 0.6), std::invalid_argument);
  const std::vector<std::vector<double>> per_sample{{1, 2}, {3, 6}};
  EXPECT_EQ(sample_mean(per_sample), (std::vector<double>{2, 4}));
}

TEST(SlabAverages, DownstreamSlabsWrapRoundThePeriodicBox) {
  // 8 slabs of 1 m; a step at 6 m with 4 m of stretch: slabs 6, 7, then 0, 1 round the box.
  const std::vector<double> c{0.5, 1.5, 2.5, 3.5, 4.5, 5.5, 6.5, 7.5};
  const DownstreamSlabs d = downstream_of(c, 8.0, 6.0, 4.0);
  EXPECT_EQ(d.slabs, (std::vector<std::size_t>{6, 7, 0, 1}));
  EXPECT_EQ(d.distance, (std::vector<double>{0.5, 1.5, 2.5, 3.5}));
}

}  // namespace
}  // namespace saltation::analysis
