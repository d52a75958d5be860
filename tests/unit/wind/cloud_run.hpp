#pragma once
// A synthetic saltation cloud for the coupling tests: grains above a fixed bed height move
// under gravity and the wind's drag only (velocity Verlet, the drag at the half-step
// velocity as in model.md §3); a grain reaching the bed rebounds at 40 degrees with 60 % of
// its speed, which keeps a hopping cloud alive without contacts.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>

#include "wind/coupled_wind.hpp"
#include "wind_test_support.hpp"

namespace saltation::wind::test {

struct CloudRunStats {
  int steps = 0;
  int total_sweeps = 0;
  int max_sweeps = 0;
  int unconverged_steps = 0;
  double max_bed_stress_ratio = 0.0;  ///< max tau_b / (rho_f u*^2)
  std::size_t imaginary_cells = 0;    ///< summed over steps
};

/// Launches `launched` grains at h + [20, 40] d with v = (1, 0, 1) m/s (model.md §7) plus
/// `extra` grains spread over h + [1, 20] d, and steps the cloud. `observe` sees each report;
/// `bed_grains` resting grains below h are included in every call (for timing), and the
/// wall time of the wind's apply() is added to *apply_seconds.
inline CloudRunStats run_cloud(const WindParams& params, int launched, int extra, double dt, int steps,
                               std::uint64_t seed,
                               const std::function<void(int, const WindStepReport&)>& observe = {},
                               int bed_grains = 0, double* apply_seconds = nullptr) {
  const auto box = paper_box();
  const double h = 3.5 * kDiameter, g = 9.81;
  core::Rng rng(seed);
  core::ParticleState s;
  add_cloud(s, box, rng, launched, h + 20 * kDiameter, h + 40 * kDiameter, 1.0, 1.0, 0.0);
  for (Eigen::Index i = 0; i < s.velocity.cols(); ++i) s.velocity(2, i) = 1.0;
  add_cloud(s, box, rng, extra, h + kDiameter, h + 20 * kDiameter, 0.0, 4.0, 1.0);
  const auto moving = static_cast<Eigen::Index>(s.size());
  // Resting bed grains below h (they never move here), as in a DEM step with ~1400 in the bed.
  add_cloud(s, box, rng, bed_grains, 0.5 * kDiameter, h - 0.5 * kDiameter, 0.0, 0.0, 0.0);
  const auto n = static_cast<Eigen::Index>(s.size());
  CoupledWind wind(params, box);
  Eigen::Matrix3Xd accel = Eigen::Matrix3Xd::Zero(3, n), force(3, n), half(3, n);
  accel.row(2).setConstant(-g);
  accel.rightCols(n - moving).setZero();  // the bed rests
  const double stress_scale = params.drag.fluid_density * params.shear_velocity * params.shear_velocity;
  CloudRunStats stats;
  for (int step = 0; step < steps; ++step) {
    s.position += dt * s.velocity + 0.5 * dt * dt * accel;
    for (Eigen::Index i = 0; i < n; ++i) box.wrap(s.position.col(i));
    half = s.velocity + 0.5 * dt * accel;
    force.setZero();
    force.row(2) = -g * s.mass.transpose();
    const auto t0 = std::chrono::steady_clock::now();
    const auto report = wind.apply(s, half, h, step * dt, force);
    if (apply_seconds)
      *apply_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    stats.total_sweeps += report.sweeps;
    stats.max_sweeps = std::max(stats.max_sweeps, report.sweeps);
    stats.unconverged_steps += report.converged ? 0 : 1;
    stats.max_bed_stress_ratio = std::max(stats.max_bed_stress_ratio, report.bed_particle_stress / stress_scale);
    stats.imaginary_cells += report.imaginary_root_cells;
    if (observe) observe(step, report);
    for (Eigen::Index i = 0; i < moving; ++i) {
      const Eigen::Vector3d a_new = force.col(i) * s.inv_mass[i];
      s.velocity.col(i) += 0.5 * dt * (accel.col(i) + a_new);
      accel.col(i) = a_new;
      if (s.position(2, i) < h + s.radius[i] && s.velocity(2, i) < 0.0) {
        const double speed = 0.6 * s.velocity.col(i).norm();
        s.velocity.col(i) = Eigen::Vector3d(speed * std::cos(0.7), 0.0, speed * std::sin(0.7));
      }
    }
    ++stats.steps;
  }
  return stats;
}

}  // namespace saltation::wind::test
