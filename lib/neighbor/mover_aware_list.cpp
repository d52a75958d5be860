#include "neighbor/mover_aware_list.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace saltation::neighbor {

MoverAwareVerletList::MoverAwareVerletList(double skin, double mover_fraction)
    : skin_(skin), mover_fraction_(mover_fraction) {
  if (!(skin > 0.0))
    throw std::invalid_argument("MoverAwareVerletList: skin = " + std::to_string(skin) + " m must be > 0");
  if (!(mover_fraction >= 0.0 && mover_fraction <= 1.0))
    throw std::invalid_argument("MoverAwareVerletList: mover_fraction = " + std::to_string(mover_fraction) +
                                " must be in [0, 1]");
}

void MoverAwareVerletList::build(const Eigen::Matrix3Xd& reference, const core::ParticleState& state,
                                 const core::PeriodicBox& box) {
  max_radius_ = state.size() > 0 ? state.radius.maxCoeff() : 0.0;
  reference_ = reference;
  cells_.build(reference_, box, 2.0 * max_radius_ + skin_);
  cells_.find_pairs(reference_, state.radius, box, skin_, static_pairs_);
  built_ = true;
  ++rebuild_count_;
  pairs_are_static_ = false;
  filtered_for_.clear();
  filtered_size_ = 0;
  pairs_.clear();
}

bool MoverAwareVerletList::find_movers(const core::ParticleState& state, const core::PeriodicBox& box) {
  const double limit2 = 0.25 * skin_ * skin_;
  const auto n = static_cast<std::size_t>(state.position.cols());
  const std::size_t max_movers = std::max(kMinMovers, static_cast<std::size_t>(mover_fraction_ * static_cast<double>(n)));
  movers_.clear();
  is_mover_.assign(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const auto c = static_cast<Eigen::Index>(i);
    const double dx = core::PeriodicBox::minimum_image_1d(state.position(0, c) - reference_(0, c), box.length_x);
    const double dy = core::PeriodicBox::minimum_image_1d(state.position(1, c) - reference_(1, c), box.length_y);
    const double dz = state.position(2, c) - reference_(2, c);
    // Written as !(a <= b) so that a NaN position also counts as a mover (and then rebuilds).
    if (!(dx * dx + dy * dy + dz * dz <= limit2)) {
      movers_.push_back(static_cast<std::uint32_t>(i));
      is_mover_[i] = 1;
      if (movers_.size() > max_movers) return false;
    }
  }
  return true;
}

void MoverAwareVerletList::assemble(const core::ParticleState& state, const core::PeriodicBox& box) {
  if (movers_.empty()) {
    if (!pairs_are_static_) pairs_ = static_pairs_;
    pairs_are_static_ = true;
    return;
  }
  pairs_are_static_ = false;
  // The static pairs without movers head pairs_; they change only when the set of movers
  // does, which is rare between builds (a grain that moved away rarely comes back).
  if (movers_ != filtered_for_) {
    pairs_.clear();
    for (std::size_t p = 0; p < static_pairs_.size(); ++p) {
      const auto a = static_pairs_.first[p], b = static_pairs_.second[p];
      if (!is_mover_[a] && !is_mover_[b]) {
        pairs_.first.push_back(a);
        pairs_.second.push_back(b);
      }
    }
    filtered_for_ = movers_;
    filtered_size_ = pairs_.size();
  }
  pairs_.first.resize(filtered_size_);
  pairs_.second.resize(filtered_size_);
  // Pairs in contact now; the list is rebuilt every step for movers, so no skin is needed.
  auto touching = [&](std::uint32_t i, std::uint32_t j) {
    const auto a = static_cast<Eigen::Index>(i), b = static_cast<Eigen::Index>(j);
    const double sx = core::PeriodicBox::minimum_image_1d(state.position(0, a) - state.position(0, b), box.length_x);
    const double sy = core::PeriodicBox::minimum_image_1d(state.position(1, a) - state.position(1, b), box.length_y);
    const double sz = state.position(2, a) - state.position(2, b);
    const double cut = state.radius[a] + state.radius[b];
    return sx * sx + sy * sy + sz * sz < cut * cut;
  };
  for (const std::uint32_t i : movers_) {
    cells_.for_each_near(state.position.col(i), box, [&](std::uint32_t j) {
      if (!is_mover_[j] && touching(i, j)) {
        pairs_.first.push_back(std::min(i, j));
        pairs_.second.push_back(std::max(i, j));
      }
    });
  }
  // Mover pairs by a sweep in z: sorted by height, a mover can only touch those less than
  // one contact distance above it. Ties are broken by index, so the order is deterministic.
  by_height_.clear();
  for (const std::uint32_t i : movers_) by_height_.emplace_back(state.position(2, i), i);
  std::sort(by_height_.begin(), by_height_.end());
  const double reach = 2.0 * max_radius_;
  for (std::size_t a = 0; a < by_height_.size(); ++a) {
    const auto [za, i] = by_height_[a];
    for (std::size_t b = a + 1; b < by_height_.size() && by_height_[b].first - za < reach; ++b) {
      const std::uint32_t j = by_height_[b].second;
      if (touching(i, j)) {
        pairs_.first.push_back(std::min(i, j));
        pairs_.second.push_back(std::max(i, j));
      }
    }
  }
}

bool MoverAwareVerletList::update(const core::ParticleState& state, const core::PeriodicBox& box) {
  bool rebuilt = false;
  if (!built_ || reference_.cols() != state.position.cols() || !find_movers(state, box)) {
    build(state.position, state, box);
    movers_.clear();
    is_mover_.assign(state.size(), 0);
    rebuilt = true;
  }
  assemble(state, box);
  return rebuilt;
}

void MoverAwareVerletList::rebuild_from(const Eigen::Matrix3Xd& reference, const core::ParticleState& state,
                                        const core::PeriodicBox& box) {
  if (reference.cols() != state.position.cols())
    throw std::invalid_argument("MoverAwareVerletList::rebuild_from: " + std::to_string(reference.cols()) +
                                " reference positions for " + std::to_string(state.position.cols()) + " grains");
  // Only the build: the next update() finds the movers exactly as the original run did.
  build(reference, state, box);
  movers_.clear();
  is_mover_.assign(state.size(), 0);
}

}  // namespace saltation::neighbor
