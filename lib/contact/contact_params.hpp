#pragma once
// Parameters of the grain-grain and grain-wall contact law (model.md §2), with the
// paper's defaults and the options the model calls for.
#include <string>
#include <vector>

namespace saltation::contact {

/// Which part of the relative velocity the dashpot acts on.
enum class DashpotDirection {
  /// -gamma v_ij on the full relative velocity (default, model.md §2): the tangential part
  /// is a viscous drag between touching grains that lets the bed hold the wind's stress.
  FullVelocity,
  /// -gamma (v_ij . n) n only (LAMMPS gran/hooke): nothing then takes streamwise momentum
  /// out of the bed, and a bed under wind can slide (model.md §2).
  NormalOnly,
};

/// How the damping coefficient gamma_ij of a pair follows from its masses.
enum class DampingScheme {
  /// gamma_ij = ratio sqrt(k m_ij): every pair has the same restitution (model.md §2).
  PerPairRestitution,
  /// gamma_ij = zeta m_ij, zeta fixed by the mean pair (LAMMPS gran/hooke's gamma_n, used
  /// by `saltation bench` to run LAMMPS's work); other pairs' restitution then varies.
  MassProportional,
  /// One gamma for every pair (model.md §2 option).
  Constant,
};

/// What happens at the end of a contact, where the dashpot can make the normal force
/// attractive.
enum class AttractiveForce {
  Kept,     ///< the linear law as written (the closed form is exact only for this)
  Clipped,  ///< the normal force is clipped to >= 0 (model.md §2 option)
};

/// How the damping is found from the target restitution.
enum class Calibration {
  /// Root finding on simulated collisions with the real integrator, time step and
  /// options (model.md §2 "Restitution calibration"), phase-averaged over the step.
  Numerical,
  /// The continuous-time, unclipped closed form gamma = 2 sqrt(k m)|ln e|/sqrt(pi^2+ln^2 e).
  ClosedForm,
};

struct ContactParams {
  double stiffness = 1.0;              ///< k, linear normal stiffness [N/m]
  double restitution = 0.65;           ///< e, grain-grain normal restitution, in (0, 1] [-]
  double wall_stiffness = 1.0;         ///< k_w, bottom-wall stiffness [N/m] (not in the paper)
  double wall_restitution = 0.5;       ///< e_w, grain-wall restitution, in (0, 1] [-]
  DashpotDirection dashpot_direction = DashpotDirection::FullVelocity;
  DampingScheme damping_scheme = DampingScheme::PerPairRestitution;
  /// gamma for DampingScheme::Constant [kg/s]; 0 means "calibrated for the mean pair"
  /// (the wall then uses the gamma calibrated for the mean grain). Ignored otherwise.
  double constant_damping = 0.0;
  AttractiveForce attractive_force = AttractiveForce::Kept;
  Calibration calibration = Calibration::Numerical;

  /// Every problem found, each naming the field, its value and the allowed range.
  [[nodiscard]] std::vector<std::string> validate() const;
  /// Valid but risky choices (e.g. the normal-only dashpot lets the bed slide).
  [[nodiscard]] std::vector<std::string> warnings() const;
};

[[nodiscard]] const char* to_string(DashpotDirection v);
[[nodiscard]] const char* to_string(DampingScheme v);
[[nodiscard]] const char* to_string(AttractiveForce v);
[[nodiscard]] const char* to_string(Calibration v);

}  // namespace saltation::contact
