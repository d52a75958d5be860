#pragma once
// The resolved contact law (the coefficients the force loop uses, after calibration) and
// the force loops themselves, in the spirit of hoomd-blue's EvaluatorPair: to add a law,
// add its option to ContactParams, its coefficients here and its branch in pair_kernel.cpp
// (grain-grain) and contact_forces.cpp (wall).
//
// How gamma_ij follows for an arbitrary pair (m_ij = m_i m_j/(m_i + m_j)):
//   PerPairRestitution: gamma_ij = c sqrt(m_ij), c = ratio sqrt(k), where ratio =
//       gamma/sqrt(k m) is calibrated for the mean pair (m_ij = m̄/2) with the real
//       integrator, time step and options. For a linear spring e depends on gamma only
//       through this ratio and on omega_0 dt, so every pair gets the target e up to the
//       (small) dependence on omega_0 dt that differs between pairs.
//   MassProportional:   gamma_ij = c m_ij, c = gamma/m for the mean pair (LAMMPS's gamma_n).
//   Constant:           gamma_ij = c.
// The wall uses the same scheme with m_i in place of m_ij, calibrated for the mean grain
// with k_w and e_w.
#include <Eigen/Core>
#include <cmath>
#include <cstdint>

#include "contact/contact_params.hpp"
#include "core/particle_state.hpp"
#include "core/periodic_box.hpp"
#include "neighbor/pair_list.hpp"

namespace saltation::contact {

struct ContactLaw {
  double stiffness = 0.0;       ///< k [N/m]
  double wall_stiffness = 0.0;  ///< k_w [N/m]
  DashpotDirection dashpot_direction = DashpotDirection::FullVelocity;
  DampingScheme damping_scheme = DampingScheme::PerPairRestitution;
  AttractiveForce attractive_force = AttractiveForce::Kept;
  Calibration calibration = Calibration::Numerical;
  /// c for pairs: [kg^0.5/s] (PerPairRestitution), [1/s] (MassProportional), [kg/s] (Constant)
  double pair_damping_coefficient = 0.0;
  double wall_damping_coefficient = 0.0;  ///< c for the wall, units as above
  // What the calibration assumed, kept for reports.
  double time_step = 0.0;                ///< [s]
  double mean_grain_mass = 0.0;          ///< m̄ [kg]
  double mean_pair_damping = 0.0;        ///< gamma of the mean pair [kg/s]
  double mean_wall_damping = 0.0;        ///< gamma_w of the mean grain [kg/s]
  double target_restitution = 0.0;       ///< e [-]
  double target_wall_restitution = 0.0;  ///< e_w [-]
};

/// gamma [kg/s] of a contact of (reduced) mass m [kg] for a damping coefficient c of
/// the given scheme (see the table above).
[[nodiscard]] inline double damping_for_mass(DampingScheme scheme, double coefficient,
                                             double mass) {
  switch (scheme) {
    case DampingScheme::PerPairRestitution: return coefficient * std::sqrt(mass);
    case DampingScheme::MassProportional: return coefficient * mass;
    case DampingScheme::Constant: return coefficient;
  }
  return 0.0;
}

/// gamma_ij [kg/s] of a pair of reduced mass m_ij [kg].
[[nodiscard]] inline double pair_damping(const ContactLaw& law, double reduced_mass) {
  return damping_for_mass(law.damping_scheme, law.pair_damping_coefficient, reduced_mass);
}

/// gamma_w [kg/s] of a grain of mass m [kg] on the wall.
[[nodiscard]] inline double wall_damping(const ContactLaw& law, double mass) {
  return damping_for_mass(law.damping_scheme, law.wall_damping_coefficient, mass);
}

/// Validates `params` (throws std::invalid_argument listing every problem) and calibrates
/// the damping for time step dt [s] and mean grain mass m̄ [kg] (model.md §2).
[[nodiscard]] ContactLaw make_contact_law(const ContactParams& params, double time_step,
                                          double mean_grain_mass);

// ---- The force loops ----
// The grain-grain and grain-wall force loops (model.md §2). Forces are ADDED to `force`.
//
// For a pair with overlap delta = r_i + r_j - |x_i - x_j| > 0 (minimum image in x, y),
// n = (x_i - x_j)/|x_i - x_j|, v = v_i - v_j (the half-step velocities, model.md §3) and
// v_n = v . n, the force on i is
//   F = f_n n - gamma_ij (v - v_n n)     (FullVelocity; only f_n n for NormalOnly)
//   f_n = k delta - gamma_ij v_n          (clipped to >= 0 with AttractiveForce::Clipped)
// which for the unclipped full-velocity law is k delta n - gamma_ij v; -F acts on j.
// The wall at z = 0: overlap r_i - z_i, n = e_z, mass m_i, the wall at rest.
//
// A grain with inv_mass = 0 is held fixed by the integrator (e.g. a fixed bottom layer);
// the damping uses `mass`, so it still sees its real mass.


/// Running diagnostics; the force loops only raise the maximum and add to the counts, so
/// reset (= ContactStats{}) whenever a new measuring interval starts.
struct ContactStats {
  /// max over contacts of delta / min(d_i, d_j) (wall: delta / d_i) [-]; the soft
  /// production contacts reach ~0.2 (model.md §1).
  double max_overlap_ratio = 0.0;
  /// contacts with delta > min(d_i, d_j) (wall: delta > d_i): the grains may pass through
  /// each other (model.md §2 asks to count them) [-]
  std::uint64_t deep_overlaps = 0;
  std::uint64_t contacts = 0;       ///< grain-grain contacts evaluated (summed over calls) [-]
  std::uint64_t wall_contacts = 0;  ///< grain-wall contacts evaluated (summed over calls) [-]
  /// pairs at zero distance, skipped because they have no normal (should never happen) [-]
  std::uint64_t coincident_pairs = 0;
};

/// Adds the grain-grain contact forces of the candidate pairs. Positions must be wrapped
/// into the primary cell in x and y; `half_step_velocity` is what the dashpot sees.
void accumulate_contact_forces(const core::ParticleState& state,
                               const Eigen::Matrix3Xd& half_step_velocity,
                               const neighbor::PairList& pairs, const core::PeriodicBox& box,
                               const ContactLaw& law, Eigen::Matrix3Xd& force, ContactStats& stats);

/// Adds the forces of the flat dissipative wall at z = 0 on every grain touching it.
void accumulate_wall_forces(const core::ParticleState& state,
                            const Eigen::Matrix3Xd& half_step_velocity,
                            const core::PeriodicBox& box, const ContactLaw& law,
                            Eigen::Matrix3Xd& force, ContactStats& stats);

}  // namespace saltation::contact
