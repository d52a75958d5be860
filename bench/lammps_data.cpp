#include "lammps_data.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "core/constants.hpp"

namespace saltation::bench {
namespace {

std::string strip_comment(const std::string& line) {
  const auto hash = line.find('#');
  std::string s = hash == std::string::npos ? line : line.substr(0, hash);
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return {};
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

}  // namespace

LammpsData read_lammps_data(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(fmt::format("--lammps-data {}: cannot open the file", path));
  auto fail = [&](std::size_t line_no, const std::string& what) {
    return std::runtime_error(fmt::format("--lammps-data {}:{}: {}", path, line_no, what));
  };
  std::string line;
  std::size_t line_no = 0, n_atoms = 0;
  double lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0};
  bool have[3] = {false, false, false};
  std::getline(in, line);  // the first line is a title
  ++line_no;
  std::string section;
  std::vector<bool> seen_atom, seen_velocity;
  LammpsData out;
  std::vector<double> diameter, density;
  Eigen::Matrix3Xd x, v;
  while (std::getline(in, line)) {
    ++line_no;
    const std::string raw = line;
    const std::string s = strip_comment(line);
    if (s.empty()) continue;
    if (s == "Atoms" || s == "Velocities" || s == "Masses" || s == "Bonds") {
      section = s;
      if (section == "Atoms" && raw.find("sphere") == std::string::npos && raw.find('#') != std::string::npos)
        throw fail(line_no, "Atoms section is not of atom style sphere: " + raw);
      if (n_atoms == 0) throw fail(line_no, "section before the 'N atoms' header line");
      continue;
    }
    std::istringstream ls(s);
    if (section.empty()) {
      double a = 0, b = 0;
      std::string k1, k2;
      ls >> a;
      if (s.find(" atoms") != std::string::npos && s.find("types") == std::string::npos) {
        n_atoms = static_cast<std::size_t>(a);
        diameter.assign(n_atoms, 0.0);
        density.assign(n_atoms, 0.0);
        x.setZero(3, static_cast<Eigen::Index>(n_atoms));
        v.setZero(3, static_cast<Eigen::Index>(n_atoms));
        seen_atom.assign(n_atoms, false);
        seen_velocity.assign(n_atoms, false);
        continue;
      }
      ls >> b >> k1 >> k2;
      for (int axis = 0; axis < 3; ++axis) {
        const char c = "xyz"[axis];
        if (k1 == std::string(1, c) + "lo" && k2 == std::string(1, c) + "hi") {
          lo[axis] = a;
          hi[axis] = b;
          have[axis] = true;
        }
      }
      continue;  // other header lines (atom types, ...) are not needed
    }
    if (section == "Atoms") {
      long id = 0;
      int type = 0;
      double dia = 0, rho = 0, px = 0, py = 0, pz = 0;
      if (!(ls >> id >> type >> dia >> rho >> px >> py >> pz))
        throw fail(line_no, "expected 'id type diameter density x y z' (atom style sphere): " + s);
      if (id < 1 || static_cast<std::size_t>(id) > n_atoms || seen_atom[static_cast<std::size_t>(id - 1)])
        throw fail(line_no, fmt::format("atom id {} out of range 1..{} or repeated", id, n_atoms));
      const auto i = static_cast<std::size_t>(id - 1);
      if (!(dia > 0.0) || !(rho > 0.0))
        throw fail(line_no, fmt::format("diameter {} and density {} must be > 0 (point particles "
                                        "are not supported)", dia, rho));
      seen_atom[i] = true;
      diameter[i] = dia;
      density[i] = rho;
      x.col(static_cast<Eigen::Index>(i)) = Eigen::Vector3d(px, py, pz);
    } else if (section == "Velocities") {
      long id = 0;
      double vx = 0, vy = 0, vz = 0;
      if (!(ls >> id >> vx >> vy >> vz)) throw fail(line_no, "expected 'id vx vy vz': " + s);
      if (id < 1 || static_cast<std::size_t>(id) > n_atoms)
        throw fail(line_no, fmt::format("velocity for atom id {} out of range 1..{}", id, n_atoms));
      seen_velocity[static_cast<std::size_t>(id - 1)] = true;
      v.col(static_cast<Eigen::Index>(id - 1)) = Eigen::Vector3d(vx, vy, vz);
    }
  }
  if (n_atoms == 0) throw fail(line_no, "no 'N atoms' header line");
  for (int axis = 0; axis < 3; ++axis)
    if (!have[axis] || !(hi[axis] > lo[axis]))
      throw fail(line_no, fmt::format("missing or empty box extent along {}", "xyz"[axis]));
  for (std::size_t i = 0; i < n_atoms; ++i)
    if (!seen_atom[i]) throw fail(line_no, fmt::format("atom id {} missing from the Atoms section", i + 1));
  out.box = core::PeriodicBox{.length_x = hi[0] - lo[0], .length_y = hi[1] - lo[1], .height = hi[2] - lo[2]};
  out.has_velocities = std::find(seen_velocity.begin(), seen_velocity.end(), true) != seen_velocity.end();
  auto& st = out.state;
  st.resize(n_atoms);
  double rho_sum = 0.0;
  for (std::size_t i = 0; i < n_atoms; ++i) {
    const auto c = static_cast<Eigen::Index>(i);
    Eigen::Vector3d p = x.col(c) - Eigen::Vector3d(lo[0], lo[1], lo[2]);
    out.box.wrap(p);
    st.position.col(c) = p;
    st.velocity.col(c) = v.col(c);
    st.radius[c] = 0.5 * diameter[i];
    // LAMMPS (atom style sphere): mass = 4/3 pi r^3 density.
    st.mass[c] = core::sphere_mass(diameter[i], density[i]);
    st.inv_mass[c] = 1.0 / st.mass[c];
    rho_sum += density[i];
  }
  out.mean_density = rho_sum / static_cast<double>(n_atoms);
  return out;
}

}  // namespace saltation::bench
