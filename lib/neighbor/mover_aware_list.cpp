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
  build_work_ = state.size() + cells_.find_pairs(reference_, state.radius, box, skin_, pairs_);
  query_work_ = 0;
  static_size_ = pairs_.size();
  // Each grain's static partners (CSR), so a mover's contact can be checked against them.
  const std::size_t n = state.size();
  partner_start_.assign(n + 1, 0);
  for (std::size_t p = 0; p < static_size_; ++p) {
    ++partner_start_[pairs_.first[p] + 1];
    ++partner_start_[pairs_.second[p] + 1];
  }
  for (std::size_t i = 0; i < n; ++i) partner_start_[i + 1] += partner_start_[i];
  partners_.resize(2 * static_size_);
  cursor_.assign(partner_start_.begin(), partner_start_.end() - 1);
  for (std::size_t p = 0; p < static_size_; ++p) {
    partners_[cursor_[pairs_.first[p]]++] = pairs_.second[p];
    partners_[cursor_[pairs_.second[p]]++] = pairs_.first[p];
  }
  mover_grid_.configure(box, 2.0 * max_radius_ + skin_);
  nonmovers_per_layer_ = cells_.layer_counts();
  built_ = true;
  ++rebuild_count_;
}

bool MoverAwareVerletList::is_static_pair(std::uint32_t i, std::uint32_t j) const {
  for (std::uint32_t k = partner_start_[i]; k < partner_start_[i + 1]; ++k)
    if (partners_[k] == j) return true;
  return false;
}

bool MoverAwareVerletList::find_movers(const core::ParticleState& state, const core::PeriodicBox& box) {
  const double limit2 = 0.25 * skin_ * skin_;
  const auto n = static_cast<std::size_t>(state.position.cols());
  const std::size_t max_movers = std::max(kMinMovers, static_cast<std::size_t>(mover_fraction_ * static_cast<double>(n)));
  for (const std::uint32_t i : movers_) ++nonmovers_per_layer_[static_cast<std::size_t>(cells_.layer_of(i))];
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
      --nonmovers_per_layer_[static_cast<std::size_t>(cells_.layer_of(static_cast<std::uint32_t>(i)))];
      if (movers_.size() > max_movers) return false;
    }
  }
  return true;
}

void MoverAwareVerletList::assemble(const core::ParticleState& state, const core::PeriodicBox& box) {
  // The static pairs stay in the list whatever moved: the force loop checks every pair for
  // contact anyway, and a static pair whose grain has flown away is a cheap miss. Movers
  // then add only the contacts that the static pairs do not already hold, so the list
  // between builds is the static pairs followed by this step's extra contacts.
  pairs_.first.resize(static_size_);
  pairs_.second.resize(static_size_);
  if (movers_.empty()) return;
  // Pairs in contact now; the list is rebuilt every step for movers, so no skin is needed.
  auto touching = [&](std::uint32_t i, std::uint32_t j) {
    const auto a = static_cast<Eigen::Index>(i), b = static_cast<Eigen::Index>(j);
    const double sx = core::PeriodicBox::minimum_image_1d(state.position(0, a) - state.position(0, b), box.length_x);
    const double sy = core::PeriodicBox::minimum_image_1d(state.position(1, a) - state.position(1, b), box.length_y);
    const double sz = state.position(2, a) - state.position(2, b);
    const double cut = state.radius[a] + state.radius[b];
    return sx * sx + sy * sy + sz * sz < cut * cut;
  };
  // A layer holding movers only is skipped, its candidates still counted as query work
  // (visiting them would count each), so rebuilds come when they came before.
  const auto only_movers = [&](int layer) { return nonmovers_per_layer_[static_cast<std::size_t>(layer)] == 0; };
  for (const std::uint32_t i : movers_) {
    cells_.for_each_near_skipping(state.position.col(i), box, only_movers, query_work_, [&](std::uint32_t j) {
      ++query_work_;
      if (!is_mover_[j] && touching(i, j) && !is_static_pair(i, j)) {
        pairs_.first.push_back(std::min(i, j));
        pairs_.second.push_back(std::max(i, j));
      }
    });
  }
  // Mover pairs from the movers binned at their current positions: touching means closer
  // than 2 r_max, less than a cell, so they are in the same or adjacent cells.
  mover_grid_.bin(movers_, state.position, box);
  mover_grid_.for_each_pair([&](std::uint32_t i, std::uint32_t j) {
    ++query_work_;
    if (touching(i, j) && !is_static_pair(i, j)) {
      pairs_.first.push_back(i);
      pairs_.second.push_back(j);
    }
  });
}

bool MoverAwareVerletList::update(const core::ParticleState& state, const core::PeriodicBox& box) {
  bool rebuilt = false;
  // Rebuild when the movers' queries since the build have cost as much as a build (the
  // ski-rental rule: never more than twice the best possible total). In a creeping bed
  // the movers are slow grains that a build would make static again; in strong transport
  // they are grains in the air, whose queries are cheap and which a build cannot settle.
  if (!built_ || reference_.cols() != state.position.cols() || query_work_ > build_work_ ||
      !find_movers(state, box)) {
    build(state.position, state, box);
    movers_.clear();
    is_mover_.assign(state.size(), 0);
    rebuilt = true;
  }
  assemble(state, box);
  return rebuilt;
}

void MoverAwareVerletList::rebuild_from(const Eigen::Matrix3Xd& reference, std::uint64_t query_work,
                                        const core::ParticleState& state, const core::PeriodicBox& box) {
  if (reference.cols() != state.position.cols())
    throw std::invalid_argument("MoverAwareVerletList::rebuild_from: " + std::to_string(reference.cols()) +
                                " reference positions for " + std::to_string(state.position.cols()) + " grains");
  // Only the build: the next update() finds the movers exactly as the original run did.
  build(reference, state, box);
  query_work_ = query_work;
  movers_.clear();
  is_mover_.assign(state.size(), 0);
}

}  // namespace saltation::neighbor
