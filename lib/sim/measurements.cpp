#include "sim/measurements.hpp"

#include <cmath>

namespace saltation::sim {

Transport measure_transport(const core::ParticleState& state, const core::PeriodicBox& box,
                            double height, double min_speed) {
  Transport t;
  const double min_speed2 = min_speed * min_speed;
  for (Eigen::Index i = 0; i < state.position.cols(); ++i) {
    if (state.position(2, i) <= height) continue;
    if (min_speed > 0.0 && state.velocity.col(i).squaredNorm() <= min_speed2) continue;
    const double m = state.mass[i], vx = state.velocity(0, i);
    t.mass += m;
    t.flux += m * vx;
    t.second_moment += m * vx * vx;
    ++t.grains;
  }
  const double area = box.footprint();
  t.mass /= area;
  t.flux /= area;
  t.second_moment /= area;
  return t;
}

Profiles measure_profiles(const core::ParticleState& state, const core::PeriodicBox& box,
                          double bin_height, std::size_t bins) {
  Profiles p;
  p.bin_height = bin_height;
  p.density.assign(bins, 0.0);
  p.momentum.assign(bins, 0.0);
  p.second_moment.assign(bins, 0.0);
  p.wind.assign(bins, 0.0);
  for (Eigen::Index i = 0; i < state.position.cols(); ++i) {
    const double z = state.position(2, i);
    if (z < 0.0) continue;
    const auto bin = static_cast<std::size_t>(z / bin_height);
    if (bin >= bins) continue;
    const double m = state.mass[i], vx = state.velocity(0, i);
    p.density[bin] += m;
    p.momentum[bin] += m * vx;
    p.second_moment[bin] += m * vx * vx;
  }
  const double volume = box.footprint() * bin_height;
  for (std::size_t b = 0; b < bins; ++b) {
    p.density[b] /= volume;
    p.momentum[b] /= volume;
    p.second_moment[b] /= volume;
  }
  return p;
}

}  // namespace saltation::sim
