#include "sim/placement.hpp"

#include <fmt/core.h>
#include <stdexcept>

namespace saltation::sim {
namespace {
// Enough tries that a slab filled to a few per cent by volume (bed rain: ~2.5 %) never
// fails by chance, while a slab that is really full is reported quickly.
constexpr int kMaxTriesPerGrain = 100000;

bool overlaps_any(const core::ParticleState& state, const core::PeriodicBox& box,
                  const Eigen::Vector3d& at, double radius) {
  for (Eigen::Index j = 0; j < state.position.cols(); ++j) {
    const Eigen::Vector3d d = box.minimum_image(at - state.position.col(j));
    const double contact = radius + state.radius[j];
    if (d.squaredNorm() < contact * contact) return true;
  }
  return false;
}
}  // namespace

void place_without_overlap(core::ParticleState& state, const core::PeriodicBox& box,
                           const std::vector<double>& diameters, double density, double z_min,
                           double z_max, core::Rng& rng) {
  for (std::size_t k = 0; k < diameters.size(); ++k) {
    const double r = 0.5 * diameters[k];
    bool placed = false;
    for (int attempt = 0; attempt < kMaxTriesPerGrain && !placed; ++attempt) {
      const Eigen::Vector3d at(core::uniform(rng, 0.0, box.length_x),
                               core::uniform(rng, 0.0, box.length_y),
                               core::uniform(rng, z_min, z_max));
      if (!overlaps_any(state, box, at, r)) {
        state.add_grain(at, diameters[k], density);
        placed = true;
      }
    }
    if (!placed) {
      throw std::runtime_error(fmt::format(
          "could not place grain {} of {} (diameter {:.3g} m) without overlap between z = {:.4g} "
          "and {:.4g} m after {} tries: the region is too full for this many grains",
          k + 1, diameters.size(), diameters[k], z_min, z_max, kMaxTriesPerGrain));
    }
  }
}

}  // namespace saltation::sim
