#include "neighbor/cell_list.hpp"

#include "neighbor/grid_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace saltation::neighbor {
using grid::clamp_cell;
using grid::unique_offsets;
using grid::wrap_cell;

void CellList::build(const Eigen::Matrix3Xd& position, const core::PeriodicBox& box,
                     double min_cell_size) {
  if (!(min_cell_size > 0.0) || !std::isfinite(min_cell_size))
    throw std::invalid_argument("CellList: min_cell_size = " + std::to_string(min_cell_size) +
                                " m must be finite and > 0");
  const auto shape = grid::shape_for(box.length_x, box.length_y, box.height, min_cell_size);
  nx_ = shape.nx;
  ny_ = shape.ny;
  nz_ = shape.nz;
  inv_wx_ = nx_ / box.length_x;
  inv_wy_ = ny_ / box.length_y;
  inv_wz_ = nz_ / box.height;
  dx_offsets_ = unique_offsets(nx_);
  dy_offsets_ = unique_offsets(ny_);

  const auto n = static_cast<std::size_t>(position.cols());
  // Only the layers up to the highest grain are needed (the bed is a few cells deep in a
  // box hundreds of cells tall); grains above them would be clamped into the top one.
  int top = 0;
  top_z_ = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < n; ++i) {
    const double z = position(2, static_cast<Eigen::Index>(i));
    top = std::max(top, clamp_cell(z * inv_wz_, nz_));
    top_z_ = std::max(top_z_, z);
  }
  cell_height_ = box.height / nz_;
  nz_ = top + 1;
  const auto cells = static_cast<std::size_t>(nx_) * ny_ * nz_;
  cell_of_.resize(n);
  cell_start_.assign(cells + 1, 0);
  sorted_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto c = static_cast<Eigen::Index>(i);
    const double x = core::PeriodicBox::wrap_1d(position(0, c), box.length_x);
    const double y = core::PeriodicBox::wrap_1d(position(1, c), box.length_y);
    const int ix = clamp_cell(x * inv_wx_, nx_);
    const int iy = clamp_cell(y * inv_wy_, ny_);
    const int iz = clamp_cell(position(2, c) * inv_wz_, nz_);
    cell_of_[i] = static_cast<std::uint32_t>(cell_index(ix, iy, iz));
    ++cell_start_[cell_of_[i] + 1];
  }
  layer_count_.assign(static_cast<std::size_t>(nz_), 0);
  const auto layer_cells = static_cast<std::size_t>(nx_) * ny_;
  for (std::size_t c = 0; c < cells; ++c) layer_count_[c / layer_cells] += cell_start_[c + 1];
  for (std::size_t c = 0; c < cells; ++c) cell_start_[c + 1] += cell_start_[c];
  cursor_.assign(cell_start_.begin(), cell_start_.end() - 1);
  for (std::size_t i = 0; i < n; ++i) sorted_[cursor_[cell_of_[i]]++] = static_cast<std::uint32_t>(i);
  stencil_memo_.assign(cells, kUnknown);
}

std::uint32_t CellList::stencil_count(int ix, int iy, int iz) const {
  std::uint32_t& memo = stencil_memo_[static_cast<std::size_t>(cell_index(ix, iy, iz))];
  if (memo == kUnknown) {
    memo = 0;
    for (const int dy : dy_offsets_)
      for (const int dx : dx_offsets_) memo += occupancy(wrap_cell(ix + dx, nx_), wrap_cell(iy + dy, ny_), iz);
  }
  return memo;
}

std::uint32_t CellList::occupancy(int ix, int iy, int iz) const {
  const auto c = static_cast<std::size_t>(cell_index(ix, iy, iz));
  return cell_start_[c + 1] - cell_start_[c];
}

namespace {

// Pairs of grain i with every grain in cells [begin, end) of the sorted array, passing `keep`.
template <class Keep>
[[gnu::always_inline]] inline void scan_cell(std::uint32_t i, const std::uint32_t* begin,
                                             const std::uint32_t* end, const double* x,
                                             const double* r, double lx, double ly, double skin,
                                             Keep keep, PairList& out, std::size_t& checks) {
  checks += static_cast<std::size_t>(end - begin);
  const double xi = x[3 * i], yi = x[3 * i + 1], zi = x[3 * i + 2], ri = r[i] + skin;
  for (const std::uint32_t* it = begin; it != end; ++it) {
    const std::uint32_t j = *it;
    if (!keep(j)) continue;
    const double sx = core::PeriodicBox::minimum_image_1d(xi - x[3 * j], lx);
    const double sy = core::PeriodicBox::minimum_image_1d(yi - x[3 * j + 1], ly);
    const double sz = zi - x[3 * j + 2];
    const double cut = ri + r[j];
    if (sx * sx + sy * sy + sz * sz < cut * cut) {
      out.first.push_back(std::min(i, j));
      out.second.push_back(std::max(i, j));
    }
  }
}

}  // namespace

std::size_t CellList::find_pairs(const Eigen::Matrix3Xd& position, const Eigen::VectorXd& radius,
                          const core::PeriodicBox& box, double skin, PairList& out) const {
  // Keep the capacity: after the first build the lists are reused without allocating.
  out.clear();
  const auto n = static_cast<std::size_t>(position.cols());
  if (n != cell_of_.size())
    throw std::invalid_argument("CellList::find_pairs: " + std::to_string(n) +
                                " positions but the cells hold " + std::to_string(cell_of_.size()) +
                                " grains; rebuild first");
  const double lx = box.length_x, ly = box.length_y;
  const double* x = position.data();
  const double* r = radius.data();
  const std::uint32_t* sorted = sorted_.data();
  auto any = [](std::uint32_t) { return true; };
  std::size_t checks = 0;
  if (nx_ >= 3 && ny_ >= 3) {
    // Half stencil: each cell with itself (k < l) and with the 13 cells after it.
    for (int iz = 0; iz < nz_; ++iz)
      for (int iy = 0; iy < ny_; ++iy)
        for (int ix = 0; ix < nx_; ++ix) {
          const auto c = static_cast<std::size_t>(cell_index(ix, iy, iz));
          const std::uint32_t b = cell_start_[c], e = cell_start_[c + 1];
          if (b == e) continue;
          for (std::uint32_t k = b; k < e; ++k) {
            const std::uint32_t i = sorted[k];
            scan_cell(i, sorted + k + 1, sorted + e, x, r, lx, ly, skin, any, out, checks);
            for (const auto& o : grid::kForwardStencil) {
              const int jz = iz + o[2];
              if (jz >= nz_) continue;  // open in z: no images
              const int jx = wrap_cell(ix + o[0], nx_), jy = wrap_cell(iy + o[1], ny_);
              const auto cj = static_cast<std::size_t>(cell_index(jx, jy, jz));
              scan_cell(i, sorted + cell_start_[cj], sorted + cell_start_[cj + 1], x, r, lx, ly,
                        skin, any, out, checks);
            }
          }
        }
    return checks;
  }
  // Narrow box: full stencil over the distinct neighbour cells, keeping j > i.
  for (std::size_t i = 0; i < n; ++i) {
    const auto ci = static_cast<int>(cell_of_[i]);
    const int ix = ci % nx_, iy = (ci / nx_) % ny_, iz = ci / (nx_ * ny_);
    const auto gi = static_cast<std::uint32_t>(i);
    auto after_i = [gi](std::uint32_t j) { return j > gi; };
    for (int dz = -1; dz <= 1; ++dz) {
      const int jz = iz + dz;
      if (jz < 0 || jz >= nz_) continue;
      for (int dy : dy_offsets_) {
        const int jy = (iy + dy + ny_) % ny_;
        for (int dx : dx_offsets_) {
          const int jx = (ix + dx + nx_) % nx_;
          const auto c = static_cast<std::size_t>(cell_index(jx, jy, jz));
          scan_cell(gi, sorted + cell_start_[c], sorted + cell_start_[c + 1], x, r, lx, ly, skin,
                    after_i, out, checks);
        }
      }
    }
  }
  return checks;
}

}  // namespace saltation::neighbor
