#pragma once
// A Verlet list for saltation: the bed creeps at mm/s while grains in the air move a
// large part of the skin in every step (10 m/s x 4.6e-6 s = 0.23 d). A plain Verlet list
// would then rebuild almost every step. Here the few fast grains ("movers": moved more
// than skin/2 since the build) leave the rebuild criterion: their pairs are found afresh
// each step (a cell query against the slow grains, binned at the build, and a direct
// check among the movers), and the list is rebuilt only when movers become many.
//
// Correct for the same reason as a Verlet list: a slow grain j has moved less than skin/2,
// so a mover i touching it now lies within 2 r_max + skin/2 of j's binned position, i.e.
// in an adjacent cell; pairs of slow grains are covered by the skin as usual.
//
// Deterministic: pairs() depends only on the current state and the reference positions
// of the last build, so a run resumed with rebuild_from(reference) is bit-identical.
#include <Eigen/Core>
#include <cstdint>
#include <utility>
#include <vector>

#include "core/particle_state.hpp"
#include "core/periodic_box.hpp"
#include "neighbor/cell_list.hpp"
#include "neighbor/pair_list.hpp"

namespace saltation::neighbor {

class MoverAwareVerletList {
 public:
  /// skin [m] > 0; the list is rebuilt when more than max(kMinMovers, mover_fraction N)
  /// grains are movers.
  explicit MoverAwareVerletList(double skin, double mover_fraction = 0.05);

  /// Brings pairs() up to date for the current positions (wrapped in x and y); returns
  /// true if it rebuilt the list from scratch.
  bool update(const core::ParticleState& state, const core::PeriodicBox& box);

  /// Rebuilds from given reference positions (a checkpoint's) instead of the current ones;
  /// the next update() then continues exactly as the run that saved them.
  void rebuild_from(const Eigen::Matrix3Xd& reference, const core::ParticleState& state,
                    const core::PeriodicBox& box);

  /// Every pair that may touch now (each once, first != second).
  [[nodiscard]] const PairList& pairs() const { return pairs_; }
  [[nodiscard]] const Eigen::Matrix3Xd& reference_positions() const { return reference_; }
  [[nodiscard]] std::uint64_t rebuild_count() const { return rebuild_count_; }
  [[nodiscard]] std::size_t mover_count() const { return movers_.size(); }
  [[nodiscard]] double skin() const { return skin_; }

  static constexpr std::size_t kMinMovers = 16;

 private:
  void build(const Eigen::Matrix3Xd& reference, const core::ParticleState& state,
             const core::PeriodicBox& box);
  [[nodiscard]] bool find_movers(const core::ParticleState& state, const core::PeriodicBox& box);
  void assemble(const core::ParticleState& state, const core::PeriodicBox& box);

  double skin_, mover_fraction_;
  bool built_ = false;
  std::uint64_t rebuild_count_ = 0;
  CellList cells_;
  Eigen::Matrix3Xd reference_;
  PairList static_pairs_, pairs_;
  double max_radius_ = 0.0;  // at the last build [m]
  std::vector<std::uint32_t> movers_;
  std::vector<std::pair<double, std::uint32_t>> by_height_;  // movers sorted by z
  std::vector<char> is_mover_;
  bool pairs_are_static_ = false;
  std::vector<std::uint32_t> filtered_for_;  // the movers the head of pairs_ excludes
  std::size_t filtered_size_ = 0;            // length of that head
};

}  // namespace saltation::neighbor
