#pragma once
// The arithmetic shared by the neighbour grids (CellList, MoverGrid): how many cells fit
// along an axis, which cell a coordinate falls in, and which neighbour offsets are distinct.
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace saltation::neighbor::grid {

/// Cells of edge >= min_cell_size [m] along `length` [m], at least 1 and capped so that a
/// tiny cell size in a tall box cannot allocate without bound.
inline int cells_along(double length, double min_cell_size, const char* axis) {
  if (!(length > 0.0) || !std::isfinite(length))
    throw std::invalid_argument(std::string("neighbour grid: box length ") + axis + " = " +
                                std::to_string(length) + " must be finite and > 0");
  const double n = std::floor(length / min_cell_size);
  return static_cast<int>(std::clamp(n, 1.0, 1.0e6));
}

/// Cells along x, y and z for a box, with the total capped at 4e6 by shrinking z only (x
/// and y stay intact for periodicity).
struct GridShape {
  int nx = 0, ny = 0, nz = 0;
};
inline GridShape shape_for(double length_x, double length_y, double height, double min_cell_size) {
  GridShape g{cells_along(length_x, min_cell_size, "x"), cells_along(length_y, min_cell_size, "y"),
              cells_along(height, min_cell_size, "z (height)")};
  const double max_cells = 4.0e6;
  if (static_cast<double>(g.nx) * g.ny * g.nz > max_cells)
    g.nz = std::max(1, static_cast<int>(max_cells / (static_cast<double>(g.nx) * g.ny)));
  return g;
}

/// Index of the cell at fractional cell coordinate c in [0, n); outside values (a grain
/// above the top, NaN) are clamped into the first or last cell. Clamping never increases
/// the index distance between two points, so adjacency is preserved.
inline int clamp_cell(double c, int n) {
  // Comparisons before the conversion so NaN or huge values cannot overflow the int.
  if (!(c >= 0.0)) return 0;
  if (c >= static_cast<double>(n)) return n - 1;
  return static_cast<int>(c);
}

/// Offsets -1, 0, +1 that are distinct modulo n (with n <= 2 some coincide, and visiting
/// the same cell twice would report a pair twice).
inline std::vector<int> unique_offsets(int n) {
  std::vector<int> out;
  for (int d = -1; d <= 1; ++d) {
    const int wrapped = ((d % n) + n) % n;
    bool seen = false;
    for (int o : out) seen = seen || (((o % n) + n) % n == wrapped);
    if (!seen) out.push_back(d);
  }
  return out;
}

/// Half stencil: the 13 neighbour cells "after" a cell (x fastest, then y, then z), so
/// that every unordered pair of adjacent cells is visited once. Needs at least three
/// cells across x and y, or +1 and -1 would be the same cell.
inline constexpr int kForwardStencil[13][3] = {{1, 0, 0},  {-1, 1, 0}, {0, 1, 0},  {1, 1, 0},  {-1, -1, 1},
                                               {0, -1, 1}, {1, -1, 1}, {-1, 0, 1}, {0, 0, 1},  {1, 0, 1},
                                               {-1, 1, 1}, {0, 1, 1},  {1, 1, 1}};

/// Periodic neighbour index for an offset of at most one cell.
inline int wrap_cell(int c, int n) { return c < 0 ? c + n : (c >= n ? c - n : c); }

}  // namespace saltation::neighbor::grid
