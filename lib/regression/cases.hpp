#pragma once
// The regression cases of issue 7: short deterministic computations whose results are
// stored in reference_data/<case>.h5 and compared on two tiers (regression/compare.hpp).
// Each case is a configuration (TOML overrides of the defaults, so `--set` reaches every
// case) plus a function that computes it and writes one HDF5 result file.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "sim/config.hpp"
#include "sim/run_files.hpp"

namespace saltation::regression {

/// One physics-tier tolerance: datasets (with their attributes) and group attributes whose
/// path starts with `prefix` (a plain string prefix) pass when |A - B| <= atol + rtol |B|.
/// The first matching rule of a case applies, so specific rules come first.
struct ToleranceRule {
  std::string prefix;  ///< e.g. "/trajectory/position" (position_0, position_1, ...)
  double atol = 0.0;   ///< [units of the matched datasets]
  double rtol = 0.0;   ///< [-]
  std::string reason;  ///< why this tolerance survives intended numerical changes
};

/// What a case's computation gets.
struct CaseContext {
  sim::SimulationConfig config;         ///< defaults + the case's settings + --set overrides
  sim::Provenance provenance;           ///< written under /provenance of the result
  std::filesystem::path inputs_dir;     ///< stored inputs (small bed, synthetic curve)
  std::filesystem::path work_dir;       ///< scratch space of this case (exists, empty)
  /// 0: none. Otherwise the stream of a perturbation of the initial state by a few units
  /// in the last place, used to measure how far round-off-level changes carry (the basis
  /// of the physics-tier tolerances; see reference_data/README.md).
  std::uint64_t jitter = 0;
};

struct RegressionCase {
  std::string name;
  std::string description;
  /// Case settings applied to the default configuration before the user's --set overrides.
  std::vector<std::string> settings;
  /// Computes the case and writes (commits) the result file at the given path.
  std::function<void(const CaseContext&, const std::filesystem::path&)> compute;
  /// Physics tier, first match wins; datasets no rule matches must be bit-identical.
  std::vector<ToleranceRule> physics;
};

/// Every case, in the order they run.
[[nodiscard]] const std::vector<RegressionCase>& all_cases();

/// The stored inputs the cases read (created by `saltation regression --update` when
/// missing, or regenerated with --regenerate-inputs).
struct StoredInput {
  std::string file;         ///< name inside the inputs folder, e.g. "small_bed.h5"
  std::string description;
  std::vector<std::string> settings;  ///< configuration it is made from
  std::function<void(const sim::SimulationConfig&, const sim::Provenance&, const std::filesystem::path&)>
      create;
};

[[nodiscard]] const std::vector<StoredInput>& stored_inputs();

}  // namespace saltation::regression
