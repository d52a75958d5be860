#include "sim/measurements.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/core.h>
#include <numeric>

namespace saltation::sim {
namespace {
// Sums over grains -> per unit footprint area.
Transport per_area(Transport t, double area) {
  t.mass /= area;
  t.flux /= area;
  t.second_moment /= area;
  t.vertical_second_moment /= area;
  t.height_moment /= area;
  return t;
}
}  // namespace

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
    t.vertical_second_moment += m * state.velocity(2, i) * state.velocity(2, i);
    t.height_moment += m * (state.position(2, i) - height);
    ++t.grains;
  }
  return per_area(t, box.footprint());
}

namespace {
template <class Each>
CountingFamily counting_family_of(const core::ParticleState& state, double area, double height,
                                  const std::vector<double>& offsets,
                                  const std::vector<double>& speed_thresholds, const Each& each) {
  // One pass: each grain above h goes into the slab between two consecutive (sorted)
  // offsets; the sums above each offset are then the slab sums accumulated from the top.
  // The height moment above offset k follows from the slab sums of m and m (z - h):
  // sum m (z - h - offset_k) = sum m (z - h) - offset_k sum m.
  const std::size_t n_off = offsets.size(), n_fast = speed_thresholds.size();
  std::vector<std::size_t> order(n_off);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return offsets[a] < offsets[b]; });
  std::vector<double> sorted(n_off);
  for (std::size_t k = 0; k < n_off; ++k) sorted[k] = offsets[order[k]];
  std::vector<Transport> slab(n_off + 1);  // slab j: above sorted offsets 0..j-1 only
  std::vector<Transport> fast(n_fast);
  std::vector<double> thresholds2(n_fast);
  for (std::size_t k = 0; k < n_fast; ++k) thresholds2[k] = speed_thresholds[k] * speed_thresholds[k];
  // Compared as measure_transport compares (z > h + offset), so that a grain exactly at a
  // boundary is counted the same way by both.
  std::vector<double> bounds(n_off);
  for (std::size_t k = 0; k < n_off; ++k) bounds[k] = height + sorted[k];
  each([&](Eigen::Index i) {
    if (state.position(2, i) <= height) return;
    const double z = state.position(2, i) - height;
    const double m = state.mass[i], vx = state.velocity(0, i), vz = state.velocity(2, i);
    const auto add = [&](Transport& t) {
      t.mass += m;
      t.flux += m * vx;
      t.second_moment += m * vx * vx;
      t.vertical_second_moment += m * vz * vz;
      t.height_moment += m * z;  // relative to h here; shifted per offset below
      ++t.grains;
    };
    // Offsets are few (about ten): a linear scan beats a binary search.
    std::size_t j = 0;
    while (j < n_off && state.position(2, i) > bounds[j]) ++j;
    add(slab[j]);
    const double v2 = state.velocity.col(i).squaredNorm();
    for (std::size_t k = 0; k < n_fast; ++k)
      if (v2 > thresholds2[k]) add(fast[k]);
  });
  const auto shifted_per_area = [area](Transport t, double shift) {
    t.height_moment -= shift * t.mass;
    return per_area(t, area);
  };
  CountingFamily out;
  out.above.resize(n_off);
  Transport cumulative;
  for (std::size_t j = n_off; j-- > 0;) {  // above sorted offset j: slabs j+1 .. n_off
    const Transport& s = slab[j + 1];
    cumulative.mass += s.mass;
    cumulative.flux += s.flux;
    cumulative.second_moment += s.second_moment;
    cumulative.vertical_second_moment += s.vertical_second_moment;
    cumulative.height_moment += s.height_moment;
    cumulative.grains += s.grains;
    out.above[order[j]] = shifted_per_area(cumulative, sorted[j]);
  }
  out.faster.reserve(n_fast);
  for (const auto& t : fast) out.faster.push_back(per_area(t, area));
  return out;
}
}  // namespace

CountingFamily measure_counting_family(const core::ParticleState& state, const core::PeriodicBox& box,
                                       double height, const std::vector<double>& offsets,
                                       const std::vector<double>& speed_thresholds) {
  const auto n = state.position.cols();
  return counting_family_of(state, box.footprint(), height, offsets, speed_thresholds, [n](auto&& f) {
    for (Eigen::Index i = 0; i < n; ++i) f(i);
  });
}

CountingFamily measure_counting_family(const core::ParticleState& state, std::span<const Eigen::Index> members,
                                       double area, double height, const std::vector<double>& offsets,
                                       const std::vector<double>& speed_thresholds) {
  return counting_family_of(state, area, height, offsets, speed_thresholds, [members](auto&& f) {
    for (const Eigen::Index i : members) f(i);
  });
}

std::string offset_selection_name(double offset_diameters) { return fmt::format("above_{}d", offset_diameters); }
std::string speed_selection_name(double threshold) { return fmt::format("faster_{}mps", threshold); }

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
