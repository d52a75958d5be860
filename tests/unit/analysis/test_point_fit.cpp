// fit_point: the analysis `saltation fit` makes of one shear velocity's samples, on
// synthetic curves with a known saturation length and flux (synthetic_saturation.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "analysis/point_fit.hpp"
#include "core/random.hpp"
#include "synthetic_saturation.hpp"

using namespace saltation::analysis;
using namespace saltation::analysis::testing;

namespace {

constexpr std::uint64_t kSeed = 2929;
// 2 % white noise on Q in each of 6 samples: the average's L_s lands within a few percent.
constexpr double kNoise = 0.02;
constexpr double kLengthTolerance = 0.05;  // [m] of true_ls = 1 m
constexpr double kFluxTolerance = 2e-4;    // [kg/(m s)], 1 % of true_qs

std::vector<TransportSeries> noisy_samples(std::size_t n) {
  core::Rng rng(kSeed);
  std::vector<TransportSeries> out;
  for (std::size_t k = 0; k < n; ++k) out.push_back(make_sample(3.0, eq5, kNoise, &rng));
  return out;
}

PointFitOptions with_replicates(int replicates) {
  PointFitOptions o;
  o.bootstrap.replicates = replicates;
  o.bootstrap.seed = kSeed;
  return o;
}

TEST(PointFit, RecoversTheSaturationLengthFluxAndPlateauOfKnownCurves) {
  const auto samples = noisy_samples(6);
  const PointFit f = fit_point(samples, with_replicates(200));
  ASSERT_TRUE(f.saturation.ok()) << to_string(f.saturation.status) << ": " << f.saturation.message;
  EXPECT_NEAR(f.saturation.saturation_length.value, true_ls, kLengthTolerance) << "seed " << kSeed;
  EXPECT_NEAR(f.saturation.saturated_flux.value, true_qs, kFluxTolerance) << "seed " << kSeed;
  EXPECT_NEAR(f.plateau.flux.value, true_qs, kFluxTolerance) << "seed " << kSeed;
  EXPECT_NEAR(f.plateau.velocity.value, 2.5, 2.5 * kNoise) << "seed " << kSeed;  // V = 2.5 m/s after the ramp
  EXPECT_EQ(f.plateau.samples, 6);
  ASSERT_TRUE(f.bootstrap.ok()) << to_string(f.bootstrap.status) << ": " << f.bootstrap.message;
  EXPECT_EQ(f.bootstrap.replicates, 200);
  EXPECT_LT(f.bootstrap.lower, f.saturation.saturation_length.value) << "seed " << kSeed;
  EXPECT_GT(f.bootstrap.upper, f.saturation.saturation_length.value) << "seed " << kSeed;
}

TEST(PointFit, IsTheFitOfTheAverageThePlateauAndTheBootstrapBitForBit) {
  const auto samples = noisy_samples(3);
  const PointFitOptions o = with_replicates(20);
  const PointFit f = fit_point(samples, o);
  const SaturationFit alone = fit_saturation(average_samples(samples), o.saturation);
  EXPECT_EQ(f.saturation.saturation_length.value, alone.saturation_length.value);
  EXPECT_EQ(f.saturation.offset.value, alone.offset.value);
  EXPECT_EQ(f.plateau.mass.value, estimate_plateau(samples, o.plateau).mass.value);
  EXPECT_EQ(f.bootstrap.lengths, bootstrap_saturation_length(samples, o.saturation, o.bootstrap).lengths);
}

TEST(PointFit, OneSampleOrNoReplicatesMeansNoBootstrap) {
  const auto three = noisy_samples(3);
  for (const auto& [samples, replicates] :
       {std::pair{std::vector<TransportSeries>{three.front()}, 100}, std::pair{three, 0}}) {
    const PointFit f = fit_point(samples, with_replicates(replicates));
    EXPECT_TRUE(f.saturation.ok());
    EXPECT_EQ(f.bootstrap.status, BootstrapStatus::too_few_samples);
    EXPECT_TRUE(std::isnan(f.bootstrap.lower) && std::isnan(f.bootstrap.upper) && std::isnan(f.bootstrap.median));
    EXPECT_EQ(f.bootstrap.replicates, 0);
    EXPECT_EQ(f.bootstrap.fitted, 0);
  }
}

TEST(PointFit, SamplesOnDifferentGridsAreRefused) {
  auto samples = noisy_samples(2);
  samples[1] = make_sample(2.0, eq5, 0.0, nullptr);
  EXPECT_THROW((void)fit_point(samples, with_replicates(10)), std::invalid_argument);
}

}  // namespace
