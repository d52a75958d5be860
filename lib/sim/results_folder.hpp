#pragma once
// Which results folder a reproduction writes to, and whether a folder already holds
// results made otherwise (issue 16): a quick pipeline check must never overwrite the
// committed full reproduction without saying so. A folder holds exactly one configuration
// (issue 28): every file a run would reuse is compared with the configuration it must have.
#include <cstddef>
#include <filesystem>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace saltation::sim {

/// What a set of results was made with. Empty fields are unknown and not compared.
struct ResultsIdentity {
  std::string preset;                          ///< "full", "quick"
  std::map<std::string, std::string> config;   ///< "section.key" -> its TOML value
  std::vector<double> shear_velocities;        ///< the sweep's u* [m/s]
  std::size_t samples = 0;                     ///< samples per u*
};

/// The default folder for a preset: the full reproduction's committed folder
/// results/paper-reproduction, and results/<preset>-reproduction for any other preset.
[[nodiscard]] std::filesystem::path default_reproduction_folder(std::string_view preset);

/// "" when results made as `wanted` may be written over (or beside) results made as
/// `found`; otherwise what differs, each difference naming the found and the wanted value.
/// Configuration keys present in only one of the two (a key added by a newer build) are
/// not differences.
[[nodiscard]] std::string results_conflict(const ResultsIdentity& found, const ResultsIdentity& wanted);

/// "section.key" -> value of every `key = value` line of TOML as the configuration
/// recorded in every output (/provenance/config) writes it.
[[nodiscard]] std::map<std::string, std::string> toml_key_values(std::string_view toml_text);

/// One key whose value differs between two configurations.
struct ConfigDifference {
  std::string key;     ///< "contact.restitution"
  std::string found;   ///< its TOML value in the existing file
  std::string wanted;  ///< its TOML value in this run's configuration
};

/// The keys on which two configurations (TOML text, as recorded in /provenance/config)
/// differ, in key order. Keys present in only one of them are not differences, as in
/// results_conflict: a key added by a newer build does not invalidate older files.
[[nodiscard]] std::vector<ConfigDifference> config_differences(const std::map<std::string, std::string>& found,
                                                               const std::map<std::string, std::string>& wanted);
[[nodiscard]] std::vector<ConfigDifference> config_differences(std::string_view found_toml,
                                                               std::string_view wanted_toml);

/// "" when the HDF5 file's /provenance/config agrees with `wanted_toml` (config_differences
/// finds nothing); otherwise "<file>: made with k = v (this run: w); ..." naming every
/// differing key. A file that cannot be read or has no /provenance/config gives a message
/// naming it and why, or "" if not `unreadable_is_conflict` (for a file whose own reader
/// fails naming it). Never throws.
[[nodiscard]] std::string file_config_conflict(const std::filesystem::path& file, std::string_view wanted_toml,
                                               bool unreadable_is_conflict = true);

/// Moves `folder` aside, whole, to the sibling `<folder>.replaced-<UTC time, YYYYMMDDTHHMMSSZ>`
/// (`-2`, `-3`, ... appended if that exists), so that nothing is lost and nothing of it is
/// left in `folder`; returns the new path. Throws std::filesystem::filesystem_error if the
/// rename fails (e.g. across file systems: a sibling is on the same one).
std::filesystem::path move_results_aside(const std::filesystem::path& folder);

}  // namespace saltation::sim
