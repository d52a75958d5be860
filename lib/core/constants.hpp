#pragma once
// Mathematical constants used across components (SI units throughout the project).
#include <numbers>

namespace saltation::core {

inline constexpr double pi = std::numbers::pi;

}  // namespace saltation::core
