#include "analysis/saturation_fit.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "analysis/options_check.hpp"
#include "analysis/resampling.hpp"

namespace saltation::analysis {
namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();
constexpr Estimate no_estimate{nan, nan, nan, nan};

using detail::throw_if_invalid;

std::string check_series(std::span<const double> time, std::span<const double> velocity,
                         std::span<const double> flux, int min_points) {
  if (time.size() != velocity.size() || time.size() != flux.size())
    return fmt::format("time/velocity/flux have {}/{}/{} points (must match)", time.size(),
                       velocity.size(), flux.size());
  if (time.size() < static_cast<std::size_t>(min_points))
    return fmt::format("{} points (need at least min_window_points = {})", time.size(), min_points);
  for (std::size_t i = 0; i < time.size(); ++i) {
    if (!std::isfinite(time[i]) || !std::isfinite(velocity[i]) || !std::isfinite(flux[i]))
      return fmt::format("point {} is not finite (t = {} s, V = {} m/s, Q = {} kg/(m s))", i,
                         time[i], velocity[i], flux[i]);
    if (i > 0 && !(time[i] > time[i - 1]))
      return fmt::format("time[{}] = {} s is not after time[{}] = {} s (must increase)", i,
                         time[i], i - 1, time[i - 1]);
  }
  return {};
}

// From above, the window starts after the last point above it: a rise through the window
// before the overshoot is not the relaxation the model describes.
std::size_t after_last_above(std::span<const double> flux, double qs, double half_width) {
  std::size_t first = 0;
  for (std::size_t i = 0; i < flux.size(); ++i)
    if (flux[i] >= (1.0 + half_width) * qs) first = i + 1;
  return first;
}

std::vector<std::size_t> window_for(std::span<const double> flux, std::span<const double> x,
                                    std::span<const double> params, const SaturationFitOptions& o,
                                    bool from_above) {
  std::vector<std::size_t> w;
  const double x_begin = params[1] + params[2] * std::log(1.0 / o.window_half_width);
  const std::size_t first = from_above ? after_last_above(flux, params[0], o.window_half_width) : 0;
  for (std::size_t i = first; i < flux.size(); ++i) {
    const bool in = o.selection == WindowSelection::measured_flux
                        ? std::abs(1.0 - flux[i] / params[0]) < o.window_half_width
                        : x[i] > x_begin;
    if (in) w.push_back(i);
  }
  return w;
}

// First guess of (Q_s, x_0, L_s): the times the curve first passes 0.8 and 0.95 of Q_s (from
// above: 1.2 and 1.05, after its last point above 1.2) are ln(0.2/0.05) = ln 4 saturation
// lengths apart on the model curve.
std::vector<double> initial_guess(std::span<const double> x, std::span<const double> flux, double qs,
                                  bool from_above) {
  const std::size_t start = from_above ? after_last_above(flux, qs, 0.2) : 0;
  const auto first_at = [&](double level) {
    for (std::size_t i = start; i < flux.size(); ++i)
      if (from_above ? flux[i] <= (2.0 - level) * qs : flux[i] >= level * qs) return i;
    return flux.size();
  };
  const std::size_t a = first_at(0.8), b = first_at(0.95);
  const double span = x.back() - x.front();
  double length = (a < b && b < flux.size()) ? (x[b] - x[a]) / std::log(4.0) : span / 10.0;
  if (!(length > 0.0)) length = span / 10.0;
  const double xa = a < flux.size() ? x[a] : x.front();
  return {qs, xa - length * std::log(5.0), length};
}

}  // namespace

// The exponent −(X − x_0)/L_s is capped: a trust-region trial with L_s near or below zero
// would otherwise overflow exp to inf, BLAS's scaled norm of such residuals is NaN, and
// GSL's step test (rho > 0 is false for NaN, so the step is not rejected) accepts it: the
// fit then ends on a non-finite model (measured: 10 % of the bootstrap replicates at
// u* = 1.2 m/s). With the cap such trials cost ~e^100 Q_s² and are rejected. Near any fit
// the exponent is below a few units, so the cap changes nothing there.
constexpr double kMaxExponent = 50.0;

namespace {
// e = exp(−(X − x_0)/L_s), the exponent capped (above); the one place the model computes it.
struct SaturationTerm {
  double e;
  bool capped;
};
inline SaturationTerm saturation_term(std::span<const double> b, double x) {
  const double exponent = -(x - b[1]) / b[2];
  const bool capped = !(exponent < kMaxExponent);
  return {std::exp(capped ? kMaxExponent : exponent), capped};
}
// With s = ∓1 (below/above): Q = Q_s (1 + s e), ∂Q/∂Q_s = 1 + s e, ∂Q/∂x_0 = s Q_s e/L_s,
// ∂Q/∂L_s = s Q_s e (X − x_0)/L_s²; past the cap e is constant and only ∂Q/∂Q_s remains.
inline void saturation_gradient(double s, std::span<const double> b, double x, SaturationTerm t, double* g) {
  g[0] = 1.0 + s * t.e;
  g[1] = t.capped ? 0.0 : s * b[0] * t.e / b[2];
  g[2] = t.capped ? 0.0 : s * b[0] * t.e * (x - b[1]) / (b[2] * b[2]);
}
}  // namespace

FitModel saturation_model(bool from_above) {
  // s = −1: Eq. (5), the approach from below; s = +1: the approach from above.
  const double s = from_above ? 1.0 : -1.0;
  FitModel m;
  m.value = [s](std::span<const double> b, double x) { return b[0] * (1.0 + s * saturation_term(b, x).e); };
  m.gradient = [s](std::span<const double> b, double x, std::span<double> g) {
    saturation_gradient(s, b, x, saturation_term(b, x), g.data());
  };
  m.batch = [s](std::span<const double> b, std::span<const double> x, std::span<double> values,
                std::span<double> jacobian) {
    for (std::size_t i = 0; i < x.size(); ++i) {
      const SaturationTerm t = saturation_term(b, x[i]);
      values[i] = b[0] * (1.0 + s * t.e);
      saturation_gradient(s, b, x[i], t, &jacobian[3 * i]);
    }
  };
  return m;
}

const char* to_string(Approach approach) {
  switch (approach) {
    case Approach::automatic: return "automatic";
    case Approach::from_below: return "from_below";
    case Approach::from_above: return "from_above";
  }
  return "unknown";
}

const char* to_string(SaturationStatus status) {
  switch (status) {
    case SaturationStatus::converged: return "converged";
    case SaturationStatus::invalid_input: return "invalid_input";
    case SaturationStatus::never_saturates: return "never_saturates";
    case SaturationStatus::too_short: return "too_short";
    case SaturationStatus::window_too_small: return "window_too_small";
    case SaturationStatus::window_not_converged: return "window_not_converged";
    case SaturationStatus::fit_failed: return "fit_failed";
    case SaturationStatus::overshoots: return "overshoots";
    case SaturationStatus::converged_from_above: return "converged_from_above";
  }
  return "unknown";
}

const char* to_string(BootstrapStatus status) {
  switch (status) {
    case BootstrapStatus::ok: return "ok";
    case BootstrapStatus::too_few_samples: return "too_few_samples";
    case BootstrapStatus::too_many_failures: return "too_many_failures";
    case BootstrapStatus::invalid_input: return "invalid_input";
  }
  return "unknown";
}

std::vector<std::string> SaturationFitOptions::validate() const {
  std::vector<std::string> problems;
  if (!(window_half_width > 0.0 && window_half_width < 1.0))
    problems.push_back(fmt::format("window_half_width = {} (must be in (0, 1))", window_half_width));
  if (max_window_iterations < 1)
    problems.push_back(fmt::format("max_window_iterations = {} (must be >= 1)", max_window_iterations));
  if (min_window_points < 4)
    problems.push_back(fmt::format("min_window_points = {} (must be >= 4: 3 parameters + 1 dof)",
                                   min_window_points));
  if (!(max_tail_rise > 0.0 && std::isfinite(max_tail_rise)))
    problems.push_back(fmt::format("max_tail_rise = {} (must be finite and > 0)", max_tail_rise));
  if (!(initial_tail_fraction > 0.0 && initial_tail_fraction <= 1.0))
    problems.push_back(fmt::format("initial_tail_fraction = {} (must be in (0, 1])", initial_tail_fraction));
  if (!(min_start_excess >= 0.0 && min_start_excess <= 1.0))
    problems.push_back(fmt::format("min_start_excess = {} (must be in [0, 1])", min_start_excess));
  if (max_points_above < 0)
    problems.push_back(fmt::format("max_points_above = {} (must be >= 0)", max_points_above));
  if (!(min_saturated_lengths >= 0.0 && std::isfinite(min_saturated_lengths)))
    problems.push_back(fmt::format("min_saturated_lengths = {} (must be finite and >= 0)", min_saturated_lengths));
  for (auto& p : fit.validate()) problems.push_back("fit." + p);
  return problems;
}

std::vector<std::string> BootstrapOptions::validate() const {
  std::vector<std::string> problems;
  if (replicates < 2) problems.push_back(fmt::format("replicates = {} (must be >= 2)", replicates));
  if (!(confidence_level > 0.0 && confidence_level < 1.0))
    problems.push_back(fmt::format("confidence_level = {} (must be in (0, 1))", confidence_level));
  if (!(min_success_fraction >= 0.0 && min_success_fraction <= 1.0))
    problems.push_back(fmt::format("min_success_fraction = {} (must be in [0, 1])", min_success_fraction));
  if (threads < 1) problems.push_back(fmt::format("threads = {} (must be >= 1)", threads));
  return problems;
}

namespace {

// The late part's change, (second half − first half)/their mean, of the last `tail` points.
double tail_change(std::span<const double> flux, std::size_t tail) {
  const std::size_t n = flux.size(), half = tail / 2;
  if (half < 1) return 0.0;
  double first = 0.0, second = 0.0;
  for (std::size_t i = n - tail; i < n - tail + half; ++i) first += flux[i];
  for (std::size_t i = n - tail + half; i < n; ++i) second += flux[i];
  first /= static_cast<double>(half);
  second /= static_cast<double>(tail - half);
  return (second - first) / (0.5 * (first + second));
}

// One side's window iteration and checks; `r` arrives with the input checks done, X(t) in
// r.distance and no estimates.
SaturationFit fit_side(SaturationFit r, std::span<const double> time, std::span<const double> flux,
                       double qs, std::size_t tail, const SaturationFitOptions& options, bool from_above) {
  r.from_above = from_above;
  const double hw = options.window_half_width;
  // Model-free check: the flux still moving towards Q_s at the end of the run.
  const double change = tail_change(flux, tail);
  if ((from_above ? -change : change) > options.max_tail_rise) {
    r.status = SaturationStatus::too_short;
    r.message = fmt::format("the flux still {} by {:.3g} (fraction) across the last {} of the "
                            "run (max_tail_rise = {}): the run ends before saturating",
                            from_above ? "falls" : "rises", std::abs(change), options.initial_tail_fraction,
                            options.max_tail_rise);
    return r;
  }
  const double max_flux = *std::max_element(flux.begin(), flux.end());
  const FitModel model = saturation_model(from_above);
  std::vector<double> params = initial_guess(r.distance, flux, qs, from_above);
  std::vector<std::size_t> previous;
  bool stable = false;
  for (int it = 1; it <= options.max_window_iterations && !stable; ++it) {
    std::vector<std::size_t> w = window_for(flux, r.distance, params, options, from_above);
    // Stable only once a window has been fitted: an empty first window equals the empty
    // `previous` and would otherwise pass as stable with no window (r.window.front() below).
    if (!previous.empty() && w == previous) {
      stable = true;
      break;
    }
    r.window_iterations = it;
    r.window_points = static_cast<int>(w.size());
    if (w.size() < static_cast<std::size_t>(options.min_window_points)) {
      const bool never_reached = !from_above && max_flux <= (1.0 - hw) * params[0];
      r.status = never_reached ? SaturationStatus::too_short : SaturationStatus::window_too_small;
      r.message = never_reached
                      ? fmt::format("the flux never comes within {} of Q_s = {} kg/(m s) (largest "
                                    "Q = {}): the run ends before saturating",
                                    hw, params[0], max_flux)
                      : fmt::format("{} points in the {}window (need min_window_points = {})", w.size(),
                                    from_above ? "from-above " : "", options.min_window_points);
      return r;
    }
    std::vector<double> xw(w.size()), qw(w.size());
    for (std::size_t k = 0; k < w.size(); ++k) {
      xw[k] = r.distance[w[k]];
      qw[k] = flux[w[k]];
    }
    r.fit = fit_curve(model, xw, qw, {}, params, options.fit);
    r.window = w;
    if (!r.fit.ok()) {
      r.status = SaturationStatus::fit_failed;
      r.message = fmt::format("window iteration {}: fit {}: {}", it, to_string(r.fit.status), r.fit.message);
      return r;
    }
    params = r.fit.estimates;
    previous = std::move(w);
  }
  r.window_begin_time = time[r.window.front()];
  r.window_end_time = time[r.window.back()];
  r.window_begin_distance = r.distance[r.window.front()];
  r.window_end_distance = r.distance[r.window.back()];
  if (!stable) {
    r.status = SaturationStatus::window_not_converged;
    r.message = fmt::format("the window still changed after max_window_iterations = {}",
                            options.max_window_iterations);
    return r;
  }
  const double qs_fit = params[0], x0 = params[1], ls = params[2];
  if (!(qs_fit > 0.0 && ls > 0.0)) {
    r.status = SaturationStatus::never_saturates;
    r.message = fmt::format("fitted Q_s = {} kg/(m s), L_s = {} m: no approach to saturation from {}",
                            qs_fit, ls, from_above ? "above" : "below");
    return r;
  }
  for (double q : flux) r.points_above_window += q > (1.0 + hw) * qs_fit;
  for (std::size_t i = r.window.front(); i < flux.size(); ++i)
    r.points_below_window += flux[i] < (1.0 - hw) * qs_fit;
  const double reached = (r.distance.back() - x0) / ls;
  if (reached < options.min_saturated_lengths) {
    r.status = SaturationStatus::too_short;
    r.message = fmt::format("the run covers (X_end − x_0)/L_s = {:.3g} saturation lengths (need "
                            "min_saturated_lengths = {})",
                            reached, options.min_saturated_lengths);
    return r;
  }
  r.saturated_flux = parameter_estimate(r.fit, 0);
  r.offset = parameter_estimate(r.fit, 1);
  r.saturation_length = parameter_estimate(r.fit, 2);
  if (from_above) {
    // The fitted curve must cover a resolved part of the relaxation at the window's start:
    // after a lone spike above the window, a flat series fits with the exponential already
    // gone, which is no approach from above.
    const double excess = std::exp(-(r.window_begin_distance - x0) / ls);
    if (excess < options.min_start_excess * hw) {
      r.status = SaturationStatus::never_saturates;
      r.message = fmt::format("the fit from above starts its window at Q/Q_s − 1 = {:.3g}, below "
                              "min_start_excess × half width = {:.3g}: no resolved approach from above",
                              excess, options.min_start_excess * hw);
      r.saturated_flux = r.offset = r.saturation_length = no_estimate;
      return r;
    }
    if (r.points_below_window > options.max_points_above) {
      r.status = SaturationStatus::overshoots;
      r.message = fmt::format("the fit from above converged, but {} points after the window's start fall "
                              "below (1 − {}) Q_s (max_points_above = {}): not a relaxation from above",
                              r.points_below_window, hw, options.max_points_above);
      return r;
    }
    r.status = SaturationStatus::converged_from_above;
    r.message = fmt::format("from above: window stable after {} iterations, {} points after the last of {} "
                            "points above (1 + {}) Q_s",
                            r.window_iterations, r.window_points, r.points_above_window, hw);
    return r;
  }
  if (r.points_above_window > options.max_points_above) {
    const auto peak = std::max_element(flux.begin(), flux.end()) - flux.begin();
    r.status = SaturationStatus::overshoots;
    r.message = fmt::format(
        "the fit converged, but {} points exceed (1 + {}) Q_s (largest Q = {:.3g} Q_s at t = {:.3g} s; "
        "max_points_above = {}): Q comes down to Q_s from above for part of the run, which Eq. (5) "
        "cannot describe, so the window's rise need not be the approach to saturation",
        r.points_above_window, hw, flux[static_cast<std::size_t>(peak)] / qs_fit,
        time[static_cast<std::size_t>(peak)], options.max_points_above);
    return r;
  }
  r.status = SaturationStatus::converged;
  r.message = fmt::format("window stable after {} iterations, {} points", r.window_iterations, r.window_points);
  return r;
}

}  // namespace

SaturationFit fit_saturation(std::span<const double> time, std::span<const double> velocity,
                             std::span<const double> flux, const SaturationFitOptions& options) {
  throw_if_invalid(options, "SaturationFitOptions");
  SaturationFit r;
  r.saturated_flux = r.offset = r.saturation_length = no_estimate;
  r.window_begin_time = r.window_end_time = r.window_begin_distance = r.window_end_distance = nan;
  if (auto msg = check_series(time, velocity, flux, options.min_window_points); !msg.empty()) {
    r.status = SaturationStatus::invalid_input;
    r.message = std::move(msg);
    return r;
  }
  r.distance = travelled_distance(time, velocity);
  const std::size_t n = flux.size();
  const auto tail = std::max<std::size_t>(
      1, static_cast<std::size_t>(std::ceil(options.initial_tail_fraction * static_cast<double>(n))));
  double qs = 0.0;
  for (std::size_t i = n - tail; i < n; ++i) qs += flux[i];
  qs /= static_cast<double>(tail);
  if (!(qs > 0.0)) {
    r.status = SaturationStatus::never_saturates;
    r.message = fmt::format("the late mean flux is {} kg/(m s) (no transport to saturate)", qs);
    return r;
  }
  if (options.approach == Approach::from_above) return fit_side(std::move(r), time, flux, qs, tail, options, true);
  SaturationFit below = fit_side(r, time, flux, qs, tail, options, false);
  if (options.approach == Approach::from_below || below.ok()) return below;
  // Eq. (5) failed (overshoots, or no fit at all: a window holding the rise and the fall
  // need not converge). If the data, model-free, go above the window of the late mean, Q
  // came down from above: fit that side; if it fails, the from-below reading stays, with
  // the reason the other side was not taken.
  int above_late_mean = 0;
  for (double q : flux) above_late_mean += q > (1.0 + options.window_half_width) * qs;
  if (above_late_mean <= options.max_points_above) return below;
  SaturationFit above = fit_side(std::move(r), time, flux, qs, tail, options, true);
  if (above.ok()) return above;
  below.message += fmt::format(" (from above: {}: {})", to_string(above.status), above.message);
  return below;
}

SaturationFit fit_saturation(const TransportSeries& averaged, const SaturationFitOptions& options) {
  if (averaged.mass.size() != averaged.flux.size()) {
    SaturationFit r;
    r.saturated_flux = r.offset = r.saturation_length = no_estimate;
    r.message = fmt::format("mass has {} points but flux has {} (must match)", averaged.mass.size(),
                            averaged.flux.size());
    return r;
  }
  const std::vector<double> v = mean_velocity(averaged);
  return fit_saturation(averaged.time, v, averaged.flux, options);
}

double sorted_quantile(std::span<const double> sorted, double q) {
  if (sorted.empty()) return nan;
  const double h = q * static_cast<double>(sorted.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(h));
  const std::size_t hi = std::min(lo + 1, sorted.size() - 1);
  return sorted[lo] + (h - static_cast<double>(lo)) * (sorted[hi] - sorted[lo]);
}

BootstrapInterval bootstrap_saturation_length(std::span<const TransportSeries> samples,
                                              const SaturationFitOptions& fit_options,
                                              const BootstrapOptions& options) {
  throw_if_invalid(fit_options, "SaturationFitOptions");
  throw_if_invalid(options, "BootstrapOptions");
  BootstrapInterval b;
  b.lower = b.upper = b.median = b.standard_deviation = nan;
  b.confidence_level = options.confidence_level;
  b.samples = static_cast<int>(samples.size());
  if (samples.size() < 2) {
    b.status = BootstrapStatus::too_few_samples;
    b.message = fmt::format("{} samples (resampling needs at least 2)", samples.size());
    return b;
  }
  try {
    (void)average_samples(samples);  // one grid for all, or a clear message
  } catch (const std::invalid_argument& e) {
    b.status = BootstrapStatus::invalid_input;
    b.message = e.what();
    return b;
  }
  // No interval once the failures leave fewer possible successes than needed: the fitting
  // stops there. Below the lowest u* that saturates most replicates' fits fail, many after
  // running to max_iterations.
  const double needed = options.needed_successes(static_cast<std::size_t>(options.replicates));
  const ResampledValues got = resample_until_hopeless(
      samples, static_cast<std::size_t>(options.replicates), options.seed, options.threads, needed,
      [&](const TransportSeries& averaged) {
        const SaturationFit f = fit_saturation(averaged, fit_options);
        return f.ok() ? f.saturation_length.value : nan;
      });
  for (std::size_t r = 0; r < got.fitted; ++r)
    if (!std::isnan(got.values[r])) b.lengths.push_back(got.values[r]);
  b.replicates = options.replicates;
  b.fitted = static_cast<int>(got.fitted);
  b.successful = static_cast<int>(b.lengths.size());
  if (b.successful < needed) {
    b.status = BootstrapStatus::too_many_failures;
    b.message = fmt::format("{} of the first {} of {} replicates gave no converged fit: fewer than min_success_fraction = {} "
                            "can converge{}",
                            b.fitted - b.successful, b.fitted, b.replicates, options.min_success_fraction,
                            b.fitted < b.replicates ? "; the others were not fitted" : "");
    return b;
  }
  std::sort(b.lengths.begin(), b.lengths.end());
  const double alpha = 1.0 - options.confidence_level;
  b.lower = sorted_quantile(b.lengths, 0.5 * alpha);
  b.upper = sorted_quantile(b.lengths, 1.0 - 0.5 * alpha);
  b.median = sorted_quantile(b.lengths, 0.5);
  double mean = 0.0;
  for (double l : b.lengths) mean += l;
  mean /= b.successful;
  double ss = 0.0;
  for (double l : b.lengths) ss += (l - mean) * (l - mean);
  b.standard_deviation = std::sqrt(ss / (b.successful - 1));
  b.status = BootstrapStatus::ok;
  b.message = fmt::format("{} of {} replicates converged", b.successful, b.replicates);
  return b;
}

}  // namespace saltation::analysis
