#include "analysis/plateau.hpp"

#include <fmt/core.h>

#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>

namespace saltation::analysis {
namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

struct Moments {
  double mass = 0, flux = 0, momentum = 0;
};

Moments tail_mean(const TransportSeries& s, std::size_t from, std::size_t to) {
  Moments m;
  const bool with_p = s.momentum_flux.size() == s.flux.size();
  for (std::size_t i = from; i < to; ++i) {
    m.mass += s.mass[i];
    m.flux += s.flux[i];
    m.momentum += with_p ? s.momentum_flux[i] : nan;
  }
  const double inv = 1.0 / static_cast<double>(to - from);
  return {m.mass * inv, m.flux * inv, m.momentum * inv};
}

Moments average(std::span<const Moments> per, std::size_t skip) {
  Moments a;
  for (std::size_t i = 0; i < per.size(); ++i) {
    if (i == skip) continue;
    a.mass += per[i].mass;
    a.flux += per[i].flux;
    a.momentum += per[i].momentum;
  }
  const double k = static_cast<double>(per.size() - (skip < per.size() ? 1 : 0));
  return {a.mass / k, a.flux / k, a.momentum / k};
}

// Jackknife over samples: θ from all samples, standard error from the leave-one-out values.
Estimate jackknife(std::span<const Moments> per, const std::function<double(const Moments&)>& theta) {
  const std::size_t n = per.size();
  Estimate e{theta(average(per, n)), nan, nan, nan};
  if (n < 2) return e;
  std::vector<double> loo(n);
  double mean = 0;
  for (std::size_t i = 0; i < n; ++i) mean += (loo[i] = theta(average(per, i)));
  mean /= static_cast<double>(n);
  double ss = 0;
  for (double v : loo) ss += (v - mean) * (v - mean);
  e.standard_error = std::sqrt(ss * static_cast<double>(n - 1) / static_cast<double>(n));
  const double t = student_t_quantile(0.95, static_cast<int>(n) - 1);
  e.lower = e.value - t * e.standard_error;
  e.upper = e.value + t * e.standard_error;
  return e;
}

bool is_zero(const Estimate& change, double level, const PlateauOptions& o) {
  const double tol = std::max(std::isnan(change.standard_error) ? 0.0 : o.significance * change.standard_error,
                              o.relative_tolerance * std::abs(level));
  return std::abs(change.value) <= tol;
}

}  // namespace

const char* to_string(PlateauVerdict verdict) {
  return verdict == PlateauVerdict::plateau ? "plateau" : "still_changing";
}

std::vector<std::string> PlateauOptions::validate() const {
  std::vector<std::string> problems;
  if (!(tail_fraction > 0.0 && tail_fraction <= 1.0))
    problems.push_back(fmt::format("tail_fraction = {} (must be in (0, 1])", tail_fraction));
  if (!(significance > 0.0 && std::isfinite(significance)))
    problems.push_back(fmt::format("significance = {} (must be finite and > 0)", significance));
  if (!(relative_tolerance >= 0.0 && relative_tolerance < 1.0))
    problems.push_back(fmt::format("relative_tolerance = {} (must be in [0, 1))", relative_tolerance));
  return problems;
}

PlateauEstimate estimate_plateau(std::span<const TransportSeries> samples, const PlateauOptions& options) {
  if (const auto problems = options.validate(); !problems.empty()) {
    std::string all = "invalid PlateauOptions:";
    for (const auto& p : problems) all += " " + p + ";";
    throw std::invalid_argument(all);
  }
  const TransportSeries avg = average_samples(samples);  // checks grids, throws with the sample
  const std::size_t n = avg.time.size();
  const auto tail = static_cast<std::size_t>(std::ceil(options.tail_fraction * static_cast<double>(n)));
  if (tail < 2)
    throw std::invalid_argument(fmt::format(
        "tail_fraction = {} of {} points leaves {} (need at least 2)", options.tail_fraction, n, tail));
  const std::size_t from = n - tail, mid = from + tail / 2;
  std::vector<Moments> whole, change;
  for (const auto& s : samples) {
    whole.push_back(tail_mean(s, from, n));
    const Moments a = tail_mean(s, from, mid), b = tail_mean(s, mid, n);
    change.push_back({b.mass - a.mass, b.flux - a.flux, 0.0});
  }
  PlateauEstimate p;
  p.samples = static_cast<int>(samples.size());
  p.points = static_cast<int>(tail);
  p.begin_time = avg.time[from];
  p.end_time = avg.time[n - 1];
  p.mass = jackknife(whole, [](const Moments& m) { return m.mass; });
  p.flux = jackknife(whole, [](const Moments& m) { return m.flux; });
  p.velocity = jackknife(whole, [](const Moments& m) { return m.flux / m.mass; });
  // c_v = P/(M V²) = P M / Q² with every moment averaged over the samples first (§9).
  p.velocity_shape = jackknife(whole, [](const Moments& m) { return m.momentum * m.mass / (m.flux * m.flux); });
  p.flux_change = jackknife(change, [](const Moments& m) { return m.flux; });
  p.mass_change = jackknife(change, [](const Moments& m) { return m.mass; });
  const bool flat = is_zero(p.flux_change, p.flux.value, options) && is_zero(p.mass_change, p.mass.value, options);
  p.verdict = flat ? PlateauVerdict::plateau : PlateauVerdict::still_changing;
  p.message = fmt::format(
      "late part t in [{:.4g}, {:.4g}] s: Q changes by {:.3g} ± {:.3g}, M by {:.3g} ± {:.3g} between its "
      "halves ({}: zero within {} standard errors or {} of the value){}",
      p.begin_time, p.end_time, p.flux_change.value, p.flux_change.standard_error, p.mass_change.value,
      p.mass_change.standard_error, to_string(p.verdict), options.significance, options.relative_tolerance,
      samples.size() < 2 ? "; one sample: no standard errors" : "");
  return p;
}

}  // namespace saltation::analysis
