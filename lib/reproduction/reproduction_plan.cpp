#include "reproduction/reproduction_plan.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace saltation::reproduction {

Preset preset_named(const std::string& name) {
  // u* from 0.2 m/s: where transport started from rest stops (issue 13). The descent's steps
  // last 1 s: a few relaxation times L_s/V_s at low wind (0.1-0.3 s) plus the 0.25 s window of
  // the sustains-transport verdict, a third of a run from rest. All 15 samples descend, so a
  // surviving fraction is resolved to 1/15. The descent stops at the first step without transport.
  if (name == "full")
    return {{0.2, 0.25, 0.3, 0.35, 0.4, 0.5, 0.6, 0.7, 0.8, 1.0, 1.2, 1.4, 1.6, 1.8}, 15, 3.0,
            0.5, {0.45, 0.4, 0.35, 0.3, 0.25, 0.2, 0.15, 0.1}, 1.0, 15};
  // A pipeline check in a few minutes: short runs that show the start of transport only.
  if (name == "quick") return {{0.6, 1.2}, 3, 0.25, 0.6, {0.5, 0.4}, 0.1, 3};
  throw std::invalid_argument(fmt::format("--preset = '{}': choose 'full' or 'quick'", name));
}

std::optional<ensemble::DescentPlan> descent_plan(const ensemble::SweepPlan& sweep, const sim::SimulationConfig& base,
                                                  const Preset& preset, const DescentOverrides& overrides,
                                                  std::size_t stream_block) {
  ensemble::DescentPlan d;
  d.folder = sweep.folder;
  d.stream_block = stream_block;
  const double start = preset.descent_start;
  const auto point = std::find_if(sweep.points.begin(), sweep.points.end(), [&](const auto& p) {
    return std::abs(p.config.wind.shear_velocity - start) < 1e-9;
  });
  if (point == sweep.points.end() && overrides.steps.empty()) return std::nullopt;
  if (point == sweep.points.end())
    throw std::invalid_argument(fmt::format("the descent starts from u* = {} m/s, which the sweep does not have (add it "
                                            "to --shear-velocities, or --no-descent)", start));
  const auto files = ensemble::sample_files(sweep, *point);
  const std::size_t n = std::min<std::size_t>(
      files.size(), static_cast<std::size_t>(overrides.samples > 0 ? overrides.samples : preset.descent_samples));
  d.start_files.assign(files.begin(), files.begin() + static_cast<std::ptrdiff_t>(n));
  for (double u : overrides.steps.empty() ? preset.descent_steps : overrides.steps) {
    sim::SimulationConfig c = base;
    c.wind.shear_velocity = u;
    c.time.end_time = overrides.step_time > 0 ? overrides.step_time : preset.descent_step_time;
    sim::require_valid(c);
    d.steps.push_back(c);
  }
  if (const auto p = d.validate(); !p.empty()) throw std::invalid_argument("--descent-steps: " + p.front());
  return d;
}

std::vector<ThresholdPoint> threshold_points(const ensemble::SweepPlan& sweep) {
  std::vector<ThresholdPoint> out;
  for (const auto& p : sweep.points) {
    auto files = ensemble::sample_files(sweep, p);
    for (auto& f : files) f = std::filesystem::absolute(f);
    if (!std::all_of(files.begin(), files.end(), [](const auto& f) { return std::filesystem::exists(f); })) continue;
    out.push_back({p.label, p.config.wind.shear_velocity, files});
  }
  return out;
}

std::vector<ThresholdPoint> descent_points(const ensemble::DescentPlan& plan) {
  std::vector<ThresholdPoint> out;
  for (std::size_t j = 0; j < plan.steps.size(); ++j) {
    const auto step = threshold_points(ensemble::descent_step(plan, j));
    out.insert(out.end(), step.begin(), step.end());
  }
  return out;
}

}  // namespace saltation::reproduction
