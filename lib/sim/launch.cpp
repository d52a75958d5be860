#include "sim/launch.hpp"

#include "core/grain_sizes.hpp"
#include "sim/placement.hpp"
#include "sim/simulation.hpp"

namespace saltation::sim {

void launch_grains(core::ParticleState& state, const SimulationConfig& config, double bed_height,
                   core::Rng& rng) {
  const auto& launch = config.launch;
  const double d = config.grains.sizes.mean_diameter;
  const auto first = static_cast<Eigen::Index>(state.size());
  const auto diameters =
      core::sample_diameters(config.grains.sizes, static_cast<std::size_t>(launch.grains), rng);
  place_without_overlap(state, make_box(config), diameters, config.grains.density,
                        bed_height + launch.min_height_diameters * d,
                        bed_height + launch.max_height_diameters * d, rng);
  for (Eigen::Index i = first; i < state.position.cols(); ++i)
    state.velocity.col(i) = Eigen::Vector3d(launch.velocity_x, 0.0, launch.velocity_z);
}

}  // namespace saltation::sim
