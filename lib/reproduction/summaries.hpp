#pragma once
// The reproduction's tables: summary.csv and summary.md from the analysis plan's result
// (reproduction/analysis_plan.hpp), one table per meaning of "above the bed".
#include <filesystem>
#include <nlohmann/json.hpp>

namespace saltation::reproduction {

/// Writes summary.csv, summary.md and (with a step response) step_response.csv from analyse_sweep()'s result (plus `run_info`:
/// command, commit, finished, wall_seconds, threads).
void write_summaries(const std::filesystem::path& folder, const nlohmann::json& fits,
                     const nlohmann::json& run_info);

}  // namespace saltation::reproduction
