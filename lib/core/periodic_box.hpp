#pragma once
// The simulation box: periodic in x (streamwise) and y (lateral), a wall at z = 0 and an
// open top at z = height. A value type in the spirit of hoomd-blue's BoxDim.
#include <Eigen/Core>
#include <cmath>

namespace saltation::core {

struct PeriodicBox {
  double length_x = 0.0;  ///< L, streamwise period [m]
  double length_y = 0.0;  ///< W, lateral period [m]
  double height = 0.0;    ///< H, height of the open top [m]

  /// Footprint area L*W [m^2]: the area over which stresses and fluxes are averaged.
  [[nodiscard]] double footprint() const { return length_x * length_y; }

  /// Minimum-image separation along one periodic axis: the result lies in [-L/2, L/2].
  /// Written with comparisons (not rounding) because separations of neighbours are never
  /// more than one period away, and this is the innermost loop of the contact kernel.
  [[nodiscard]] static double minimum_image_1d(double d, double period) {
    const double half = 0.5 * period;
    if (d > half) return d - period;
    if (d < -half) return d + period;
    return d;
  }

  /// Minimum image of a separation vector (z is not periodic).
  [[nodiscard]] Eigen::Vector3d minimum_image(Eigen::Vector3d d) const {
    d.x() = minimum_image_1d(d.x(), length_x);
    d.y() = minimum_image_1d(d.y(), length_y);
    return d;
  }

  /// Wraps one periodic coordinate into [0, period); exact for any displacement.
  [[nodiscard]] static double wrap_1d(double c, double period) {
    if (c >= 0.0 && c < period) return c;
    double w = c - period * std::floor(c / period);
    // floor can round c/period up for tiny negative c, leaving w == period.
    return (w >= period) ? w - period : w;
  }

  /// Wraps a position into the primary cell in x and y.
  void wrap(Eigen::Ref<Eigen::Vector3d> p) const {
    p.x() = wrap_1d(p.x(), length_x);
    p.y() = wrap_1d(p.y(), length_y);
  }
};

}  // namespace saltation::core
