#pragma once
// Saturation in space (model.md §11): the box split into streamwise slabs of equal length,
// each with its own Eq. (1) wind; the shear velocity u*_2 blows over the stretch
// [stretch_begin, stretch_end) of x and u*_1 (wind.shear_velocity) everywhere else, so the
// flux meets one step at stretch_begin and the opposite step at stretch_end. The defaults
// give one slab and no stretch: today's homogeneous wind.
#include <cstddef>
#include <string>
#include <vector>

namespace saltation::wind {

struct SlabParams {
  /// Slab length [d]; 0 = one slab spanning the box (the homogeneous wind).
  double slab_length_diameters = 0.0;
  double shear_velocity_2 = 1.2;          ///< u*_2 over the stretch [m/s]
  double stretch_begin_diameters = 0.0;   ///< x where the stretch of u*_2 begins [d]
  double stretch_end_diameters = 0.0;     ///< x where it ends [d]; = begin: no stretch

  /// Problems of these fields against a box of `box_length_diameters` [d] (the slab length
  /// divides it, the stretch lies on slab boundaries inside the box), each naming the
  /// field, its value and the allowed range.
  [[nodiscard]] std::vector<std::string> validate(double box_length_diameters) const;
  /// Slabs in a box of `box_length_diameters` [d] (1 when slab_length_diameters is 0).
  [[nodiscard]] std::size_t slab_count(double box_length_diameters) const;
  /// u* of each slab [m/s]: u*_2 where the slab's centre lies in the stretch, else u*_1.
  [[nodiscard]] std::vector<double> slab_shear_velocities(double shear_velocity_1,
                                                          double box_length_diameters) const;
};

}  // namespace saltation::wind
