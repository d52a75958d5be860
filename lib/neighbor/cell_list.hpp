#pragma once
// Linked cells (binned by counting sort) over the box: periodic in x and y, open in z.
// The grid covers 0 <= z <= box.height; grains outside (a fast grain above the top, a
// grain pressed slightly into the wall) are clamped into the top or bottom layer, which
// keeps every pair within one cell of each other (clamping never increases the index
// distance), so no pair is lost; it only makes those layers more crowded.
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <vector>

#include "core/periodic_box.hpp"
#include "neighbor/grid_geometry.hpp"
#include "neighbor/pair_list.hpp"

namespace saltation::neighbor {

class CellList {
 public:
  /// Bins the grains into cells whose edges are at least `min_cell_size` [m] (so every
  /// pair closer than that lies in the same or an adjacent cell). Throws std::invalid_argument for a non-positive cell size or a degenerate box.
  void build(const Eigen::Matrix3Xd& position, const core::PeriodicBox& box, double min_cell_size);

  /// Writes into `out` (cleared first) every pair i < j whose minimum-image distance is
  /// below radius_i + radius_j + skin [m]. The cells must have been built with
  /// min_cell_size >= 2 max(radius) + skin from the same positions, which must be wrapped
  /// into the primary cell in x and y (the minimum image assumes separations within one
  /// period). With a box narrower than twice the cut-off a pair is reported once, at its
  /// minimum image, and contacts through other images are not seen. Pairs come in cell
  /// order (good locality for the force loop), each with first < second. Returns the
  /// number of distance checks made (the work, for callers that weigh a rebuild).
  /// Not const: it copies the coordinates into cell order first (kept between calls).
  std::size_t find_pairs(const Eigen::Matrix3Xd& position, const Eigen::VectorXd& radius,
                         const core::PeriodicBox& box, double skin, PairList& out);
  /// The same pairs in the same order, the periodic image chosen pair by pair (what
  /// find_pairs does in a grid fewer than kShiftCells cells across); for the tests that
  /// check find_pairs' shifts against it.
  std::size_t find_pairs_minimum_image(const Eigen::Matrix3Xd& position, const Eigen::VectorXd& radius,
                                       const core::PeriodicBox& box, double skin, PairList& out);
  /// Cells across x and y from which find_pairs adds each neighbour cell's periodic shift
  /// instead of choosing the image pair by pair.
  static constexpr int kShiftCells = 5;

  [[nodiscard]] std::array<int, 3> cell_counts() const { return {nx_, ny_, nz_}; }

  /// Calls visit(j) for every grain j binned (at build time) in the cell that contains the
  /// point p (wrapped in x, y; clamped in z like the binning) or in an adjacent cell: every
  /// grain whose binned position is closer to p than the cell size is visited. A point a
  /// full cell height above the highest binned grain visits none: that is where the grains
  /// in the air are, and the top layer they would be clamped into is the bed's surface.
  template <class Visit>
  void for_each_near(const Eigen::Vector3d& p, const core::PeriodicBox& box, Visit&& visit) const;
  /// As for_each_near, but the grains of a z layer for which skip_layer(iz) is true are not
  /// visited: their number is added to `skipped` instead (from the cells' offsets, without
  /// touching the grains), so a caller that counts visits as work counts the same either way.
  template <class Skip, class Visit>
  void for_each_near_skipping(const Eigen::Vector3d& p, const core::PeriodicBox& box,
                              Skip&& skip_layer, std::uint64_t& skipped, Visit&& visit) const;
  /// The z layer grain i was binned in, and the number of grains binned per layer.
  [[nodiscard]] int layer_of(std::uint32_t grain) const {
    return static_cast<int>(cell_of_[grain] / (static_cast<std::uint32_t>(nx_) * static_cast<std::uint32_t>(ny_)));
  }
  [[nodiscard]] const std::vector<std::uint32_t>& layer_counts() const { return layer_count_; }
  /// Number of grains in cell (ix, iy, iz).
  [[nodiscard]] std::uint32_t occupancy(int ix, int iy, int iz) const;

 private:
  [[nodiscard]] int cell_index(int ix, int iy, int iz) const { return (iz * ny_ + iy) * nx_ + ix; }
  /// Grains in the (unique) 3 x 3 cells around (ix, iy) in layer iz, computed on first use
  /// after a build and kept: summed afresh for every skipped layer it cost more than the
  /// visits it saved, and computed for every cell at each build more again (measured).
  [[nodiscard]] std::uint32_t stencil_count(int ix, int iy, int iz) const;
  void check_binned(const Eigen::Matrix3Xd& position, const char* who) const;
  /// At least 3 cells across x and y: each cell with itself and its 13 forward cells.
  template <bool kMinimumImage>
  std::size_t find_pairs_half_stencil(const Eigen::Matrix3Xd& position, const Eigen::VectorXd& radius,
                                      const core::PeriodicBox& box, double skin, PairList& out);
  /// Fewer: every distinct neighbour cell, keeping j > i.
  std::size_t find_pairs_full_stencil(const Eigen::Matrix3Xd& position, const Eigen::VectorXd& radius,
                                      const core::PeriodicBox& box, double skin, PairList& out) const;

  int nx_ = 0, ny_ = 0, nz_ = 0;
  double inv_wx_ = 0.0, inv_wy_ = 0.0, inv_wz_ = 0.0;  ///< cells per metre [1/m]
  double cell_height_ = 0.0;                           ///< [m], >= the min cell size
  double top_z_ = 0.0;                                 ///< highest binned grain [m]
  std::vector<std::uint32_t> cell_of_;                 ///< cell of grain i
  std::vector<std::uint32_t> cell_start_;              ///< CSR offsets into sorted_, size cells+1
  std::vector<std::uint32_t> sorted_;                  ///< grain indices ordered by cell
  std::vector<std::uint32_t> cursor_;                  ///< scratch for the counting sort
  std::vector<std::uint32_t> layer_count_;             ///< grains binned per z layer
  std::vector<double> xs_, ys_, zs_, rs_;               ///< find_pairs' coordinates in cell order
  static constexpr std::uint32_t kUnknown = 0xffffffffu;
  mutable std::vector<std::uint32_t> stencil_memo_;    ///< stencil_count() per cell, or kUnknown
  // Unique neighbour cell offsets in x and y (in a box only one or two cells wide, -1 and
  // +1 are the same cell, and visiting it twice would report a pair twice).
  std::vector<int> dx_offsets_, dy_offsets_;
};

template <class Visit>
void CellList::for_each_near(const Eigen::Vector3d& p, const core::PeriodicBox& box,
                             Visit&& visit) const {
  std::uint64_t none = 0;
  for_each_near_skipping(p, box, [](int) { return false; }, none, visit);
}

template <class Skip, class Visit>
void CellList::for_each_near_skipping(const Eigen::Vector3d& p, const core::PeriodicBox& box,
                                      Skip&& skip_layer, std::uint64_t& skipped, Visit&& visit) const {
  if (p.z() - top_z_ >= cell_height_) return;
  const int ix = grid::clamp_cell(core::PeriodicBox::wrap_1d(p.x(), box.length_x) * inv_wx_, nx_);
  const int iy = grid::clamp_cell(core::PeriodicBox::wrap_1d(p.y(), box.length_y) * inv_wy_, ny_);
  const int iz = grid::clamp_cell(p.z() * inv_wz_, nz_);
  for (int dz = -1; dz <= 1; ++dz) {
    const int cz = iz + dz;
    // An empty layer has nothing to visit (the grid reaches the highest grain, and a
    // grain in the air may query layers that hold none). On the saturated states this
    // saves under 1 % of the queries' instructions: the grains aloft were binned too, so
    // few layers are empty; it pays only once those are left out of the cells (open work).
    if (cz < 0 || cz >= nz_ || layer_count_[static_cast<std::size_t>(cz)] == 0) continue;
    if (skip_layer(cz)) {
      skipped += stencil_count(ix, iy, cz);
      continue;
    }
    for (const int dy : dy_offsets_) {
      const auto row = static_cast<std::size_t>(cell_index(0, grid::wrap_cell(iy + dy, ny_), cz));
      // The grains of cells [first, last) of this row, which are consecutive in sorted_.
      const auto cells = [&](std::size_t first, std::size_t last) {
        for (std::uint32_t k = cell_start_[row + first]; k < cell_start_[row + last]; ++k) visit(sorted_[k]);
      };
      const auto nx = static_cast<std::size_t>(nx_), x = static_cast<std::size_t>(ix);
      // Cells ix - 1, ix, ix + 1 in that order, as one run where none wraps: most cells of
      // a query are empty, and setting up and testing a loop per cell was a large part of
      // a query's cost (perf annotate at u* = 1.8 m/s).
      if (nx_ < 3) {
        for (const int dx : dx_offsets_) {
          const auto cx = static_cast<std::size_t>(grid::wrap_cell(ix + dx, nx_));
          cells(cx, cx + 1);
        }
      } else if (x == 0) {
        cells(nx - 1, nx);
        cells(0, 2);
      } else if (x == nx - 1) {
        cells(nx - 2, nx);
        cells(0, 1);
      } else {
        cells(x - 1, x + 2);
      }
    }
  }
}

}  // namespace saltation::neighbor
