#include "wind/slab_params.hpp"

#include <fmt/core.h>

#include <cmath>

namespace saltation::wind {

namespace {
// A length "divides" the box, or a position "lies on" a slab boundary, when the quotient is
// within this of a whole number: the lengths are decimal numbers of diameters (25, 37.5),
// whose quotients are exact or off by a few ulps.
constexpr double kWholeTolerance = 1e-9;

bool is_whole(double q) { return std::abs(q - std::round(q)) <= kWholeTolerance * std::max(1.0, std::abs(q)); }
}  // namespace

std::size_t SlabParams::slab_count(double box_length_diameters) const {
  if (!(slab_length_diameters > 0.0)) return 1;
  return static_cast<std::size_t>(std::llround(box_length_diameters / slab_length_diameters));
}

std::vector<std::string> SlabParams::validate(double box_length_diameters) const {
  std::vector<std::string> problems;
  const double L = box_length_diameters;
  if (slab_length_diameters != 0.0) {
    if (!(slab_length_diameters > 0.0 && slab_length_diameters <= L) || !is_whole(L / slab_length_diameters))
      problems.push_back(fmt::format(
          "space.slab_length_diameters = {} must divide the box length geometry.length_x_diameters = {} "
          "into a whole number of slabs: allowed 0 (one slab) or L/n for a whole n >= 1", slab_length_diameters, L));
  }
  if (!(shear_velocity_2 > 0.0) || !std::isfinite(shear_velocity_2))
    problems.push_back(fmt::format("space.shear_velocity_2 = {} m/s must be positive", shear_velocity_2));
  const auto in_box = [&](const char* field, double x) {
    if (!(x >= 0.0 && x <= L)) {
      problems.push_back(fmt::format("space.{} = {} must lie in the box: allowed [0, {}] "
                                     "(geometry.length_x_diameters)", field, x, L));
      return false;
    }
    return true;
  };
  const bool begin_ok = in_box("stretch_begin_diameters", stretch_begin_diameters);
  const bool end_ok = in_box("stretch_end_diameters", stretch_end_diameters);
  if (begin_ok && end_ok && stretch_end_diameters < stretch_begin_diameters)
    problems.push_back(fmt::format("space.stretch_end_diameters = {} is below space.stretch_begin_diameters = {}: "
                                   "allowed [stretch_begin_diameters, {}]", stretch_end_diameters,
                                   stretch_begin_diameters, L));
  // A step inside a slab would give that slab two winds; each slab has one u*.
  if (begin_ok && end_ok && stretch_end_diameters > stretch_begin_diameters) {
    const double slab = slab_length_diameters > 0.0 ? slab_length_diameters : L;
    for (const auto& [field, x] : {std::pair{"stretch_begin_diameters", stretch_begin_diameters},
                                   std::pair{"stretch_end_diameters", stretch_end_diameters}})
      if (!is_whole(x / slab))
        problems.push_back(fmt::format("space.{} = {} must lie on a slab boundary (a multiple of the slab "
                                       "length {} d): each slab has one shear velocity", field, x, slab));
  }
  return problems;
}

std::vector<double> SlabParams::slab_shear_velocities(double shear_velocity_1, double box_length_diameters) const {
  const std::size_t n = slab_count(box_length_diameters);
  const double slab = box_length_diameters / static_cast<double>(n);
  std::vector<double> out(n, shear_velocity_1);
  for (std::size_t j = 0; j < n; ++j) {
    const double centre = (static_cast<double>(j) + 0.5) * slab;
    if (centre >= stretch_begin_diameters && centre < stretch_end_diameters) out[j] = shear_velocity_2;
  }
  return out;
}

}  // namespace saltation::wind
