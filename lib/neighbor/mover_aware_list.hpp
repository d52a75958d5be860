#pragma once
// A Verlet list for saltation: the bed creeps at mm/s while grains in the air move a
// large part of the skin in every step (10 m/s x 4.6e-6 s = 0.23 d). A plain Verlet list
// would then rebuild almost every step. Here the few fast grains ("movers": moved more
// than skin/2 since the build) leave the rebuild criterion: their pairs are found afresh
// each step (a cell query against the slow grains, binned at the build, and one among the
// movers, binned afresh in a MoverGrid), and the list is rebuilt only when movers become many.
//
// Correct for the same reason as a Verlet list: a slow grain j has moved less than skin/2,
// so a mover i touching it now lies within 2 r_max + skin/2 of j's binned position, i.e.
// in an adjacent cell; pairs of slow grains are covered by the skin as usual.
//
// Deterministic: pairs() depends only on the current state and the reference positions
// of the last build, so a run resumed with rebuild_from(reference) is bit-identical.
#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "core/particle_state.hpp"
#include "core/periodic_box.hpp"
#include "neighbor/cell_list.hpp"
#include "neighbor/mover_grid.hpp"
#include "neighbor/pair_list.hpp"

namespace saltation::neighbor {

class MoverAwareVerletList {
 public:
  /// skin [m] > 0; the list is rebuilt when more than max(kMinMovers, mover_fraction N)
  /// grains are movers, or when the movers' queries have cost as much as a build.
  explicit MoverAwareVerletList(double skin, double mover_fraction = 0.05);

  /// Brings pairs() up to date for the current positions (wrapped in x and y); returns
  /// true if it rebuilt the list from scratch.
  bool update(const core::ParticleState& state, const core::PeriodicBox& box);

  /// Rebuilds from given reference positions and query work (a checkpoint's) instead of
  /// the current ones; the next update() then continues exactly as the run that saved them.
  void rebuild_from(const Eigen::Matrix3Xd& reference, std::uint64_t query_work,
                    const core::ParticleState& state, const core::PeriodicBox& box);

  /// Every pair that may touch now (each once, first != second).
  [[nodiscard]] const PairList& pairs() const { return pairs_; }
  [[nodiscard]] const Eigen::Matrix3Xd& reference_positions() const { return reference_; }
  /// Distance checks the movers' queries made since the last build (decides the next one).
  [[nodiscard]] std::uint64_t query_work() const { return query_work_; }
  [[nodiscard]] std::uint64_t rebuild_count() const { return rebuild_count_; }
  [[nodiscard]] std::size_t mover_count() const { return movers_.size(); }
  [[nodiscard]] double skin() const { return skin_; }

  static constexpr std::size_t kMinMovers = 16;

 private:
  void build(const Eigen::Matrix3Xd& reference, const core::ParticleState& state,
             const core::PeriodicBox& box);
  [[nodiscard]] bool find_movers(const core::ParticleState& state, const core::PeriodicBox& box);
  void assemble(const core::ParticleState& state, const core::PeriodicBox& box);
  [[nodiscard]] bool is_static_pair(std::uint32_t i, std::uint32_t j) const;

  double skin_, mover_fraction_;
  bool built_ = false;
  std::uint64_t rebuild_count_ = 0;
  std::uint64_t build_work_ = 0, query_work_ = 0;  // distance checks of the build / since it
  CellList cells_;
  Eigen::Matrix3Xd reference_;
  PairList pairs_;            // the static pairs of the build, then this step's extra contacts
  std::size_t static_size_ = 0;
  std::vector<std::uint32_t> partner_start_, partners_, cursor_;  // static partners per grain (CSR)
  double max_radius_ = 0.0;  // at the last build [m]
  std::vector<std::uint32_t> movers_;
  MoverGrid mover_grid_;
  std::vector<char> is_mover_;
  // Per z layer of cells_: the grains binned there that are not movers now. A layer without
  // any holds nothing a mover's query keeps, and most grains aloft query only such layers
  // (at u* = 1.2 m/s a third of the queries' candidates were movers, rejected one by one).
  std::vector<std::uint32_t> nonmovers_per_layer_;
};

}  // namespace saltation::neighbor
