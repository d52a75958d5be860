#pragma once
// Verlet (skin) list over a linked-cell search: candidate pairs closer than
// r_i + r_j + skin, reused until some grain has moved more than skin/2 since the build
// (then no pair can have come into contact unseen: each of the two moved < skin/2).
#include <Eigen/Core>
#include <cstdint>

#include "core/particle_state.hpp"
#include "core/periodic_box.hpp"
#include "neighbor/cell_list.hpp"
#include "neighbor/pair_list.hpp"

namespace saltation::neighbor {

class VerletList {
 public:
  /// skin [m] > 0; throws std::invalid_argument otherwise.
  explicit VerletList(double skin);

  /// Rebuilds when forced, when the number of grains changed, or when any grain moved
  /// more than skin/2 (minimum image, so wrapping is not a move) since the last build.
  /// Returns true if it rebuilt. Positions must be wrapped into the primary cell in x, y.
  bool update(const core::ParticleState& state, const core::PeriodicBox& box);

  /// Makes the next update() rebuild (e.g. after grains were added or moved by hand).
  void force_rebuild() { must_rebuild_ = true; }

  [[nodiscard]] const PairList& pairs() const { return pairs_; }
  [[nodiscard]] std::uint64_t rebuild_count() const { return rebuild_count_; }
  [[nodiscard]] double skin() const { return skin_; }

 private:
  void rebuild(const core::ParticleState& state, const core::PeriodicBox& box);

  double skin_;
  bool must_rebuild_ = true;
  std::uint64_t rebuild_count_ = 0;
  PairList pairs_;
  CellList cells_;
  Eigen::Matrix3Xd reference_position_;  ///< positions at the last build [m]
};

}  // namespace saltation::neighbor
