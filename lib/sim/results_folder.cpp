#include "sim/results_folder.hpp"

#include <fmt/core.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <sstream>
#include <stdexcept>

#include "io/h5_file.hpp"
#include "sim/run_files.hpp"

namespace saltation::sim {
namespace {
// "k = v (this run: w)" for each difference.
std::vector<std::string> describe(const std::vector<ConfigDifference>& differences) {
  std::vector<std::string> out;
  for (const auto& d : differences) out.push_back(fmt::format("{} = {} (this run: {})", d.key, d.found, d.wanted));
  return out;
}
}  // namespace

std::filesystem::path default_reproduction_folder(std::string_view preset) {
  if (preset == "full") return "results/paper-reproduction";
  return std::filesystem::path("results") / (std::string(preset) + "-reproduction");
}

std::string results_conflict(const ResultsIdentity& found, const ResultsIdentity& wanted) {
  std::vector<std::string> differences;
  if (!found.preset.empty() && !wanted.preset.empty() && found.preset != wanted.preset)
    differences.push_back(fmt::format("preset '{}' (this run: '{}')", found.preset, wanted.preset));
  if (found.samples > 0 && wanted.samples > 0 && found.samples != wanted.samples)
    differences.push_back(fmt::format("{} samples per u* (this run: {})", found.samples, wanted.samples));
  if (!found.shear_velocities.empty() && !wanted.shear_velocities.empty() &&
      found.shear_velocities != wanted.shear_velocities)
    differences.push_back(fmt::format("u* = [{}] m/s (this run: [{}] m/s)", fmt::join(found.shear_velocities, ", "),
                                      fmt::join(wanted.shear_velocities, ", ")));
  for (auto& d : describe(config_differences(found.config, wanted.config))) differences.push_back(std::move(d));
  if (differences.empty()) return "";
  return fmt::format("it holds results made with {}", fmt::join(differences, "; "));
}

std::map<std::string, std::string> toml_key_values(std::string_view toml_text) {
  std::map<std::string, std::string> out;
  std::istringstream in{std::string(toml_text)};
  std::string line, section;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (line[0] == '[') {
      section = line.substr(1, line.find(']') - 1);
      continue;
    }
    if (const auto eq = line.find(" = "); eq != std::string::npos)
      out[section + "." + line.substr(0, eq)] = line.substr(eq + 3);
  }
  return out;
}

std::vector<ConfigDifference> config_differences(const std::map<std::string, std::string>& found,
                                                 const std::map<std::string, std::string>& wanted) {
  std::vector<ConfigDifference> out;
  for (const auto& [key, value] : found)
    if (const auto it = wanted.find(key); it != wanted.end() && it->second != value)
      out.push_back({key, value, it->second});
  return out;
}

std::vector<ConfigDifference> config_differences(std::string_view found_toml, std::string_view wanted_toml) {
  return config_differences(toml_key_values(found_toml), toml_key_values(wanted_toml));
}

std::string file_config_conflict(const std::filesystem::path& file, std::string_view wanted_toml,
                                 bool unreadable_is_conflict) {
  std::string found;
  try {
    const io::H5File f = io::H5File::open_read(file);
    if (!f.exists("/provenance/config")) throw std::runtime_error("no /provenance/config");
    found = f.read_string("/provenance/config");
  } catch (const std::exception& e) {
    if (!unreadable_is_conflict) return "";
    return fmt::format("{}: cannot read the configuration it was made with ({}); move it away", file.string(),
                       e.what());
  }
  const auto differences = config_differences(found, wanted_toml);
  if (differences.empty()) return "";
  return fmt::format("{}: made with {}", file.string(), fmt::join(describe(differences), "; "));
}

std::filesystem::path move_results_aside(const std::filesystem::path& folder) {
  std::filesystem::path from = folder.lexically_normal();
  if (from.filename().empty()) from = from.parent_path();  // "q1/" -> "q1"
  std::string stamp = utc_now();                            // 2026-12-18T10:15:30Z
  std::erase_if(stamp, [](char c) { return c == '-' || c == ':'; });
  const std::string base = from.filename().string() + ".replaced-" + stamp;
  std::filesystem::path to = from.parent_path() / base;
  for (int k = 2; std::filesystem::exists(to); ++k) to = from.parent_path() / fmt::format("{}-{}", base, k);
  std::filesystem::rename(from, to);
  return to;
}

}  // namespace saltation::sim
