#pragma once
// Seeded random numbers with fully specified algorithms, so that a seed gives the same
// stream on every platform and standard library (std::normal_distribution does not).
// The generator is always passed in, never global.
#include <cstdint>
#include <random>

namespace saltation::core {

using Rng = std::mt19937_64;  // the engine is specified by the standard, bit for bit

/// SplitMix64 finaliser: a bijective mixer used to derive independent seeds.
[[nodiscard]] std::uint64_t splitmix64(std::uint64_t x);

/// Derives the seed of stream `index` from a base seed (documented scheme:
/// splitmix64(splitmix64(base) ^ splitmix64(index + 0x9E3779B97F4A7C15))).
[[nodiscard]] std::uint64_t derive_seed(std::uint64_t base, std::uint64_t index);

/// Uniform double in [0, 1) from the top 53 bits of one draw.
[[nodiscard]] double uniform01(Rng& rng);

/// Uniform double in [lo, hi).
[[nodiscard]] double uniform(Rng& rng, double lo, double hi);

/// Standard normal deviate by the Marsaglia polar method (deterministic given the rng).
[[nodiscard]] double standard_normal(Rng& rng);

}  // namespace saltation::core
