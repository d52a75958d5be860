#include "analysis/spatial_saturation.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

#include "analysis/resampling.hpp"

namespace saltation::analysis {

namespace {
constexpr double nan = std::numeric_limits<double>::quiet_NaN();

// The flux change along the stretch, model-free: mean of its last third minus mean of its
// first third (thirds of the slabs, at least one slab each).
double change_along(std::span<const double> flux) {
  const std::size_t n = flux.size(), third = std::max<std::size_t>(1, n / 3);
  const double first = std::accumulate(flux.begin(), flux.begin() + static_cast<std::ptrdiff_t>(third), 0.0);
  const double last = std::accumulate(flux.end() - static_cast<std::ptrdiff_t>(third), flux.end(), 0.0);
  return (last - first) / static_cast<double>(third);
}

struct Fitted {
  FitSummary fit;
  double length = nan;  // L_s, NaN unless converged with L_s > 0
};

// A saturation length beyond the stretch is not measured by it: the flux would still be far
// from Q_s at its end, and L_s trades against Q_s. Such fits count as failures.
Fitted fit_mean(std::span<const double> distance, std::span<const double> flux, const SpatialFitOptions& options) {
  const double ell = options.slab_length;
  FitModel model;
  model.value = [ell](std::span<const double> p, double xi) {
    // p = (Q_s, Q_0, L_s)
    return p[0] - (p[0] - p[1]) * std::exp(-xi / p[2]) * (ell > 0.0 ? slab_average_factor(ell, p[2]) : 1.0);
  };
  // Start: Q_s from the last third, Q_0 from the nearest slab, L_s where the flux has made
  // half of its change (a quarter of the stretch if it never does).
  const std::size_t n = flux.size(), third = std::max<std::size_t>(1, n / 3);
  const double qs = std::accumulate(flux.end() - static_cast<std::ptrdiff_t>(third), flux.end(), 0.0) /
                    static_cast<double>(third);
  const double q0 = flux[0];
  double l0 = 0.25 * distance.back();
  for (std::size_t k = 0; k < n; ++k)
    if (std::abs(flux[k] - qs) <= 0.5 * std::abs(q0 - qs)) {
      l0 = std::max(distance[k] / std::log(2.0), 0.1 * distance[0] + 1e-12);
      break;
    }
  const std::vector<double> initial{qs, q0, l0};
  Fitted out;
  out.fit = fit_curve(model, distance, flux, {}, initial, options.fit);
  const double stretch = distance.back() + 0.5 * ell;
  if (out.fit.ok() && out.fit.estimates[2] > 0.0 && out.fit.estimates[2] <= stretch) out.length = out.fit.estimates[2];
  return out;
}
}  // namespace

double slab_average_factor(double slab_length, double length) {
  const double a = 0.5 * slab_length / length;
  return std::abs(a) < 1e-4 ? 1.0 + a * a / 6.0 : std::sinh(a) / a;
}

const char* to_string(SpatialFitStatus s) {
  switch (s) {
    case SpatialFitStatus::adapting: return "adapting";
    case SpatialFitStatus::no_adaptation: return "no_adaptation";
    case SpatialFitStatus::fit_failed: return "fit_failed";
    case SpatialFitStatus::invalid_input: return "invalid_input";
  }
  return "?";
}

std::vector<double> window_mean(std::span<const double> times, const std::vector<std::vector<double>>& rows,
                                double begin, double end) {
  if (rows.size() != times.size())
    throw std::invalid_argument(fmt::format("window_mean: {} times but {} rows", times.size(), rows.size()));
  std::vector<double> sum;
  std::size_t count = 0;
  for (std::size_t t = 0; t < times.size(); ++t) {
    if (times[t] < begin || times[t] > end) continue;
    if (sum.empty()) sum.assign(rows[t].size(), 0.0);
    if (rows[t].size() != sum.size()) throw std::invalid_argument("window_mean: rows of different lengths");
    for (std::size_t j = 0; j < sum.size(); ++j) sum[j] += rows[t][j];
    ++count;
  }
  if (count == 0)
    throw std::invalid_argument(fmt::format("window_mean: no sample time in [{}, {}] s", begin, end));
  for (double& v : sum) v /= static_cast<double>(count);
  return sum;
}

std::vector<double> sample_mean(std::span<const std::vector<double>> per_sample) {
  if (per_sample.empty()) return {};
  std::vector<double> sum(per_sample[0].size(), 0.0);
  for (const auto& s : per_sample) {
    if (s.size() != sum.size()) throw std::invalid_argument("sample_mean: samples of different lengths");
    for (std::size_t j = 0; j < sum.size(); ++j) sum[j] += s[j];
  }
  for (double& v : sum) v /= static_cast<double>(per_sample.size());
  return sum;
}

DownstreamSlabs downstream_of(std::span<const double> centres, double box_length, double step, double stretch) {
  std::vector<std::pair<double, std::size_t>> found;
  for (std::size_t j = 0; j < centres.size(); ++j) {
    double xi = std::fmod(centres[j] - step, box_length);
    if (xi < 0.0) xi += box_length;
    if (xi < stretch) found.emplace_back(xi, j);
  }
  std::sort(found.begin(), found.end());
  DownstreamSlabs out;
  for (const auto& [xi, j] : found) {
    out.slabs.push_back(j);
    out.distance.push_back(xi);
  }
  return out;
}

SpatialFit fit_spatial_relaxation(std::span<const double> distance, std::span<const std::vector<double>> per_sample,
                                  const SpatialFitOptions& options) {
  SpatialFit out;
  out.saturated_flux = out.step_flux = out.saturation_length = Estimate{nan, nan, nan, nan};
  out.bootstrap_length.lower = out.bootstrap_length.median = out.bootstrap_length.upper = nan;
  if (distance.size() < 4 || per_sample.size() < 2) {
    out.message = fmt::format("needs at least 4 slabs and 2 samples (has {} and {})", distance.size(), per_sample.size());
    return out;
  }
  for (const auto& s : per_sample)
    if (s.size() != distance.size()) {
      out.message = fmt::format("a sample has {} values for {} slabs", s.size(), distance.size());
      return out;
    }
  out.distance.assign(distance.begin(), distance.end());
  out.flux = sample_mean(per_sample);
  const std::size_t n = per_sample.size(), replicates = static_cast<std::size_t>(options.bootstrap.replicates);
  std::vector<double> changes(replicates), lengths(replicates, nan);
  std::vector<std::vector<double>> picked(n);
  std::vector<std::vector<double>> means(replicates);
  for (std::size_t r = 0; r < replicates; ++r) {
    const auto idx = resample_indices(options.bootstrap.seed, r, n);
    for (std::size_t k = 0; k < n; ++k) picked[k] = per_sample[idx[k]];
    means[r] = sample_mean(picked);
    changes[r] = change_along(means[r]);
  }
  out.change = percentile_interval(changes, options.bootstrap);
  if (!out.change.ok() || (out.change.lower <= 0.0 && out.change.upper >= 0.0)) {
    out.status = SpatialFitStatus::no_adaptation;
    out.message = fmt::format("the flux changes along the stretch by {:.3g} [{:.3g}, {:.3g}] kg/(m s): not "
                              "distinguishable from zero", change_along(out.flux), out.change.lower, out.change.upper);
    return out;
  }
  const Fitted mean_fit = fit_mean(distance, out.flux, options);
  out.fit = mean_fit.fit;
  if (!std::isfinite(mean_fit.length)) {
    out.status = SpatialFitStatus::fit_failed;
    out.message = out.fit.ok() ? fmt::format("the fit to the sample mean gives L_s = {:.3g} m, not in (0, {:.3g}] m "
                                             "(the stretch)", out.fit.estimates[2], distance.back() + 0.5 * options.slab_length)
                               : fmt::format("the fit to the sample mean ended with {} ({})", to_string(out.fit.status),
                                             out.fit.message);
    return out;
  }
  out.saturated_flux = parameter_estimate(out.fit, 0);
  out.step_flux = parameter_estimate(out.fit, 1);
  out.saturation_length = parameter_estimate(out.fit, 2);
  for (std::size_t r = 0; r < replicates; ++r) lengths[r] = fit_mean(distance, means[r], options).length;
  out.bootstrap_length = percentile_interval(lengths, options.bootstrap);
  if (!out.bootstrap_length.ok()) {
    out.status = SpatialFitStatus::fit_failed;
    out.message = fmt::format("L_s = {:.3g} m from the sample mean, but only {} of {} resampled means give an L_s "
                              "within the stretch: no interval", mean_fit.length, out.bootstrap_length.successful,
                              out.bootstrap_length.replicates);
    return out;
  }
  out.status = SpatialFitStatus::adapting;
  return out;
}

}  // namespace saltation::analysis
