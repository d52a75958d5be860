#include "wind/coupled_wind.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace saltation::wind {

namespace {
std::string join_problems(const std::vector<std::string>& problems) {
  std::string all = "invalid wind parameters:";
  for (const auto& p : problems) all += "\n  " + p;
  return all;
}
}  // namespace

CoupledWind::CoupledWind(const WindParams& params, const core::PeriodicBox& box) : params_(params) {
  auto problems = params.validate();
  if (!(box.footprint() > 0.0))
    problems.push_back(fmt::format("box footprint = {} m^2: must be > 0", box.footprint()));
  if (!problems.empty()) throw std::invalid_argument(join_problems(problems));
  inv_area_ = 1.0 / box.footprint();
  stress_scale_ = params.drag.fluid_density * params.shear_velocity * params.shear_velocity;
  prefactor_ = params.shear_velocity / params.von_karman;
  profile_.reset(params_, 0.0);
  profile_.close(0.0);
}

void CoupledWind::reset() {
  warm_start_ = 0.0;
  have_update_ = false;
  field_.clear();
  last_mismatch_ = 0.0;
  growing_alternations_ = 0;
  step_ = 0;
  slope_ = 1.0;
}

std::vector<double> CoupledWind::save_state() const {
  // Layout (kStateLayout = 2): six scalars, then what a held profile (update_interval
  // > 0) needs to be rebuilt exactly (its bed height, the bed stress it reported and its
  // segments), then the field, and last the root finder's remembered slope (new in 2).
  std::vector<double> saved{warm_start_, have_update_ ? 1.0 : 0.0, last_update_time_,
                            last_mismatch_, static_cast<double>(growing_alternations_),
                            static_cast<double>(step_), profile_.bed_height(),
                            report_.bed_particle_stress,
                            static_cast<double>(profile_faces_.size())};
  for (const std::size_t face : profile_faces_) saved.push_back(static_cast<double>(face));
  saved.insert(saved.end(), profile_stresses_.begin(), profile_stresses_.end());
  saved.insert(saved.end(), field_.begin(), field_.end());
  saved.push_back(slope_);
  return saved;
}

void CoupledWind::restore_state(std::span<const double> saved) {
  constexpr std::size_t kScalars = 9, kTrailing = 1;  // the slope
  if (saved.empty()) {
    reset();
    return;
  }
  const auto malformed = [&](const std::string& why) {
    return std::invalid_argument("CoupledWind::restore_state: saved state has " +
                                 std::to_string(saved.size()) + " values: " + why);
  };
  if (saved.size() < kScalars + kTrailing)
    throw malformed("fewer than " + std::to_string(kScalars + kTrailing));
  const double segments = saved[8];
  if (!(segments >= 0.0) || segments != std::floor(segments) ||
      saved.size() < kScalars + 2 * static_cast<std::size_t>(segments) + kTrailing)
    throw malformed("its segment count " + std::to_string(segments) + " does not fit");
  warm_start_ = saved[0];
  have_update_ = saved[1] != 0.0;
  last_update_time_ = saved[2];
  last_mismatch_ = saved[3];
  growing_alternations_ = static_cast<int>(saved[4]);
  step_ = static_cast<std::size_t>(saved[5]);
  const double profile_bed_height = saved[6];
  report_ = WindStepReport{};
  report_.bed_particle_stress = saved[7];
  const auto n = static_cast<std::size_t>(segments);
  profile_faces_.clear();
  for (const double face : saved.subspan(kScalars, n)) profile_faces_.push_back(static_cast<std::size_t>(face));
  const auto stresses = saved.subspan(kScalars + n, n);
  profile_stresses_.assign(stresses.begin(), stresses.end());
  field_.assign(saved.begin() + static_cast<std::ptrdiff_t>(kScalars + 2 * n), saved.end() - kTrailing);
  slope_ = saved.back();
  if (!(slope_ >= 1.0) || !std::isfinite(slope_)) throw malformed("its slope " + std::to_string(slope_) + " is not finite and >= 1");
  // The profile as the saved run last built it, so that a held profile is not recomputed.
  profile_.reset(params_, profile_bed_height);
  if (params_.coupling == Coupling::RootFind) {
    for (std::size_t j = 0; j < n; ++j) profile_.append(profile_faces_[j], profile_stresses_[j]);
  } else {
    for (std::size_t k = 0; k < field_.size(); ++k) profile_.append(k + 1, field_[k]);
  }
  profile_.close(0.0);
}

// The per-grain and per-cell constants of gather(), computed once and kept (a cbrt per
// grain aloft and a log per occupied cell in every step were a quarter of the wind's
// instructions at u* = 1.2 m/s): the same expressions, so the same bits, as computed afresh.
const DragFactors& CoupledWind::grain_factors(const core::ParticleState& state, Eigen::Index i) {
  GrainDragCache& cache = *cache_;
  const auto k = static_cast<std::size_t>(i);
  if (cache.radius[k] != state.radius[i]) {  // not made yet, or for another radius
    cache.radius[k] = state.radius[i];
    cache.factors[k] = drag_factors(2.0 * state.radius[i], params_.drag);
  }
  return cache.factors[k];
}

double CoupledWind::log_top_of(std::size_t cell) {
  const double z0 = params_.roughness_length, dz = params_.grid_spacing;
  while (log_top_.size() <= cell)
    log_top_.push_back(std::log((z0 + static_cast<double>(log_top_.size() + 1) * dz) / z0));
  return log_top_[cell];
}

namespace {
// The grains a wind sees. AllOf: every grain of the state (the homogeneous wind); SlabOf:
// those of one slab (model.md §11). Both visit grains in increasing index order.
struct AllOf {
  Eigen::Index n;
  [[nodiscard]] bool holds(Eigen::Index i) const { return i < n; }
  template <class F>
  void each(F&& f) const {
    for (Eigen::Index i = 0; i < n; ++i) f(i);
  }
};
struct SlabOf {
  Eigen::Index n;
  const GrainSubset& subset;
  [[nodiscard]] bool holds(Eigen::Index i) const {
    return i < n && subset.slab_of[static_cast<std::size_t>(i)] == subset.slab;
  }
  template <class F>
  void each(F&& f) const {
    for (const Eigen::Index i : subset.members) f(i);
  }
};
}  // namespace

void CoupledWind::gather(const core::ParticleState& state, const Eigen::Matrix3Xd& v,
                         double bed_height) {
  cache_ = &own_cache_;
  gather_impl(state, v, bed_height, AllOf{static_cast<Eigen::Index>(state.size())});
}

template <class Grains>
void CoupledWind::gather_impl(const core::ParticleState& state, const Eigen::Matrix3Xd& v,
                              double bed_height, const Grains& grains) {
  bed_height_ = bed_height;
  const double z0 = params_.roughness_length, dz = params_.grid_spacing;
  const double bottom = bed_height + z0;
  order_.clear();
  below_.clear();
  const auto n = static_cast<Eigen::Index>(state.size());
  if (cache_->radius.size() != static_cast<std::size_t>(n)) {
    cache_->radius.assign(static_cast<std::size_t>(n), 0.0);
    cache_->factors.assign(static_cast<std::size_t>(n), DragFactors{});
  }
  // Height, then index: a strict total order, so the result does not depend on the sort.
  // The grains still aloft go first in the previous step's order (heights change little in
  // a step, so that order is nearly sorted), then those that rose above h + z_0; insertion
  // sort then costs about one pass, where std::sort from scratch was 1.6 % of the step.
  // listed_ is cleared after use rather than refilled, so that a slab's wind costs its own
  // grains, not the whole box's.
  if (listed_.size() != static_cast<std::size_t>(n)) listed_.assign(static_cast<std::size_t>(n), 0);
  for (const Eigen::Index i : grain_) {
    if (!grains.holds(i)) continue;  // another, smaller state, or a grain that left the slab
    const double z = state.position(2, i);
    if (z > bottom) {
      order_.emplace_back(z, i);
      listed_[static_cast<std::size_t>(i)] = 1;
    }
  }
  const std::size_t kept = order_.size();
  grains.each([&](Eigen::Index i) {
    const double z = state.position(2, i);
    if (z > bottom) {
      if (!listed_[static_cast<std::size_t>(i)]) order_.emplace_back(z, i);
    } else if (params_.drag_application == DragApplication::AllGrains) {
      below_.push_back(i);
    }
  });
  for (std::size_t g = 0; g < kept; ++g) listed_[static_cast<std::size_t>(order_[g].second)] = 0;
  // Many newcomers (the first step, a restored state) would make insertion sort quadratic.
  if (order_.size() - kept > 64) {
    std::sort(order_.begin(), order_.end());
  } else {
    for (std::size_t g = 1; g < order_.size(); ++g) {
      const auto item = order_[g];
      std::size_t h = g;
      for (; h > 0 && item < order_[h - 1]; --h) order_[h] = order_[h - 1];
      order_[h] = item;
    }
  }
  const std::size_t m = order_.size();
  grain_.resize(m);
  log_height_.resize(m);
  vx_.resize(m);
  vperp2_.resize(m);
  x_drag_.resize(m);
  factors_.resize(m);
  cell_.resize(m);
  speed_.resize(m);
  best_speed_.resize(m);
  group_end_.clear();
  group_cell_.clear();
  group_log_top_.clear();
  for (std::size_t g = 0; g < m; ++g) {
    const Eigen::Index i = order_[g].second;
    const double above = order_[g].first - bed_height;
    grain_[g] = i;
    log_height_[g] = std::log(above / z0);
    vx_[g] = v(0, i);
    vperp2_[g] = v(1, i) * v(1, i) + v(2, i) * v(2, i);
    factors_[g] = grain_factors(state, i);
    cell_[g] = static_cast<std::size_t>(std::floor((above - z0) / dz));
    if (group_cell_.empty() || group_cell_.back() != cell_[g]) {
      if (!group_cell_.empty()) group_end_.push_back(g);
      group_cell_.push_back(cell_[g]);
      group_log_top_.push_back(log_top_of(cell_[g]));
    }
  }
  if (m > 0) group_end_.push_back(m);
}

template <bool kWithSlope>
double CoupledWind::sweep_impl(double bed_particle_stress, std::vector<double>& speed,
                               double& slope) const {
  const double inv_scale = 1.0 / stress_scale_;
  double tau = bed_particle_stress, u_start = 0.0, log_start = 0.0;
  // kWithSlope: dR/dtau_b carried along (forward mode) beside the chain. The chain's own
  // operations are those of the plain sweep, so R is the same bits either way; the extra
  // work is off the chain's critical path, which is its latency (each cell's wind needs the
  // stress the cells below left).
  double dtau = 1.0, du_start = 0.0;
  std::size_t g = 0;
  for (std::size_t j = 0; j < group_end_.size(); ++j) {
    const double ratio = tau * inv_scale;
    const double factor = stress_factor(ratio, params_.imaginary_root);
    const double cs = prefactor_ * factor;
    // Infinite at the branch point (ratio = 1), where the caller falls back.
    double dcs = 0.0;
    if constexpr (kWithSlope)
      dcs = prefactor_ * stress_factor_slope(ratio, params_.imaginary_root, factor) * inv_scale * dtau;
    for (; g < group_end_[j]; ++g) {
      const double arg = u_start + cs * (log_height_[g] - log_start);
      const double u = std::max(0.0, arg);
      speed[g] = u;
      const double rx = u - vx_[g];
      const double q = rx * rx + vperp2_[g];
      if constexpr (kWithSlope) {
        const DragRateSlope d = drag_rate_and_slope(factors_[g], rx, q);
        tau -= d.rate * rx * inv_area_;
        // d(rate rx)/du, the clamp u = max(0, arg) passing the derivative only where open.
        const double du = arg > 0.0 ? du_start + dcs * (log_height_[g] - log_start) : 0.0;
        dtau -= (d.d_rate_dx * rx + d.rate) * inv_area_ * du;
      } else {
        tau -= drag_rate(factors_[g], q) * rx * inv_area_;
      }
    }
    const double top_arg = u_start + cs * (group_log_top_[j] - log_start);
    if constexpr (kWithSlope) du_start = top_arg > 0.0 ? du_start + dcs * (group_log_top_[j] - log_start) : 0.0;
    u_start = std::max(0.0, top_arg);
    log_start = group_log_top_[j];
  }
  if constexpr (kWithSlope) slope = dtau;
  return tau;
}

double CoupledWind::sweep(double bed_particle_stress, std::vector<double>& speed) const {
  double unused = 0.0;
  return sweep_impl<false>(bed_particle_stress, speed, unused);
}

double CoupledWind::sweep_with_slope(double bed_particle_stress, std::vector<double>& speed,
                                     double& slope) const {
  return sweep_impl<true>(bed_particle_stress, speed, slope);
}

double CoupledWind::residual(const core::ParticleState& state, const Eigen::Matrix3Xd& v,
                             double bed_height, double bed_particle_stress) {
  gather(state, v, bed_height);
  return sweep(bed_particle_stress, speed_);
}

std::pair<double, double> CoupledWind::residual_and_slope(const core::ParticleState& state,
                                                          const Eigen::Matrix3Xd& v, double bed_height,
                                                          double bed_particle_stress) {
  gather(state, v, bed_height);
  double slope = 0.0;
  const double r = sweep_with_slope(bed_particle_stress, speed_, slope);
  return {r, slope};
}

void CoupledWind::solve_root(WindStepReport& report) {
  const double ftol = params_.tolerance * stress_scale_;
  double best_abs = std::numeric_limits<double>::infinity();
  double prev_tau = 0.0, prev_r = 0.0, secant = 0.0;
  auto evaluate = [&](double tau, double* slope = nullptr) {
    const double r = slope ? sweep_with_slope(tau, speed_, *slope) : sweep(tau, speed_);
    if (report.sweeps > 0 && tau != prev_tau) secant = (r - prev_r) / (tau - prev_tau);
    prev_tau = tau;
    prev_r = r;
    ++report.sweeps;
    if (!std::isfinite(r))
      throw std::runtime_error(fmt::format(
          "wind: non-finite residual {} at tau_b = {} Pa in step {} (a grain velocity or "
          "position is not finite)", r, tau, step_));
    if (std::abs(r) < best_abs) {
      best_abs = std::abs(r);
      report.residual = r;
      speed_.swap(best_speed_);
    }
    return r;
  };
  // Bracket: R(t0) > 0 puts the root in [t0 - R(t0), t0] because D(root) >= D(t0); the
  // mirror argument covers R(t0) < 0. Round-off can leave the far end on the same side, in
  // which case the fixed-point step is repeated. The second guess is a Newton step: the
  // first sweep also carries dR/dtau_b (>= 1, so the guess stays in that exact bracket);
  // where that slope is not finite (a cell at the branch point tau_p = rho u*^2) the slope
  // remembered from the previous step (a secant, kept only when >= 1) stands in. Sweeps per
  // step at u* = 1.2 / 1.8 m/s (issue 14): 4.59 / 4.69 with t0 - R(t0), 3.06 / 3.30 with the
  // remembered slope, 2.70 / 2.54 with the Newton step.
  double slope_at_a = 0.0;
  double a = warm_start_, fa = evaluate(a, &slope_at_a);
  if (std::abs(fa) < ftol) return;
  const double newton = std::isfinite(slope_at_a) && slope_at_a >= 1.0 ? slope_at_a : slope_;
  double b = a - fa / newton, fb = evaluate(b);
  while (std::abs(fb) >= ftol && (fa > 0.0) == (fb > 0.0) && report.sweeps < params_.max_sweeps) {
    a = b;
    fa = fb;
    b = a - fa;
    fb = evaluate(b);
  }
  // Brent's method (Brent 1973, as in Numerical Recipes' zbrent), stopping on |R| < ftol.
  double c = a, fc = fa, d = b - a, e = d;
  const double eps = std::numeric_limits<double>::epsilon();
  const double xfloor = eps * stress_scale_;
  while (std::abs(fb) >= ftol && report.sweeps < params_.max_sweeps) {
    if ((fb > 0.0) == (fc > 0.0)) {
      c = a;
      fc = fa;
      d = e = b - a;
    }
    if (std::abs(fc) < std::abs(fb)) {
      a = b; b = c; c = a;
      fa = fb; fb = fc; fc = fa;
    }
    const double tol1 = 2.0 * eps * std::abs(b) + xfloor;
    const double xm = 0.5 * (c - b);
    if (std::abs(xm) <= tol1) {
      // The root is located to round-off in tau_b, yet |R| is not small: R is continuous but
      // rises like (tau_c - tau_b)^(1/2^k) below the branch point tau_c = rho u*^2 when k
      // dense layers of slow grains each take the stress to it (each layer's wind is the
      // square root of the stress the layer below left). No double closer to the root exists.
      report.root_at_round_off = true;
      break;
    }
    if (std::abs(e) >= tol1 && std::abs(fa) > std::abs(fb)) {
      const double s = fb / fa;
      double p, q;
      if (a == c) {
        p = 2.0 * xm * s;
        q = 1.0 - s;
      } else {
        const double qq = fa / fc, r = fb / fc;
        p = s * (2.0 * xm * qq * (qq - r) - (b - a) * (r - 1.0));
        q = (qq - 1.0) * (r - 1.0) * (s - 1.0);
      }
      if (p > 0.0) q = -q;
      p = std::abs(p);
      if (2.0 * p < std::min(3.0 * xm * q - std::abs(tol1 * q), std::abs(e * q))) {
        e = d;
        d = p / q;
      } else {
        d = xm;
        e = d;
      }
    } else {
      d = xm;
      e = d;
    }
    a = b;
    fa = fb;
    b += std::abs(d) > tol1 ? d : std::copysign(tol1, xm);
    fb = evaluate(b);
  }
  report.converged = best_abs < ftol || report.root_at_round_off;
  if (std::isfinite(secant) && secant >= 1.0) slope_ = secant;
}

void CoupledWind::drag_from_profile() {
  // Drag from the stored profile at each grain's height (no feedback this step).
  for (std::size_t g = 0; g < grain_.size(); ++g) best_speed_[g] = profile_.wind_speed(order_[g].first);
}

void CoupledWind::add_forces(const core::ParticleState& state, const Eigen::Matrix3Xd& v,
                             Eigen::Matrix3Xd& force, WindStepReport& report) {
  double total = 0.0;
  for (std::size_t g = 0; g < grain_.size(); ++g) {
    const Eigen::Index i = grain_[g];
    const double rx = best_speed_[g] - vx_[g];
    const double rate = drag_rate(factors_[g], rx * rx + vperp2_[g]);
    x_drag_[g] = rate * rx;
    force(0, i) += x_drag_[g];
    force(1, i) -= rate * v(1, i);
    force(2, i) -= rate * v(2, i);
    total += x_drag_[g];
  }
  for (const Eigen::Index i : below_) {  // AllGrains: still air below h + z_0
    const Eigen::Vector3d f = drag_force(2.0 * state.radius[i], -v.col(i), params_.drag);
    force.col(i) += f;
    total += f.x();
  }
  if (!std::isfinite(total))
    throw std::runtime_error(fmt::format("wind: non-finite drag in step {}", step_));
  report.total_x_drag = total;
}

void CoupledWind::rebuild_profile_from_drag(WindStepReport& report) {
  // tau_p of each segment = x-drag of the grains in and above its occupied cell / (L W),
  // summed from the top so that the stress above the highest grain is exactly zero and the
  // bed value is the very number the momentum balance uses.
  const std::size_t groups = group_end_.size();
  group_tau_scratch_.resize(groups);
  double tau = 0.0;
  for (std::size_t j = groups; j-- > 0;) {
    const std::size_t begin = j == 0 ? 0 : group_end_[j - 1];
    double cell_drag = 0.0;
    for (std::size_t g = begin; g < group_end_[j]; ++g) cell_drag += x_drag_[g];
    tau += cell_drag * inv_area_;
    group_tau_scratch_[j] = tau;
  }
  profile_.reset(params_, bed_height_);
  profile_faces_.resize(groups);
  for (std::size_t j = 0; j < groups; ++j) {
    profile_faces_[j] = group_cell_[j] + 1;
    profile_.append(profile_faces_[j], group_tau_scratch_[j]);
  }
  profile_stresses_.assign(group_tau_scratch_.begin(), group_tau_scratch_.begin() + static_cast<std::ptrdiff_t>(groups));
  profile_.close(0.0);
  report.bed_particle_stress = groups > 0 ? group_tau_scratch_[0] : 0.0;
}

void CoupledWind::rebuild_profile_from_field() {
  profile_.reset(params_, bed_height_);
  for (std::size_t k = 0; k < field_.size(); ++k) profile_.append(k + 1, field_[k]);
  profile_.close(0.0);
}

void CoupledWind::relax(WindStepReport& report, double time) {
  // Drag from the profile of the relaxed field (model.md §5: "drag from the last profile"),
  // then the field moves a fraction w towards the stress of that drag.
  rebuild_profile_from_field();
  drag_from_profile();
  for (std::size_t g = 0; g < grain_.size(); ++g) {
    const double rx = best_speed_[g] - vx_[g];
    x_drag_[g] = drag_rate(factors_[g], rx * rx + vperp2_[g]) * rx;
  }
  const std::size_t cells = std::max(field_.size(), group_cell_.empty() ? 0 : group_cell_.back() + 1);
  field_.resize(cells, 0.0);
  fresh_field_.assign(cells, 0.0);
  for (std::size_t g = 0; g < grain_.size(); ++g) fresh_field_[cell_[g]] += x_drag_[g] * inv_area_;
  for (std::size_t k = cells; k-- > 1;) fresh_field_[k - 1] += fresh_field_[k];  // tau_p = sum above
  const double w = params_.coupling == Coupling::Explicit ? 1.0 : params_.relaxation_weight;
  const double mismatch = cells > 0 ? fresh_field_[0] - field_[0] : 0.0;
  for (std::size_t k = 0; k < cells; ++k) field_[k] += w * (fresh_field_[k] - field_[k]);
  rebuild_profile_from_field();
  report.sweeps = 1;
  report.residual = mismatch;
  report.bed_particle_stress = cells > 0 ? field_[0] : 0.0;

  // The instability of model.md §5: the mismatch flips sign every step without decaying.
  const bool alternating = mismatch * last_mismatch_ < 0.0 &&
                           std::abs(mismatch) >= std::abs(last_mismatch_) &&
                           std::abs(mismatch) > params_.instability_threshold * stress_scale_;
  growing_alternations_ = alternating ? growing_alternations_ + 1 : 0;
  last_mismatch_ = mismatch;
  if (growing_alternations_ >= params_.instability_steps)
    throw std::runtime_error(fmt::format(
        "wind coupling '{}' is unstable: at step {} (t = {} s) the bed particle stress "
        "mismatch flipped sign without decaying for {} consecutive steps and is now {:.3g} "
        "rho_f u*^2; use coupling root-find (the default) or time-relaxation with a smaller "
        "relaxation_weight (now {})",
        to_string(params_.coupling), step_, time, growing_alternations_,
        mismatch / stress_scale_, w));
}

WindStepReport CoupledWind::apply(const core::ParticleState& state,
                                  const Eigen::Matrix3Xd& half_step_velocity, double bed_height,
                                  double time, Eigen::Matrix3Xd& force) {
  cache_ = &own_cache_;
  return apply_impl(state, half_step_velocity, bed_height, time, force,
                    AllOf{static_cast<Eigen::Index>(state.size())});
}

WindStepReport CoupledWind::apply(const core::ParticleState& state,
                                  const Eigen::Matrix3Xd& half_step_velocity, double bed_height,
                                  double time, Eigen::Matrix3Xd& force, const GrainSubset& subset) {
  if (subset.slab_of.size() != state.size())
    throw std::invalid_argument(fmt::format("CoupledWind::apply: {} grains but {} slab assignments",
                                            state.size(), subset.slab_of.size()));
  cache_ = subset.cache ? subset.cache : &own_cache_;
  return apply_impl(state, half_step_velocity, bed_height, time, force,
                    SlabOf{static_cast<Eigen::Index>(state.size()), subset});
}

template <class Grains>
WindStepReport CoupledWind::apply_impl(const core::ParticleState& state,
                                       const Eigen::Matrix3Xd& half_step_velocity, double bed_height,
                                       double time, Eigen::Matrix3Xd& force, const Grains& grains) {
  if (half_step_velocity.cols() != static_cast<Eigen::Index>(state.size()) ||
      force.cols() != static_cast<Eigen::Index>(state.size()))
    throw std::invalid_argument(fmt::format(
        "CoupledWind::apply: {} grains but {} velocities and {} forces", state.size(),
        half_step_velocity.cols(), force.cols()));
  if (!std::isfinite(bed_height))
    throw std::invalid_argument(fmt::format("CoupledWind::apply: bed_height = {} m", bed_height));
  WindStepReport report;
  gather_impl(state, half_step_velocity, bed_height, grains);
  report.grains_aloft = grain_.size();
  const bool due = !have_update_ || params_.update_interval <= 0.0 ||
                   time - last_update_time_ >= params_.update_interval * (1.0 - 1e-9);
  if (!due) {
    drag_from_profile();
    add_forces(state, half_step_velocity, force, report);
    report.bed_particle_stress = report_.bed_particle_stress;
  } else if (params_.coupling == Coupling::RootFind) {
    if (grain_.empty()) {
      report.sweeps = 0;
    } else {
      solve_root(report);
    }
    add_forces(state, half_step_velocity, force, report);
    rebuild_profile_from_drag(report);
    warm_start_ = report.bed_particle_stress;
  } else {
    relax(report, time);
    add_forces(state, half_step_velocity, force, report);
  }
  if (due) {
    have_update_ = true;
    last_update_time_ = time;
  }
  report.profile_updated = due;
  report.imaginary_root_cells = profile_.imaginary_root_cells();
  report.fluid_bed_stress = stress_scale_ - report.bed_particle_stress;
  report_ = report;
  ++step_;
  return report;
}

}  // namespace saltation::wind
