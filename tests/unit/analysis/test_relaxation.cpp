// Relaxation to saturation (issue 12 §5) on synthetic curves with known rates: the entry
// into the ±10 % band and the rate fitted near saturation, with bootstrap intervals.
#include <gtest/gtest.h>

#include <cmath>

#include "analysis/relaxation.hpp"
#include "core/random.hpp"

using namespace saltation;
using analysis::TransportSeries;

namespace {

constexpr double kDt = 0.005;       // [s] the default sample interval
constexpr double kDuration = 3.0;   // [s] the default run
constexpr double kMs = 0.1;         // [kg/m^2]
constexpr double kQs = 0.2;         // [kg/(m s)]
constexpr double kLambdaM = 5.0;    // [1/s] M relaxes over 0.2 s
constexpr double kLambdaQ = 8.0;    // [1/s] Q over 0.125 s: V comes down from above
// Noise-free curves are exactly the fitted model: λ comes back to the fit's tolerance.
constexpr double kExactRelative = 1e-6;

std::vector<double> times() {
  std::vector<double> t;
  for (int i = 0; i * kDt <= kDuration + 1e-12; ++i) t.push_back(i * kDt);
  return t;
}

// The first sampled time at or after the analytic entry time ln(1/band)/λ of
// X = X_s (1 ± A e^{−λt}), within the rounding of X_s to its late-part mean (e^{−10}).
double entry_on_grid(double amplitude, double lambda, double band = 0.1) {
  return std::ceil(std::log(amplitude / band) / lambda / kDt - 1e-9) * kDt;
}

// One sample: M = M_s (1 − e^{−λ_M t}), Q = Q_s (1 − e^{−λ_Q t}), each with white relative
// noise of `noise` per point.
TransportSeries sample(double noise, core::Rng& rng) {
  TransportSeries s;
  for (const double t : times()) {
    s.time.push_back(t);
    s.mass.push_back(kMs * (1.0 - std::exp(-kLambdaM * t)) * (1.0 + noise * core::standard_normal(rng)));
    s.flux.push_back(kQs * (1.0 - std::exp(-kLambdaQ * t)) * (1.0 + noise * core::standard_normal(rng)));
  }
  return s;
}

std::vector<TransportSeries> ensemble(std::size_t n, double noise, std::uint64_t seed) {
  core::Rng rng(seed);
  std::vector<TransportSeries> out;
  for (std::size_t k = 0; k < n; ++k) out.push_back(sample(noise, rng));
  return out;
}

}  // namespace

TEST(Relaxation, NoiseFreeCurvesFromBelowAndAboveGiveTheirRatesAndEntryTimes) {
  const auto t = times();
  std::vector<double> m, v;
  for (const double s : t) {
    m.push_back(kMs * (1.0 - std::exp(-kLambdaM * s)));           // from below
    v.push_back(2.0 * (1.0 + 0.5 * std::exp(-12.0 * s)));           // from above, λ = 12 1/s
  }
  const auto rm = analysis::relaxation_of(t, m);
  ASSERT_TRUE(rm.has_rate()) << rm.message;
  EXPECT_NEAR(rm.rate.value, kLambdaM, kExactRelative * kLambdaM);
  EXPECT_GT(rm.amplitude, 0.0);
  EXPECT_NEAR(rm.entry_time, entry_on_grid(1.0, kLambdaM), 1e-12);  // ln 10 / 5 = 0.4605 -> 0.465 s
  EXPECT_NEAR(rm.window_begin_time, entry_on_grid(1.0, kLambdaM, 0.2), 1e-12);
  const auto rv = analysis::relaxation_of(t, v);
  ASSERT_TRUE(rv.has_rate()) << rv.message;
  EXPECT_NEAR(rv.rate.value, 12.0, kExactRelative * 12.0);
  EXPECT_LT(rv.amplitude, 0.0);
  EXPECT_NEAR(rv.entry_time, entry_on_grid(0.5, 12.0), 1e-12);  // ln 5 / 12 = 0.134 -> 0.135 s
}

TEST(Relaxation, ACurveThatNeverSettlesHasNoEntryTimeAndNoRate) {
  const auto t = times();
  std::vector<double> x;
  for (const double s : t) x.push_back(1.0 + 0.3 * std::sin(40.0 * s));  // ±30 % to the end
  const auto r = analysis::relaxation_of(t, x);
  EXPECT_EQ(r.status, analysis::RelaxationStatus::never_settles);
  EXPECT_TRUE(std::isnan(r.entry_time));
  EXPECT_TRUE(std::isnan(r.rate.value));
}

TEST(Relaxation, TheEnsembleIntervalsHoldTheTrueRatesAndEntryTimes) {
  // 15 samples of 3 % noise per point: the paper's ensemble size.
  const auto samples = ensemble(15, 0.03, 11);
  analysis::BootstrapOptions b;
  b.replicates = 200;  // enough for a 95 % percentile interval in a fast test
  b.seed = 3;
  const auto e = analysis::relaxation_of_ensemble(samples, {}, b);
  EXPECT_EQ(e.samples, 15);
  ASSERT_TRUE(e.mass.curve.has_rate()) << e.mass.curve.message;
  ASSERT_TRUE(e.flux.curve.has_rate()) << e.flux.curve.message;
  ASSERT_TRUE(e.mass.rate.ok() && e.flux.rate.ok() && e.velocity.entry_time.ok());
  EXPECT_LT(e.mass.rate.lower, kLambdaM);
  EXPECT_GT(e.mass.rate.upper, kLambdaM);
  EXPECT_LT(e.flux.rate.lower, kLambdaQ);
  EXPECT_GT(e.flux.rate.upper, kLambdaQ);
  // Entry times within their intervals, widened by one sample interval (the grid).
  EXPECT_LE(e.mass.entry_time.lower, entry_on_grid(1.0, kLambdaM) + kDt);
  EXPECT_GE(e.mass.entry_time.upper, entry_on_grid(1.0, kLambdaM) - kDt);
  EXPECT_LE(e.flux.entry_time.lower, entry_on_grid(1.0, kLambdaQ) + kDt);
  EXPECT_GE(e.flux.entry_time.upper, entry_on_grid(1.0, kLambdaQ) - kDt);
  // The physics the table reports: M is the slower here, so V = Q/M comes down from above
  // and ends on M's rate, V/V_s − 1 ≈ e^{−λ_M t} late on.
  EXPECT_LT(e.mass.rate.upper, e.flux.rate.lower);
  EXPECT_LT(e.velocity.curve.amplitude, 0.0);
  // The intervals are not degenerate: the noise moves the replicates.
  EXPECT_GT(e.mass.rate.upper - e.mass.rate.lower, 0.01 * kLambdaM);
}

TEST(Relaxation, TheBootstrapIsTheSameBitsForOneAndThreeThreadsAndNeedsTwoSamples) {
  const auto samples = ensemble(6, 0.03, 5);
  analysis::BootstrapOptions b;
  b.replicates = 40;
  const auto one = analysis::relaxation_of_ensemble(samples, {}, b);
  b.threads = 3;
  const auto three = analysis::relaxation_of_ensemble(samples, {}, b);
  for (const auto& [x, y] : {std::pair{&one.mass, &three.mass}, std::pair{&one.velocity, &three.velocity},
                             std::pair{&one.flux, &three.flux}}) {
    EXPECT_EQ(x->rate.lower, y->rate.lower);
    EXPECT_EQ(x->rate.upper, y->rate.upper);
    EXPECT_EQ(x->entry_time.median, y->entry_time.median);
  }
  const auto single = analysis::relaxation_of_ensemble(std::span(samples).first(1), {}, b);
  EXPECT_EQ(single.mass.rate.status, analysis::BootstrapStatus::too_few_samples);
  EXPECT_TRUE(single.mass.curve.has_rate());
}

// A rate whose interval the failures make impossible stops being fitted there (the same
// prefix of replicates for any thread count); the entry times, which need no fit, and the
// other rates keep every replicate.
TEST(Relaxation, AHopelessRateStopsAtItsDecidingFailureAndLeavesTheOthersWhole) {
  core::Rng rng(29);
  std::vector<TransportSeries> samples;
  for (int k = 0; k < 8; ++k) {
    TransportSeries s = sample(0.03, rng);
    // M jumps to its plateau at once and then only scatters: nothing relaxes, and most
    // resampled averages have no exponential to fit.
    for (double& m : s.mass) m = kMs * (1.0 + 0.03 * core::standard_normal(rng));
    samples.push_back(std::move(s));
  }
  analysis::BootstrapOptions b;
  b.replicates = 120;
  b.seed = 6;
  const auto one = analysis::relaxation_of_ensemble(samples, {}, b);
  ASSERT_EQ(one.mass.rate.status, analysis::BootstrapStatus::too_many_failures);
  EXPECT_LT(one.mass.rate.fitted, b.replicates);
  // 0.9 of 120 must converge: the 13th failure decides it.
  EXPECT_EQ(one.mass.rate.fitted - one.mass.rate.successful, 13);
  EXPECT_EQ(one.mass.entry_time.fitted, b.replicates);
  EXPECT_EQ(one.flux.rate.fitted, b.replicates);
  EXPECT_TRUE(one.flux.rate.ok());
  b.threads = 3;
  const auto three = analysis::relaxation_of_ensemble(samples, {}, b);
  EXPECT_EQ(three.mass.rate.fitted, one.mass.rate.fitted);
  EXPECT_EQ(three.mass.rate.successful, one.mass.rate.successful);
  EXPECT_EQ(three.mass.entry_time.median, one.mass.entry_time.median);
  EXPECT_EQ(three.flux.rate.lower, one.flux.rate.lower);
  EXPECT_EQ(three.flux.rate.upper, one.flux.rate.upper);
}
