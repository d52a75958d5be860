#pragma once
// Velocity Störmer–Verlet (model.md §3) in kick–drift–kick form:
//   kick(v, F_old, dt/2); drift(x, v, dt); forces F(x_new, v_half); kick(v, F, dt/2)
// which equals x += dt v + dt^2 a/2, v += dt (a_old + a_new)/2, and leaves the half-step
// velocity v + dt a_old/2 in `velocity` while forces are computed, so velocity-dependent
// forces (dashpot, drag) see it, as model.md §3 requires.
#include <Eigen/Core>

#include "contact/contact_params.hpp"

namespace saltation::integrate {

/// velocity += dt force * inv_mass (per grain); a grain with inv_mass = 0 stays put.
void kick(Eigen::Matrix3Xd& velocity, const Eigen::Matrix3Xd& force,
          const Eigen::VectorXd& inv_mass, double dt);

/// position += dt velocity. Does not wrap: the caller wraps into the periodic box.
void drift(Eigen::Matrix3Xd& position, const Eigen::Matrix3Xd& velocity, double dt);

// ---- The time step (model.md §3) ----

/// Smallest validated number of steps per collision (model.md §3 rejects fewer than 10).
inline constexpr int min_steps_per_collision = 10;

/// dt = t_c,min / steps_per_collision [s], where t_c,min is the shorter of the closed-form
/// collision times of the two smallest grains (reduced mass m_min/2, k, e) and of the
/// smallest grain on the wall (m_min, k_w, e_w). For the defaults (k = 1 N/m, d_min =
/// 0.7 d) t_c,min ≈ 1.38e-4 s and dt ≈ 4.6e-6 s. The damping of that pair is taken as the
/// one giving e (exact for PerPairRestitution; the other schemes damp small pairs
/// differently, which changes t_c by a factor sqrt(1 - zeta^2) close to 1).
/// Throws std::invalid_argument if steps_per_collision < 10 or the inputs are invalid.
[[nodiscard]] double time_step_for(const contact::ContactParams& params,
                                   double smallest_grain_mass, int steps_per_collision = 30);

}  // namespace saltation::integrate
