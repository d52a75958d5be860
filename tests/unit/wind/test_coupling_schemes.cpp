#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "cloud_run.hpp"

using namespace saltation;
using namespace saltation::wind::test;
using wind::WindParams;

namespace {
constexpr std::uint64_t kSeed = 977;
constexpr double kDt = 2e-5;  // [s] 4x the DEM step: the cloud moves 4x further per step
}  // namespace

TEST(CouplingSchemes, ExplicitPassIsDetectedAndStopped) {
  // model.md §5: ten grains at 1 m/s in a ~20 m/s wind take ~4 rho u*^2 of drag, and the
  // single explicit pass oscillates from the first step.
  WindParams p;
  p.coupling = wind::Coupling::Explicit;
  int last_step = -1;
  try {
    (void)run_cloud(p, 10, 0, kDt, 2000, kSeed, [&](int step, const wind::WindStepReport&) { last_step = step; });
    FAIL() << "the explicit pass ran 2000 steps without being stopped";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("explicit"), std::string::npos) << what;
    EXPECT_NE(what.find("root-find"), std::string::npos) << what;
    EXPECT_NE(what.find("t = "), std::string::npos) << what;
    std::printf("explicit stopped after %d steps: %s\n", last_step + 1, what.c_str());
    EXPECT_LT(last_step, 50);
  }
}

TEST(CouplingSchemes, RootFindConvergesAtEveryStepOfASaltatingCloud) {
  // 2000 steps (0.04 s) from the launch; the slow test runs 0.5 s.
  for (int extra : {0, 150}) {
    const auto stats = run_cloud(WindParams{}, 10, extra, kDt, 2000, kSeed);
    EXPECT_EQ(stats.unconverged_steps, 0) << extra;
    std::printf("root-find, %d grains aloft: mean %.2f sweeps/step, max %d, max tau_b = %.3f rho u*^2\n",
                10 + extra, double(stats.total_sweeps) / stats.steps, stats.max_sweeps,
                stats.max_bed_stress_ratio);
    EXPECT_LE(stats.max_sweeps, WindParams{}.max_sweeps);
  }
}

namespace {
struct RelaxationCheck {
  double slope;  ///< R'(tau*) [-]
  std::vector<double> error;  ///< tau_b(step) - tau* [Pa]
};

// Frozen grains, relaxed field starting from clear air. Near the root the bed stress error
// obeys e_n+1 = (1 - w R') e_n, R' = dR/dtau_b >= 1, so the response time is dt/(w R'); R' -> 1
// when the drag hardly depends on the wind (model.md §5's "fluid response time dt/w").
RelaxationCheck relax_frozen(const core::ParticleState& s, double w, int steps) {
  const auto box = paper_box();
  const double h = 3.5 * kDiameter;
  WindParams p;
  p.coupling = wind::Coupling::TimeRelaxation;
  p.relaxation_weight = w;
  WindParams exact;
  exact.tolerance = 1e-14;  // tau* must be far more accurate than the errors measured
  wind::CoupledWind relaxed(p, box), root(exact, box);
  const auto n = static_cast<Eigen::Index>(s.size());
  Eigen::Matrix3Xd f = Eigen::Matrix3Xd::Zero(3, n);
  const double tau_star = root.apply(s, s.velocity, h, 0.0, f).bed_particle_stress;
  const double dtau = 1e-6 * tau_star;
  RelaxationCheck check;
  check.slope = (root.residual(s, s.velocity, h, tau_star + dtau) -
                 root.residual(s, s.velocity, h, tau_star - dtau)) / (2 * dtau);
  for (int step = 0; step < steps; ++step) {
    f.setZero();
    check.error.push_back(relaxed.apply(s, s.velocity, h, step * 1e-5, f).bed_particle_stress - tau_star);
  }
  return check;
}
// The map is linear to O(e/tau*); from step 40 on e/tau* < 1e-2.
constexpr double kLinearisation = 2e-3;
}  // namespace

TEST(CouplingSchemes, TimeRelaxationRespondsInDtOverWTimesTheFeedback) {
  core::Rng rng(kSeed);
  core::ParticleState s;
  const double h = 3.5 * kDiameter;
  add_cloud(s, paper_box(), rng, 3, h + 30 * kDiameter, h + 40 * kDiameter, 2.0, 3.0, 0.5);
  const double w = 0.05;
  const auto check = relax_frozen(s, w, 200);
  EXPECT_GT(check.slope, 1.5);  // three grains in a 20 m/s wind: strong feedback
  for (int step = 40; step < 120; ++step)
    ASSERT_NEAR(check.error[step + 1] / check.error[step], 1.0 - w * check.slope, kLinearisation) << step;
  std::printf("relaxation w = %.2f, strong feedback: R' = %.4f, factor/step %.4f\n", w, check.slope,
              check.error[100] / check.error[99]);
}

TEST(CouplingSchemes, TimeRelaxationRespondsInDtOverWForWeakFeedback) {
  // One grain moving 0.05 m/s slower than the clear-air wind at its height: its drag hardly
  // changes with the wind, R' ~ 1, and the error e-folds in 1/w steps.
  core::ParticleState s;
  const double h = 3.5 * kDiameter, z = h + 30 * kDiameter;
  s.add_grain(Eigen::Vector3d(1e-3, 1e-4, z), kDiameter, kGrainDensity);
  const WindParams p;
  s.velocity(0, 0) = p.shear_velocity / p.von_karman * std::log((z - h) / p.roughness_length) - 0.05;
  const double w = 0.05;
  const auto check = relax_frozen(s, w, 120);
  // Even a grain at the wind's speed feels the Stokes drag 4 pi rho nu d per unit u_r, so
  // R' - 1 = (that rate) du/dtau_b / (L W) ~ 0.02 for one grain here.
  constexpr double kStokesFloor = 0.05;
  EXPECT_NEAR(check.slope, 1.0, kStokesFloor);
  // Over 1/w steps the error falls by (1 - w R')^(1/w) ~ e^-R' (about e^-1).
  const int efold = static_cast<int>(std::lround(1.0 / w));
  EXPECT_NEAR(check.error[10 + efold] / check.error[10], std::pow(1.0 - w * check.slope, efold),
              kLinearisation);
  EXPECT_NEAR(check.error[10 + efold] / check.error[10], std::exp(-1.0), 0.05);
  for (int step = 10; step < 100; ++step)
    ASSERT_NEAR(check.error[step + 1] / check.error[step], 1.0 - w * check.slope, kLinearisation) << step;
}

TEST(CouplingSchemes, UpdateIntervalHoldsTheProfile) {
  WindParams p;
  p.update_interval = 10 * kDt;
  std::vector<bool> updated;
  (void)run_cloud(p, 10, 20, kDt, 35, kSeed,
                  [&](int, const wind::WindStepReport& r) { updated.push_back(r.profile_updated); });
  for (int step = 0; step < 35; ++step) EXPECT_EQ(updated[step], step % 10 == 0) << step;
}
