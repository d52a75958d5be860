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

// A stretch [begin, end) of the sorted order that one grain is checked against: cells
// adjacent in the stencil and in memory, seen through the same periodic image.
struct Run {
  std::uint32_t begin = 0, end = 0;
  double shift_x = 0.0, shift_y = 0.0;  // added to x_i - x_j [m]: 0 or -+ the period
};

// Grain i (sorted position k) against one run, the coordinates in sorted order. With
// kMinimumImage the image is chosen pair by pair, as minimum_image_1d does; otherwise the
// run's shifts are added, which are the same operations on the same values wherever a
// grid is at least kShiftCells across (see find_pairs). Hits are written unconditionally
// and kept by advancing the count, so the loop has no data-dependent branch.
template <bool kMinimumImage>
[[gnu::always_inline]] inline std::size_t scan_run(std::uint32_t i, double xi, double yi, double zi,
                                                  double ri, const Run& run, const double* xs,
                                                  const double* ys, const double* zs,
                                                  const double* rs, const std::uint32_t* index,
                                                  double lx, double ly, std::uint32_t* first,
                                                  std::uint32_t* second, std::size_t count) {
  for (std::uint32_t k = run.begin; k < run.end; ++k) {
    double sx = xi - xs[k], sy = yi - ys[k];
    if constexpr (kMinimumImage) {
      sx = core::PeriodicBox::minimum_image_1d(sx, lx);
      sy = core::PeriodicBox::minimum_image_1d(sy, ly);
    } else {
      sx += run.shift_x;
      sy += run.shift_y;
    }
    const double sz = zi - zs[k];
    const double cut = ri + rs[k];
    const std::uint32_t j = index[k];
    first[count] = std::min(i, j);
    second[count] = std::max(i, j);
    count += static_cast<std::size_t>(sx * sx + sy * sy + sz * sz < cut * cut);
  }
  return count;
}

}  // namespace

template <bool kMinimumImage>
std::size_t CellList::find_pairs_half_stencil(const Eigen::Matrix3Xd& position, const Eigen::VectorXd& radius,
                                              const core::PeriodicBox& box, double skin, PairList& out) {
  const auto n = static_cast<std::size_t>(position.cols());
  const double lx = box.length_x, ly = box.length_y;
  // The coordinates in cell order: a run of cells is then one contiguous stretch.
  xs_.resize(n);
  ys_.resize(n);
  zs_.resize(n);
  rs_.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    const auto c = static_cast<Eigen::Index>(sorted_[k]);
    xs_[k] = position(0, c);
    ys_[k] = position(1, c);
    zs_[k] = position(2, c);
    rs_[k] = radius[c];
  }
  const std::uint32_t* index = sorted_.data();
  // Room for every candidate of a grain is made before its scan (the hits are written
  // before they are known to be hits); the lists keep their capacity between builds.
  std::size_t count = 0, checks = 0;
  auto reserve = [&](std::size_t more) {
    if (count + more <= out.first.size()) return;
    const std::size_t size = std::max(2 * out.first.size(), count + more);
    out.first.resize(size);
    out.second.resize(size);
  };
  out.first.resize(std::max(out.first.capacity(), std::size_t{1024}));
  out.second.resize(out.first.size());
  std::array<Run, 14> runs{};
  for (int iz = 0; iz < nz_; ++iz) {
    if (layer_count_[static_cast<std::size_t>(iz)] == 0) continue;
    for (int iy = 0; iy < ny_; ++iy)
      for (int ix = 0; ix < nx_; ++ix) {
        const auto c = static_cast<std::size_t>(cell_index(ix, iy, iz));
        const std::uint32_t b = cell_start_[c], e = cell_start_[c + 1];
        if (b == e) continue;
        // The cell itself, then the 13 forward cells in stencil order, merged into runs
        // where a cell follows the previous one in memory with the same image.
        std::size_t m = 0;
        runs[m++] = Run{b, e, 0.0, 0.0};
        std::size_t candidates = e - b;
        for (const auto& o : grid::kForwardStencil) {
          const int jz = iz + o[2];
          if (jz >= nz_) continue;  // open in z: no images
          const int rx = ix + o[0], ry = iy + o[1];
          const int jx = wrap_cell(rx, nx_), jy = wrap_cell(ry, ny_);
          const auto cj = static_cast<std::size_t>(cell_index(jx, jy, jz));
          // x_i - x_j is near -L where the neighbour is across x = 0 and near +L across x = L.
          const double shift_x = rx < 0 ? lx : (rx >= nx_ ? -lx : 0.0);
          const double shift_y = ry < 0 ? ly : (ry >= ny_ ? -ly : 0.0);
          const std::uint32_t cb = cell_start_[cj], ce = cell_start_[cj + 1];
          candidates += ce - cb;
          Run& last = runs[m - 1];
          if (cb == last.end && (kMinimumImage || (shift_x == last.shift_x && shift_y == last.shift_y)))
            last.end = ce;
          else if (cb != ce)
            runs[m++] = Run{cb, ce, shift_x, shift_y};
        }
        for (std::uint32_t k = b; k < e; ++k) {
          const std::uint32_t i = index[k];
          const double xi = xs_[k], yi = ys_[k], zi = zs_[k], ri = rs_[k] + skin;
          reserve(candidates);
          checks += candidates - (k + 1 - b);
          Run self = runs[0];
          self.begin = k + 1;
          count = scan_run<kMinimumImage>(i, xi, yi, zi, ri, self, xs_.data(), ys_.data(), zs_.data(),
                                          rs_.data(), index, lx, ly, out.first.data(), out.second.data(), count);
          for (std::size_t r = 1; r < m; ++r)
            count = scan_run<kMinimumImage>(i, xi, yi, zi, ri, runs[r], xs_.data(), ys_.data(), zs_.data(),
                                            rs_.data(), index, lx, ly, out.first.data(), out.second.data(),
                                            count);
        }
      }
  }
  out.first.resize(count);
  out.second.resize(count);
  return checks;
}

std::size_t CellList::find_pairs_minimum_image(const Eigen::Matrix3Xd& position, const Eigen::VectorXd& radius,
                                               const core::PeriodicBox& box, double skin, PairList& out) {
  check_binned(position, "find_pairs_minimum_image");
  if (nx_ >= 3 && ny_ >= 3) return find_pairs_half_stencil<true>(position, radius, box, skin, out);
  return find_pairs_full_stencil(position, radius, box, skin, out);
}

std::size_t CellList::find_pairs(const Eigen::Matrix3Xd& position, const Eigen::VectorXd& radius,
                                 const core::PeriodicBox& box, double skin, PairList& out) {
  check_binned(position, "find_pairs");
  // With at least kShiftCells cells across, a neighbour cell that is not across the
  // boundary is closer than two cell widths (< half a period) and one that is across is
  // farther than kShiftCells - 2 widths (> half a period), whatever the rounding of the
  // binning: minimum_image_1d would add exactly the run's shift, so adding it gives the
  // same bits without a branch per pair.
  if (nx_ >= kShiftCells && ny_ >= kShiftCells) return find_pairs_half_stencil<false>(position, radius, box, skin, out);
  return find_pairs_minimum_image(position, radius, box, skin, out);
}

void CellList::check_binned(const Eigen::Matrix3Xd& position, const char* who) const {
  const auto n = static_cast<std::size_t>(position.cols());
  if (n != cell_of_.size())
    throw std::invalid_argument(std::string("CellList::") + who + ": " + std::to_string(n) +
                                " positions but the cells hold " + std::to_string(cell_of_.size()) +
                                " grains; rebuild first");
}

std::size_t CellList::find_pairs_full_stencil(const Eigen::Matrix3Xd& position, const Eigen::VectorXd& radius,
                                              const core::PeriodicBox& box, double skin, PairList& out) const {
  out.clear();
  const auto n = static_cast<std::size_t>(position.cols());
  const double lx = box.length_x, ly = box.length_y;
  const double* x = position.data();
  const double* r = radius.data();
  const std::uint32_t* sorted = sorted_.data();
  std::size_t checks = 0;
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
