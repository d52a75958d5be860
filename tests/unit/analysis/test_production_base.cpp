// The production-rate base (issue 27 §4) on profiles with a known answer: τ_p and ⟨v_x⟩ given
// in closed form, the wind integrated from Eq. (1) with that τ_p, so that the function must
// recover τ_p from the wind to find the peak of τ_p d⟨v_x⟩/dz.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "analysis/production_base.hpp"

namespace saltation::analysis {
namespace {

constexpr double us = 0.5, kappa = 0.4, z0 = 200e-6 / 30;

double tau_share(double z) { return std::exp(-z / 2e-3); }                      // τ_p/(ρ_f u*²)
double velocity(double z) { return 2.0 / (1.0 + std::exp(-(z - 1.5e-3) / 3e-4)); }  // ⟨v_x⟩ [m/s]
double shear(double z) {
  const double e = std::exp(-(z - 1.5e-3) / 3e-4);
  return 2.0 * e / (3e-4 * (1.0 + e) * (1.0 + e));
}

struct Profiles {
  std::vector<double> z, rho, mom, u;
};

Profiles profiles(double dz) {
  Profiles p;
  double u = 0.0, z = z0;
  for (int i = 0; i < 400; ++i) {
    const double zc = (i + 0.5) * dz;
    // u from Eq. (1) by small midpoint steps up to the bin centre.
    while (z < zc) {
      const double h = std::min(dz / 50, zc - z);
      const double zm = z + h / 2;
      u += h * us / (kappa * zm) * std::sqrt(1.0 - tau_share(zm));
      z += h;
    }
    p.z.push_back(zc);
    p.u.push_back(zc > z0 ? u : 0.0);
    p.rho.push_back(500.0 * std::exp(-zc / 1e-3));
    p.mom.push_back(p.rho.back() * velocity(zc));
  }
  return p;
}

TEST(ProductionBase, FindsThePeakOfTauTimesShearFromTheWindAlone) {
  const double dz = 1e-5;
  const auto p = profiles(dz);
  // The true peak of τ_p d⟨v_x⟩/dz, on the same bins.
  double best = -1, at = 0;
  for (double z : p.z)
    if (z > z0 && tau_share(z) * shear(z) > best) best = tau_share(z) * shear(z), at = z;
  const auto r = production_peak(p.z, p.rho, p.mom, p.u, us, kappa, z0);
  ASSERT_TRUE(r.found) << r.message;
  EXPECT_NEAR(r.height, at, 1.01 * dz);  // within a bin of the truth
  EXPECT_NEAR(r.production, best, 0.01 * best);
  EXPECT_LT(r.height, 1.5e-3);  // the decaying stress pulls the peak below the shear's
}

TEST(ProductionBase, NoGrainsOrNoShearIsNotFound) {
  auto p = profiles(1e-5);
  auto empty = p;
  std::fill(empty.rho.begin(), empty.rho.end(), 0.0);
  EXPECT_FALSE(production_peak(empty.z, empty.rho, empty.mom, empty.u, us, kappa, z0).found);
  auto still = p;
  for (std::size_t i = 0; i < still.mom.size(); ++i) still.mom[i] = 0.0;
  EXPECT_FALSE(production_peak(still.z, still.rho, still.mom, still.u, us, kappa, z0).found);
  EXPECT_FALSE(production_peak({}, {}, {}, {}, us, kappa, z0).found);
}

}  // namespace
}  // namespace saltation::analysis
