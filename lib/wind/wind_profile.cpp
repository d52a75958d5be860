#include "wind/wind_profile.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace saltation::wind {

void WindProfile::reset(const WindParams& params, double bed_height) {
  shear_velocity_ = params.shear_velocity;
  prefactor_ = params.shear_velocity / params.von_karman;
  stress_scale_ = params.drag.fluid_density * params.shear_velocity * params.shear_velocity;
  roughness_ = params.roughness_length;
  spacing_ = params.grid_spacing;
  bed_height_ = bed_height;
  imaginary_root_ = params.imaginary_root;
  top_face_ = 0;
  imaginary_cells_ = 0;
  closed_ = false;
  start_.clear();
  log_start_.clear();
  speed_.clear();
  factor_.clear();
  stress_.clear();
  // The first segment starts at the bottom face z - h = z_0 where u = 0 and ln(1) = 0.
  start_.push_back(roughness_);
  log_start_.push_back(0.0);
  speed_.push_back(0.0);
}

double WindProfile::face_height(std::size_t face) const {
  return bed_height_ + (roughness_ + static_cast<double>(face) * spacing_);
}

void WindProfile::append(std::size_t end_face, double particle_stress) {
  if (closed_ || end_face <= top_face_)
    throw std::invalid_argument(fmt::format(
        "WindProfile::append: end_face = {} must exceed the top face {} of an open profile",
        end_face, top_face_));
  const double s = stress_factor(particle_stress / stress_scale_, imaginary_root_);
  if (particle_stress > stress_scale_) imaginary_cells_ += end_face - top_face_;
  factor_.push_back(s);
  stress_.push_back(particle_stress);
  const double end = roughness_ + static_cast<double>(end_face) * spacing_;
  const double log_end = std::log(end / roughness_);
  // u is kept >= 0 where S < 0 (model.md §5); a clipped segment stays at zero above.
  const double u = std::max(0.0, speed_.back() + prefactor_ * s * (log_end - log_start_.back()));
  start_.push_back(end);
  log_start_.push_back(log_end);
  speed_.push_back(u);
  top_face_ = end_face;
}

void WindProfile::close(double particle_stress_above) {
  if (closed_) throw std::invalid_argument("WindProfile::close: profile already closed");
  factor_.push_back(stress_factor(particle_stress_above / stress_scale_, imaginary_root_));
  stress_.push_back(particle_stress_above);
  closed_ = true;
}

std::size_t WindProfile::segment_of(double height_above_bed) const {
  // Last segment whose start is <= the height; segments are sorted by start.
  const auto it = std::upper_bound(start_.begin(), start_.end(), height_above_bed);
  return static_cast<std::size_t>(it - start_.begin()) - 1;
}

double WindProfile::wind_speed(double z) const {
  if (!closed_) throw std::logic_error("WindProfile::wind_speed: close() the profile first");
  const double above = z - bed_height_;
  if (!(above > roughness_)) return 0.0;
  const std::size_t j = std::min(segment_of(above), factor_.size() - 1);
  return std::max(0.0, speed_[j] + prefactor_ * factor_[j] *
                                       (std::log(above / roughness_) - log_start_[j]));
}

double WindProfile::particle_stress(double z) const {
  const double above = z - bed_height_;
  if (!(above > roughness_) || stress_.empty()) return 0.0;
  return stress_[std::min(segment_of(above), stress_.size() - 1)];
}

void WindProfile::sample(std::span<const double> heights, std::span<double> out) const {
  if (heights.size() != out.size())
    throw std::invalid_argument(fmt::format("WindProfile::sample: {} heights but {} outputs",
                                            heights.size(), out.size()));
  for (std::size_t i = 0; i < heights.size(); ++i) out[i] = wind_speed(heights[i]);
}

WindProfile prescribed_stress_profile(const WindParams& params, double bed_height,
                                      const std::function<double(double)>& stress,
                                      double grid_top) {
  WindProfile profile;
  profile.reset(params, bed_height);
  const double span = grid_top - (bed_height + params.roughness_length);
  const auto cells = span > 0.0 ? static_cast<std::size_t>(std::ceil(span / params.grid_spacing))
                                : std::size_t{0};
  for (std::size_t e = 0; e < cells; ++e) profile.append(e + 1, stress(profile.face_height(e)));
  profile.close(stress(profile.face_height(cells)));
  return profile;
}

}  // namespace saltation::wind
