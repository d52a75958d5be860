#pragma once
// Restitution measured the way a simulation sees it: one grain-grain collision or one wall
// bounce stepped with the real force loops, Verlet list and integrator (no gravity), so
// anyone can check the calibration (`saltation collide`, and the integrate tests).
#include <Eigen/Core>

#include "contact/contact_law.hpp"

namespace saltation::integrate {

struct MeasuredCollision {
  double restitution = 0.0;     ///< -(normal exit velocity)/(normal approach velocity) [-]
  double contact_time = 0.0;    ///< time with the contact seen [s]
  double max_overlap_ratio = 0.0;  ///< largest delta / smaller diameter [-]
};

/// Grains of diameters d0, d1 [m] and density rho [kg/m^3] meet head-on along `direction`
/// at relative speed `speed` [m/s]; contact begins at entry phase `phase` in (0, 1] of a step.
[[nodiscard]] MeasuredCollision measure_binary_collision(const contact::ContactLaw& law,
                                                         double time_step, double d0, double d1,
                                                         double density,
                                                         const Eigen::Vector3d& direction,
                                                         double speed, double phase);

/// A grain of diameter d [m] falls onto the wall at `speed` [m/s] (entry phase as above).
[[nodiscard]] MeasuredCollision measure_wall_bounce(const contact::ContactLaw& law, double time_step,
                                                    double diameter, double density, double speed,
                                                    double phase);

}  // namespace saltation::integrate
