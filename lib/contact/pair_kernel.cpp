#include "contact/pair_kernel.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "contact/option_dispatch.hpp"

// The variants are one loop body (pair_loop) inlined into thin wrappers that carry a
// target attribute, so GCC compiles it once per instruction set. No "fma" in the targets:
// the build forbids contraction (-ffp-contract=off) and the results must not depend on
// the variant.
#if defined(__x86_64__) && defined(__GNUC__)
#define SALTATION_PAIR_KERNEL_X86 1
#else
#define SALTATION_PAIR_KERNEL_X86 0
#endif

namespace saltation::contact::detail {
namespace {

// Pairs are processed in blocks that live on the stack (nothing is allocated):
//  1. find the candidates that touch and store their indices and separations (branch-free
//     compaction: whether a candidate touches is close to a coin flip, and a mispredicted
//     branch per candidate cost more than the arithmetic). It stays scalar: a vectorised
//     version (separations of all candidates, then compaction) measured 5-15 % slower in
//     the kernel benchmark, its gathers and the extra copies costing more than it saved;
//  2a. evaluate the law on those, each hit independently of the others, into the arrays of
//     `Block`: a loop without branches or stores to shared data, which the compiler
//     vectorises (the sqrt and the division then run several lanes at once; GCC emulates
//     the gathers of masses, radii and velocities with scalar loads);
//  2b. add the forces to the grains pair by pair in list order (the order of the sums
//     decides the bits) and update the diagnostics.
constexpr std::size_t kBlock = 256;

struct Block {
  std::uint32_t i[kBlock], j[kBlock];
  double dx[kBlock], dy[kBlock], dz[kBlock], r2[kBlock];  // separation of the hit
  double fx[kBlock], fy[kBlock], fz[kBlock];              // force on i
  double delta[kBlock], dmin[kBlock];                     // overlap, smaller diameter
};

template <DampingScheme Scheme, DashpotDirection Direction, AttractiveForce Attractive>
[[gnu::always_inline]] inline void pair_loop(const core::ParticleState& state,
                                             const Eigen::Matrix3Xd& vel,
                                             const neighbor::PairList& pairs,
                                             const core::PeriodicBox& box, const ContactLaw& law,
                                             Eigen::Matrix3Xd& force, ContactStats& stats) {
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
  Block b;
  for (std::size_t start = 0; start < n_pairs; start += kBlock) {
    const std::size_t end = std::min(n_pairs, start + kBlock);
    std::size_t n_hit = 0;
    for (std::size_t p = start; p < end; ++p) {
      const std::uint32_t i = first[p], j = second[p];
      const double dx = core::PeriodicBox::minimum_image_1d(x[3 * i] - x[3 * j], lx);
      const double dy = core::PeriodicBox::minimum_image_1d(x[3 * i + 1] - x[3 * j + 1], ly);
      const double dz = x[3 * i + 2] - x[3 * j + 2];
      const double r2 = dx * dx + dy * dy + dz * dz;
      const double rsum = rad[i] + rad[j];
      b.i[n_hit] = i;
      b.j[n_hit] = j;
      b.dx[n_hit] = dx;
      b.dy[n_hit] = dy;
      b.dz[n_hit] = dz;
      b.r2[n_hit] = r2;
      // Zero distance has no normal: not a contact (counted below as coincident).
      n_hit += static_cast<std::size_t>((r2 < rsum * rsum) & (r2 > 0.0));
      coincident += static_cast<std::uint64_t>(r2 == 0.0);
    }
    for (std::size_t h = 0; h < n_hit; ++h) {
      const std::size_t i = b.i[h], j = b.j[h];
      const double r = std::sqrt(b.r2[h]);
      const double mi = mass[i], mj = mass[j], msum = mi + mj;
      // One division for both 1/r and 1/(m_i + m_j): divisions dominate this loop.
      const double q = 1.0 / (r * msum);
      const double inv_r = q * msum;
      const double nx = b.dx[h] * inv_r, ny = b.dy[h] * inv_r, nz = b.dz[h] * inv_r;
      const double delta = rad[i] + rad[j] - r;
      const double gamma = damping_of<Scheme>(c, mi * mj * (q * r));
      const double vx = v[3 * i] - v[3 * j], vy = v[3 * i + 1] - v[3 * j + 1],
                   vz = v[3 * i + 2] - v[3 * j + 2];
      const double vn = vx * nx + vy * ny + vz * nz;
      double fn = k * delta - gamma * vn;
      if constexpr (Attractive == AttractiveForce::Clipped) fn = std::max(fn, 0.0);
      if constexpr (Direction == DashpotDirection::FullVelocity) {
        // f_n n - gamma (v - v_n n) = (f_n + gamma v_n) n - gamma v
        const double a = fn + gamma * vn;
        b.fx[h] = a * nx - gamma * vx;
        b.fy[h] = a * ny - gamma * vy;
        b.fz[h] = a * nz - gamma * vz;
      } else {
        b.fx[h] = fn * nx;
        b.fy[h] = fn * ny;
        b.fz[h] = fn * nz;
      }
      b.delta[h] = delta;
      b.dmin[h] = 2.0 * std::min(rad[i], rad[j]);
    }
    for (std::size_t h = 0; h < n_hit; ++h) {
      const std::size_t i = b.i[h], j = b.j[h];
      f[3 * i] += b.fx[h];
      f[3 * i + 1] += b.fy[h];
      f[3 * i + 2] += b.fz[h];
      f[3 * j] -= b.fx[h];
      f[3 * j + 1] -= b.fy[h];
      f[3 * j + 2] -= b.fz[h];
      const double delta = b.delta[h], dmin = b.dmin[h];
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

#if SALTATION_PAIR_KERNEL_X86
template <DampingScheme S, DashpotDirection D, AttractiveForce A, class... Args>
[[gnu::target("avx2")]] void pair_loop_avx2(Args&... args) {
  pair_loop<S, D, A>(args...);
}
template <DampingScheme S, DashpotDirection D, AttractiveForce A, class... Args>
[[gnu::target("avx512f")]] void pair_loop_avx512(Args&... args) {
  pair_loop<S, D, A>(args...);
}
#endif

template <DampingScheme S, DashpotDirection D, AttractiveForce A>
struct PairLoop {
  template <class... Args>
  static void run(PairKernel kernel, Args&... args) {
    switch (kernel) {
#if SALTATION_PAIR_KERNEL_X86
      case PairKernel::Avx512: return pair_loop_avx512<S, D, A>(args...);
      case PairKernel::Avx2: return pair_loop_avx2<S, D, A>(args...);
#endif
      default: return pair_loop<S, D, A>(args...);
    }
  }
};

// What the CPU offers, asked once (__builtin_cpu_supports also checks that the OS saves
// the wider registers).
struct CpuFeatures {
  bool avx2 = false, avx512f = false;
  CpuFeatures() {
#if SALTATION_PAIR_KERNEL_X86
    __builtin_cpu_init();
    avx2 = __builtin_cpu_supports("avx2");
    avx512f = __builtin_cpu_supports("avx512f");
#endif
  }
};
const CpuFeatures& cpu() {
  static const CpuFeatures features;
  return features;
}

}  // namespace

const char* to_string(PairKernel kernel) {
  switch (kernel) {
    case PairKernel::Portable: return "portable";
    case PairKernel::Avx2: return "avx2";
    case PairKernel::Avx512: return "avx512";
  }
  return "?";
}

bool pair_kernel_supported(PairKernel kernel) {
  switch (kernel) {
    case PairKernel::Portable: return true;
    case PairKernel::Avx2: return cpu().avx2;
    case PairKernel::Avx512: return cpu().avx512f;
  }
  return false;
}

PairKernel fastest_pair_kernel() {
  static const PairKernel fastest = pair_kernel_supported(PairKernel::Avx512) ? PairKernel::Avx512
                                    : pair_kernel_supported(PairKernel::Avx2) ? PairKernel::Avx2
                                                                              : PairKernel::Portable;
  return fastest;
}

void accumulate_pair_forces(PairKernel kernel, const core::ParticleState& state,
                            const Eigen::Matrix3Xd& half_step_velocity,
                            const neighbor::PairList& pairs, const core::PeriodicBox& box,
                            const ContactLaw& law, Eigen::Matrix3Xd& force, ContactStats& stats) {
  if (!pair_kernel_supported(kernel))
    throw std::invalid_argument(std::string("accumulate_pair_forces: the ") + to_string(kernel) +
                                " kernel is not available on this machine or build");
  dispatch<PairLoop>(law, kernel, state, half_step_velocity, pairs, box, law, force, stats);
}

}  // namespace saltation::contact::detail
