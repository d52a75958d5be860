#pragma once
// Which relaxes slower, M or V (issue 12 §5, model.md §9): per u* and per meaning of
// "above the bed", when M, V and Q each enter and stay within 10 % of saturation and the
// rate λ fitted near saturation (analysis/relaxation.hpp), each with its 95 % bootstrap
// interval. Its JSON goes to fits.json (each point's "relaxation"), its tables to summary.md.
#include <nlohmann/json.hpp>
#include <ostream>
#include <span>

#include "analysis/relaxation.hpp"

namespace saltation::reproduction {

/// {"M": {...}, "V": {...}, "Q": {...}, "slower_rate": "M" | "V" | "unresolved",
///  "later_within_band": "M" | "V" | "unresolved"}; each quantity has "saturated",
/// "status", "from" ("below"/"above"), "entry_time" and "rate": each its "value" and the
/// bootstrap over samples ("status", "successful", "fitted", "replicates", and when "ok"
/// "bootstrap_low", "bootstrap_median", "bootstrap_high"), the rate also the fit's own 95 %
/// interval "fit_ci_low", "fit_ci_high" (fits.json format 2; format 1 named them "low",
/// "median", "high" and "ci_low", "ci_high"). "slower_rate" names the quantity whose
/// bootstrap interval of λ lies wholly below the other's; "later_within_band" the one whose
/// entry-time interval lies wholly after the other's.
[[nodiscard]] nlohmann::json relaxation_json(const analysis::EnsembleRelaxation& relaxation);

/// The relaxation of the samples of one ensemble and one selection, as relaxation_json.
[[nodiscard]] nlohmann::json analyse_relaxation(std::span<const analysis::TransportSeries> samples,
                                                const analysis::BootstrapOptions& bootstrap);

/// The summary.md section: one table per selection of fits["tables"] (rows: u*), from each
/// point's "relaxation".
void write_relaxation_markdown(std::ostream& md, const nlohmann::json& fits);

}  // namespace saltation::reproduction
