#pragma once
// Linked cells for a few grains that are binned afresh every step: the grains in the air
// (MoverAwareVerletList's movers). A counting sort over the whole box (tens of thousands
// of cells, almost all empty) would cost more than the grains themselves, so each cell
// holds the head of a linked list, and only the cells that were filled are emptied again.
//
// The grid spans the whole box height (grains in the air are far above the bed, where
// CellList's grid ends); grains outside it are clamped into the top or bottom layer.
#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <bit>
#include <cstdint>
#include <span>
#include <vector>

#include "core/periodic_box.hpp"
#include "neighbor/grid_geometry.hpp"

namespace saltation::neighbor {

class MoverGrid {
 public:
  /// Sets the grid for cells of edge >= min_cell_size [m] over the box (allocates once).
  void configure(const core::PeriodicBox& box, double min_cell_size);

  /// Bins `grains` (indices into `position`, whose x and y are wrapped) at their current
  /// positions, replacing whatever was binned before.
  void bin(std::span<const std::uint32_t> grains, const Eigen::Matrix3Xd& position,
           const core::PeriodicBox& box);

  /// Calls visit(i, j) once for every unordered pair of binned grains in the same or
  /// adjacent cells (i < j), i.e. every pair closer than the cell size, and more. The
  /// order depends only on the binned grains and their positions (deterministic).
  template <class Visit>
  void for_each_pair(Visit&& visit) const;

  [[nodiscard]] std::size_t cell_count() const { return head_.size(); }

 private:
  static constexpr std::uint32_t kNone = 0xffffffffu;
  int nx_ = 0, ny_ = 0, nz_ = 0;
  double inv_wx_ = 0.0, inv_wy_ = 0.0, inv_wz_ = 0.0;  ///< cells per metre [1/m]
  std::vector<int> dx_offsets_, dy_offsets_;
  std::vector<std::uint32_t> head_;   ///< per cell: the first grain binned there, or kNone
  // One bit per cell, set where head_ is not kNone: the grid is mostly empty air, and the
  // bits (a few kB, in L1) answer "empty?" where head_ (tens of kB) would miss the cache.
  std::vector<std::uint64_t> occupied_;
  [[nodiscard]] bool occupied(std::size_t c) const { return (occupied_[c >> 6] >> (c & 63)) & 1u; }
  std::vector<std::uint32_t> next_;   ///< per grain index: the next grain in its cell
  std::vector<std::uint32_t> binned_;       ///< the grains binned, in the order given
  std::vector<std::array<int, 3>> coords_;  ///< their cells (parallel to binned_)
};

template <class Visit>
void MoverGrid::for_each_pair(Visit&& visit) const {
  auto cell = [&](int cx, int cy, int cz) { return static_cast<std::size_t>((cz * ny_ + cy) * nx_ + cx); };
  if (nx_ >= 3 && ny_ >= 3) {
    // Half stencil (as CellList::find_pairs): the grains after i in its own cell's list and
    // every grain of the 13 cells "after" it, so each pair of cells is visited once. Almost
    // all of those cells are empty air, and testing them one by one was half of the movers'
    // queries at u* = 1.8 m/s (perf): the 13 occupancy bits are gathered first, unrolled and
    // without branches, and only the occupied cells are walked, in stencil order (so the
    // visits, and the pair order, are the same).
    for (std::size_t k = 0; k < binned_.size(); ++k) {
      const std::uint32_t i = binned_[k];
      const auto [ix, iy, iz] = coords_[k];
      for (std::uint32_t j = next_[i]; j != kNone; j = next_[j]) visit(std::min(i, j), std::max(i, j));
      const int xs[3] = {grid::wrap_cell(ix - 1, nx_), ix, grid::wrap_cell(ix + 1, nx_)};
      const int ys[3] = {grid::wrap_cell(iy - 1, ny_), iy, grid::wrap_cell(iy + 1, ny_)};
      // The layer above, where there is one (open in z: no images); else this layer again,
      // its bits masked off.
      const bool above = iz + 1 < nz_;
      const int up = above ? iz + 1 : iz;
      std::array<std::size_t, 13> cells{};
      std::uint32_t mask = 0;
#pragma GCC unroll 13
      for (std::size_t s = 0; s < 13; ++s) {
        const auto& o = grid::kForwardStencil[s];
        const std::size_t c = cell(xs[o[0] + 1], ys[o[1] + 1], o[2] != 0 ? up : iz);
        cells[s] = c;
        mask |= (static_cast<std::uint32_t>(occupied(c)) & static_cast<std::uint32_t>(o[2] == 0 || above)) << s;
      }
      for (; mask != 0; mask &= mask - 1) {
        const std::size_t c = cells[static_cast<std::size_t>(std::countr_zero(mask))];
        for (std::uint32_t j = head_[c]; j != kNone; j = next_[j]) visit(std::min(i, j), std::max(i, j));
      }
    }
    return;
  }
  // Narrow box: the distinct neighbour cells, keeping j > i.
  for (std::size_t k = 0; k < binned_.size(); ++k) {
    const std::uint32_t i = binned_[k];
    const auto [ix, iy, iz] = coords_[k];
    for (int dz = -1; dz <= 1; ++dz) {
      const int cz = iz + dz;
      if (cz < 0 || cz >= nz_) continue;
      for (const int dy : dy_offsets_)
        for (const int dx : dx_offsets_) {
          const std::size_t c = cell(grid::wrap_cell(ix + dx, nx_), grid::wrap_cell(iy + dy, ny_), cz);
          if (!occupied(c)) continue;
          for (std::uint32_t j = head_[c]; j != kNone; j = next_[j])
            if (j > i) visit(i, j);
        }
    }
  }
}

}  // namespace saltation::neighbor
