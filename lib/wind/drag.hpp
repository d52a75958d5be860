#pragma once
// Fluid drag on one grain (model.md §4): Cheng's (1997) drag coefficient with the full 3-D
// relative velocity. No lift, no buoyancy, no turbulent fluctuations.
#include <Eigen/Core>
#include <string>
#include <vector>

namespace saltation::wind {

struct DragParams {
  double fluid_density = 1.174;         ///< rho_f, air [kg/m^3] (model.md §1)
  double kinematic_viscosity = 1.59e-5;  ///< nu, air [m^2/s] (model.md §1)

  /// Every problem found, each naming the field, its value and the allowed range.
  [[nodiscard]] std::vector<std::string> validate() const;
};

/// Cheng (1997): C_D = ((32/Re)^(2/3) + 1)^(3/2) [-] for Re = |u_r| d_p / nu > 0.
/// Tends to 32/Re (Stokes-like) for Re -> 0 and to 1 for Re -> infinity.
[[nodiscard]] double drag_coefficient(double reynolds);

/// F_d = (pi/8) rho_f d_p^2 C_D |u_r| u_r [N] on a grain of diameter d_p [m] moving with
/// relative velocity u_r = u(z) e_x - v [m/s] through the fluid (model.md §4).
/// Evaluated as (pi/8) rho_f d_p^2 (a^(2/3) + |u_r|^(2/3))^(3/2) u_r with a = 32 nu/d_p,
/// which equals C_D |u_r| u_r identically and stays finite at u_r = 0 (Re = 0).
[[nodiscard]] Eigen::Vector3d drag_force(double diameter, const Eigen::Vector3d& relative_velocity,
                                         const DragParams& params);

/// The part of the drag that depends only on the grain: F_d = coefficient * g(|u_r|^2) * u_r
/// with g = (a23 + cbrt(|u_r|^2))^(3/2). Precomputed once per grain and step by the coupled
/// wind so that its sweeps evaluate one cbrt and one sqrt per grain.
struct DragFactors {
  double coefficient = 0.0;  ///< (pi/8) rho_f d_p^2 [kg/m]
  double a23 = 0.0;          ///< (32 nu / d_p)^(2/3) [(m/s)^(2/3)]
};
[[nodiscard]] DragFactors drag_factors(double diameter, const DragParams& params);

/// C_D |u_r| times the coefficient, i.e. |F_d| / |u_r| [kg/s], from |u_r|^2 [m^2/s^2].
[[nodiscard]] inline double drag_rate(const DragFactors& f, double relative_speed_squared);

/// drag_rate (the same bits) and its derivative with respect to the x component rx of the
/// relative velocity [kg/m], for |u_r|^2 = rx^2 + perpendicular^2; the wind's Newton step.
struct DragRateSlope {
  double rate = 0.0;     ///< [kg/s]
  double d_rate_dx = 0.0;  ///< d rate / d rx [kg/m]
};
[[nodiscard]] inline DragRateSlope drag_rate_and_slope(const DragFactors& f, double rx,
                                                       double relative_speed_squared);

/// Terminal velocity [m/s] of a grain falling in still fluid: the root of |F_d(w)| = m g,
/// found by bisection to machine precision (for tests and documentation).
[[nodiscard]] double settling_velocity(double diameter, double grain_density, double gravity,
                                       const DragParams& params);

}  // namespace saltation::wind

#include <cmath>

#include "wind/fast_cbrt.hpp"

namespace saltation::wind {
inline double drag_rate(const DragFactors& f, double relative_speed_squared) {
  // fast_cbrt, not std::cbrt: this runs once per grain aloft per wind sweep, and glibc's cbrt
  // (with its out-of-line frexp/scalbn) was ~12 % of a strong-transport run; fast_cbrt is
  // inline, within 1 ulp of the correctly rounded root and, using only IEEE basic operations,
  // gives the same bits in every build and with every libm (fast_cbrt.hpp).
  const double t = f.a23 + fast_cbrt(relative_speed_squared);
  return f.coefficient * t * std::sqrt(t);
}

inline DragRateSlope drag_rate_and_slope(const DragFactors& f, double rx, double relative_speed_squared) {
  const double q = relative_speed_squared;
  const double root = fast_cbrt(q);
  const double t = f.a23 + root;
  const double sqrt_t = std::sqrt(t);
  // d rate/drx = coefficient (3/2) sqrt(t) dt/drx with dt/drx = (2/3) rx cbrt(q)/q (0 at q = 0,
  // where the grain moves with the air and the cube root's slope is unbounded).
  const double dt_dx = q > 0.0 ? (2.0 / 3.0) * rx * root / q : 0.0;
  return {f.coefficient * t * sqrt_t, f.coefficient * 1.5 * sqrt_t * dt_dx};
}
}  // namespace saltation::wind
