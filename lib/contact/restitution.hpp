#pragma once
// Restitution calibration (model.md §2), in inverse pairs with the mass convention in the
// name: "reduced_mass" means m_ij = m_i m_j/(m_i + m_j) for a pair, or m_i for a wall.
//
// Closed form (continuous time, attractive force kept): the normal overlap obeys
// m delta'' + gamma delta' + k delta = 0 during contact, so with omega_0 = sqrt(k/m) and
// zeta = gamma/(2 sqrt(k m)) the contact lasts t_c = pi/(omega_0 sqrt(1 - zeta^2)) and
// e = exp(-zeta pi/sqrt(1 - zeta^2)), i.e. gamma = 2 sqrt(k m)|ln e|/sqrt(pi^2 + ln^2 e).
//
// Numerical: the same collision stepped with the integrator of model.md §3 (velocity
// Störmer–Verlet, kick–drift–kick, the dashpot seeing the half-step velocity), which is
// what the simulation really does; at ~30 steps per collision the half-step lag and the
// step's phase change e by a few per cent, and clipping changes it further.
#include <cstdint>

#include "contact/contact_params.hpp"

namespace saltation::contact {

/// gamma [kg/s] giving restitution e in (0, 1] for stiffness k [N/m] and mass m [kg].
[[nodiscard]] double damping_for_restitution_reduced_mass(double stiffness, double reduced_mass,
                                                          double restitution);
/// Inverse of the above; 0 for gamma >= 2 sqrt(k m) (overdamped: the grains never part).
[[nodiscard]] double restitution_for_damping_reduced_mass(double stiffness, double reduced_mass,
                                                          double damping);
/// Contact duration t_c [s] of the damped linear oscillator (infinite when overdamped).
[[nodiscard]] double collision_time_reduced_mass(double stiffness, double reduced_mass,
                                                 double damping);

/// One head-on collision stepped with the real integrator.
struct SimulatedCollision {
  double restitution = 0.0;  ///< -(normal exit velocity)/(normal approach velocity) [-]
  double duration = 0.0;     ///< from the first to the last step in contact [s]
  std::uint64_t steps = 0;   ///< steps in contact [-]
  bool separated = false;    ///< false if the grains were still touching at the step limit
};

/// Steps the normal relative motion (reduced mass m) through one collision with
/// kick–drift–kick at time step dt [s]. entry_phase in (0, 1] sets where in a step contact
/// begins: the first overlap seen is (1 - entry_phase) v dt. Linear in the approach speed,
/// so the speed does not matter.
[[nodiscard]] SimulatedCollision simulate_collision_reduced_mass(double stiffness,
                                                                 double reduced_mass,
                                                                 double damping, double time_step,
                                                                 AttractiveForce attractive,
                                                                 double entry_phase);

/// Number of entry phases averaged over by the numerical calibration (midpoints of
/// equal sub-intervals of the step): in a simulation contacts begin at any phase.
inline constexpr int calibration_phases = 16;

/// Phase-averaged restitution of simulated collisions [-].
[[nodiscard]] double restitution_for_damping_numerical_reduced_mass(double stiffness,
                                                                    double reduced_mass,
                                                                    double damping,
                                                                    double time_step,
                                                                    AttractiveForce attractive);
/// gamma [kg/s] whose phase-averaged simulated restitution is e, by bisection to full
/// precision. If even gamma = 0 gives less than e (possible for e near 1 at coarse steps),
/// returns 0. Throws std::invalid_argument if omega_0 dt >= 1 (too coarse to calibrate:
/// fewer than ~3 steps per collision).
[[nodiscard]] double damping_for_restitution_numerical_reduced_mass(double stiffness,
                                                                    double reduced_mass,
                                                                    double restitution,
                                                                    double time_step,
                                                                    AttractiveForce attractive);

}  // namespace saltation::contact
