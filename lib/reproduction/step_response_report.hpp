#pragma once
// The step response's tables (issue 27 §3): per target u*, L_s from the step beside L_s from
// the launch from rest, L_s/(V_s²/g) under both, the other readings of L_s (X = V_s t, the
// mass balance) and which of M and V relaxes slower in the step, from each table of
// fits.json that has a "step_response" (analysis_plan.hpp).
#include <filesystem>
#include <nlohmann/json.hpp>
#include <ostream>

namespace saltation::reproduction {

/// The summary.md section; nothing when no table has a step response.
void write_step_response_markdown(std::ostream& md, const nlohmann::json& fits);

/// step_response.csv: one row per (selection, target u*) with both protocols' L_s and
/// bootstrap intervals [m], V_s [m/s], L_s g/V_s² [-], the alternatives and the relaxation
/// order. Not written when no table has a step response.
void write_step_response_csv(const std::filesystem::path& file, const nlohmann::json& fits);

}  // namespace saltation::reproduction
