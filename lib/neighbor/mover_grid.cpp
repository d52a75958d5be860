#include "neighbor/mover_grid.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "neighbor/grid_geometry.hpp"

namespace saltation::neighbor {

void MoverGrid::configure(const core::PeriodicBox& box, double min_cell_size) {
  if (!(min_cell_size > 0.0) || !std::isfinite(min_cell_size))
    throw std::invalid_argument("MoverGrid: min_cell_size = " + std::to_string(min_cell_size) +
                                " m must be finite and > 0");
  const auto shape = grid::shape_for(box.length_x, box.length_y, box.height, min_cell_size);
  nx_ = shape.nx;
  ny_ = shape.ny;
  nz_ = shape.nz;
  inv_wx_ = nx_ / box.length_x;
  inv_wy_ = ny_ / box.length_y;
  inv_wz_ = nz_ / box.height;
  dx_offsets_ = grid::unique_offsets(nx_);
  dy_offsets_ = grid::unique_offsets(ny_);
  head_.assign(static_cast<std::size_t>(nx_) * ny_ * nz_, kNone);
  occupied_.assign((head_.size() + 63) / 64, 0);
  binned_.clear();
  coords_.clear();
}

void MoverGrid::bin(std::span<const std::uint32_t> grains, const Eigen::Matrix3Xd& position,
                    const core::PeriodicBox& box) {
  if (head_.empty()) throw std::logic_error("MoverGrid::bin before configure");
  // Empty only the cells the previous grains filled.
  for (const auto& [ix, iy, iz] : coords_) {
    const auto c = static_cast<std::size_t>((iz * ny_ + iy) * nx_ + ix);
    head_[c] = kNone;
    occupied_[c >> 6] = 0;
  }
  if (next_.size() < static_cast<std::size_t>(position.cols()))
    next_.resize(static_cast<std::size_t>(position.cols()));
  binned_.assign(grains.begin(), grains.end());
  coords_.clear();
  for (const std::uint32_t i : grains) {
    const auto c = static_cast<Eigen::Index>(i);
    const int ix = grid::clamp_cell(core::PeriodicBox::wrap_1d(position(0, c), box.length_x) * inv_wx_, nx_);
    const int iy = grid::clamp_cell(core::PeriodicBox::wrap_1d(position(1, c), box.length_y) * inv_wy_, ny_);
    const int iz = grid::clamp_cell(position(2, c) * inv_wz_, nz_);
    coords_.push_back({ix, iy, iz});
    const auto cell = static_cast<std::size_t>((iz * ny_ + iy) * nx_ + ix);
    next_[i] = head_[cell];
    head_[cell] = i;
    occupied_[cell >> 6] |= std::uint64_t{1} << (cell & 63);
  }
}

}  // namespace saltation::neighbor
