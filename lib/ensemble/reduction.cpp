#include "ensemble/reduction.hpp"

#include <cmath>
#include <fmt/core.h>
#include <map>
#include <stdexcept>

#include "ensemble/profile_reduction.hpp"
#include "io/h5_file.hpp"
#include "sim/provenance_file.hpp"

namespace saltation::ensemble {
namespace {

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (start <= s.size()) {
    const auto end = s.find(sep, start);
    out.push_back(s.substr(start, end == std::string::npos ? std::string::npos : end - start));
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return out;
}

bool is_per_sample_curve(const std::string& name) {
  for (const char* prefix : {"M", "Q", "V", "Mvx2", "Mvz2", "Mz", "time", "bed_height"})
    if (name == prefix || name.rfind(std::string(prefix) + "_", 0) == 0) return true;
  return name == "grains_above_bed";
}

// Both files name the samples they came from and the run that made them.
void describe(io::H5File& f, const char* kind, std::size_t samples, const sim::Provenance& provenance,
              const std::string& sources) {
  f.set_attribute("/", "kind", kind);
  f.set_attribute("/", "format_version", kEnsembleFormatVersion);
  f.set_attribute("/", "samples", static_cast<std::int64_t>(samples));
  sim::write_provenance(f, provenance);
  f.write_string("/provenance/sample_files", sources);
}

}  // namespace

std::filesystem::path samples_file(const std::filesystem::path& ensemble_file) {
  std::filesystem::path p = ensemble_file;
  return p.replace_extension(".samples" + ensemble_file.extension().string());
}

io::H5File open_samples(const std::filesystem::path& ensemble_file) {
  if (const auto companion = samples_file(ensemble_file); std::filesystem::exists(companion))
    return io::H5File::open_read(companion);
  io::H5File f = io::H5File::open_read(ensemble_file);
  if (!f.exists("/samples"))
    throw std::runtime_error(fmt::format("{}: the per-sample curves are in {}, which does not exist (it is not "
                                         "committed with a results folder; run the sweep's command without "
                                         "--analysis-only to simulate or re-reduce it)",
                                         ensemble_file.string(), samples_file(ensemble_file).string()));
  return f;
}

void reduce_samples(const std::vector<std::filesystem::path>& sample_files,
                    const std::filesystem::path& output, const sim::Provenance& provenance) {
  if (sample_files.empty()) throw std::runtime_error("reduce_samples: no sample files");
  std::vector<io::H5File> files;
  for (const auto& p : sample_files) files.push_back(io::H5File::open_read(p));
  const auto names = split(files[0].attribute_string("/timeseries", "order"), ',');
  const std::size_t n = files.size();

  std::string sources;
  for (const auto& p : sample_files) sources += p.filename().string() + "\n";
  io::H5File out = io::H5File::create(output);
  describe(out, "saltation-ensemble", n, provenance, sources);
  out.set_attribute("/", "samples_file", samples_file(output).filename().string());
  io::H5File detail = io::H5File::create(samples_file(output));
  describe(detail, "saltation-ensemble-samples", n, provenance, sources);
  detail.set_attribute("/", "ensemble_file", output.filename().string());

  std::vector<double> reference_time = files[0].read_vector("/timeseries/time");
  std::map<std::string, std::vector<double>> means;
  for (const auto& name : names) {
    const std::string path = "/timeseries/" + name;
    const std::string units = files[0].attribute_string(path, "units");
    Eigen::MatrixXd rows(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(reference_time.size()));
    for (std::size_t s = 0; s < n; ++s) {
      const auto v = files[s].read_vector(path);
      if (v.size() != reference_time.size())
        throw std::runtime_error(fmt::format("{}: {} has {} samples in time, the first file {}; the "
                                             "runs of one ensemble must share the sampling",
                                             sample_files[s].string(), path, v.size(), reference_time.size()));
      for (std::size_t t = 0; t < v.size(); ++t) rows(static_cast<Eigen::Index>(s), static_cast<Eigen::Index>(t)) = v[t];
    }
    std::vector<double> mean(reference_time.size()), spread(reference_time.size());
    for (Eigen::Index t = 0; t < rows.cols(); ++t) {
      double sum = 0.0;
      for (Eigen::Index s = 0; s < rows.rows(); ++s) sum += rows(s, t);
      const double m = sum / static_cast<double>(n);
      double ss = 0.0;
      for (Eigen::Index s = 0; s < rows.rows(); ++s) ss += (rows(s, t) - m) * (rows(s, t) - m);
      mean[static_cast<std::size_t>(t)] = m;
      spread[static_cast<std::size_t>(t)] = n > 1 ? std::sqrt(ss / static_cast<double>(n - 1)) : 0.0;
    }
    if (name == "time" && rows.rows() > 1 && (rows.rowwise() - rows.row(0)).cwiseAbs().maxCoeff() > 0.0)
      throw std::runtime_error("the sample files' time grids differ; they cannot be averaged");
    means[name] = mean;
    out.write("/timeseries_std/" + name, spread, units);
    if (is_per_sample_curve(name)) detail.write_matrix("/samples/" + name, rows, {.units = units});
  }
  // V = <Q>/<M> from the averaged M and Q (model.md §8), not the mean of per-sample V.
  for (const auto& name : names) {
    if (name == "V" || name.rfind("V_", 0) == 0) {
      const std::string suffix = name.substr(1);
      const auto& m = means.at("M" + suffix);
      const auto& q = means.at("Q" + suffix);
      for (std::size_t t = 0; t < m.size(); ++t) means[name][t] = m[t] > 0.0 ? q[t] / m[t] : 0.0;
    }
  }
  for (const auto& name : names)
    out.write("/timeseries/" + name, means.at(name), files[0].attribute_string("/timeseries/" + name, "units"));
  std::string order;
  for (const auto& name : names) order += (order.empty() ? "" : ",") + name;
  out.set_attribute("/timeseries", "order", order);
  if (files[0].has_attribute("/timeseries", "selections"))
    out.set_attribute("/timeseries", "selections", files[0].attribute_string("/timeseries", "selections"));

  reduce_profiles(files, sample_files, out, detail, plateau_begin_time(reference_time));
  // The companion first: an ensemble file on disk always has its samples beside it.
  detail.commit();
  out.commit();
}

}  // namespace saltation::ensemble
