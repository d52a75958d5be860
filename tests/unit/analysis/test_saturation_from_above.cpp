// The approach to saturation from above (model.md §9, "relaxation from both sides"): where Q
// overshoots Q_s, Q/Q_s = 1 + exp(−(X − x_0)/L_s) over the same |1 − Q/Q_s| < 0.2 window,
// restricted to the points after the curve last left the window upwards.
#include <gtest/gtest.h>

#include <cmath>

#include "analysis/saturation_fit.hpp"
#include "core/random.hpp"
#include "synthetic_saturation.hpp"

using namespace saltation::analysis;
using namespace saltation::analysis::testing;

namespace {

// Starts at Q_s (ξ = −x0/L_s = 0.1), rises steeply through the window to 1.8 Q_s at ξ ≈ 0.2
// (the launched grains accelerating in clear air), then relaxes as 1 + e^{−ξ}. The rise puts
// three points inside |1 − Q/Q_s| < 0.2 that are not the relaxation: the fit must leave them out.
const Shape overshoot_then_relax = [](double xi) { return std::min(1.0 + std::exp(-xi), 0.2 + 8.0 * xi); };

}  // namespace

TEST(SaturationFromAbove, CleanOvershootIsRecoveredExactly) {
  const auto s = make_sample(3.0, overshoot_then_relax, 0.0, nullptr);
  const SaturationFit f = fit_saturation(s);
  ASSERT_EQ(f.status, SaturationStatus::converged_from_above) << f.message;
  EXPECT_TRUE(f.ok());
  EXPECT_TRUE(f.from_above);
  constexpr double exact = 1e-9;  // relative: noise-free data, converged to 1e-12 step tolerance
  EXPECT_NEAR(f.saturated_flux.value, true_qs, exact * true_qs);
  EXPECT_NEAR(f.saturation_length.value, true_ls, exact * true_ls);
  EXPECT_NEAR(f.offset.value, true_x0, exact);
  // The window starts where 1 + e^{−ξ} enters 1.2: ξ = ln 5 (not at the rise near ξ = 0.1).
  EXPECT_GE(f.window_begin_distance, true_x0 + true_ls * std::log(5.0));
  EXPECT_LT(f.window_begin_distance - dt * 2.5, true_x0 + true_ls * std::log(5.0));
  EXPECT_EQ(f.points_below_window, 0);
  EXPECT_GT(f.points_above_window, 20);
}

TEST(SaturationFromAbove, ForcedFromBelowTheSameCurveOvershoots) {
  const auto s = make_sample(3.0, overshoot_then_relax, 0.0, nullptr);
  SaturationFitOptions below;
  below.approach = Approach::from_below;
  const SaturationFit f = fit_saturation(s, below);
  // Measured: Eq. (5) on a window holding the rise and the fall has no identifiable L_s
  // (singular Jacobian at the first window), so no number from below either.
  EXPECT_EQ(f.status, SaturationStatus::fit_failed) << f.message;
  EXPECT_FALSE(f.ok());
  EXPECT_FALSE(f.from_above);
}

TEST(SaturationFromAbove, ACurveFromBelowStaysConverged) {
  // The default (automatic) tries the side from above only when Eq. (5) overshoots.
  const auto s = make_sample(3.0, eq5, 0.0, nullptr);
  const SaturationFit f = fit_saturation(s);
  EXPECT_EQ(f.status, SaturationStatus::converged) << f.message;
  EXPECT_FALSE(f.from_above);
  // Forced from above, a curve from below has no point above the window to start after, and
  // its window holds a rise the decreasing model cannot follow: no converged_from_above.
  SaturationFitOptions above;
  above.approach = Approach::from_above;
  const SaturationFit g = fit_saturation(s, above);
  EXPECT_NE(g.status, SaturationStatus::converged_from_above) << g.message;
  EXPECT_FALSE(g.ok());
}

TEST(SaturationFromAbove, NoisySamplesHaveTheTruthInsideBothIntervals) {
  // 15 samples with 5 % AR(1) noise (correlation time 0.05 s), as the from-below bootstrap test.
  const std::uint64_t seed = 1313;
  core::Rng rng(seed);
  std::vector<TransportSeries> samples;
  for (int k = 0; k < 15; ++k) samples.push_back(make_sample(3.0, overshoot_then_relax, 0.05, &rng, 0.05));
  const SaturationFit f = fit_saturation(average_samples(samples));
  ASSERT_EQ(f.status, SaturationStatus::converged_from_above) << f.message;
  EXPECT_LE(f.saturation_length.lower, true_ls) << "seed " << seed;
  EXPECT_GE(f.saturation_length.upper, true_ls) << "seed " << seed;
  BootstrapOptions bo;
  bo.replicates = 200;
  bo.seed = 7;
  SaturationFitOptions above;
  above.approach = Approach::from_above;
  const BootstrapInterval b = bootstrap_saturation_length(samples, above, bo);
  ASSERT_TRUE(b.ok()) << b.message;
  std::printf("[from above] fit L_s = %.4f m [%.4f, %.4f]; bootstrap [%.4f, %.4f] (%d/%d)\n",
              f.saturation_length.value, f.saturation_length.lower, f.saturation_length.upper, b.lower,
              b.upper, b.successful, b.replicates);
  EXPECT_LE(b.lower, true_ls);
  EXPECT_GE(b.upper, true_ls);
  EXPECT_GT(b.upper - b.lower, f.saturation_length.upper - f.saturation_length.lower);
}

TEST(SaturationFromAbove, AFlatSeriesAfterALoneSpikeIsNoApproachFromAbove) {
  // Saturated from the start with one spike to 1.5 Q_s at t = 1 s: the points after the spike
  // are flat, so the exponential, if fitted at all, is gone by the window's start.
  auto s = make_sample(3.0, [](double) { return 1.0; }, 0.0, nullptr);
  s.flux[200] *= 1.5;
  core::Rng rng(5);
  for (auto& q : s.flux) q *= 1.0 + 0.01 * core::standard_normal(rng);
  SaturationFitOptions above;
  above.approach = Approach::from_above;
  const SaturationFit f = fit_saturation(s, above);
  EXPECT_FALSE(f.ok()) << to_string(f.status) << ": " << f.message;
  std::printf("[from above] flat after a spike: %s: %s\n", to_string(f.status), f.message.c_str());
  above.min_start_excess = 1.5;
  EXPECT_THROW((void)fit_saturation(s, above), std::invalid_argument);
}

TEST(SaturationFromAbove, ASpikeAtTheLastPointLeavesAnEmptyWindowNotACrash) {
  // From above, the window starts after the last point at or above 1.2 Q_s. When that is the
  // run's last point (intermittent transport near threshold: a bootstrap replicate of three
  // samples at u* = 0.2-0.35 m/s ended so), the first window is empty. It used to equal the
  // empty "previous window" and pass as stable, and the fit then read the first point of an
  // empty window (a segfault in the full sweep's analysis). Now: window_too_small.
  auto s = make_sample(3.0, [](double) { return 1.0; }, 0.0, nullptr);
  s.flux.back() *= 2.0;
  SaturationFitOptions above;
  above.approach = Approach::from_above;
  const SaturationFit f = fit_saturation(s, above);
  EXPECT_EQ(f.status, SaturationStatus::window_too_small) << f.message;
  EXPECT_EQ(f.window_points, 0);
  EXPECT_FALSE(f.ok());
}

TEST(SaturationFromAbove, ModelGradientMatchesCentralDifferences) {
  const FitModel m = saturation_model(true);
  const std::vector<double> b{0.02, -0.1, 1.0};
  constexpr double agreement = 1e-7;  // relative, as the from-below gradient test (steps 3e-6)
  for (const double xi : {0.2, 1.0, 3.0}) {
    const double x = b[1] + b[2] * xi;
    std::vector<double> g(3);
    m.gradient(b, x, g);
    for (std::size_t k = 0; k < 3; ++k) {
      const double h = 3e-6 * (k == 0 ? b[0] : b[2]);
      std::vector<double> up = b, down = b;
      up[k] += h;
      down[k] -= h;
      const double fd = (m.value(up, x) - m.value(down, x)) / (2 * h);
      EXPECT_NEAR(g[k], fd, agreement * std::abs(g[k])) << "xi " << xi << " component " << k;
    }
  }
  EXPECT_DOUBLE_EQ(m.value(b, b[1]), 2.0 * b[0]);  // Q = 2 Q_s at X = x_0
}

TEST(SaturationModel, BatchGivesTheBitsOfValueAndGradientOnBothSidesAndPastTheCap) {
  // The fit uses the batch and reports with value(): they must agree to the bit, including
  // where the exponent is capped (L_s near zero) or not a number (L_s = 0 at X = x_0).
  const std::vector<std::vector<double>> params{{0.02, -0.1, 1.0}, {0.02, -0.1, 1e-3}, {0.02, 0.5, 0.0}};
  const std::vector<double> x{-0.5, -0.1, 0.0, 0.3, 2.0, 40.0};
  for (const bool from_above : {false, true}) {
    const FitModel m = saturation_model(from_above);
    ASSERT_TRUE(m.batch);
    for (const auto& b : params) {
      std::vector<double> values(x.size()), jacobian(3 * x.size()), g(3);
      m.batch(b, x, values, jacobian);
      for (std::size_t i = 0; i < x.size(); ++i) {
        const double v = m.value(b, x[i]);
        EXPECT_TRUE(v == values[i] || (std::isnan(v) && std::isnan(values[i]))) << x[i];
        m.gradient(b, x[i], g);
        for (std::size_t k = 0; k < 3; ++k)
          EXPECT_TRUE(g[k] == jacobian[3 * i + k] || (std::isnan(g[k]) && std::isnan(jacobian[3 * i + k])))
              << "x " << x[i] << " component " << k;
      }
    }
  }
}
