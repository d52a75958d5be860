#include "contact/contact_law.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "contact/option_dispatch.hpp"
#include "contact/pair_kernel.hpp"

namespace saltation::contact {
namespace {

using detail::damping_of;
using detail::dispatch;

template <DampingScheme Scheme, DashpotDirection Direction, AttractiveForce Attractive>
void wall_loop(const core::ParticleState& state, const Eigen::Matrix3Xd& vel,
               const ContactLaw& law, Eigen::Matrix3Xd& force, ContactStats& stats) {
  const Eigen::Index n = state.position.cols();
  const double k = law.wall_stiffness, c = law.wall_damping_coefficient;
  for (Eigen::Index i = 0; i < n; ++i) {
    const double delta = state.radius[i] - state.position(2, i);
    if (!(delta > 0.0)) continue;
    const double gamma = damping_of<Scheme>(c, state.mass[i]);
    const double vz = vel(2, i);
    double fn = k * delta - gamma * vz;
    if constexpr (Attractive == AttractiveForce::Clipped) fn = std::max(fn, 0.0);
    force(2, i) += fn;
    if constexpr (Direction == DashpotDirection::FullVelocity) {
      force(0, i) -= gamma * vel(0, i);
      force(1, i) -= gamma * vel(1, i);
    }
    ++stats.wall_contacts;
    const double d = 2.0 * state.radius[i];
    stats.max_overlap_ratio = std::max(stats.max_overlap_ratio, delta / d);
    if (delta > d) ++stats.deep_overlaps;
  }
}

template <DampingScheme S, DashpotDirection D, AttractiveForce A>
struct WallLoop {
  template <class... Args>
  static void run(Args&... args) { wall_loop<S, D, A>(args...); }
};

void check_sizes(const core::ParticleState& state, const Eigen::Matrix3Xd& vel,
                 const Eigen::Matrix3Xd& force, const char* who) {
  const Eigen::Index n = static_cast<Eigen::Index>(state.size());
  if (state.position.cols() != n || vel.cols() != n || force.cols() != n || state.mass.size() != n)
    throw std::invalid_argument(std::string(who) + ": arrays disagree in size (radius " +
                                std::to_string(n) + ", position " +
                                std::to_string(state.position.cols()) + ", velocity " +
                                std::to_string(vel.cols()) + ", force " +
                                std::to_string(force.cols()) + ")");
}

}  // namespace

void accumulate_contact_forces(const core::ParticleState& state,
                               const Eigen::Matrix3Xd& half_step_velocity,
                               const neighbor::PairList& pairs, const core::PeriodicBox& box,
                               const ContactLaw& law, Eigen::Matrix3Xd& force, ContactStats& stats) {
  check_sizes(state, half_step_velocity, force, "accumulate_contact_forces");
  // The force loop itself lives in pair_kernel.cpp, compiled for several instruction sets.
  detail::accumulate_pair_forces(detail::fastest_pair_kernel(), state, half_step_velocity, pairs,
                                 box, law, force, stats);
}

void accumulate_wall_forces(const core::ParticleState& state,
                            const Eigen::Matrix3Xd& half_step_velocity,
                            const core::PeriodicBox& /*box*/, const ContactLaw& law,
                            Eigen::Matrix3Xd& force, ContactStats& stats) {
  check_sizes(state, half_step_velocity, force, "accumulate_wall_forces");
  dispatch<WallLoop>(law, state, half_step_velocity, law, force, stats);
}

}  // namespace saltation::contact
