#pragma once
// Internal: the grain-grain force loop behind accumulate_contact_forces, compiled for
// several x86-64 instruction sets from one source. Every variant gives the same bits (the
// same IEEE operations per pair, the forces added to `force` pair by pair in list order);
// they differ only in vector width. Exposed so the tests can run each variant explicitly.
#include <Eigen/Core>

#include "contact/contact_law.hpp"

namespace saltation::contact::detail {

enum class PairKernel {
  Portable,  ///< the baseline target of the build (plain x86-64: SSE2), any platform
  Avx2,      ///< x86-64 with AVX2 (GCC-compatible compilers only)
  Avx512,    ///< x86-64 with AVX-512F (GCC-compatible compilers only)
};

[[nodiscard]] const char* to_string(PairKernel kernel);

/// Whether this build has `kernel` and this CPU (and OS) can run it.
[[nodiscard]] bool pair_kernel_supported(PairKernel kernel);

/// The widest supported variant, chosen once per process.
[[nodiscard]] PairKernel fastest_pair_kernel();

/// accumulate_contact_forces with the variant `kernel` (std::invalid_argument if it is
/// not supported); the sizes are assumed checked.
void accumulate_pair_forces(PairKernel kernel, const core::ParticleState& state,
                            const Eigen::Matrix3Xd& half_step_velocity,
                            const neighbor::PairList& pairs, const core::PeriodicBox& box,
                            const ContactLaw& law, Eigen::Matrix3Xd& force, ContactStats& stats);

}  // namespace saltation::contact::detail
