#pragma once
// What an existing `saltation reproduce` results folder was made with (its fits.json), for
// sim::results_conflict (issue 16), and what to do when it, or any file the run would
// reuse, was made otherwise (issue 28): refuse, or when forced move the folder aside.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "sim/config.hpp"
#include "sim/results_folder.hpp"

namespace saltation::reproduction {

/// The identity of the results in `folder` (its fits.json), or nothing when it has none.
[[nodiscard]] std::optional<sim::ResultsIdentity> read_results_identity(const std::filesystem::path& folder);

/// A folder moved aside by check_results_folder.
struct MovedAside {
  std::filesystem::path to;  ///< the sibling <folder>.replaced-<UTC time>
  std::string reason;        ///< "<folder>: " and everything found that did not belong
};

/// Checks `folder` before a reproduction made as `wanted` writes to it: its fits.json
/// (results_conflict) and `file_conflicts`, the files of the run's plan made with another
/// configuration (sim::file_config_conflict, ensemble::sweep_conflicts). When anything
/// does not belong, throws std::runtime_error naming the folder, everything found and how
/// to proceed (--out, --force), unless `force`: then it moves the folder aside whole
/// (sim::move_results_aside) and returns where it went and why.
std::optional<MovedAside> check_results_folder(const std::filesystem::path& folder, const sim::ResultsIdentity& wanted,
                                               const std::vector<std::string>& file_conflicts, bool force);

/// As above for a folder whose identity is recorded elsewhere than in fits.json (e.g.
/// `saltation space`'s space-record.json): `identity_conflict` is what sim::results_conflict
/// found ("" when nothing, or nothing recorded yet).
std::optional<MovedAside> check_results_folder(const std::filesystem::path& folder, std::string identity_conflict,
                                               const std::vector<std::string>& file_conflicts, bool force);

}  // namespace saltation::reproduction
