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

/// The calibration check of `saltation collide`: a contact law as the configuration makes it,
/// and what it does in simulated collisions.
struct CalibrationCheckInput {
  contact::ContactParams contact;
  int steps_per_collision = 30;
  double mean_diameter = 200e-6;    ///< d [m]
  double min_diameter_ratio = 0.7;  ///< smallest grain / d: sets the time step (model.md §1)
  double density = 2650.0;          ///< [kg/m^3]
  double time_step = 0.0;           ///< [s]; 0: from steps_per_collision and the smallest grain
  int phases = 16;                  ///< entry phases averaged over
};

/// Measured collisions over `phases` entry phases (k + 1/2)/phases, head-on at 1 m/s.
struct RestitutionSpread {
  double mean = 0.0, min = 1e300, max = -1e300;  ///< restitution [-]
  double contact_time = 0.0;                     ///< mean [s]
  double max_overlap = 0.0;                      ///< largest delta / smaller diameter [-]
};

struct CalibrationCheck {
  double time_step = 0.0;                ///< [s]
  double mean_grain_mass = 0.0;          ///< [kg]
  contact::ContactLaw law;               ///< for the mean grain mass
  double closed_form_pair_damping = 0.0;  ///< of the mean pair (reduced mass m/2) [kg/s]
  double closed_form_wall_damping = 0.0;  ///< of the mean grain [kg/s]
  double collision_time_pair = 0.0;      ///< closed form at the law's mean-pair damping [s]
  double collision_time_wall = 0.0;      ///< [s]
  RestitutionSpread mean_pair;           ///< two grains of d
  RestitutionSpread small_large;         ///< min_diameter_ratio d and (2 - min_diameter_ratio) d
  RestitutionSpread wall;                ///< a grain of d on the wall
};

[[nodiscard]] CalibrationCheck check_calibration(const CalibrationCheckInput& input);

}  // namespace saltation::integrate
