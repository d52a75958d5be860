#include "wind/slab_wind.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace saltation::wind {

namespace {
std::vector<CoupledWind> make_slabs(const WindParams& params, std::span<const double> shear_velocities,
                                    const core::PeriodicBox& box) {
  if (shear_velocities.empty()) throw std::invalid_argument("SlabWind: no slabs");
  core::PeriodicBox slab_box = box;
  slab_box.length_x = box.length_x / static_cast<double>(shear_velocities.size());
  std::vector<CoupledWind> out;
  out.reserve(shear_velocities.size());
  for (const double u : shear_velocities) {
    WindParams p = params;
    p.shear_velocity = u;
    // One slab keeps the box itself: its footprint is then L W exactly as before slabs.
    out.emplace_back(p, shear_velocities.size() == 1 ? box : slab_box);
  }
  return out;
}
}  // namespace

SlabWind::SlabWind(const WindParams& params, std::span<const double> shear_velocities, const core::PeriodicBox& box)
    : slabs_(make_slabs(params, shear_velocities, box)) {}

WindStepReport SlabWind::apply(const core::ParticleState& state, const Eigen::Matrix3Xd& half_step_velocity,
                               std::span<const double> bed_heights, const SlabPartition* partition, double time,
                               Eigen::Matrix3Xd& force) {
  if (bed_heights.size() != slabs_.size())
    throw std::invalid_argument(fmt::format("SlabWind::apply: {} slabs but {} bed heights", slabs_.size(),
                                            bed_heights.size()));
  if (slabs_.size() == 1) {
    report_ = slabs_[0].apply(state, half_step_velocity, bed_heights[0], time, force);
    return report_;
  }
  if (!partition || partition->count() != slabs_.size())
    throw std::invalid_argument("SlabWind::apply: several slabs need a partition with as many slabs");
  WindStepReport sum;
  sum.profile_updated = false;
  double bed_stress = 0.0, fluid_stress = 0.0;
  for (std::size_t j = 0; j < slabs_.size(); ++j) {
    const GrainSubset subset{.members = partition->members(j), .slab_of = partition->slab_of(),
                             .slab = static_cast<std::uint32_t>(j), .cache = &cache_};
    const WindStepReport r = slabs_[j].apply(state, half_step_velocity, bed_heights[j], time, force, subset);
    sum.sweeps += r.sweeps;
    sum.converged = sum.converged && r.converged;
    sum.root_at_round_off = sum.root_at_round_off || r.root_at_round_off;
    sum.profile_updated = sum.profile_updated || r.profile_updated;
    sum.grains_aloft += r.grains_aloft;
    sum.imaginary_root_cells += r.imaginary_root_cells;
    bed_stress += r.bed_particle_stress;
    fluid_stress += r.fluid_bed_stress;
    if (std::abs(r.residual) > std::abs(sum.residual)) sum.residual = r.residual;
    sum.total_x_drag += r.total_x_drag;
  }
  const double n = static_cast<double>(slabs_.size());
  sum.bed_particle_stress = bed_stress / n;
  sum.fluid_bed_stress = fluid_stress / n;
  report_ = sum;
  return report_;
}

std::vector<double> SlabWind::save_state() const {
  if (slabs_.size() == 1) return slabs_[0].save_state();
  std::vector<double> out{static_cast<double>(slabs_.size())};
  for (const auto& s : slabs_) {
    const auto one = s.save_state();
    out.push_back(static_cast<double>(one.size()));
    out.insert(out.end(), one.begin(), one.end());
  }
  return out;
}

void SlabWind::restore_state(std::span<const double> saved) {
  if (slabs_.size() == 1) {
    slabs_[0].restore_state(saved);
    return;
  }
  if (saved.empty()) {  // a run that starts from rest
    for (auto& s : slabs_) s.restore_state(saved);
    return;
  }
  const auto malformed = [&](const std::string& why) {
    return std::invalid_argument(fmt::format("SlabWind::restore_state: saved state of {} values for {} slabs: {}",
                                             saved.size(), slabs_.size(), why));
  };
  if (saved[0] != static_cast<double>(slabs_.size()))
    throw malformed(fmt::format("it holds {} slabs", saved[0]));
  std::size_t at = 1;
  for (auto& s : slabs_) {
    if (at >= saved.size()) throw malformed("it ends early");
    const double len = saved[at++];
    if (!(len >= 0.0) || len != std::floor(len) || at + static_cast<std::size_t>(len) > saved.size())
      throw malformed(fmt::format("a slab's length {} does not fit", len));
    s.restore_state(saved.subspan(at, static_cast<std::size_t>(len)));
    at += static_cast<std::size_t>(len);
  }
  if (at != saved.size()) throw malformed("values are left over");
}

}  // namespace saltation::wind
