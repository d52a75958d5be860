#include "reproduction/relaxation_report.hpp"

#include <fmt/core.h>

#include <cmath>
#include <string>

namespace saltation::reproduction {
namespace {

using nlohmann::json;

// NaN is written as null by nlohmann: both mean "not determined".
bool is_value(const json& j) { return j.is_number() && std::isfinite(j.get<double>()); }

json interval_json(const analysis::PercentileInterval& p) {
  json j{{"status", analysis::to_string(p.status)}, {"successful", p.successful}, {"fitted", p.fitted},
         {"replicates", p.replicates}};
  if (p.ok()) {
    j["bootstrap_low"] = p.lower;
    j["bootstrap_median"] = p.median;
    j["bootstrap_high"] = p.upper;
  }
  return j;
}

json quantity_json(const analysis::QuantityRelaxation& q) {
  const analysis::Relaxation& c = q.curve;
  json entry = interval_json(q.entry_time);
  entry["value"] = c.entry_time;
  json rate = interval_json(q.rate);
  rate["value"] = c.rate.value;
  rate["fit_ci_low"] = c.rate.lower;  // the fit's own 95 % t-interval
  rate["fit_ci_high"] = c.rate.upper;
  json j{{"status", analysis::to_string(c.status)}, {"message", c.message}, {"saturated", c.saturated},
         {"entry_time", entry}, {"rate", rate}, {"window_t_start", c.window_begin_time},
         {"window_points", c.window_points}};
  if (c.has_rate()) j["from"] = c.amplitude > 0 ? "below" : "above";
  return j;
}

// Which of a, b (named) has its bootstrap interval wholly below the other's.
std::string wholly_below(const json& a, const json& b, const char* name_a, const char* name_b) {
  if (!is_value(a.value("bootstrap_high", json())) || !is_value(b.value("bootstrap_high", json()))) return "unresolved";
  if (a["bootstrap_high"].get<double>() < b["bootstrap_low"].get<double>()) return name_a;
  if (b["bootstrap_high"].get<double>() < a["bootstrap_low"].get<double>()) return name_b;
  return "unresolved";
}

std::string cell(const json& number, double scale, const char* spec) {
  if (!is_value(number.value("value", json()))) return "–";
  std::string s = fmt::format(fmt::runtime(spec), scale * number["value"].get<double>());
  if (is_value(number.value("bootstrap_low", json())))
    s += fmt::format(fmt::runtime(std::string(" [") + spec + ", " + spec + "]"),
                     scale * number["bootstrap_low"].get<double>(), scale * number["bootstrap_high"].get<double>());
  return s;
}

}  // namespace

json relaxation_json(const analysis::EnsembleRelaxation& r) {
  json j{{"M", quantity_json(r.mass)}, {"V", quantity_json(r.velocity)}, {"Q", quantity_json(r.flux)},
         {"samples", r.samples}};
  // The slower relaxation has the smaller rate; the later entry comes after the other's.
  j["slower_rate"] = wholly_below(j["M"]["rate"], j["V"]["rate"], "M", "V");
  j["later_within_band"] = wholly_below(j["V"]["entry_time"], j["M"]["entry_time"], "M", "V");
  return j;
}

json analyse_relaxation(std::span<const analysis::TransportSeries> samples, const analysis::BootstrapOptions& bootstrap) {
  return relaxation_json(analysis::relaxation_of_ensemble(samples, analysis::RelaxationOptions{}, bootstrap));
}

void write_relaxation_markdown(std::ostream& md, const json& fits) {
  const analysis::RelaxationOptions o;
  md << "\n## Relaxation to saturation: which of M and V is slower (issue 12 §5)\n\n"
     << fmt::format("t_{0:g}: the first sampled time from which the ensemble-averaged curve stays within "
                    "±{0:g} % of its saturated value (the late-third mean, as M_s). λ: the rate of "
                    "X = X_s − B exp(−λ (t − t_w)) fitted from when the curve stays within ±{1:g} % to the end "
                    "(B < 0: from above, marked ↓). Brackets: 95 % bootstrap over samples (none: fewer than {2:g} % "
                    "of the replicates gave the number). \"Slower\": the "
                    "quantity whose interval of λ lies wholly below the other's (t_{0:g}: wholly after); "
                    "– where the intervals overlap or a number is missing.\n",
                    100.0 * o.band, 100.0 * o.fit_band, 100.0 * analysis::BootstrapOptions{}.min_success_fraction);
  for (const auto& table : fits["tables"]) {
    md << "\n### \"Above the bed\" = " << table["selection"].get<std::string>() << "\n\n"
       << "| u* [m/s] | t_10 M [s] | t_10 V [s] | t_10 Q [s] | λ_M [1/s] | λ_V [1/s] | λ_Q [1/s] | slower (λ) | "
          "later (t_10) |\n|---|---|---|---|---|---|---|---|---|\n";
    for (const auto& p : table["points"]) {
      if (!p.contains("relaxation")) continue;
      const json& r = p["relaxation"];
      const auto rate = [&](const char* q) {
        const json& x = r[q];
        return cell(x["rate"], 1.0, "{:.3g}") + (x.value("from", "") == "above" ? " ↓" : "");
      };
      const auto verdict = [&](const char* key) {
        const std::string v = r[key].get<std::string>();
        return v == "unresolved" ? std::string("–") : v;
      };
      md << fmt::format("| {:.2f} | {} | {} | {} | {} | {} | {} | {} | {} |\n", p["shear_velocity"].get<double>(),
                        cell(r["M"]["entry_time"], 1.0, "{:.3f}"), cell(r["V"]["entry_time"], 1.0, "{:.3f}"),
                        cell(r["Q"]["entry_time"], 1.0, "{:.3f}"), rate("M"), rate("V"), rate("Q"),
                        verdict("slower_rate"), verdict("later_within_band"));
    }
  }
}

}  // namespace saltation::reproduction
