#include "space/stretch_state.hpp"

#include <cmath>
#include <limits>
#include <numeric>

#include "analysis/spatial_saturation.hpp"

namespace saltation::space {

namespace {
SampleMean over_samples(const std::vector<double>& v) {
  const double n = static_cast<double>(v.size());
  const double mean = std::accumulate(v.begin(), v.end(), 0.0) / n;
  double ss = 0.0;
  for (const double x : v) ss += (x - mean) * (x - mean);
  return {mean, v.size() < 2 ? std::numeric_limits<double>::quiet_NaN() : std::sqrt(ss / (n - 1.0) / n)};
}

// Mean of the slab values whose centre lies in [begin, end).
double over_slabs(const std::vector<double>& x, const std::vector<double>& values, double begin, double end) {
  double sum = 0.0, count = 0.0;
  for (std::size_t j = 0; j < x.size(); ++j)
    if (x[j] >= begin && x[j] < end) {
      sum += values[j];
      count += 1.0;
    }
  return sum / count;
}

struct Triple {
  std::vector<double> flux, mass, velocity;
};
}  // namespace

StretchState stretch_state(const std::vector<SlabRecord>& samples, double window_begin, double window_end,
                           double begin, double end) {
  Triple t;
  for (const auto& r : samples) {
    t.flux.push_back(over_slabs(r.x, analysis::window_mean(r.times, r.flux, window_begin, window_end), begin, end));
    t.mass.push_back(over_slabs(r.x, analysis::window_mean(r.times, r.mass, window_begin, window_end), begin, end));
    t.velocity.push_back(t.flux.back() / t.mass.back());
  }
  return {begin, end, over_samples(t.flux), over_samples(t.mass), over_samples(t.velocity)};
}

WindowDrift window_drift(const std::vector<SlabRecord>& samples, double window_begin, double window_end) {
  const double middle = 0.5 * (window_begin + window_end);
  Triple change;
  const double all = std::numeric_limits<double>::infinity();
  for (const auto& r : samples) {
    const auto box = [&](const std::vector<std::vector<double>>& rows, double a, double b) {
      return over_slabs(r.x, analysis::window_mean(r.times, rows, a, b), -all, all);
    };
    const double q0 = box(r.flux, window_begin, middle), m0 = box(r.mass, window_begin, middle);
    const double q1 = box(r.flux, middle, window_end), m1 = box(r.mass, middle, window_end);
    change.flux.push_back(q1 - q0);
    change.mass.push_back(m1 - m0);
    change.velocity.push_back(q1 / m1 - q0 / m0);
  }
  return {over_samples(change.flux), over_samples(change.mass), over_samples(change.velocity)};
}

}  // namespace saltation::space
