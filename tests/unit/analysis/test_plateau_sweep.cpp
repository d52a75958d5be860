// Plateau values with sample-spread errors, the plateau check, and the sweep-level fits on
// synthetic data with known u_t, μ, a, b, c and α.
#include <gtest/gtest.h>

#include <limits>

#include <cmath>

#include "analysis/plateau.hpp"
#include "analysis/sweep_fits.hpp"
#include "core/random.hpp"
#include "synthetic_saturation.hpp"

using namespace saltation::analysis;
using namespace saltation::analysis::testing;

namespace {
constexpr double gravity = 9.81;       // [m/s²]
constexpr double air_density = 1.174;  // [kg/m³] model.md §1
}  // namespace

TEST(Plateau, ValuesAndStandardErrorsFromTheSampleSpread) {
  core::Rng rng(31);
  std::vector<TransportSeries> samples;
  for (int k = 0; k < 15; ++k) {
    auto s = make_sample(3.0, eq5, 0.05, &rng, 0.05);
    for (std::size_t i = 0; i < s.flux.size(); ++i) s.momentum_flux.push_back(1.3 * s.flux[i] * velocity_at(s.time[i]));
    samples.push_back(std::move(s));
  }
  const PlateauEstimate p = estimate_plateau(samples);
  EXPECT_EQ(p.verdict, PlateauVerdict::plateau) << p.message;
  // Independent recomputation: per-sample late means, then mean and sd/√n.
  const std::size_t n = samples[0].time.size(), tail = static_cast<std::size_t>(std::ceil(static_cast<double>(n) / 3.0));
  std::vector<double> q;
  for (const auto& s : samples) {
    double sum = 0;
    for (std::size_t i = n - tail; i < n; ++i) sum += s.flux[i];
    q.push_back(sum / static_cast<double>(tail));
  }
  double mean = 0, ss = 0;
  for (double v : q) mean += v / static_cast<double>(q.size());
  for (double v : q) ss += (v - mean) * (v - mean);
  constexpr double rounding = 1e-12;  // relative: same sums in another order
  EXPECT_NEAR(p.flux.value, mean, rounding * mean);
  EXPECT_NEAR(p.flux.standard_error, std::sqrt(ss / 14 / 15), 1e-9 * mean);
  // Truth: the late part sits at ξ ≥ 4.7, within 1 % of Q_s; V_s = 2.5 m/s exactly; c_v = 1.3.
  EXPECT_LE(p.flux.lower, true_qs);
  EXPECT_GE(p.flux.upper, true_qs * 1.0);
  EXPECT_NEAR(p.velocity.value, 2.5, 1e-12);
  EXPECT_NEAR(p.velocity_shape.value, 1.3, 1e-12);
  EXPECT_GT(p.flux.standard_error, 0.0);
}

TEST(Plateau, RisingRunIsStillChanging) {
  std::vector<TransportSeries> samples;
  core::Rng rng(32);
  for (int k = 0; k < 5; ++k) samples.push_back(make_sample(0.6, eq5, 0.01, &rng));
  const PlateauEstimate p = estimate_plateau(samples);
  EXPECT_EQ(p.verdict, PlateauVerdict::still_changing) << p.message;
  EXPECT_GT(p.flux_change.value, 5 * p.flux_change.standard_error);
}

TEST(Plateau, OneSampleHasNoStandardErrors) {
  std::vector<TransportSeries> one{make_sample(3.0, eq5, 0.0, nullptr)};
  const PlateauEstimate p = estimate_plateau(one);
  EXPECT_TRUE(std::isnan(p.flux.standard_error));
  EXPECT_EQ(p.verdict, PlateauVerdict::plateau) << p.message;
  EXPECT_THROW((void)estimate_plateau(std::span<const TransportSeries>{}), std::invalid_argument);
}

namespace {
// A synthetic sweep: u* from 0.4 to 1.9 m/s, seeded relative noise with error bars.
struct Sweep {
  std::vector<double> u, q, q_err, m, m_err, ls, ls_err, vs;
};
constexpr double true_ut = 0.2, true_a_flux = 0.015, true_mu = 0.8;
constexpr double true_a = 120.0, true_b = 5.0, true_alpha = 60.0;

Sweep make_sweep(double noise, std::uint64_t seed) {
  core::Rng rng(seed);
  Sweep s;
  for (int i = 0; i < 16; ++i) {
    const double u = 0.4 + 0.1 * i;
    const double q = true_a_flux * (u * u - true_ut * true_ut);
    const double m = air_density * (u * u - true_ut * true_ut) / (true_mu * gravity);
    const double l = true_a * u * u / gravity - true_b;
    s.u.push_back(u);
    s.q_err.push_back(noise * q);
    s.q.push_back(q + noise * q * core::standard_normal(rng));
    s.m_err.push_back(noise * m);
    s.m.push_back(m + noise * m * core::standard_normal(rng));
    s.ls_err.push_back(noise * l);
    s.ls.push_back(l + noise * l * core::standard_normal(rng));
    s.vs.push_back(std::sqrt(l * gravity / true_alpha));  // V_s such that L = α V_s²/g exactly
  }
  return s;
}

void expect_inside(const Estimate& e, double truth, const char* what) {
  EXPECT_LE(e.lower, truth) << what;
  EXPECT_GE(e.upper, truth) << what;
}
}  // namespace

TEST(SweepFits, CleanDataAreRecoveredExactly) {
  const Sweep s = make_sweep(0.0, 1);
  const LineFit t = fit_flux_threshold(s.u, s.q, {});
  ASSERT_TRUE(t.ok()) << t.fit.message;
  constexpr double exact = 1e-8;  // relative: noise-free, converged fits
  EXPECT_NEAR(t.parameter(1).value, true_ut, exact);
  EXPECT_NEAR(t.parameter(0).value, true_a_flux, exact * true_a_flux);
  const LineFit mu = fit_mass_friction(s.u, s.m, {}, air_density, gravity);
  ASSERT_TRUE(mu.ok()) << mu.fit.message;
  EXPECT_NEAR(mu.parameter(0).value, true_mu, exact);
  EXPECT_NEAR(mu.parameter(1).value, true_ut, exact);
  const auto lines = fit_saturation_length_lines(s.u, s.ls, {}, s.vs, true_ut, gravity);
  EXPECT_EQ(lines.points, 11);  // u* > 4 u_t = 0.8 m/s: 0.9 … 1.9
  ASSERT_TRUE(lines.affine.ok() && lines.velocity.ok()) << lines.affine.fit.message << " / " << lines.velocity.fit.message;
  EXPECT_NEAR(lines.affine.parameter(0).value, true_a, exact * true_a);
  EXPECT_NEAR(lines.affine.parameter(1).value, true_b, exact);
  EXPECT_NEAR(lines.velocity.parameter(0).value, true_alpha, exact * true_alpha);
  EXPECT_NEAR(lines.affine.r_squared, 1.0, 1e-12);
}

TEST(SweepFits, NoisyWeightedDataHaveTheTruthInsideTheIntervalsAndChiSquareTellsTheLines) {
  const std::uint64_t seed = 2024;
  const Sweep s = make_sweep(0.03, seed);  // 3 % error bars, matching the noise
  const LineFit t = fit_flux_threshold(s.u, s.q, s.q_err);
  ASSERT_TRUE(t.ok() && t.weighted);
  expect_inside(t.parameter(1), true_ut, "u_t from Q_s");
  expect_inside(t.parameter(0), true_a_flux, "A");
  const LineFit mu = fit_mass_friction(s.u, s.m, s.m_err, air_density, gravity);
  ASSERT_TRUE(mu.ok());
  expect_inside(mu.parameter(0), true_mu, "mu");
  expect_inside(mu.parameter(1), true_ut, "u_t from M_s");
  const auto lines = fit_saturation_length_lines(s.u, s.ls, s.ls_err, s.vs, true_ut, gravity);
  ASSERT_TRUE(lines.affine.ok() && lines.proportional.ok() && lines.velocity.ok());
  expect_inside(lines.affine.parameter(0), true_a, "a");
  expect_inside(lines.affine.parameter(1), true_b, "b");
  expect_inside(lines.velocity.parameter(0), true_alpha, "alpha");
  // χ²/dof of the right line is ~1 (with 13 dof, < 2 at 99 %); the proportional line misses
  // the offset b, which at these error bars shows as χ²/dof ≫ 1.
  std::printf("[sweep] reduced chi2: affine %.3g, proportional %.3g, velocity %.3g; c = %.4g\n",
              lines.affine.reduced_chi_square, lines.proportional.reduced_chi_square,
              lines.velocity.reduced_chi_square, lines.proportional.parameter(0).value);
  EXPECT_LT(lines.affine.reduced_chi_square, 2.0) << "seed " << seed;
  EXPECT_LT(lines.velocity.reduced_chi_square, 2.0) << "seed " << seed;
  EXPECT_GT(lines.proportional.reduced_chi_square, 5.0) << "seed " << seed;
}

TEST(SweepFits, UnweightedFitsHaveNoReducedChiSquare) {
  const Sweep s = make_sweep(0.03, 5);
  const LineFit t = fit_flux_threshold(s.u, s.q, {});
  EXPECT_FALSE(t.weighted);
  EXPECT_TRUE(std::isnan(t.reduced_chi_square));
  expect_inside(t.parameter(1), true_ut, "u_t unweighted");
}

TEST(SweepFits, ThresholdFromTheLowEndIgnoresASteeperLawAbove) {
  // Q_s = A (u*^2 - u_t^2) up to 1 m/s, then growing faster (as in the strong-transport
  // runs): the low-end points give u_t exactly, all points do not.
  std::vector<double> u, q;
  for (double x = 0.4; x < 1.85; x += 0.1) {
    u.push_back(x);
    const double steeper = x > 1.0 ? 1.0 + 3.0 * (x - 1.0) * (x - 1.0) : 1.0;
    q.push_back(true_a_flux * (x * x - true_ut * true_ut) * steeper);
  }
  const SweepPoints low = points_up_to(1.0 + 1e-9, u, q, {});
  EXPECT_EQ(low.shear_velocity.size(), 7u);  // 0.4 ... 1.0
  EXPECT_TRUE(low.error.empty());
  const LineFit t = fit_flux_threshold(low.shear_velocity, low.value, low.error);
  ASSERT_TRUE(t.ok()) << t.fit.message;
  EXPECT_NEAR(t.parameter(1).value, true_ut, 1e-8);
  const LineFit all = fit_flux_threshold(u, q, {});
  ASSERT_TRUE(all.ok()) << all.fit.message;
  EXPECT_GT(std::abs(all.parameter(1).value - true_ut), 0.05);  // the selection matters
  EXPECT_EQ(points_up_to(std::numeric_limits<double>::infinity(), u, q, {}).value.size(), u.size());
  EXPECT_THROW((void)points_up_to(1.0, u, std::vector<double>(3, 0.0), {}), std::invalid_argument);
}
