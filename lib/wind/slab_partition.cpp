#include "wind/slab_partition.hpp"

#include <algorithm>
#include <stdexcept>

#include "core/periodic_box.hpp"

namespace saltation::wind {

SlabPartition::SlabPartition(double box_length, std::size_t count)
    : box_length_(box_length), slab_length_(box_length / static_cast<double>(count)), count_(count) {
  if (!(box_length > 0.0) || count == 0)
    throw std::invalid_argument("SlabPartition: the box length must be > 0 and the slab count >= 1");
  start_.assign(count_ + 1, 0);
}

std::uint32_t SlabPartition::slab_of_x(double x) const {
  const double w = core::PeriodicBox::wrap_1d(x, box_length_);
  // min(): w / slab_length can round up to count for w just below the box length.
  return static_cast<std::uint32_t>(std::min<std::size_t>(count_ - 1, static_cast<std::size_t>(w / slab_length_)));
}

void SlabPartition::assign(const core::ParticleState& state) {
  const auto n = static_cast<Eigen::Index>(state.size());
  slab_.resize(static_cast<std::size_t>(n));
  std::fill(start_.begin(), start_.end(), 0);
  for (Eigen::Index i = 0; i < n; ++i) {
    const std::uint32_t s = slab_of_x(state.position(0, i));
    slab_[static_cast<std::size_t>(i)] = s;
    ++start_[s + 1];
  }
  for (std::size_t j = 0; j < count_; ++j) start_[j + 1] += start_[j];
  order_.resize(static_cast<std::size_t>(n));
  fill_.assign(start_.begin(), start_.end() - 1);
  for (Eigen::Index i = 0; i < n; ++i) order_[fill_[slab_[static_cast<std::size_t>(i)]]++] = i;
  complete_ = true;
}

void SlabPartition::assign_above(const core::ParticleState& state, double height) {
  const auto n = static_cast<Eigen::Index>(state.size());
  slab_.resize(static_cast<std::size_t>(n));
  std::fill(start_.begin(), start_.end(), 0);
  placed_.clear();
  for (Eigen::Index i = 0; i < n; ++i) {
    // Compared as the wind compares (z > h + z_0), so that no grain it uses is left out.
    if (state.position(2, i) > height) {
      const std::uint32_t s = slab_of_x(state.position(0, i));
      slab_[static_cast<std::size_t>(i)] = s;
      ++start_[s + 1];
      placed_.push_back(i);
    } else {
      slab_[static_cast<std::size_t>(i)] = kNoSlab;
    }
  }
  for (std::size_t j = 0; j < count_; ++j) start_[j + 1] += start_[j];
  order_.resize(placed_.size());
  fill_.assign(start_.begin(), start_.end() - 1);
  for (const Eigen::Index i : placed_) order_[fill_[slab_[static_cast<std::size_t>(i)]]++] = i;
  complete_ = false;
}

}  // namespace saltation::wind
