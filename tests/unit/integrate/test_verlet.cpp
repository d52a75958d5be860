// The integrator against exact solutions (style.md: openmm's TestVerletIntegrator).
#include <gtest/gtest.h>

#include <cmath>

#include "core/particle_state.hpp"
#include "integrate/verlet.hpp"

namespace {
using namespace saltation::integrate;

// One kick-drift-kick step of a single free grain under force f(x).
template <class Force>
void kdk(Eigen::Matrix3Xd& x, Eigen::Matrix3Xd& v, Eigen::Matrix3Xd& f, const Eigen::VectorXd& w,
         double dt, Force force) {
  kick(v, f, w, 0.5 * dt);
  drift(x, v, dt);
  f = force(x);
  kick(v, f, w, 0.5 * dt);
}

TEST(Verlet, ExactUnderConstantForce) {
  const double m = 2.0, dt = 1e-3;
  const Eigen::Vector3d a(0.5, -1.0, -9.81), x0(1, 2, 3), v0(0.3, 0.2, 5.0);
  Eigen::Matrix3Xd x = x0, v = v0, f = m * a;
  const Eigen::VectorXd w = Eigen::VectorXd::Constant(1, 1.0 / m);
  const int n = 1000;
  for (int i = 0; i < n; ++i) kdk(x, v, f, w, dt, [&](const Eigen::Matrix3Xd&) { return Eigen::Matrix3Xd(m * a); });
  const double t = n * dt;
  // Exact for a quadratic trajectory; only rounding accumulates (~n ulps of |x|).
  constexpr double kAccumulatedRounding = 1e-12;
  EXPECT_LT((x.col(0) - (x0 + v0 * t + 0.5 * a * t * t)).norm(), kAccumulatedRounding * 10);
  EXPECT_LT((v.col(0) - (v0 + a * t)).norm(), kAccumulatedRounding * 10);
}

TEST(Verlet, SecondOrderOnTheHarmonicOscillator) {
  const double k = 3.0, m = 0.7, omega = std::sqrt(k / m), t_end = 10.0;
  auto error_at = [&](double dt) {
    Eigen::Matrix3Xd x = Eigen::Vector3d(1.0, 0, 0), v = Eigen::Vector3d(0, 0, 0);
    Eigen::Matrix3Xd f = -k * x;
    const Eigen::VectorXd w = Eigen::VectorXd::Constant(1, 1.0 / m);
    const auto n = static_cast<int>(std::lround(t_end / dt));
    for (int i = 0; i < n; ++i) kdk(x, v, f, w, dt, [&](const Eigen::Matrix3Xd& p) { return Eigen::Matrix3Xd(-k * p); });
    return std::hypot(x(0, 0) - std::cos(omega * t_end), v(0, 0) / omega + std::sin(omega * t_end));
  };
  const double dt = t_end / 2000;
  const double e1 = error_at(dt), e2 = error_at(dt / 2), e4 = error_at(dt / 4);
  // Second order: halving dt divides the error by 4 (to within the next order's share).
  EXPECT_NEAR(e1 / e2, 4.0, 0.1);
  EXPECT_NEAR(e2 / e4, 4.0, 0.1);
  EXPECT_LT(e1, std::pow(omega * dt, 2) * omega * t_end);  // phase error ~ (omega dt)^2 omega t / 24
}

TEST(Verlet, AGrainWithZeroInverseMassStaysPut) {
  Eigen::Matrix3Xd v = Eigen::Matrix3Xd::Zero(3, 2), f = Eigen::Matrix3Xd::Ones(3, 2);
  Eigen::VectorXd w(2);
  w << 0.0, 2.0;
  kick(v, f, w, 0.5);
  EXPECT_EQ(v.col(0).norm(), 0.0);
  EXPECT_EQ(v.col(1), Eigen::Vector3d::Ones());
}

TEST(TimeStep, DefaultsGiveAbout4point6Microseconds) {
  const double m_min = saltation::core::sphere_mass(0.7 * 200e-6, 2650.0);
  const double dt = time_step_for(saltation::contact::ContactParams{}, m_min);
  EXPECT_NEAR(dt, 4.6e-6, 0.05e-6);  // model.md §3
  EXPECT_NEAR(time_step_for(saltation::contact::ContactParams{}, m_min, 60), dt / 2, 1e-20);
  EXPECT_THROW((void)time_step_for(saltation::contact::ContactParams{}, m_min, 9), std::invalid_argument);
  EXPECT_THROW((void)time_step_for(saltation::contact::ContactParams{}, -1.0), std::invalid_argument);
}

TEST(TimeStep, TheStifferOrLighterWallContactCanSetTheStep) {
  const double m = saltation::core::sphere_mass(200e-6, 2650.0);
  saltation::contact::ContactParams p;
  const double pair_limited = time_step_for(p, m);
  p.wall_stiffness = 100.0;  // wall contact now 10x shorter than the pair's
  EXPECT_LT(time_step_for(p, m), 0.2 * pair_limited);
}

}  // namespace
