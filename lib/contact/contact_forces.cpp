#include "contact/contact_law.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace saltation::contact {
namespace {

// The options are template parameters so that the inner loop carries no option branches
// (the switch in damping_for_mass folds away for a constant scheme).
template <DampingScheme Scheme>
inline double damping_of(double coefficient, double mass) {
  return damping_for_mass(Scheme, coefficient, mass);
}

// Pairs are processed in blocks: a first pass finds the candidates that touch and stores
// their separations (branch-free compaction: whether a candidate touches is close to a coin
// flip, and a mispredicted branch per candidate cost more than the arithmetic), a second
// pass evaluates the law on those only. The blocks live on the stack: nothing is allocated.
constexpr std::size_t kBlock = 256;

template <DampingScheme Scheme, DashpotDirection Direction, AttractiveForce Attractive>
void pair_loop(const core::ParticleState& state, const Eigen::Matrix3Xd& vel,
               const neighbor::PairList& pairs, const core::PeriodicBox& box,
               const ContactLaw& law, Eigen::Matrix3Xd& force, ContactStats& stats) {
  const double* __restrict x = state.position.data();
  const double* __restrict v = vel.data();
  const double* __restrict rad = state.radius.data();
  const double* __restrict mass = state.mass.data();
  double* __restrict f = force.data();
  const std::uint32_t* __restrict first = pairs.first.data();
  const std::uint32_t* __restrict second = pairs.second.data();
  const std::size_t n_pairs = pairs.size();
  const double lx = box.length_x, ly = box.length_y;
  const double k = law.stiffness, c = law.pair_damping_coefficient;
  double max_ratio = stats.max_overlap_ratio;
  std::uint64_t deep = 0, contacts = 0, coincident = 0;
  std::uint32_t hit[kBlock];
  double sep[kBlock][4];  // dx, dy, dz, r^2 of the touching candidates
  for (std::size_t start = 0; start < n_pairs; start += kBlock) {
    const std::size_t end = std::min(n_pairs, start + kBlock);
    std::size_t n_hit = 0;
    for (std::size_t p = start; p < end; ++p) {
      const std::size_t i = first[p], j = second[p];
      const double dx = core::PeriodicBox::minimum_image_1d(x[3 * i] - x[3 * j], lx);
      const double dy = core::PeriodicBox::minimum_image_1d(x[3 * i + 1] - x[3 * j + 1], ly);
      const double dz = x[3 * i + 2] - x[3 * j + 2];
      const double r2 = dx * dx + dy * dy + dz * dz;
      const double rsum = rad[i] + rad[j];
      hit[n_hit] = static_cast<std::uint32_t>(p);
      sep[n_hit][0] = dx;
      sep[n_hit][1] = dy;
      sep[n_hit][2] = dz;
      sep[n_hit][3] = r2;
      // Zero distance has no normal: not a contact (counted below as coincident).
      n_hit += static_cast<std::size_t>((r2 < rsum * rsum) & (r2 > 0.0));
      coincident += static_cast<std::uint64_t>(r2 == 0.0);
    }
    for (std::size_t h = 0; h < n_hit; ++h) {
      const std::size_t p = hit[h];
      const std::size_t i = first[p], j = second[p];
      const double r = std::sqrt(sep[h][3]);
      const double mi = mass[i], mj = mass[j], msum = mi + mj;
      // One division for both 1/r and 1/(m_i + m_j): divisions dominate this loop.
      const double q = 1.0 / (r * msum);
      const double inv_r = q * msum;
      const double nx = sep[h][0] * inv_r, ny = sep[h][1] * inv_r, nz = sep[h][2] * inv_r;
      const double delta = rad[i] + rad[j] - r;
      const double gamma = damping_of<Scheme>(c, mi * mj * (q * r));
      const double vx = v[3 * i] - v[3 * j], vy = v[3 * i + 1] - v[3 * j + 1],
                   vz = v[3 * i + 2] - v[3 * j + 2];
      const double vn = vx * nx + vy * ny + vz * nz;
      double fn = k * delta - gamma * vn;
      if constexpr (Attractive == AttractiveForce::Clipped) fn = std::max(fn, 0.0);
      double fx, fy, fz;
      if constexpr (Direction == DashpotDirection::FullVelocity) {
        // f_n n - gamma (v - v_n n) = (f_n + gamma v_n) n - gamma v
        const double a = fn + gamma * vn;
        fx = a * nx - gamma * vx;
        fy = a * ny - gamma * vy;
        fz = a * nz - gamma * vz;
      } else {
        fx = fn * nx;
        fy = fn * ny;
        fz = fn * nz;
      }
      f[3 * i] += fx;
      f[3 * i + 1] += fy;
      f[3 * i + 2] += fz;
      f[3 * j] -= fx;
      f[3 * j + 1] -= fy;
      f[3 * j + 2] -= fz;
      const double dmin = 2.0 * std::min(rad[i], rad[j]);
      // Divide only when the maximum may change (rarely, once it has settled).
      if (delta > max_ratio * dmin) max_ratio = std::max(max_ratio, delta / dmin);
      deep += static_cast<std::uint64_t>(delta > dmin);
    }
    contacts += n_hit;
  }
  stats.max_overlap_ratio = max_ratio;
  stats.deep_overlaps += deep;
  stats.contacts += contacts;
  stats.coincident_pairs += coincident;
}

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

// Resolves the three options into one template instantiation.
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

template <DampingScheme S, DashpotDirection D, AttractiveForce A>
struct PairLoop {
  template <class... Args>
  static void run(Args&... args) { pair_loop<S, D, A>(args...); }
};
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
  dispatch<PairLoop>(law, state, half_step_velocity, pairs, box, law, force, stats);
}

void accumulate_wall_forces(const core::ParticleState& state,
                            const Eigen::Matrix3Xd& half_step_velocity,
                            const core::PeriodicBox& /*box*/, const ContactLaw& law,
                            Eigen::Matrix3Xd& force, ContactStats& stats) {
  check_sizes(state, half_step_velocity, force, "accumulate_wall_forces");
  dispatch<WallLoop>(law, state, half_step_velocity, law, force, stats);
}

}  // namespace saltation::contact
