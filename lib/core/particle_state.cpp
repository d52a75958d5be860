#include "core/particle_state.hpp"

#include "core/constants.hpp"

namespace saltation::core {

double sphere_mass(double diameter, double density) {
  return density * pi / 6.0 * diameter * diameter * diameter;
}

void ParticleState::resize(std::size_t n) {
  const auto old = static_cast<Eigen::Index>(size());
  const auto m = static_cast<Eigen::Index>(n);
  position.conservativeResize(3, m);
  velocity.conservativeResize(3, m);
  force.conservativeResize(3, m);
  radius.conservativeResize(m);
  mass.conservativeResize(m);
  inv_mass.conservativeResize(m);
  if (m > old) {
    const auto added = m - old;
    position.rightCols(added).setZero();
    velocity.rightCols(added).setZero();
    force.rightCols(added).setZero();
    radius.tail(added).setZero();
    mass.tail(added).setZero();
    inv_mass.tail(added).setZero();
  }
}

void ParticleState::add_grain(const Eigen::Vector3d& at, double diameter, double density) {
  const auto i = static_cast<Eigen::Index>(size());
  resize(size() + 1);
  position.col(i) = at;
  radius[i] = 0.5 * diameter;
  mass[i] = sphere_mass(diameter, density);
  inv_mass[i] = 1.0 / mass[i];
}

void ParticleState::set_masses_from_density(double density) {
  for (Eigen::Index i = 0; i < radius.size(); ++i) {
    mass[i] = sphere_mass(2.0 * radius[i], density);
    inv_mass[i] = 1.0 / mass[i];
  }
}

}  // namespace saltation::core
