#pragma once
// The state of a run as plain data: one array per property (structure of arrays).
// Physics are free functions over it; nothing here knows about contacts or wind.
#include <Eigen/Core>
#include <cstddef>

namespace saltation::core {

struct ParticleState {
  Eigen::Matrix3Xd position;  ///< column i = grain i's centre [m]
  Eigen::Matrix3Xd velocity;  ///< [m/s]
  Eigen::Matrix3Xd force;     ///< force accumulated in the current step [N]
  Eigen::VectorXd radius;     ///< [m]
  Eigen::VectorXd mass;       ///< [kg]
  Eigen::VectorXd inv_mass;   ///< 1/mass [1/kg], cached because the kick divides by it

  [[nodiscard]] std::size_t size() const { return static_cast<std::size_t>(radius.size()); }

  /// Resizes every array to n grains; new entries are zero.
  void resize(std::size_t n);

  /// Appends one grain of the given diameter and density at rest at `at`.
  void add_grain(const Eigen::Vector3d& at, double diameter, double density);

  /// Recomputes mass and inv_mass from the radii and a common density [kg/m^3].
  void set_masses_from_density(double density);
};

/// Mass of a sphere of diameter d and density rho [kg].
[[nodiscard]] double sphere_mass(double diameter, double density);

}  // namespace saltation::core
