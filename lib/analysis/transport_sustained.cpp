#include "analysis/transport_sustained.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace saltation::analysis {
namespace {

// Sorted by decreasing u*, so that both thresholds are read from the top down.
std::vector<SustainCount> by_decreasing_shear(std::span<const SustainCount> counts) {
  std::vector<SustainCount> c(counts.begin(), counts.end());
  std::sort(c.begin(), c.end(), [](const auto& a, const auto& b) { return a.shear_velocity > b.shear_velocity; });
  return c;
}

template <class Keep>
double lowest_from_top(std::span<const SustainCount> counts, Keep keep) {
  double lowest = std::numeric_limits<double>::quiet_NaN();
  for (const auto& c : by_decreasing_shear(counts)) {
    if (!keep(c)) break;
    lowest = c.shear_velocity;
  }
  return lowest;
}

}  // namespace

std::vector<std::string> SustainOptions::validate() const {
  std::vector<std::string> problems;
  if (!(floor_grains > 0.0 && std::isfinite(floor_grains)))
    problems.push_back(fmt::format("floor_grains = {} (must be finite and > 0)", floor_grains));
  if (!(window > 0.0 && std::isfinite(window)))
    problems.push_back(fmt::format("window = {} s (must be finite and > 0)", window));
  return problems;
}

SustainVerdict sustains_transport(std::span<const double> time, std::span<const double> grains,
                                  const SustainOptions& options) {
  if (const auto p = options.validate(); !p.empty())
    throw std::invalid_argument("invalid SustainOptions: " + p.front());
  if (time.size() != grains.size() || time.empty())
    throw std::invalid_argument(fmt::format("sustains_transport: {} times and {} grain counts (need equal, > 0)",
                                            time.size(), grains.size()));
  SustainVerdict v;
  const double begin = time.back() - options.window;
  double sum = 0.0;
  int empty = 0;
  for (std::size_t i = 0; i < time.size(); ++i) {
    if (time[i] < begin - 1e-12) continue;  // round-off of sampled times on whole steps
    if (v.points == 0) v.window_begin = time[i];
    ++v.points;
    sum += grains[i];
    empty += grains[i] <= 0.0;
  }
  v.mean_grains = sum / v.points;
  v.fraction_empty = static_cast<double>(empty) / v.points;
  v.sustained = v.mean_grains >= options.floor_grains;
  v.message = fmt::format("{:.3g} grains in motion on average over t in [{:.3g}, {:.3g}] s ({} samples, {:.0f} % "
                          "with none); floor {} grain(s): {}",
                          v.mean_grains, v.window_begin, time.back(), v.points, 100.0 * v.fraction_empty,
                          options.floor_grains, v.sustained ? "sustained" : "transport stopped");
  return v;
}

double lowest_all_sustained(std::span<const SustainCount> counts) {
  return lowest_from_top(counts, [](const SustainCount& c) { return c.samples > 0 && c.sustained == c.samples; });
}

double lowest_any_sustained(std::span<const SustainCount> counts) {
  return lowest_from_top(counts, [](const SustainCount& c) { return c.sustained > 0; });
}

std::pair<double, double> wilson_interval(int successes, int trials, double z) {
  if (trials <= 0) return {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN()};
  const double n = trials, p = successes / n, z2 = z * z;
  const double centre = (p + z2 / (2 * n)) / (1 + z2 / n);
  const double half = z * std::sqrt(p * (1 - p) / n + z2 / (4 * n * n)) / (1 + z2 / n);
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

HalfSustainedThreshold half_sustained_threshold(std::span<const SustainCount> counts, double z) {
  std::vector<SustainCount> c(counts.begin(), counts.end());
  std::sort(c.begin(), c.end(), [](const auto& a, const auto& b) { return a.shear_velocity > b.shear_velocity; });
  // The lowest u* of the run from the top in which `holds` is true (NaN if the top fails).
  const auto run_end = [&](auto holds) {
    double lowest = std::numeric_limits<double>::quiet_NaN();
    for (const auto& k : c) {
      if (!holds(k)) break;
      lowest = k.shear_velocity;
    }
    return lowest;
  };
  HalfSustainedThreshold t;
  t.value = run_end([](const SustainCount& k) { return k.samples > 0 && 2 * k.sustained >= k.samples; });
  t.low = run_end([&](const SustainCount& k) { return wilson_interval(k.sustained, k.samples, z).second >= 0.5; });
  t.high = run_end([&](const SustainCount& k) { return wilson_interval(k.sustained, k.samples, z).first >= 0.5; });
  return t;
}

}  // namespace saltation::analysis
