#pragma once
// Internal to the force loops (contact_forces.cpp, pair_kernel.cpp): the three law options
// become template parameters, so that the inner loops carry no option branches.
#include "contact/contact_law.hpp"

namespace saltation::contact::detail {

// The switch in damping_for_mass folds away for a constant scheme.
template <DampingScheme Scheme>
inline double damping_of(double coefficient, double mass) {
  return damping_for_mass(Scheme, coefficient, mass);
}

// Resolves the three options of `law` into one instantiation, Loop<S, D, A>::run(args...).
template <template <DampingScheme, DashpotDirection, AttractiveForce> class Loop, class... Args>
void dispatch(const ContactLaw& law, Args&&... args) {
  auto with_attractive = [&]<DampingScheme S, DashpotDirection D>() {
    if (law.attractive_force == AttractiveForce::Kept)
      Loop<S, D, AttractiveForce::Kept>::run(args...);
    else
      Loop<S, D, AttractiveForce::Clipped>::run(args...);
  };
  auto with_direction = [&]<DampingScheme S>() {
    if (law.dashpot_direction == DashpotDirection::FullVelocity)
      with_attractive.template operator()<S, DashpotDirection::FullVelocity>();
    else
      with_attractive.template operator()<S, DashpotDirection::NormalOnly>();
  };
  switch (law.damping_scheme) {
    case DampingScheme::PerPairRestitution:
      with_direction.template operator()<DampingScheme::PerPairRestitution>();
      break;
    case DampingScheme::MassProportional:
      with_direction.template operator()<DampingScheme::MassProportional>();
      break;
    case DampingScheme::Constant:
      with_direction.template operator()<DampingScheme::Constant>();
      break;
  }
}

}  // namespace saltation::contact::detail
