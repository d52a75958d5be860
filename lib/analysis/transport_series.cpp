#include "analysis/transport_series.hpp"

#include <fmt/core.h>

#include <limits>
#include <numeric>
#include <stdexcept>

namespace saltation::analysis {

std::vector<double> mean_velocity(const TransportSeries& series) {
  if (series.mass.size() != series.flux.size())
    throw std::invalid_argument(fmt::format("mass has {} points but flux has {} (must match)",
                                            series.mass.size(), series.flux.size()));
  std::vector<double> v(series.mass.size());
  for (std::size_t i = 0; i < v.size(); ++i)
    v[i] = series.mass[i] > 0.0 ? series.flux[i] / series.mass[i]
                                : std::numeric_limits<double>::quiet_NaN();
  return v;
}

TransportSeries average_samples(std::span<const TransportSeries> samples,
                                std::span<const std::size_t> indices) {
  if (samples.empty() || indices.empty())
    throw std::invalid_argument("average_samples: no samples (need at least 1)");
  const TransportSeries& first = samples[indices[0]];
  const std::size_t n = first.time.size();
  bool with_momentum = true;
  for (std::size_t s : indices) {
    if (s >= samples.size())
      throw std::invalid_argument(fmt::format("sample index {} (must be < {})", s, samples.size()));
    const auto& x = samples[s];
    if (x.time.size() != n || x.mass.size() != n || x.flux.size() != n)
      throw std::invalid_argument(fmt::format(
          "sample {}: time/mass/flux have {}/{}/{} points (every sample needs {})", s,
          x.time.size(), x.mass.size(), x.flux.size(), n));
    for (std::size_t i = 0; i < n; ++i)
      if (x.time[i] != first.time[i])
        throw std::invalid_argument(fmt::format(
            "sample {}: time[{}] = {} s differs from {} s (samples need one time grid)", s, i,
            x.time[i], first.time[i]));
    with_momentum = with_momentum && x.momentum_flux.size() == n;
  }
  TransportSeries avg;
  avg.time = first.time;
  avg.mass.assign(n, 0.0);
  avg.flux.assign(n, 0.0);
  if (with_momentum) avg.momentum_flux.assign(n, 0.0);
  // Samples are summed in the order given, so the result is reproducible bit for bit.
  for (std::size_t s : indices) {
    const auto& x = samples[s];
    for (std::size_t i = 0; i < n; ++i) {
      avg.mass[i] += x.mass[i];
      avg.flux[i] += x.flux[i];
      if (with_momentum) avg.momentum_flux[i] += x.momentum_flux[i];
    }
  }
  const double inv = 1.0 / static_cast<double>(indices.size());
  for (std::size_t i = 0; i < n; ++i) {
    avg.mass[i] *= inv;
    avg.flux[i] *= inv;
    if (with_momentum) avg.momentum_flux[i] *= inv;
  }
  return avg;
}

TransportSeries average_samples(std::span<const TransportSeries> samples) {
  std::vector<std::size_t> all(samples.size());
  std::iota(all.begin(), all.end(), std::size_t{0});
  return average_samples(samples, all);
}

std::vector<double> travelled_distance(std::span<const double> time, std::span<const double> velocity) {
  if (time.size() != velocity.size())
    throw std::invalid_argument(fmt::format("time has {} points but velocity has {} (must match)",
                                            time.size(), velocity.size()));
  std::vector<double> x(time.size(), 0.0);
  for (std::size_t i = 1; i < time.size(); ++i)
    x[i] = x[i - 1] + 0.5 * (velocity[i] + velocity[i - 1]) * (time[i] - time[i - 1]);
  return x;
}

}  // namespace saltation::analysis
