#include "analysis/transport_input.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <map>
#include <stdexcept>
#include <vector>

#include "io/h5_file.hpp"

namespace saltation::analysis {
namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  const auto e = s.find_last_not_of(" \t\r");
  return b == std::string::npos ? std::string{} : s.substr(b, e - b + 1);
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::size_t start = 0;
  for (;;) {
    const auto comma = line.find(',', start);
    out.push_back(trim(line.substr(start, comma == std::string::npos ? std::string::npos : comma - start)));
    if (comma == std::string::npos) return out;
    start = comma + 1;
  }
}

}  // namespace

TransportSeries read_transport_csv(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(fmt::format("{}: cannot open for reading", path.string()));
  const std::map<std::string, std::string> aliases{
      {"t", "t"}, {"time", "t"}, {"M", "M"}, {"mass", "M"}, {"Q", "Q"}, {"flux", "Q"},
      {"V", "V"}, {"velocity", "V"}, {"P", "P"}, {"momentum_flux", "P"}};
  std::map<std::string, std::vector<double>> columns;
  std::vector<std::string> header;
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    const std::string t = trim(line);
    if (t.empty() || t[0] == '#') continue;
    const auto fields = split(t);
    if (header.empty()) {
      for (const auto& f : fields) {
        const auto it = aliases.find(f);
        header.push_back(it == aliases.end() ? f : it->second);
      }
      for (const char* need : {"t", "M", "Q"})
        if (std::find(header.begin(), header.end(), need) == header.end())
          throw std::runtime_error(fmt::format(
              "{}:{}: header has no column '{}' (need t|time, M|mass, Q|flux; optional V, P)",
              path.string(), line_no, need));
      continue;
    }
    if (fields.size() != header.size())
      throw std::runtime_error(fmt::format("{}:{}: {} fields, header has {} columns", path.string(),
                                           line_no, fields.size(), header.size()));
    for (std::size_t c = 0; c < fields.size(); ++c) {
      double v = 0;
      const auto& f = fields[c];
      const auto [ptr, ec] = std::from_chars(f.data(), f.data() + f.size(), v);
      if (ec != std::errc{} || ptr != f.data() + f.size())
        throw std::runtime_error(fmt::format("{}:{}: column '{}' value '{}' is not a number",
                                             path.string(), line_no, header[c], f));
      columns[header[c]].push_back(v);
    }
  }
  if (header.empty()) throw std::runtime_error(fmt::format("{}: no header line", path.string()));
  TransportSeries s;
  s.time = columns["t"];
  s.mass = columns["M"];
  s.flux = columns["Q"];
  if (columns.count("P")) s.momentum_flux = columns["P"];
  if (columns.count("V")) {
    const auto v = mean_velocity(s);
    for (std::size_t i = 0; i < v.size(); ++i)
      if (s.mass[i] != 0.0 && std::abs(v[i] - columns["V"][i]) > 1e-6 * std::abs(v[i]) + 1e-12)
        throw std::runtime_error(fmt::format(
            "{}: row {}: V = {} m/s differs from Q/M = {} m/s (V must be Q/M of the same row)",
            path.string(), i + 1, columns["V"][i], v[i]));
  }
  return s;
}

TransportSeries read_transport_hdf5(const std::filesystem::path& path) {
  const io::H5File f = io::H5File::open_read(path);
  for (const char* d : {"/timeseries/time", "/timeseries/M", "/timeseries/Q"})
    if (!f.exists(d))
      throw std::runtime_error(fmt::format("{}: no dataset {} (need /timeseries/time, M, Q)", path.string(), d));
  TransportSeries s;
  s.time = f.read_vector("/timeseries/time");
  s.mass = f.read_vector("/timeseries/M");
  s.flux = f.read_vector("/timeseries/Q");
  return s;
}

DroppedRows drop_rows_without_mass(std::vector<TransportSeries>& samples) {
  DroppedRows dropped;
  if (samples.empty()) return dropped;
  const std::size_t n = samples.front().time.size();
  for (const auto& s : samples)
    if (s.time.size() != n || s.mass.size() != n || s.flux.size() != n) return dropped;
  std::vector<bool> keep(n, true);
  for (const auto& s : samples)
    for (std::size_t i = 0; i < n; ++i) keep[i] = keep[i] && s.mass[i] != 0.0;
  for (std::size_t i = 0; i < n; ++i)
    if (!keep[i]) {
      if (dropped.count == 0) dropped.first_time = samples.front().time[i];
      dropped.last_time = samples.front().time[i];
      ++dropped.count;
    }
  if (dropped.count == 0) return dropped;
  const auto filter = [&keep](std::vector<double>& v) {
    if (v.size() != keep.size()) return;
    std::size_t out = 0;
    for (std::size_t i = 0; i < v.size(); ++i)
      if (keep[i]) v[out++] = v[i];
    v.resize(out);
  };
  for (auto& s : samples) {
    filter(s.time);
    filter(s.mass);
    filter(s.flux);
    filter(s.momentum_flux);
  }
  return dropped;
}

TransportSeries read_transport_series(const std::filesystem::path& path) {
  const auto ext = path.extension().string();
  if (ext == ".h5" || ext == ".hdf5") return read_transport_hdf5(path);
  return read_transport_csv(path);
}

}  // namespace saltation::analysis
