#include "neighbor/cell_list.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace saltation::neighbor {
namespace {

int cells_along(double length, double min_cell_size, const char* axis) {
  if (!(length > 0.0) || !std::isfinite(length))
    throw std::invalid_argument(std::string("CellList: box length ") + axis + " = " +
                                std::to_string(length) + " must be finite and > 0");
  const double n = std::floor(length / min_cell_size);
  // Cap the grid: a tiny cell size in a tall box would otherwise allocate without bound.
  return static_cast<int>(std::clamp(n, 1.0, 1.0e6));
}

int clamp_cell(double c, int n) {
  // Comparisons before the conversion so NaN or huge values cannot overflow the int.
  if (!(c >= 0.0)) return 0;
  if (c >= static_cast<double>(n)) return n - 1;
  return static_cast<int>(c);
}

std::vector<int> unique_offsets(int n) {
  // Offsets -1, 0, +1 reduced modulo n; with n <= 2 some coincide.
  std::vector<int> out;
  for (int d = -1; d <= 1; ++d) {
    const int wrapped = ((d % n) + n) % n;
    bool seen = false;
    for (int o : out) seen = seen || (((o % n) + n) % n == wrapped);
    if (!seen) out.push_back(d);
  }
  return out;
}

}  // namespace

void CellList::build(const Eigen::Matrix3Xd& position, const core::PeriodicBox& box,
                     double min_cell_size) {
  if (!(min_cell_size > 0.0) || !std::isfinite(min_cell_size))
    throw std::invalid_argument("CellList: min_cell_size = " + std::to_string(min_cell_size) +
                                " m must be finite and > 0");
  nx_ = cells_along(box.length_x, min_cell_size, "x");
  ny_ = cells_along(box.length_y, min_cell_size, "y");
  nz_ = cells_along(box.height, min_cell_size, "z (height)");
  // Cap the total number of cells; keeping x and y intact (periodicity) and shrinking z.
  const double max_cells = 4.0e6;
  if (static_cast<double>(nx_) * ny_ * nz_ > max_cells)
    nz_ = std::max(1, static_cast<int>(max_cells / (static_cast<double>(nx_) * ny_)));
  inv_wx_ = nx_ / box.length_x;
  inv_wy_ = ny_ / box.length_y;
  inv_wz_ = nz_ / box.height;
  dx_offsets_ = unique_offsets(nx_);
  dy_offsets_ = unique_offsets(ny_);

  const auto n = static_cast<std::size_t>(position.cols());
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
  for (std::size_t c = 0; c < cells; ++c) cell_start_[c + 1] += cell_start_[c];
  cursor_.assign(cell_start_.begin(), cell_start_.end() - 1);
  for (std::size_t i = 0; i < n; ++i) sorted_[cursor_[cell_of_[i]]++] = static_cast<std::uint32_t>(i);
}

std::uint32_t CellList::occupancy(int ix, int iy, int iz) const {
  const auto c = static_cast<std::size_t>(cell_index(ix, iy, iz));
  return cell_start_[c + 1] - cell_start_[c];
}

void CellList::find_pairs(const Eigen::Matrix3Xd& position, const Eigen::VectorXd& radius,
                          const core::PeriodicBox& box, double skin, PairList& out) const {
  out.clear();
  const auto n = static_cast<std::size_t>(position.cols());
  if (n != cell_of_.size())
    throw std::invalid_argument("CellList::find_pairs: " + std::to_string(n) +
                                " positions but the cells hold " + std::to_string(cell_of_.size()) +
                                " grains; rebuild first");
  const double lx = box.length_x, ly = box.length_y;
  for (std::size_t i = 0; i < n; ++i) {
    const auto ci = static_cast<int>(cell_of_[i]);
    const int ix = ci % nx_, iy = (ci / nx_) % ny_, iz = ci / (nx_ * ny_);
    const auto ei = static_cast<Eigen::Index>(i);
    const double xi = position(0, ei), yi = position(1, ei), zi = position(2, ei);
    const double ri = radius[ei] + skin;
    for (int dz = -1; dz <= 1; ++dz) {
      const int jz = iz + dz;
      if (jz < 0 || jz >= nz_) continue;  // open in z: no images
      for (int dy : dy_offsets_) {
        const int jy = (iy + dy + ny_) % ny_;
        for (int dx : dx_offsets_) {
          const int jx = (ix + dx + nx_) % nx_;
          const auto c = static_cast<std::size_t>(cell_index(jx, jy, jz));
          for (std::uint32_t k = cell_start_[c]; k < cell_start_[c + 1]; ++k) {
            const std::uint32_t j = sorted_[k];
            if (j <= i) continue;
            const auto ej = static_cast<Eigen::Index>(j);
            const double sx = core::PeriodicBox::minimum_image_1d(xi - position(0, ej), lx);
            const double sy = core::PeriodicBox::minimum_image_1d(yi - position(1, ej), ly);
            const double sz = zi - position(2, ej);
            const double cut = ri + radius[ej];
            if (sx * sx + sy * sy + sz * sz < cut * cut) {
              out.first.push_back(static_cast<std::uint32_t>(i));
              out.second.push_back(j);
            }
          }
        }
      }
    }
  }
}

}  // namespace saltation::neighbor
