#include "ensemble/profile_reduction.hpp"

#include <cmath>
#include <fmt/core.h>
#include <stdexcept>
#include <string>

namespace saltation::ensemble {
namespace {

// Profile matrices are (profile times × height bins); the dynamics' h is one column.
constexpr const char* kMatrices[] = {"density", "momentum", "second_moment", "wind"};

struct MeanSpread {
  Eigen::MatrixXd mean, spread;
};

// Element-wise sample mean and standard deviation (n − 1) of equally shaped matrices, summed
// in the given order (the order fixes the bits).
MeanSpread mean_spread(const std::vector<Eigen::MatrixXd>& xs) {
  const auto n = static_cast<double>(xs.size());
  MeanSpread r{Eigen::MatrixXd::Zero(xs[0].rows(), xs[0].cols()), Eigen::MatrixXd::Zero(xs[0].rows(), xs[0].cols())};
  for (const auto& x : xs) r.mean += x;
  r.mean /= n;
  if (xs.size() < 2) return r;
  for (const auto& x : xs) r.spread += (x - r.mean).cwiseAbs2();
  r.spread = (r.spread / (n - 1.0)).cwiseSqrt();
  return r;
}

Eigen::MatrixXd as_column(const std::vector<double>& v) {
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

std::vector<double> as_vector(const Eigen::MatrixXd& m) { return {m.data(), m.data() + m.size()}; }

}  // namespace

double plateau_begin_time(const std::vector<double>& series_time, double tail_fraction) {
  if (series_time.empty()) throw std::runtime_error("plateau_begin_time: an empty time series");
  const std::size_t n = series_time.size();
  const auto tail = std::min(n, static_cast<std::size_t>(std::ceil(tail_fraction * static_cast<double>(n))));
  return series_time[n - std::max<std::size_t>(1, tail)];
}

void reduce_profiles(const std::vector<io::H5File>& files, const std::vector<std::filesystem::path>& names,
                     io::H5File& out, io::H5File& time_resolved, double plateau_begin) {
  const io::H5File& first = files[0];
  const std::vector<double> times = first.read_vector("/profiles/time");
  for (std::size_t s = 1; s < files.size(); ++s)
    if (files[s].read_vector("/profiles/time") != times)
      throw std::runtime_error(fmt::format("{}: its profile times differ from those of {}; the runs of one "
                                           "ensemble must share the schedule",
                                           names[s].string(), names[0].string()));
  out.write("/profiles/z", first.read_vector("/profiles/z"), "m");
  out.write("/profiles/time", times, "s");
  if (first.has_attribute("/profiles", "bin_height"))
    out.set_attribute("/profiles", "bin_height", first.attribute_double("/profiles", "bin_height"));

  // The profile rows of the plateau window.
  std::vector<Eigen::Index> window;
  for (std::size_t k = 0; k < times.size(); ++k)
    if (times[k] >= plateau_begin) window.push_back(static_cast<Eigen::Index>(k));

  // Each sample's average over the window, then the samples' mean and spread.
  const auto saturated = [&](const std::vector<Eigen::MatrixXd>& per_sample) {
    std::vector<Eigen::MatrixXd> averaged;
    for (const auto& x : per_sample) {
      Eigen::MatrixXd sum = Eigen::MatrixXd::Zero(1, x.cols());
      for (const Eigen::Index k : window) sum += x.row(k);
      averaged.push_back(sum / static_cast<double>(window.size()));
    }
    return mean_spread(averaged);
  };

  for (const char* name : kMatrices) {
    const std::string path = std::string("/profiles/") + name;
    const std::string units = first.attribute_string(path, "units");
    std::vector<Eigen::MatrixXd> per_sample;
    for (std::size_t s = 0; s < files.size(); ++s) {
      per_sample.push_back(files[s].read_matrix(path));
      if (per_sample.back().rows() != per_sample[0].rows() || per_sample.back().cols() != per_sample[0].cols())
        throw std::runtime_error(fmt::format("{}: {} is {} x {}, in {} {} x {}", names[s].string(), path,
                                             per_sample.back().rows(), per_sample.back().cols(), names[0].string(),
                                             per_sample[0].rows(), per_sample[0].cols()));
    }
    const MeanSpread at_each_time = mean_spread(per_sample);
    time_resolved.write_matrix(path, at_each_time.mean, {.units = units});
    time_resolved.write_matrix(std::string("/profiles_std/") + name, at_each_time.spread, {.units = units});
    if (window.empty()) continue;
    const MeanSpread plateau = saturated(per_sample);
    out.write(std::string("/profiles_saturated/") + name, as_vector(plateau.mean), units);
    out.write(std::string("/profiles_saturated_std/") + name, as_vector(plateau.spread), units);
  }
  // The dynamics' h at each profile time, so that z − h can be drawn (files of other
  // writers may lack it).
  const bool with_h = first.exists("/profiles/bed_height");
  if (with_h) {
    std::vector<Eigen::MatrixXd> per_sample;
    for (const auto& f : files) per_sample.push_back(as_column(f.read_vector("/profiles/bed_height")));
    const MeanSpread at_each_time = mean_spread(per_sample);
    out.write("/profiles/bed_height", as_vector(at_each_time.mean), "m");
    out.write("/profiles_std/bed_height", as_vector(at_each_time.spread), "m");
    if (!window.empty()) {
      const MeanSpread plateau = saturated(per_sample);
      out.set_attribute("/profiles_saturated", "bed_height", plateau.mean(0, 0));
      out.set_attribute("/profiles_saturated", "bed_height_std", plateau.spread(0, 0));
    }
  }
  if (window.empty()) return;
  out.set_attribute("/profiles_saturated", "begin_time", plateau_begin);
  out.set_attribute("/profiles_saturated", "first_profile_time", times[static_cast<std::size_t>(window.front())]);
  out.set_attribute("/profiles_saturated", "last_profile_time", times[static_cast<std::size_t>(window.back())]);
  out.set_attribute("/profiles_saturated", "profiles", static_cast<std::int64_t>(window.size()));
}

}  // namespace saltation::ensemble
