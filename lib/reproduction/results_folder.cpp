#include "reproduction/results_folder.hpp"

#include <fmt/core.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "reproduction/analysis_plan.hpp"

namespace saltation::reproduction {
namespace {
constexpr std::size_t kFilesListed = 20;  // a full sweep may hold hundreds
}  // namespace

std::optional<sim::ResultsIdentity> read_results_identity(const std::filesystem::path& folder) {
  const auto fits = folder / "fits.json";
  if (!std::filesystem::exists(fits)) return std::nullopt;  // an interrupted run: its files are checked one by one
  sim::ResultsIdentity found;
  std::ifstream in(fits);
  const nlohmann::json j = nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded())
    throw std::runtime_error(fmt::format("{}: not valid JSON; move it away or give --force", fits.string()));
  // Formats 1 (no format_version) and 2 hold the identity alike; a newer one may not.
  if (const int version = j.value("format_version", 1); version > kFitsFormatVersion)
    throw std::runtime_error(fmt::format("{}: format_version {} is newer than this build reads ({}); move it away "
                                         "or give --force", fits.string(), version, kFitsFormatVersion));
  if (j.contains("run_info") && j["run_info"].contains("preset")) found.preset = j["run_info"]["preset"];
  if (j.contains("config")) found.config = sim::toml_key_values(j["config"].get<std::string>());
  if (j.contains("samples")) found.samples = j["samples"].get<std::size_t>();
  if (j.contains("points"))
    for (const auto& p : j["points"]) found.shear_velocities.push_back(p["shear_velocity"].get<double>());
  return found;
}

std::optional<MovedAside> check_results_folder(const std::filesystem::path& folder, const sim::ResultsIdentity& wanted,
                                               const std::vector<std::string>& file_conflicts, bool force) {
  std::string found;
  try {
    if (const auto identity = read_results_identity(folder)) found = sim::results_conflict(*identity, wanted);
  } catch (const std::runtime_error& e) {
    if (!force) throw;
    found = e.what();  // an unreadable fits.json does not belong either
  }
  return check_results_folder(folder, std::move(found), file_conflicts, force);
}

std::optional<MovedAside> check_results_folder(const std::filesystem::path& folder, std::string found,
                                               const std::vector<std::string>& file_conflicts, bool force) {
  if (!file_conflicts.empty()) {
    found += fmt::format("{}{} file(s) made with another configuration than this run's:", found.empty() ? "" : "; ",
                         file_conflicts.size());
    for (std::size_t k = 0; k < file_conflicts.size() && k < kFilesListed; ++k) found += "\n  - " + file_conflicts[k];
    if (file_conflicts.size() > kFilesListed)
      found += fmt::format("\n  - ... and {} more", file_conflicts.size() - kFilesListed);
  }
  if (found.empty()) return std::nullopt;
  const std::string message = fmt::format("{}: {}", folder.string(), found);
  if (!force)
    throw std::runtime_error(fmt::format("refusing to write over {}\nChoose another folder with --out, or give "
                                         "--force to move the whole folder aside to {}.replaced-<UTC time> and "
                                         "start afresh",
                                         message, folder.string()));
  return MovedAside{sim::move_results_aside(folder), message};
}

}  // namespace saltation::reproduction
