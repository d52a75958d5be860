#include "analysis/relaxation.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "analysis/options_check.hpp"
#include "analysis/resampling.hpp"

namespace saltation::analysis {
namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

// The first index from which |x/x_s − 1| ≤ band to the end; n if the last point is outside.
std::size_t stays_within_from(std::span<const double> x, double saturated, double band) {
  std::size_t from = 0;
  for (std::size_t i = 0; i < x.size(); ++i)
    if (!(std::abs(x[i] / saturated - 1.0) <= band)) from = i + 1;
  return from;
}

// X(t) = X_s − B exp(−λ (t − t_w)) with parameters (X_s, B, λ); t is passed as t − t_w.
// ∂X/∂X_s = 1, ∂X/∂B = −e, ∂X/∂λ = B s e with e = exp(−λ s).
inline void relaxation_gradient(std::span<const double> p, double s, double e, double* g) {
  g[0] = 1.0;
  g[1] = -e;
  g[2] = p[1] * s * e;
}

FitModel relaxation_model() {
  FitModel m;
  m.value = [](std::span<const double> p, double s) { return p[0] - p[1] * std::exp(-p[2] * s); };
  m.gradient = [](std::span<const double> p, double s, std::span<double> g) {
    relaxation_gradient(p, s, std::exp(-p[2] * s), g.data());
  };
  m.batch = [](std::span<const double> p, std::span<const double> s, std::span<double> values,
               std::span<double> jacobian) {
    for (std::size_t i = 0; i < s.size(); ++i) {
      const double e = std::exp(-p[2] * s[i]);
      values[i] = p[0] - p[1] * e;
      relaxation_gradient(p, s[i], e, &jacobian[3 * i]);
    }
  };
  return m;
}

using detail::throw_if_invalid;

}  // namespace

const char* to_string(RelaxationStatus status) {
  switch (status) {
    case RelaxationStatus::ok: return "ok";
    case RelaxationStatus::never_settles: return "never_settles";
    case RelaxationStatus::window_too_small: return "window_too_small";
    case RelaxationStatus::fit_failed: return "fit_failed";
    case RelaxationStatus::invalid_input: return "invalid_input";
  }
  return "unknown";
}

std::vector<std::string> RelaxationOptions::validate() const {
  std::vector<std::string> problems;
  if (!(band > 0.0 && band < 1.0)) problems.push_back(fmt::format("band = {} (must be in (0, 1))", band));
  if (!(fit_band >= band && fit_band < 1.0))
    problems.push_back(fmt::format("fit_band = {} (must be in [band = {}, 1))", fit_band, band));
  if (!(tail_fraction > 0.0 && tail_fraction <= 1.0))
    problems.push_back(fmt::format("tail_fraction = {} (must be in (0, 1])", tail_fraction));
  if (min_fit_points < 4)
    problems.push_back(fmt::format("min_fit_points = {} (must be at least 4: three parameters)", min_fit_points));
  for (const auto& p : fit.validate()) problems.push_back("fit." + p);
  return problems;
}

namespace {

// relaxation_of up to the fit: X_s, the entry time and the rate's window. Returns false
// where that already decides the outcome (r.status and r.message say why).
// M (k = 0), V = ⟨Q⟩/⟨M⟩ (1, computed into `velocity` once) or Q (2) of an averaged ensemble.
std::span<const double> quantity(const TransportSeries& a, int k, std::vector<double>& velocity) {
  if (k == 0) return a.mass;
  if (k == 2) return a.flux;
  if (velocity.empty()) velocity = mean_velocity(a);
  return velocity;
}

bool settle(std::span<const double> time, std::span<const double> value, const RelaxationOptions& options,
            Relaxation& r) {
  r.rate = {nan, nan, nan, nan};
  r.entry_time = r.window_begin_time = r.amplitude = r.saturated = nan;
  const std::size_t n = time.size();
  if (value.size() != n || n < 2) {
    r.message = fmt::format("{} times and {} values (need equal sizes, at least 2)", n, value.size());
    return false;
  }
  // A value may be undefined early on (V = Q/M while M = 0): it counts as outside the band.
  for (std::size_t i = 0; i < n; ++i)
    if (!std::isfinite(time[i]) || (i > 0 && !(time[i] > time[i - 1]))) {
      r.message = fmt::format("point {}: t = {} (need finite, increasing times)", i, time[i]);
      return false;
    }
  const auto tail = std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(options.tail_fraction * static_cast<double>(n))));
  double sum = 0.0;
  for (std::size_t i = n - tail; i < n; ++i) sum += value[i];
  r.saturated = sum / static_cast<double>(tail);
  if (!std::isfinite(r.saturated) || r.saturated == 0.0) {
    r.message = fmt::format("the saturated value (mean of the last {} points) is {}: no relaxation to measure",
                            tail, r.saturated);
    return false;
  }
  const std::size_t entry = stays_within_from(value, r.saturated, options.band);
  if (entry >= n) {
    r.status = RelaxationStatus::never_settles;
    r.message = fmt::format("the last point is {:.3g} % from X_s: not within {} %",
                            100.0 * (value[n - 1] / r.saturated - 1.0), 100.0 * options.band);
    return false;
  }
  r.entry_time = time[entry];
  const std::size_t w = stays_within_from(value, r.saturated, options.fit_band);
  r.window_begin_time = time[w];
  r.window_points = static_cast<int>(n - w);
  if (r.window_points < options.min_fit_points) {
    r.status = RelaxationStatus::window_too_small;
    r.message = fmt::format("{} points within {} % of X_s to the end (need {})", r.window_points,
                            100.0 * options.fit_band, options.min_fit_points);
    return false;
  }
  return true;
}

}  // namespace

Relaxation relaxation_of(std::span<const double> time, std::span<const double> value,
                         const RelaxationOptions& options) {
  throw_if_invalid(options, "RelaxationOptions");
  Relaxation r;
  if (!settle(time, value, options, r)) return r;
  const std::size_t n = time.size(), w = n - static_cast<std::size_t>(r.window_points);
  std::vector<double> s(n - w), y(n - w);
  for (std::size_t i = w; i < n; ++i) {
    s[i - w] = time[i] - time[w];
    y[i - w] = value[i];
  }
  // First guess: from the fit band to the 10 % band is a halving of the deviation when the
  // entry is later; otherwise the window's length sets the scale.
  const double halving = r.entry_time - r.window_begin_time;
  const double lambda0 = halving > 0.0 ? std::log(options.fit_band / options.band) / halving : 3.0 / s.back();
  const std::vector<double> initial{r.saturated, r.saturated - y[0], lambda0};
  const FitSummary fit = fit_curve(relaxation_model(), s, y, {}, initial, options.fit);
  if (!fit.ok() || !(fit.estimates[2] > 0.0)) {
    r.status = RelaxationStatus::fit_failed;
    r.message = fit.ok() ? fmt::format("fitted λ = {:.3g} 1/s is not a relaxation", fit.estimates[2]) : fit.message;
    return r;
  }
  r.rate = parameter_estimate(fit, 2);
  r.amplitude = fit.estimates[1];
  r.status = RelaxationStatus::ok;
  r.message = fmt::format("within {} % from t = {:.4g} s; λ = {:.4g} 1/s over t in [{:.4g}, {:.4g}] s ({} points, from {})",
                          100.0 * options.band, r.entry_time, r.rate.value, r.window_begin_time, time[n - 1],
                          r.window_points, r.amplitude > 0 ? "below" : "above");
  return r;
}

PercentileInterval percentile_interval(std::vector<double> values, const BootstrapOptions& options) {
  PercentileInterval p;
  p.lower = p.median = p.upper = nan;
  p.replicates = static_cast<int>(values.size());
  p.fitted = p.replicates;
  std::erase_if(values, [](double v) { return !std::isfinite(v); });
  p.successful = static_cast<int>(values.size());
  if (p.successful < options.needed_successes(static_cast<std::size_t>(p.replicates))) {
    p.status = BootstrapStatus::too_many_failures;
    return p;
  }
  std::sort(values.begin(), values.end());
  const double alpha = 1.0 - options.confidence_level;
  p.lower = sorted_quantile(values, 0.5 * alpha);
  p.median = sorted_quantile(values, 0.5);
  p.upper = sorted_quantile(values, 1.0 - 0.5 * alpha);
  p.status = BootstrapStatus::ok;
  return p;
}

EnsembleRelaxation relaxation_of_ensemble(std::span<const TransportSeries> samples, const RelaxationOptions& options,
                                          const BootstrapOptions& bootstrap) {
  throw_if_invalid(options, "RelaxationOptions");
  throw_if_invalid(bootstrap, "BootstrapOptions");
  struct Three {
    Relaxation m, v, q;
  };
  const auto of = [&](const TransportSeries& a) {
    return Three{relaxation_of(a.time, a.mass, options), relaxation_of(a.time, mean_velocity(a), options),
                 relaxation_of(a.time, a.flux, options)};
  };
  const Three whole = of(average_samples(samples));  // throws for differing grids
  EnsembleRelaxation e;
  e.samples = static_cast<int>(samples.size());
  e.mass.curve = whole.m;
  e.velocity.curve = whole.v;
  e.flux.curve = whole.q;
  if (samples.size() < 2) {
    for (auto* q : {&e.mass, &e.velocity, &e.flux}) {
      q->entry_time.status = q->rate.status = BootstrapStatus::too_few_samples;
      q->entry_time.lower = q->entry_time.median = q->entry_time.upper = nan;
      q->rate.lower = q->rate.median = q->rate.upper = nan;
    }
    return e;
  }
  const auto replicates = static_cast<std::size_t>(bootstrap.replicates);
  // The entry times need no fit: all three from one pass over every replicate.
  std::vector<std::array<double, 3>> entry(replicates);
  for_each_resample(samples, replicates, bootstrap.seed, bootstrap.threads,
                    [&](std::size_t rep, const TransportSeries& averaged) {
                      std::vector<double> v;
                      for (int k = 0; k < 3; ++k) {
                        Relaxation r;
                        (void)settle(averaged.time, quantity(averaged, k, v), options, r);
                        entry[rep][static_cast<std::size_t>(k)] = r.entry_time;
                      }
                    });
  // The rates, one pass each: a rate's fitting stops once its failures leave no interval
  // possible (below u* = 1 m/s most rates' intervals end so, their failed fits running to
  // max_iterations, and they were most of the analysis).
  const auto rate_of = [&](int k) {
    return resample_until_hopeless(samples, replicates, bootstrap.seed, bootstrap.threads,
                                   bootstrap.needed_successes(replicates), [&](const TransportSeries& averaged) {
                                     std::vector<double> v;
                                     const Relaxation r = relaxation_of(averaged.time, quantity(averaged, k, v), options);
                                     return r.has_rate() ? r.rate.value : nan;
                                   });
  };
  int k = 0;
  for (auto* q : {&e.mass, &e.velocity, &e.flux}) {
    std::vector<double> times(replicates);
    for (std::size_t r = 0; r < replicates; ++r) times[r] = entry[r][static_cast<std::size_t>(k)];
    q->entry_time = percentile_interval(std::move(times), bootstrap);
    ResampledValues rates = rate_of(k++);
    q->rate = percentile_interval(std::move(rates.values), bootstrap);
    q->rate.fitted = static_cast<int>(rates.fitted);
  }
  return e;
}

}  // namespace saltation::analysis
