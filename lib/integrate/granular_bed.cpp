#include "integrate/granular_bed.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <vector>

#include <fmt/core.h>

#include "integrate/dem_step.hpp"

namespace saltation::integrate {

SettledBed rain_and_settle(const core::PeriodicBox& box, const contact::ContactLaw& law,
                           double time_step, const BedParams& params, core::Rng& rng) {
  const double d = params.sizes.mean_diameter;
  const double d_max = d * (1.0 + params.sizes.max_deviation());
  // Lattice spacing > the largest diameter: no two grains overlap at the start.
  const double a = 1.05 * d_max;
  const auto nx = static_cast<std::size_t>(std::floor(box.length_x / a));
  const auto ny = static_cast<std::size_t>(std::floor(box.length_y / a));
  if (nx == 0 || ny == 0)
    throw std::invalid_argument(fmt::format(
        "rain_and_settle: box footprint {} x {} m is smaller than one grain spacing {} m",
        box.length_x, box.length_y, a));
  const std::size_t per_layer = nx * ny;
  const std::size_t layers = (params.grains + per_layer - 1) / per_layer;
  if (static_cast<double>(layers) * a > box.height)
    throw std::invalid_argument(fmt::format(
        "rain_and_settle: {} grains need {} lattice layers of {} m, more than the box height {} m",
        params.grains, layers, a, box.height));
  const double wx = box.length_x / static_cast<double>(nx), wy = box.length_y / static_cast<double>(ny);
  const double jitter_x = 0.5 * (wx - d_max), jitter_y = 0.5 * (wy - d_max),
               jitter_z = 0.5 * (a - d_max);
  SettledBed out;
  for (std::size_t g = 0; g < params.grains; ++g) {
    const std::size_t layer = g / per_layer, ix = g % nx, iy = (g / nx) % ny;
    const Eigen::Vector3d x((static_cast<double>(ix) + 0.5) * wx + core::uniform(rng, -jitter_x, jitter_x),
                            (static_cast<double>(iy) + 0.5) * wy + core::uniform(rng, -jitter_y, jitter_y),
                            (static_cast<double>(layer) + 0.5) * a + core::uniform(rng, -jitter_z, jitter_z));
    out.state.add_grain(x, core::sample_diameter(params.sizes, rng), params.density);
  }
  auto& s = out.state;
  const double mean_mass = s.mass.mean();
  const double ke_scale = static_cast<double>(s.size()) * mean_mass * params.gravity * d;
  neighbor::VerletList neighbors(params.skin);
  const DemStepInput in{box, law, Eigen::Vector3d(0, 0, -params.gravity), time_step};
  contact::ContactStats stats;
  compute_dem_forces(s, neighbors, in, stats);
  // Check the energy every ~1 ms: the bed must stay at rest, not just pass through it.
  const auto check_every = std::max<std::uint64_t>(1, static_cast<std::uint64_t>(1e-3 / time_step));
  const auto max_steps = static_cast<std::uint64_t>(params.max_settle_time / time_step);
  // KE is also tiny at the start: wait at least until the top layer could have landed.
  const double min_time = std::sqrt(2.0 * static_cast<double>(layers) * a / params.gravity) + 0.01;
  std::uint64_t step = 0;
  for (; step < max_steps; ++step) {
    step_dem(s, neighbors, in, stats);
    if ((step + 1) % check_every == 0) {
      const double ke = 0.5 * (s.velocity.colwise().squaredNorm().transpose().cwiseProduct(s.mass)).sum();
      out.kinetic_energy_ratio = ke / ke_scale;
      if (static_cast<double>(step) * time_step > min_time && out.kinetic_energy_ratio < params.rest_kinetic_energy) break;
    }
  }
  out.settle_time = static_cast<double>(step) * time_step;
  return out;
}

}  // namespace saltation::integrate
