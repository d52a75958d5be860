#include "neighbor/verlet_list.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace saltation::neighbor {

VerletList::VerletList(double skin) : skin_(skin) {
  if (!(skin > 0.0) || !std::isfinite(skin))
    throw std::invalid_argument("VerletList: skin = " + std::to_string(skin) +
                                " m must be finite and > 0");
}

bool VerletList::update(const core::ParticleState& state, const core::PeriodicBox& box) {
  bool rebuild_now = must_rebuild_ || reference_position_.cols() != state.position.cols();
  if (!rebuild_now) {
    const double limit2 = 0.25 * skin_ * skin_;
    const Eigen::Index n = state.position.cols();
    for (Eigen::Index i = 0; i < n; ++i) {
      const double dx = core::PeriodicBox::minimum_image_1d(
          state.position(0, i) - reference_position_(0, i), box.length_x);
      const double dy = core::PeriodicBox::minimum_image_1d(
          state.position(1, i) - reference_position_(1, i), box.length_y);
      const double dz = state.position(2, i) - reference_position_(2, i);
      // Written as !(a <= b) so that a NaN position also triggers a rebuild.
      if (!(dx * dx + dy * dy + dz * dz <= limit2)) {
        rebuild_now = true;
        break;
      }
    }
  }
  if (rebuild_now) rebuild(state, box);
  return rebuild_now;
}

void VerletList::rebuild(const core::ParticleState& state, const core::PeriodicBox& box) {
  const double max_radius = state.size() > 0 ? state.radius.maxCoeff() : 0.0;
  cells_.build(state.position, box, 2.0 * max_radius + skin_);
  cells_.find_pairs(state.position, state.radius, box, skin_, pairs_);
  reference_position_ = state.position;
  must_rebuild_ = false;
  ++rebuild_count_;
}

}  // namespace saltation::neighbor
