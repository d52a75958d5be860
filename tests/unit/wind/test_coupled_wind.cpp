#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "wind/coupled_wind.hpp"
#include "wind_test_support.hpp"

using namespace saltation;
using namespace saltation::wind::test;
using wind::CoupledWind;
using wind::WindParams;

namespace {
constexpr std::uint64_t kSeed = 20150101;
// Sums of a few hundred drags in different orders, and logs summed over segments.
constexpr double kRoundOff = 1e-12;

double stress_scale(const WindParams& p) {
  return p.drag.fluid_density * p.shear_velocity * p.shear_velocity;
}

// A bed of 300 grains below h (never aloft) plus a cloud of `aloft` grains.
core::ParticleState bed_and_cloud(core::Rng& rng, int aloft, double h, double z_hi, double vx_lo = 0.0,
                                  double vx_hi = 8.0) {
  core::ParticleState s;
  const auto box = paper_box();
  add_cloud(s, box, rng, 300, 0.5 * kDiameter, h - 0.5 * kDiameter, -0.01, 0.01, 0.01);
  add_cloud(s, box, rng, aloft, h + 0.2 * kDiameter, z_hi, vx_lo, vx_hi, 1.0);
  return s;
}

Eigen::Matrix3Xd zero_forces(const core::ParticleState& s) {
  return Eigen::Matrix3Xd::Zero(3, static_cast<Eigen::Index>(s.size()));
}
}  // namespace

TEST(CoupledWind, NoGrainsAloftGivesTheExactLogLaw) {
  core::Rng rng(kSeed);
  const double h = 3.5 * kDiameter;
  auto s = bed_and_cloud(rng, 0, h, h);
  CoupledWind wind(WindParams{}, paper_box());
  auto f = zero_forces(s);
  const auto report = wind.apply(s, s.velocity, h, 0.0, f);
  EXPECT_EQ(report.sweeps, 0);
  EXPECT_TRUE(report.converged);
  EXPECT_EQ(report.grains_aloft, 0u);
  EXPECT_EQ(f, zero_forces(s));  // bed grains feel no drag by default
  const WindParams p;
  const double c = p.shear_velocity / p.von_karman;
  for (double z : {h + 1e-5, h + 1e-3, h + 0.05})
    EXPECT_NEAR(wind.wind_speed(z), c * std::log((z - h) / p.roughness_length), kRoundOff * 30);
  EXPECT_DOUBLE_EQ(report.fluid_bed_stress, stress_scale(p));
}

TEST(CoupledWind, AllGrainsOptionDragsBedGrainsThroughStillAir) {
  core::Rng rng(kSeed);
  const double h = 3.5 * kDiameter;
  auto s = bed_and_cloud(rng, 0, h, h);
  WindParams p;
  p.drag_application = wind::DragApplication::AllGrains;
  CoupledWind wind(p, paper_box());
  auto f = zero_forces(s);
  (void)wind.apply(s, s.velocity, h, 0.0, f);
  for (Eigen::Index i = 0; i < f.cols(); i += 37) {
    const Eigen::Vector3d expected = wind::drag_force(2 * s.radius[i], -s.velocity.col(i), p.drag);
    EXPECT_LT((f.col(i) - expected).norm(), kRoundOff * expected.norm());
  }
}

TEST(CoupledWind, ConvergedProfileSatisfiesEquationOneWithTheAppliedDrag) {
  core::Rng rng(kSeed + 1);
  const double h = 3.5 * kDiameter;
  auto s = bed_and_cloud(rng, 150, h, h + 60 * kDiameter);
  const WindParams p;
  const auto box = paper_box();
  CoupledWind wind(p, box);
  auto f = zero_forces(s);
  const auto report = wind.apply(s, s.velocity, h, 0.0, f);
  ASSERT_TRUE(report.converged);
  EXPECT_LT(std::abs(report.residual), p.tolerance * stress_scale(p));
  // Eq. (1) rebuilt independently from the forces that were applied (tau_p at a cell's
  // bottom face = drag of every grain at or above it / L W), with grids ending at three
  // different heights above the highest grain.
  auto stress = [&](double z) {
    double sum = 0.0;
    for (Eigen::Index i = 0; i < f.cols(); ++i)
      if (s.position(2, i) >= z) sum += f(0, i);
    return sum / box.footprint();
  };
  for (double top : {h + 61 * kDiameter, h + 100 * kDiameter, h + 400 * kDiameter}) {
    const auto reference = wind::prescribed_stress_profile(p, h, stress, top);
    for (double z = h; z < h + 120 * kDiameter; z += 0.37 * kDiameter)
      ASSERT_NEAR(wind.wind_speed(z), reference.wind_speed(z), kRoundOff * 30) << z << " " << top;
  }
  // Each grain's drag is the drag at the profile's wind at its height, up to the root's
  // tolerance: |R| < 1e-6 rho u*^2 shifts S by < 1e-6/S^2 and u by that times a log ~ 10.
  constexpr double kRootTolerance = 1e-4;
  for (Eigen::Index i = 300; i < f.cols(); ++i) {
    const Eigen::Vector3d ur =
        Eigen::Vector3d(wind.wind_speed(s.position(2, i)), 0, 0) - s.velocity.col(i);
    const Eigen::Vector3d expected = wind::drag_force(2 * s.radius[i], ur, p.drag);
    EXPECT_LT((f.col(i) - expected).norm(), kRootTolerance * expected.norm() + 1e-15) << i;
  }
}

TEST(CoupledWind, MomentumBalanceAtTheBed) {
  core::Rng rng(kSeed + 2);
  const double h = 3.5 * kDiameter;
  for (int aloft : {10, 80, 200}) {
    auto s = bed_and_cloud(rng, aloft, h, h + 80 * kDiameter);
    const WindParams p;
    const auto box = paper_box();
    CoupledWind wind(p, box);
    auto f = zero_forces(s);
    const auto report = wind.apply(s, s.velocity, h, 0.0, f);
    const double sum_x = f.row(0).sum();
    // Independently of the coupling's own sums: the drag each grain aloft must feel, from
    // the drag law at the profile's wind at its height, summed here, is the momentum the
    // wind loses at the bed: rho_f u*^2 - tau_f(h + z_0) (model.md §5). Each drag is right to
    // the root's tolerance (|R| < 1e-6 rho u*^2 moves u by < 1e-4 relative: see
    // ConvergedProfileSatisfiesEquationOneWithTheAppliedDrag).
    constexpr double kRootTolerance = 1e-4;
    double expected_drag = 0.0;
    for (Eigen::Index i = 0; i < f.cols(); ++i) {
      if (s.position(2, i) <= h + p.roughness_length) continue;  // in the bed: no drag
      const Eigen::Vector3d ur = Eigen::Vector3d(wind.wind_speed(s.position(2, i)), 0, 0) - s.velocity.col(i);
      expected_drag += wind::drag_force(2 * s.radius[i], ur, p.drag).x();
    }
    ASSERT_GT(expected_drag, 0.0) << aloft;
    EXPECT_NEAR(stress_scale(p) - report.fluid_bed_stress, expected_drag / box.footprint(),
                kRootTolerance * expected_drag / box.footprint()) << aloft;
    EXPECT_NEAR(sum_x, expected_drag, kRootTolerance * expected_drag) << aloft;
    // ...and the profile's slope at the bed is Eq. (1) with that stress.
    const double z1 = h + p.roughness_length * 1.0001, z2 = h + p.roughness_length * 1.0002;
    const double slope = (wind.wind_speed(z2) - wind.wind_speed(z1)) /
                         std::log((z2 - h) / (z1 - h)) * p.von_karman / p.shear_velocity;
    const double ratio = sum_x / box.footprint() / stress_scale(p);
    constexpr double kDifferenceQuotient = 1e-8;  // log of 1e-4 apart, u ~ 1e-4 m/s
    ASSERT_LT(ratio, 1.0) << aloft;  // these clouds do not saturate the bed stress
    EXPECT_NEAR(slope, std::sqrt(1.0 - ratio), kDifferenceQuotient) << aloft;
  }
}

namespace {
// R on a ladder of tau_b values must rise with slope >= 1 (R = tau_b - D/A, D non-increasing).
void expect_monotone_residual(CoupledWind& wind, const core::ParticleState& s, double h,
                              const std::string& what) {
  const double scale = stress_scale(wind.params());
  double previous_tau = -3.0 * scale;
  double previous = wind.residual(s, s.velocity, h, previous_tau);
  // Slope >= 1 up to the round-off of subtracting a few hundred drags.
  constexpr double kSlopeRoundOff = 1e-9;
  for (int k = 1; k <= 1300; ++k) {
    const double tau = -3.0 * scale + k * 0.01 * scale;
    const double r = wind.residual(s, s.velocity, h, tau);
    ASSERT_GT(r - previous, (1.0 - kSlopeRoundOff) * (tau - previous_tau) - kSlopeRoundOff * scale)
        << what << " at tau_b = " << tau / scale << " rho u*^2";
    previous = r;
    previous_tau = tau;
  }
}
}  // namespace

TEST(CoupledWind, ResidualIsMonotoneOnRandomAndAdversarialConfigurations) {
  const double h = 3.5 * kDiameter;
  for (auto option : {wind::ImaginaryRoot::NegativeRoot, wind::ImaginaryRoot::Zero}) {
    WindParams p;
    p.imaginary_root = option;
    CoupledWind wind(p, paper_box());
    const std::string name = wind::to_string(option);
    core::Rng rng(kSeed + 3);
    for (int trial = 0; trial < 4; ++trial) {
      // Downwind and upwind movers, some faster than the wind.
      auto s = bed_and_cloud(rng, 50 + 50 * trial, h, h + 40 * kDiameter, -5.0, 25.0);
      expect_monotone_residual(wind, s, h, name + " random " + std::to_string(trial));
    }
    auto faces = bed_and_cloud(rng, 60, h, h + 30 * kDiameter);
    for (Eigen::Index i = 300; i < faces.position.cols(); ++i)  // exactly on cell faces
      faces.position(2, i) = h + (p.roughness_length + static_cast<double>(i % 40) * p.grid_spacing);
    expect_monotone_residual(wind, faces, h, name + " faces");
    auto one_cell = bed_and_cloud(rng, 100, h, h + 30 * kDiameter);
    for (Eigen::Index i = 300; i < one_cell.position.cols(); ++i)
      one_cell.position(2, i) = h + p.roughness_length + 0.5 * p.grid_spacing;
    expect_monotone_residual(wind, one_cell, h, name + " one cell");
    auto top = bed_and_cloud(rng, 30, h, h + 10 * kDiameter);
    top.position(2, 310) = h + 399 * kDiameter;  // a lone grain at the top of the box
    expect_monotone_residual(wind, top, h, name + " top");
  }
}

TEST(CoupledWind, ImaginaryRootCellsAreCountedForBothOptions) {
  // Grains blown upwind at 6 m/s just above the bed take more than rho u*^2 even where
  // the wind is zero, so the consistent profile must take the imaginary branch.
  const double h = 3.5 * kDiameter;
  for (auto option : {wind::ImaginaryRoot::NegativeRoot, wind::ImaginaryRoot::Zero}) {
    core::Rng rng(kSeed + 4);
    auto s = bed_and_cloud(rng, 0, h, h);
    add_cloud(s, paper_box(), rng, 60, h + 0.3 * kDiameter, h + 3 * kDiameter, -6.0, -6.0, 0.0);
    WindParams p;
    p.imaginary_root = option;
    CoupledWind wind(p, paper_box());
    auto f = zero_forces(s);
    const auto report = wind.apply(s, s.velocity, h, 0.0, f);
    EXPECT_TRUE(report.converged) << wind::to_string(option);
    EXPECT_GT(report.bed_particle_stress, stress_scale(p));
    EXPECT_GT(report.imaginary_root_cells, 0u) << wind::to_string(option);
    EXPECT_EQ(report.imaginary_root_cells, wind.profile().imaginary_root_cells());
    EXPECT_EQ(wind.wind_speed(h + 0.5 * kDiameter), 0.0);  // S <= 0 from u = 0 stays at 0
  }
}

TEST(CoupledWind, ResultDoesNotDependOnGrainOrder) {
  core::Rng rng(kSeed + 5);
  const double h = 3.5 * kDiameter;
  auto s = bed_and_cloud(rng, 120, h, h + 50 * kDiameter);
  CoupledWind a(WindParams{}, paper_box()), b(WindParams{}, paper_box());
  auto fa = zero_forces(s);
  (void)a.apply(s, s.velocity, h, 0.0, fa);
  // Reverse the grain order.
  core::ParticleState r = s;
  const auto n = static_cast<Eigen::Index>(s.size());
  for (Eigen::Index i = 0; i < n; ++i) {
    r.position.col(i) = s.position.col(n - 1 - i);
    r.velocity.col(i) = s.velocity.col(n - 1 - i);
    r.radius[i] = s.radius[n - 1 - i];
  }
  auto fb = zero_forces(r);
  (void)b.apply(r, r.velocity, h, 0.0, fb);
  for (Eigen::Index i = 0; i < n; ++i) ASSERT_EQ(fa.col(i), fb.col(n - 1 - i)) << i;
}

TEST(CoupledWind, KeptDragFactorsFollowTheGrains) {
  // The wind keeps each grain's drag factors between steps; a state whose grains changed
  // (other radii at the same indices, then fewer grains) must give exactly what a fresh
  // wind gives, i.e. the kept factors are never stale.
  core::Rng rng(kSeed + 6);
  const double h = 3.5 * kDiameter;
  auto s = bed_and_cloud(rng, 120, h, h + 50 * kDiameter);
  CoupledWind used(WindParams{}, paper_box());
  auto f = zero_forces(s);
  (void)used.apply(s, s.velocity, h, 0.0, f);
  core::ParticleState other = s;
  for (Eigen::Index i = 0; i < other.radius.size(); ++i) other.radius[i] *= 1.0 + 0.1 * static_cast<double>(i % 3);
  core::ParticleState fewer = bed_and_cloud(rng, 60, h, h + 50 * kDiameter);
  for (const core::ParticleState* t : {&other, &fewer}) {
    used.reset();  // the same warm start as a fresh wind; the kept factors stay
    CoupledWind fresh(WindParams{}, paper_box());
    auto fu = zero_forces(*t), ff = zero_forces(*t);
    (void)used.apply(*t, t->velocity, h, 0.0, fu);
    (void)fresh.apply(*t, t->velocity, h, 0.0, ff);
    for (Eigen::Index i = 0; i < fu.cols(); ++i) ASSERT_EQ(fu.col(i), ff.col(i)) << i;
  }
}

TEST(CoupledWind, ValidationListsEveryProblem) {
  WindParams p;
  EXPECT_TRUE(p.validate().empty());
  p.shear_velocity = -1.0;
  p.grid_spacing = 0.0;
  p.relaxation_weight = 1.5;
  p.drag.fluid_density = 0.0;
  const auto problems = p.validate();
  EXPECT_EQ(problems.size(), 4u);
  EXPECT_THROW(CoupledWind(p, paper_box()), std::invalid_argument);
  try {
    CoupledWind w(p, paper_box());
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("wind.shear_velocity = -1"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("wind.drag.fluid_density = 0"), std::string::npos);
  }
}

// The root finder's second guess is a Newton step with the first sweep's dR/dtau_b; where
// that slope is not finite or below 1 it divides by the slope remembered from the previous
// step (a secant) instead. That slope is solver memory: save_state()/restore_state() must
// carry it bit for bit, and a slope below 1 (a guess that could leave the exact bracket) is
// refused. (TheSweepsSlopeIsTheDerivativeOfTheResidual checks the Newton slope itself.)
TEST(CoupledWind, TheRememberedSlopeIsCheckpointed) {
  core::Rng rng(kSeed + 7);
  const double h = 3.5 * kDiameter;
  auto s = bed_and_cloud(rng, 250, h, h + 60 * kDiameter, 1.0, 6.0);
  const WindParams p;
  const auto box = paper_box();
  CoupledWind wind(p, box);
  auto f = zero_forces(s);
  ASSERT_TRUE(wind.apply(s, s.velocity, h, 0.0, f).converged);
  const std::vector<double> saved = wind.save_state();
  EXPECT_GT(saved.back(), 1.0);  // the drag falls as tau_b rises: dR/dtau_b = 1 - dD/dtau_b > 1
  CoupledWind restored(p, box);
  restored.restore_state(saved);
  EXPECT_EQ(restored.save_state(), saved);
  // Both continue identically: the same forces in the next step.
  auto later = s;
  later.velocity.row(0) *= 0.97;
  auto f1 = zero_forces(later), f2 = zero_forces(later);
  const auto r1 = wind.apply(later, later.velocity, h, 1e-5, f1);
  const auto r2 = restored.apply(later, later.velocity, h, 1e-5, f2);
  EXPECT_TRUE(r1.converged);
  EXPECT_EQ(r1.sweeps, r2.sweeps);
  EXPECT_EQ(f1, f2);

  std::vector<double> bad = saved;
  bad.back() = 0.5;
  CoupledWind w(p, box);
  EXPECT_THROW(w.restore_state(bad), std::invalid_argument);
}

// gather() starts from the previous step's order of the grains aloft; whatever that order,
// the sweep must see the grains exactly as a fresh object sorts them: the same bits.
TEST(CoupledWind, TheGrainsAreSortedAsAfreshWhateverTheLastStepsOrder) {
  core::Rng rng(kSeed + 9);
  const double h = 3.5 * kDiameter;
  auto a = bed_and_cloud(rng, 200, h, h + 60 * kDiameter);
  const WindParams p;
  const auto box = paper_box();
  for (const int newcomers : {3, 100}) {  // below and above the insertion-sort limit
    auto b = a;
    for (Eigen::Index i = 300; i < b.position.cols(); ++i)  // the cloud moves, its order shuffles
      b.position(2, i) += core::uniform(rng, -2.0, 2.0) * kDiameter;
    for (int k = 0; k < newcomers; ++k)  // bed grains rise above h + z_0, some aloft ones sink
      b.position(2, k) = h + core::uniform(rng, 0.1, 30.0) * kDiameter;
    b.position(2, 350) = 0.5 * h;
    for (Eigen::Index i = 0; i < b.position.cols(); ++i)
      b.position(2, i) = std::max(b.position(2, i), 0.5 * kDiameter);
    CoupledWind reused(p, box), fresh(p, box);
    (void)reused.residual(a, a.velocity, h, 0.1);
    const double tau = 0.3 * stress_scale(p);
    EXPECT_EQ(reused.residual(b, b.velocity, h, tau), fresh.residual(b, b.velocity, h, tau)) << newcomers;
    // A smaller state than the one gathered before (a grain index beyond its end).
    core::ParticleState smaller = b;
    smaller.resize(b.size() - 5);  // keeps the first grains as they are
    CoupledWind fresh_small(p, box);
    EXPECT_EQ(reused.residual(smaller, smaller.velocity, h, tau),
              fresh_small.residual(smaller, smaller.velocity, h, tau)) << newcomers;
  }
}

// The root finder's Newton step needs dR/dtau_b from the first sweep: it must be the
// derivative of R (central differences, away from the kinks where u = max(0, ...) switches),
// be >= 1 (so the step stays in the exact bracket), and leave R itself the same bits.
TEST(CoupledWind, TheSweepsSlopeIsTheDerivativeOfTheResidual) {
  const auto box = paper_box();
  for (const auto option : {wind::ImaginaryRoot::NegativeRoot, wind::ImaginaryRoot::Zero}) {
    for (const int aloft : {20, 150, 400}) {
      core::Rng rng(kSeed + 11 + static_cast<std::uint64_t>(aloft));
      const double h = 3.5 * kDiameter;
      auto s = bed_and_cloud(rng, aloft, h, h + 60 * kDiameter, -1.0, 8.0);
      WindParams p;
      p.imaginary_root = option;
      CoupledWind wind(p, box);
      // Below and above rho u*^2 (the imaginary-root branch for the lowest cells).
      for (const double fraction : {-0.3, 0.1, 0.5, 0.9, 1.2, 1.6}) {
        const double tau = fraction * stress_scale(p);
        const auto [r, slope] = wind.residual_and_slope(s, s.velocity, h, tau);
        EXPECT_EQ(r, wind.residual(s, s.velocity, h, tau));
        const double step = 1e-6 * stress_scale(p);
        const double numeric = (wind.residual(s, s.velocity, h, tau + step) -
                                wind.residual(s, s.velocity, h, tau - step)) / (2.0 * step);
        EXPECT_GE(slope, 1.0) << fraction << " " << aloft;
        EXPECT_NEAR(slope, numeric, 1e-4 * numeric) << "tau = " << fraction << " rho u*^2, " << aloft << " aloft";
      }
    }
  }
}
