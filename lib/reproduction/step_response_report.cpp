#include "reproduction/step_response_report.hpp"

#include <fmt/core.h>

#include <cmath>
#include <fstream>
#include <string>

namespace saltation::reproduction {
namespace {

using nlohmann::json;

double number(const json& j, const char* key) {
  return j.is_object() && j.contains(key) && j[key].is_number() ? j[key].get<double>() : NAN;
}

// One protocol's L_s, its bootstrap interval, V_s and L_s g/V_s², NaN where undetermined.
struct Reading {
  double length = NAN, low = NAN, high = NAN, velocity = NAN, ratio = NAN;
};

Reading reading(const json& fit_status, const json& length, const json& bootstrap, const json& velocity, double g) {
  Reading r;
  const bool ok = fit_status == "converged" || fit_status == "converged_from_above";
  if (ok) r.length = number(length, "value");
  if (ok && bootstrap.is_object() && bootstrap.value("status", "") == "ok")
    r.low = number(bootstrap, "low"), r.high = number(bootstrap, "high");
  r.velocity = number(velocity, "value");
  r.ratio = r.length * g / (r.velocity * r.velocity);
  return r;
}

Reading step_reading(const json& p, double g) {
  const auto& f = p["saturation_fit"];
  return reading(f["status"], f.value("L_s", json()), f["bootstrap"], p["V_s"], g);
}

Reading rest_reading(const json& p, double g) {
  if (!p.contains("from_rest")) return {};
  const auto& r = p["from_rest"];
  return reading(r["fit_status"], r["L_s"], r["bootstrap"], r["V_s"], g);
}

std::string mm(const Reading& r) {
  if (!std::isfinite(r.length)) return "–";
  std::string s = fmt::format("{:.0f}", 1e3 * r.length);
  if (std::isfinite(r.low)) s += fmt::format(" [{:.0f}, {:.0f}]", 1e3 * r.low, 1e3 * r.high);
  return s;
}

std::string plain(double v, const char* spec) { return std::isfinite(v) ? fmt::format(fmt::runtime(spec), v) : "–"; }

double gravity_of(const json& fits) { return fits.contains("gravity") ? fits["gravity"].get<double>() : 9.81; }

}  // namespace

void write_step_response_markdown(std::ostream& md, const json& fits) {
  bool any = false;
  for (const auto& t : fits["tables"]) any = any || t.contains("step_response");
  if (!any) return;
  const double g = gravity_of(fits);
  md << "\n## The step response (issue 27 §3)\n\n"
     << "Each sample starts from its own saturated state at the lower u* (the sweep's final state) and runs at "
        "the target u*; L_s is fitted to Q(X), X = ∫V dt, with the same window rule as the launch from rest "
        "(model.md §9). Brackets: 95 % bootstrap over samples. \"slower\": the quantity whose relaxation rate's "
        "bootstrap interval lies wholly below the other's (issue 12 §5).\n";
  for (const auto& t : fits["tables"]) {
    if (!t.contains("step_response")) continue;
    md << "\n### \"Above the bed\" = " << t["selection"].get<std::string>() << "\n\n"
       << "| u* [m/s] | L_s step [mm] | L_s from rest [mm] | L_s g/V_s² step | from rest | L_s (X = V_s t) [mm] | "
          "L_s (mass balance) [mm] | λ_M/λ_V | slower, step | slower, from rest |\n"
       << "|---|---|---|---|---|---|---|---|---|---|\n";
    for (const auto& p : t["step_response"]) {
      const Reading step = step_reading(p, g), rest = rest_reading(p, g);
      const auto& alt = p["saturation_fit"].value("alternatives", json::object());
      const auto& rel = p["relaxation"];
      const double ratio = number(rel["M"]["rate"], "value") / number(rel["V"]["rate"], "value");
      md << fmt::format("| {:.2f} → {:.2f} | {} | {} | {} | {} | {} | {} | {} | {} | {} |\n",
                        p["from_shear_velocity"].get<double>(), p["shear_velocity"].get<double>(), mm(step), mm(rest),
                        plain(step.ratio, "{:.2f}"), plain(rest.ratio, "{:.2f}"),
                        plain(1e3 * number(alt, "L_s_constant_velocity"), "{:.0f}"),
                        plain(1e3 * number(alt, "L_s_mass_balance"), "{:.0f}"), plain(ratio, "{:.2f}"),
                        rel["slower_rate"].get<std::string>(),
                        p.contains("from_rest") ? p["from_rest"]["relaxation_slower_rate"].get<std::string>() : "–");
    }
  }
}

void write_step_response_csv(const std::filesystem::path& file, const json& fits) {
  bool any = false;
  for (const auto& t : fits["tables"]) any = any || t.contains("step_response");
  if (!any) return;
  const double g = gravity_of(fits);
  std::ofstream csv(file);
  csv << "selection,from_shear_velocity,shear_velocity,L_s_step,L_s_step_boot_lo,L_s_step_boot_hi,V_s_step,"
         "ratio_step,L_s_rest,L_s_rest_boot_lo,L_s_rest_boot_hi,V_s_rest,ratio_rest,L_s_step_constant_velocity,"
         "L_s_step_mass_balance,rate_M_step,rate_V_step,slower_step,slower_rest\n";
  const auto v = [](double x) { return std::isfinite(x) ? fmt::format("{:.6g}", x) : std::string(); };
  for (const auto& t : fits["tables"]) {
    if (!t.contains("step_response")) continue;
    for (const auto& p : t["step_response"]) {
      const Reading s = step_reading(p, g), r = rest_reading(p, g);
      const auto& alt = p["saturation_fit"].value("alternatives", json::object());
      const auto& rel = p["relaxation"];
      csv << t["selection"].get<std::string>() << "," << v(p["from_shear_velocity"].get<double>()) << ","
          << v(p["shear_velocity"].get<double>()) << "," << v(s.length) << "," << v(s.low) << "," << v(s.high) << ","
          << v(s.velocity) << "," << v(s.ratio) << "," << v(r.length) << "," << v(r.low) << "," << v(r.high) << ","
          << v(r.velocity) << "," << v(r.ratio) << "," << v(number(alt, "L_s_constant_velocity")) << ","
          << v(number(alt, "L_s_mass_balance")) << "," << v(number(rel["M"]["rate"], "value")) << ","
          << v(number(rel["V"]["rate"], "value")) << "," << rel["slower_rate"].get<std::string>() << ","
          << (p.contains("from_rest") ? p["from_rest"]["relaxation_slower_rate"].get<std::string>() : "") << "\n";
    }
  }
}

}  // namespace saltation::reproduction
