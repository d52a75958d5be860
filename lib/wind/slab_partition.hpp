#pragma once
// Which streamwise slab holds each grain's centre (model.md §11): a counting sort of the
// grains by slab, each slab's grains in increasing index order, so that a slab's sums run
// in the order the homogeneous code's loops over all grains would.
#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "core/particle_state.hpp"

namespace saltation::wind {

class SlabPartition {
 public:
  /// `count` slabs of equal length over a periodic box of length `box_length` [m].
  SlabPartition(double box_length, std::size_t count);

  /// Sorts the grains of `state` (x wrapped into the box) into their slabs.
  void assign(const core::ParticleState& state);
  /// Sorts only the grains whose centre is above `height` [m] into their slabs; the others
  /// are in none (slab_of() = kNoSlab). For a wind that drags only grains above h + z_0, with
  /// `height` the lowest slab's h + z_0, this gives every slab's wind the grains it uses, in
  /// the same order, at a fraction of the cost: most grains rest in the bed.
  void assign_above(const core::ParticleState& state, double height);
  /// Whether the last assignment holds every grain (assign(), not assign_above()).
  [[nodiscard]] bool complete() const { return complete_; }
  static constexpr std::uint32_t kNoSlab = 0xffffffffu;

  [[nodiscard]] std::size_t count() const { return count_; }
  [[nodiscard]] double slab_length() const { return slab_length_; }  ///< [m]
  /// The slab of a streamwise position [m] (wrapped into the box first).
  [[nodiscard]] std::uint32_t slab_of_x(double x) const;
  /// The grains of slab j, in increasing index order (after the last assign()).
  [[nodiscard]] std::span<const Eigen::Index> members(std::size_t j) const {
    return {order_.data() + start_[j], start_[j + 1] - start_[j]};
  }
  /// The slab of every grain (after the last assign()).
  [[nodiscard]] std::span<const std::uint32_t> slab_of() const { return slab_; }

 private:
  double box_length_, slab_length_;
  std::size_t count_;
  std::vector<std::uint32_t> slab_;
  std::vector<std::size_t> start_;  // count_ + 1 offsets into order_
  std::vector<Eigen::Index> order_;
  std::vector<std::size_t> fill_;  // assign(): the next free place of each slab in order_
  std::vector<Eigen::Index> placed_;  // assign_above(): the grains above the height
  bool complete_ = false;
};

}  // namespace saltation::wind
