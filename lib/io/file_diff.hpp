#pragma once
// Dataset-by-dataset comparison of two HDF5 outputs: the engine of `saltation diff`, the
// users' audit tool for regression changes (issue 7).
//
// Every dataset and every attribute (addressed as "<object>@<name>") of both files is
// compared: numbers element by element, text as text. A numeric element passes when
// |a - b| <= atol + rtol |b| (b is the reference, numpy.isclose's convention); NaN equals NaN.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace saltation::io {

/// Whether differing configurations alone make the comparison fail.
enum class ConfigPolicy { report, fail };

/// What is ignored unless told otherwise: the times and the host name, which differ from run
/// to run. Entries starting with '/' ignore that object, everything below it and its
/// attributes; other entries ignore every dataset or attribute of that name anywhere.
[[nodiscard]] std::vector<std::string> default_diff_ignores();

struct DiffOptions {
  double atol = 0.0;  ///< absolute tolerance [units of each dataset]; 0: exact
  double rtol = 0.0;  ///< relative tolerance [1]; 0: exact
  std::vector<std::string> ignore = default_diff_ignores();
  /// Text compared line by line and reported as "configurations differ".
  std::vector<std::string> config_paths = {"/provenance/config"};
  /// Shown but never failing (program version, git commit, compiler, ...).
  std::vector<std::string> informational = {"/provenance"};
  ConfigPolicy config_policy = ConfigPolicy::report;

  /// Every problem, each naming the field, its value and the allowed range.
  [[nodiscard]] std::vector<std::string> validate() const;
};

enum class DiffStatus {
  equal,              ///< bit-identical values (or identical text)
  within_tolerance,   ///< values differ, all within atol + rtol |b|
  exceeds_tolerance,  ///< some element past the tolerance
  shape_mismatch,
  type_mismatch,  ///< e.g. float in one file, integer or text in the other
  only_in_a,
  only_in_b,
  text_differs,
};

struct DatasetDiff {
  std::string path;  ///< "/timeseries/M", or "/timeseries/M@units" for an attribute
  DiffStatus status = DiffStatus::equal;
  bool informational = false;  ///< under DiffOptions::informational: never fails
  bool is_text = false;
  std::vector<std::uint64_t> shape_a, shape_b;  ///< {} for scalars and attributes
  std::uint64_t element_count = 0;
  std::uint64_t count_exceeding = 0;  ///< elements past atol + rtol |b|
  double max_abs = 0.0;               ///< largest |a - b| [dataset units]
  std::vector<std::uint64_t> max_abs_index;  ///< where (multi-index into the shape)
  double a_at_max_abs = 0.0, b_at_max_abs = 0.0;
  double max_rel = 0.0;  ///< largest |a - b| / |b| [1]; infinite where b = 0 and a != 0
  std::vector<std::uint64_t> max_rel_index;
  /// Time at max_abs_index, if the dataset's group has a 1-D "time" of matching length [s].
  std::optional<double> time_at_max_abs;
  std::vector<std::string> differing_lines;  ///< text: "-12: old line" / "+12: new line"
  bool is_config = false;  ///< under DiffOptions::config_paths
  bool fails = false;      ///< this entry makes the comparison fail (given the options)
};

struct DiffReport {
  std::filesystem::path a, b;
  DiffOptions options;
  std::vector<DatasetDiff> entries;  ///< sorted by path; ignored paths are absent
  std::vector<std::string> ignored;  ///< paths skipped because of DiffOptions::ignore
  bool configurations_differ = false;
  std::vector<std::string> config_diff;  ///< "<path>: -line" / "+line" of every differing config

  [[nodiscard]] bool passed() const;
  [[nodiscard]] std::size_t failure_count() const;
};

/// Compares every dataset and attribute of `a` with `b` (b is the reference for rtol).
/// Throws std::runtime_error naming the file if either cannot be read, and
/// std::invalid_argument if the options are invalid.
[[nodiscard]] DiffReport compare_files(const std::filesystem::path& a, const std::filesystem::path& b,
                                       const DiffOptions& options = {});

/// Line diff (longest common subsequence) of two texts: "-<line no. in a>: text" for lines
/// only in a, "+<line no. in b>: text" for lines only in b, in reading order.
[[nodiscard]] std::vector<std::string> diff_lines(const std::string& a, const std::string& b);

/// "equal", "within tolerance", ...
[[nodiscard]] const char* to_string(DiffStatus status);

}  // namespace saltation::io
