// The alternatives to the default L_s fit (issue 27 §3) on series with a known answer.
#include <gtest/gtest.h>

#include <cmath>

#include "analysis/saturation_alternatives.hpp"

namespace saltation::analysis {
namespace {

constexpr double Ls = 0.05, Ms = 0.1, dt = 0.005;  // [m], [kg/m^2], [s]

// The mass balance dM/dt = (Q_s − Q)/L_s with Q = V(t) M, integrated exactly for constant V
// and by small RK4 steps otherwise, sampled every dt over 3 s.
TransportSeries balance(double vs, double overshoot, double tau_v) {
  const auto v = [&](double t) { return vs * (1.0 + overshoot * std::exp(-t / tau_v)); };
  TransportSeries s;
  double m = 0.0, t = 0.0;
  const int sub = 50;
  const double h = dt / sub;
  const double qs = vs * Ms;
  const auto f = [&](double tt, double mm) { return (qs - v(tt) * mm) / Ls; };
  for (int i = 0; i <= 600; ++i) {
    if (i > 0) {  // from the first sample with grains aloft (V = Q/M needs M > 0)
      s.time.push_back(t);
      s.mass.push_back(m);
      s.flux.push_back(v(t) * m);
    }
    for (int k = 0; k < sub; ++k) {
      const double k1 = f(t, m), k2 = f(t + h / 2, m + h / 2 * k1), k3 = f(t + h / 2, m + h / 2 * k2), k4 = f(t + h, m + h * k3);
      m += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
      t += h;
    }
  }
  return s;
}

TEST(SaturationAlternatives, EveryEstimateRecoversLsWhenVIsConstant) {
  const double vs = 1.0;
  const auto s = balance(vs, 0.0, 1.0);
  const auto deflt = fit_saturation(s);
  ASSERT_TRUE(deflt.ok()) << deflt.message;
  EXPECT_NEAR(deflt.saturation_length.value, Ls, 1e-4);
  const auto vst = fit_saturation_at_constant_velocity(s, vs);
  ASSERT_TRUE(vst.ok()) << vst.message;
  EXPECT_NEAR(vst.saturation_length.value, Ls, 1e-4);
  const auto mb = fit_mass_balance(s);
  ASSERT_TRUE(mb.ok);
  // Central differences of an exponential sampled every dt: relative error (dt V/L_s)²/6.
  EXPECT_NEAR(mb.length, Ls, 2e-3 * Ls);
  EXPECT_NEAR(mb.saturated_flux, vs * Ms, 1e-3 * vs * Ms);
  EXPECT_EQ(window_share_above(deflt, std::vector<double>(s.time.size(), vs), vs), 0.0);
}

TEST(SaturationAlternatives, OnlyTheMassBalanceIgnoresAVelocityOvershoot) {
  // V starts 80 % above V_s and relaxes in 0.1 s: the mass balance still holds with L_s, so
  // its regression recovers L_s; the fits in X take X from V and see another length.
  const double vs = 1.0;
  const auto s = balance(vs, 0.8, 0.1);
  const auto mb = fit_mass_balance(s);
  ASSERT_TRUE(mb.ok);
  EXPECT_NEAR(mb.length, Ls, 5e-3 * Ls);
  std::vector<double> v;
  for (std::size_t i = 0; i < s.time.size(); ++i) v.push_back(s.flux[i] / s.mass[i]);
  const auto deflt = fit_saturation(s);
  ASSERT_TRUE(deflt.has_estimates()) << deflt.message;
  EXPECT_GT(std::abs(deflt.saturation_length.value - Ls), 0.05 * Ls);  // the mapping's error is visible
  const double share = window_share_above(deflt, v, vs);
  EXPECT_GT(share, 0.0);  // part of the window lies in the overshoot
  EXPECT_LT(share, 1.0);
}

TEST(SaturationAlternatives, NoTransportOrTooFewPointsGiveNoLength) {
  TransportSeries flat;
  for (int i = 0; i < 50; ++i) flat.time.push_back(i * dt), flat.mass.push_back(0.0), flat.flux.push_back(0.0);
  EXPECT_FALSE(fit_mass_balance(flat).ok);
  const auto s = balance(1.0, 0.0, 1.0);
  EXPECT_FALSE(fit_mass_balance(s, 0.2, 1.0 / 3.0, 100000).ok);
  SaturationFit none;
  EXPECT_TRUE(std::isnan(window_share_above(none, {}, 1.0)));
}

}  // namespace
}  // namespace saltation::analysis
