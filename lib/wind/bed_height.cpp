#include "wind/bed_height.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/constants.hpp"

namespace saltation::wind {

const char* to_string(BedHeightDefinition d) {
  switch (d) {
    case BedHeightDefinition::SolidFraction: return "solid-fraction";
    case BedHeightDefinition::Wind: return "wind";
    case BedHeightDefinition::Geometric: return "geometric";
    case BedHeightDefinition::TransportBase: return "transport-base";
  }
  return "?";
}

std::vector<std::string> BedHeightParams::validate() const {
  std::vector<std::string> problems;
  auto positive = [&](const char* field, double v) {
    if (!(v > 0.0) || !std::isfinite(v))
      problems.push_back(fmt::format("bed_height.{} = {}: must be finite and > 0", field, v));
  };
  positive("mean_diameter", mean_diameter);
  positive("grid_spacing_fraction", grid_spacing_fraction);
  positive("bulk_window_fraction", bulk_window_fraction);
  positive("wind_threshold", wind_threshold);
  positive("column_width_fraction", column_width_fraction);
  if (!(threshold_fraction > 0.0 && threshold_fraction < 1.0))
    problems.push_back(
        fmt::format("bed_height.threshold_fraction = {}: must be in (0, 1)", threshold_fraction));
  if (!(transport_base_offset_diameters >= 0.0 && transport_base_offset_diameters <= 100.0))
    problems.push_back(fmt::format("bed_height.transport_base_offset_diameters = {}: must be in [0, 100]",
                                   transport_base_offset_diameters));
  if (!(contact_gap_fraction >= 0.0 && contact_gap_fraction < 1.0))
    problems.push_back(fmt::format("bed_height.contact_gap_fraction = {}: must be in [0, 1)",
                                   contact_gap_fraction));
  return problems;
}

BedHeight::BedHeight(const BedHeightParams& params, const core::PeriodicBox& box)
    : params_(params), box_(box) {
  auto problems = params.validate();
  if (!(box.footprint() > 0.0))
    problems.push_back(fmt::format("box footprint = {} m^2: must be > 0", box.footprint()));
  if (!problems.empty()) {
    std::string all = "invalid bed-height parameters:";
    for (const auto& p : problems) all += "\n  " + p;
    throw std::invalid_argument(all);
  }
  profile_.bin_height = params.grid_spacing_fraction * params.mean_diameter;
}

namespace {
// Volume of a sphere of radius r below height t relative to its centre, t in [-r, r].
double cap_volume_below(double r, double t) {
  t = std::clamp(t, -r, r);
  return core::pi * (r * r * (t + r) - (t * t * t + r * r * r) / 3.0);
}
}  // namespace

const SolidFractionProfile& BedHeight::solid_fraction(const core::ParticleState& state) {
  const auto n = static_cast<Eigen::Index>(state.size());
  return solid_fraction_of(state, [n](auto&& f) {
    for (Eigen::Index i = 0; i < n; ++i) f(i);
  });
}

const SolidFractionProfile& BedHeight::solid_fraction(const core::ParticleState& state,
                                                      std::span<const Eigen::Index> members) {
  return solid_fraction_of(state, [members](auto&& f) {
    for (const Eigen::Index i : members) f(i);
  });
}

template <class Each>
const SolidFractionProfile& BedHeight::solid_fraction_of(const core::ParticleState& state, const Each& each) {
  const double dz = profile_.bin_height;
  double top = 0.0;
  each([&](Eigen::Index i) { top = std::max(top, state.position(2, i) + state.radius[i]); });
  const auto bins = static_cast<std::size_t>(std::ceil(top / dz)) + 1;
  profile_.fraction.assign(bins, 0.0);
  const double norm = 1.0 / (box_.footprint() * dz);
  each([&](Eigen::Index i) {
    const double z = state.position(2, i), r = state.radius[i];
    const auto first = static_cast<std::ptrdiff_t>(std::floor(std::max(0.0, z - r) / dz));
    const auto last = static_cast<std::ptrdiff_t>(std::floor((z + r) / dz));
    double below = cap_volume_below(r, static_cast<double>(first) * dz - z);
    for (std::ptrdiff_t k = first; k <= last && k < static_cast<std::ptrdiff_t>(bins); ++k) {
      const double above = cap_volume_below(r, static_cast<double>(k + 1) * dz - z);
      profile_.fraction[static_cast<std::size_t>(k)] += (above - below) * norm;
      below = above;
    }
  });
  // phi_b: the largest moving average over the bulk window.
  const auto window = std::max<std::size_t>(
      1, static_cast<std::size_t>(std::lround(params_.bulk_window_fraction / params_.grid_spacing_fraction)));
  double sum = 0.0, best = 0.0;
  for (std::size_t k = 0; k < bins; ++k) {
    sum += profile_.fraction[k];
    if (k >= window) sum -= profile_.fraction[k - window];
    if (k + 1 >= window) best = std::max(best, sum / static_cast<double>(window));
  }
  profile_.bulk = bins >= window ? best : 0.0;
  return profile_;
}

double BedHeight::solid_fraction_height() const {
  const auto& phi = profile_.fraction;
  const double dz = profile_.bin_height, target = params_.threshold_fraction * profile_.bulk;
  if (phi.empty() || !(profile_.bulk > 0.0)) return 0.0;
  for (std::size_t k = phi.size(); k-- > 0;) {
    if (phi[k] >= target) {
      const double centre = (static_cast<double>(k) + 0.5) * dz;
      if (k + 1 >= phi.size()) return centre;
      // Between the centres of bin k (>= target) and bin k + 1 (< target).
      return centre + dz * (phi[k] - target) / (phi[k] - phi[k + 1]);
    }
  }
  return 0.0;
}

double BedHeight::wind_height(const std::function<double(double)>& wind_speed,
                              double shear_velocity, double z_max) const {
  const double dz = profile_.bin_height, target = params_.wind_threshold * shear_velocity;
  double z_prev = 0.0, u_prev = wind_speed(0.0);
  if (u_prev >= target) return 0.0;
  for (double z = dz; z_prev < z_max; z = std::min(z + dz, z_max)) {
    const double u = wind_speed(z);
    if (u >= target) return z_prev + (z - z_prev) * (target - u_prev) / (u - u_prev);
    z_prev = z;
    u_prev = u;
    if (z >= z_max) break;
  }
  return z_max;
}

double BedHeight::geometric_height(const core::ParticleState& state) {
  const auto n = static_cast<Eigen::Index>(state.size());
  if (n == 0) return 0.0;
  // Linked cells at least one touching distance wide, periodic in x and y.
  double r_max = 0.0, z_top = 0.0;
  for (Eigen::Index i = 0; i < n; ++i) {
    r_max = std::max(r_max, state.radius[i]);
    z_top = std::max(z_top, state.position(2, i));
  }
  const double gap = params_.contact_gap_fraction * params_.mean_diameter;
  const double reach = 2.0 * r_max + gap;
  const int nx = std::max(1, static_cast<int>(box_.length_x / reach));
  const int ny = std::max(1, static_cast<int>(box_.length_y / reach));
  const int nz = static_cast<int>(z_top / reach) + 1;
  cell_head_.assign(static_cast<std::size_t>(nx) * ny * nz, -1);
  next_.assign(static_cast<std::size_t>(n), -1);
  auto cell_of = [&](Eigen::Index i, int& cx, int& cy, int& cz) {
    cx = std::min(nx - 1, static_cast<int>(core::PeriodicBox::wrap_1d(state.position(0, i), box_.length_x) / box_.length_x * nx));
    cy = std::min(ny - 1, static_cast<int>(core::PeriodicBox::wrap_1d(state.position(1, i), box_.length_y) / box_.length_y * ny));
    cz = std::clamp(static_cast<int>(state.position(2, i) / reach), 0, nz - 1);
  };
  auto index = [&](int cx, int cy, int cz) {
    return (static_cast<std::size_t>(cz) * ny + static_cast<std::size_t>(cy)) * nx + static_cast<std::size_t>(cx);
  };
  // Insert in reverse so that each cell lists its grains in increasing index order.
  for (Eigen::Index i = n; i-- > 0;) {
    int cx, cy, cz;
    cell_of(i, cx, cy, cz);
    const auto c = index(cx, cy, cz);
    next_[static_cast<std::size_t>(i)] = cell_head_[c];
    cell_head_[c] = static_cast<int>(i);
  }
  // Flood fill from the grains touching the wall.
  in_bed_.assign(static_cast<std::size_t>(n), 0);
  stack_.clear();
  for (Eigen::Index i = 0; i < n; ++i)
    if (state.position(2, i) - state.radius[i] <= gap) {
      in_bed_[static_cast<std::size_t>(i)] = 1;
      stack_.push_back(static_cast<int>(i));
    }
  while (!stack_.empty()) {
    const int i = stack_.back();
    stack_.pop_back();
    int cx, cy, cz;
    cell_of(i, cx, cy, cz);
    for (int dzc = -1; dzc <= 1; ++dzc) {
      const int kz = cz + dzc;
      if (kz < 0 || kz >= nz) continue;
      for (int dyc = -1; dyc <= 1; ++dyc)
        for (int dxc = -1; dxc <= 1; ++dxc) {
          // With fewer than three cells along an axis, neighbours repeat; harmless here.
          const int kx = (cx + dxc + nx) % nx, ky = (cy + dyc + ny) % ny;
          for (int j = cell_head_[index(kx, ky, kz)]; j >= 0; j = next_[static_cast<std::size_t>(j)]) {
            if (in_bed_[static_cast<std::size_t>(j)]) continue;
            const Eigen::Vector3d sep = box_.minimum_image(state.position.col(i) - state.position.col(j));
            const double touch = state.radius[i] + state.radius[j] + gap;
            if (sep.squaredNorm() <= touch * touch) {
              in_bed_[static_cast<std::size_t>(j)] = 1;
              stack_.push_back(j);
            }
          }
        }
    }
  }
  // Highest bed-grain top per lateral column.
  const double width = params_.column_width_fraction * params_.mean_diameter;
  const int mx = std::max(1, static_cast<int>(std::lround(box_.length_x / width)));
  const int my = std::max(1, static_cast<int>(std::lround(box_.length_y / width)));
  column_top_.assign(static_cast<std::size_t>(mx) * my, -1.0);
  for (Eigen::Index i = 0; i < n; ++i) {
    if (!in_bed_[static_cast<std::size_t>(i)]) continue;
    const int cx = std::min(mx - 1, static_cast<int>(core::PeriodicBox::wrap_1d(state.position(0, i), box_.length_x) / box_.length_x * mx));
    const int cy = std::min(my - 1, static_cast<int>(core::PeriodicBox::wrap_1d(state.position(1, i), box_.length_y) / box_.length_y * my));
    auto& t = column_top_[static_cast<std::size_t>(cy) * mx + cx];
    t = std::max(t, state.position(2, i) + state.radius[i]);
  }
  double sum = 0.0;
  for (double t : column_top_) sum += std::max(t, 0.0);  // an empty column counts as z = 0
  return sum / static_cast<double>(column_top_.size());
}

double BedHeight::height(const core::ParticleState& state,
                         const std::function<double(double)>& wind_speed, double shear_velocity,
                         double z_max) {
  switch (params_.definition) {
    case BedHeightDefinition::SolidFraction:
      (void)solid_fraction(state);
      return solid_fraction_height();
    case BedHeightDefinition::Geometric: return geometric_height(state);
    case BedHeightDefinition::TransportBase:
      (void)solid_fraction(state);
      return solid_fraction_height() + params_.transport_base_offset_diameters * params_.mean_diameter;
    case BedHeightDefinition::Wind:
      if (!wind_speed)
        throw std::invalid_argument("BedHeight::height: the wind definition needs a wind profile");
      return wind_height(wind_speed, shear_velocity, z_max);
  }
  return 0.0;
}

double BedHeight::height(const core::ParticleState& state, std::span<const Eigen::Index> members) {
  const double offset = params_.definition == BedHeightDefinition::TransportBase
                            ? params_.transport_base_offset_diameters * params_.mean_diameter
                            : 0.0;
  if (params_.definition != BedHeightDefinition::SolidFraction &&
      params_.definition != BedHeightDefinition::TransportBase)
    throw std::invalid_argument(fmt::format("BedHeight::height: the {} definition has no per-slab form",
                                            to_string(params_.definition)));
  (void)solid_fraction(state, members);
  return solid_fraction_height() + offset;
}

}  // namespace saltation::wind
