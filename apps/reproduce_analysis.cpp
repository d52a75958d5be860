#include "reproduce_analysis.hpp"

#include <fmt/core.h>

#include <cmath>
#include <fstream>

#include "analysis/plateau.hpp"
#include "analysis/saturation_fit.hpp"
#include "analysis/sweep_fits.hpp"
#include "io/h5_file.hpp"
#include "sim/measurements.hpp"

namespace saltation::app {
namespace {

using nlohmann::json;

json estimate_json(const analysis::Estimate& e) {
  return json{{"value", e.value}, {"se", e.standard_error}, {"ci_low", e.lower}, {"ci_high", e.upper}};
}

std::vector<analysis::TransportSeries> read_samples(const std::filesystem::path& file, const std::string& sel) {
  const auto f = io::H5File::open_read(file);
  const Eigen::MatrixXd t = f.read_matrix("/samples/time");
  const Eigen::MatrixXd m = f.read_matrix("/samples/M_" + sel);
  const Eigen::MatrixXd q = f.read_matrix("/samples/Q_" + sel);
  const Eigen::MatrixXd p = f.read_matrix("/samples/Mvx2_" + sel);
  std::vector<analysis::TransportSeries> out(static_cast<std::size_t>(t.rows()));
  for (Eigen::Index s = 0; s < t.rows(); ++s) {
    auto& series = out[static_cast<std::size_t>(s)];
    series.time.assign(t.row(s).begin(), t.row(s).end());
    series.mass.assign(m.row(s).begin(), m.row(s).end());
    series.flux.assign(q.row(s).begin(), q.row(s).end());
    series.momentum_flux.assign(p.row(s).begin(), p.row(s).end());
  }
  return out;
}

double late_mean(const std::vector<double>& v, double fraction) {
  const auto n = v.size();
  const auto first = static_cast<std::size_t>(std::floor(static_cast<double>(n) * (1.0 - fraction)));
  double s = 0.0;
  for (std::size_t i = first; i < n; ++i) s += v[i];
  return n > first ? s / static_cast<double>(n - first) : NAN;
}

json analyse_point(const AnalysisInputs& in, const AnalysedPoint& point, const std::string& sel, std::uint64_t seed) {
  const auto file = in.folder / point.ensemble_file;
  const auto samples = read_samples(file, sel);
  const auto averaged = analysis::average_samples(samples);
  const analysis::SaturationFitOptions fit_options;
  const auto fit = analysis::fit_saturation(averaged, fit_options);
  analysis::BootstrapOptions boot_options;
  boot_options.replicates = in.bootstrap_replicates;
  boot_options.seed = seed;
  boot_options.threads = in.threads;
  const auto boot = analysis::bootstrap_saturation_length(samples, fit_options, boot_options);
  const auto plateau = analysis::estimate_plateau(samples);
  const auto f = io::H5File::open_read(file);
  const double aloft = late_mean(f.read_vector("/timeseries/grains_" + sel), 1.0 / 3.0);

  json fj{{"status", analysis::to_string(fit.status)}, {"message", fit.message}};
  if (fit.has_estimates()) {  // overshooting fits keep their numbers; only "converged" enters the lines
    fj["Q_s"] = estimate_json(fit.saturated_flux);
    fj["x0"] = estimate_json(fit.offset);
    fj["L_s"] = estimate_json(fit.saturation_length);
    fj["window_t_start"] = fit.window_begin_time;
    fj["window_t_end"] = fit.window_end_time;
    fj["window_points"] = fit.window_points;
    fj["points_above_window"] = fit.points_above_window;
  }
  json bj{{"status", analysis::to_string(boot.status)}, {"message", boot.message}};
  if (boot.ok()) {
    bj["low"] = boot.lower;
    bj["high"] = boot.upper;
    bj["median"] = boot.median;
    bj["std"] = boot.standard_deviation;
    bj["successful"] = boot.successful;
    bj["replicates"] = boot.replicates;
  }
  fj["bootstrap"] = bj;
  return json{{"label", point.label},
              {"shear_velocity", point.shear_velocity},
              {"ensemble_file", point.ensemble_file.string()},
              {"samples", samples.size()},
              {"M_s", estimate_json(plateau.mass)},
              {"V_s", estimate_json(plateau.velocity)},
              {"Q_s", estimate_json(plateau.flux)},
              {"c_v", estimate_json(plateau.velocity_shape)},
              {"plateau", {{"verdict", analysis::to_string(plateau.verdict)}, {"message", plateau.message},
                           {"t_start", plateau.begin_time}, {"t_end", plateau.end_time}}},
              {"grains_aloft", aloft},
              {"saturation_fit", fj}};
}

json line_json(const analysis::LineFit& line) {
  json j{{"equation", line.equation}, {"status", analysis::to_string(line.fit.status)},
         {"points", line.x.size()}, {"r_squared", line.r_squared},
         {"reduced_chi_square", line.reduced_chi_square}, {"weighted", line.weighted}};
  for (std::size_t k = 0; k < line.names.size(); ++k)
    j["parameters"][line.names[k]] = line.ok() ? estimate_json(line.parameter(k)) : json(nullptr);
  return j;
}

json analyse_selection(const AnalysisInputs& in, const std::string& sel) {
  json points = json::array();
  std::uint64_t seed = in.bootstrap_seed;
  for (const auto& p : in.points) points.push_back(analyse_point(in, p, sel, seed++));
  std::vector<double> u, qs, qse, ms, mse, ls, lse, vs;
  for (const auto& p : points) {
    u.push_back(p["shear_velocity"]);
    qs.push_back(p["Q_s"]["value"]);
    qse.push_back(p["Q_s"]["se"].is_number() ? p["Q_s"]["se"].get<double>() : NAN);
    ms.push_back(p["M_s"]["value"]);
    mse.push_back(p["M_s"]["se"].is_number() ? p["M_s"]["se"].get<double>() : NAN);
    vs.push_back(p["V_s"]["value"].is_number() ? p["V_s"]["value"].get<double>() : NAN);
    const auto& f = p["saturation_fit"];
    const bool ok = f["status"] == "converged";
    ls.push_back(ok ? f["L_s"]["value"].get<double>() : NAN);
    // Weight the L_s lines by the bootstrap spread over samples where there is one: the
    // fit's own interval is optimistic (model.md §9).
    const bool boot_ok = ok && f["bootstrap"]["status"] == "ok";
    lse.push_back(boot_ok ? f["bootstrap"]["std"].get<double>() : (ok ? f["L_s"]["se"].get<double>() : NAN));
  }
  json sweep;
  // u_t and mu from the points near threshold (AnalysisInputs::threshold_fit_max_shear_velocity).
  const auto near_q = analysis::points_up_to(in.threshold_fit_max_shear_velocity, u, qs, qse);
  const auto near_m = analysis::points_up_to(in.threshold_fit_max_shear_velocity, u, ms, mse);
  sweep["threshold_fit_max_shear_velocity"] =
      std::isfinite(in.threshold_fit_max_shear_velocity) ? json(in.threshold_fit_max_shear_velocity) : json("all");
  const auto threshold = analysis::fit_flux_threshold(near_q.shear_velocity, near_q.value, near_q.error);
  sweep["flux_threshold"] = line_json(threshold);
  const auto threshold_all = analysis::fit_flux_threshold(u, qs, qse);
  sweep["flux_threshold_all_points"] = line_json(threshold_all);
  if (threshold_all.ok()) sweep["u_t_all_points"] = estimate_json(threshold_all.parameter(1));
  const auto friction = analysis::fit_mass_friction(near_m.shear_velocity, near_m.value, near_m.error, in.air_density, in.gravity);
  sweep["mass_friction"] = line_json(friction);
  double ut = NAN;
  if (threshold.ok()) {
    ut = threshold.parameter(1).value;
    sweep["u_t"] = estimate_json(threshold.parameter(1));
  }
  if (friction.ok()) sweep["mu"] = estimate_json(friction.parameter(0));
  // The L_s lines need converged L_s values; drop the others.
  std::vector<double> u2, ls2, lse2, vs2;
  for (std::size_t k = 0; k < u.size(); ++k)
    if (std::isfinite(ls[k])) u2.push_back(u[k]), ls2.push_back(ls[k]), lse2.push_back(lse[k]), vs2.push_back(vs[k]);
  if (std::isfinite(ut)) {
    const auto lines = analysis::fit_saturation_length_lines(u2, ls2, lse2, vs2, ut, in.gravity);
    sweep["lines_points"] = lines.points;
    sweep["line_affine"] = line_json(lines.affine);
    sweep["line_proportional"] = line_json(lines.proportional);
    sweep["line_velocity"] = line_json(lines.velocity);
    if (lines.affine.ok()) sweep["a"] = estimate_json(lines.affine.parameter(0)), sweep["b"] = estimate_json(lines.affine.parameter(1));
    if (lines.proportional.ok()) sweep["c"] = estimate_json(lines.proportional.parameter(0));
    if (lines.velocity.ok()) sweep["alpha"] = estimate_json(lines.velocity.parameter(0));
  }
  return json{{"selection", sel}, {"points", points}, {"sweep", sweep}};
}

std::string fmt_est(const json& e, double scale = 1.0, const char* spec = "{:.4g}") {
  if (!e.is_object() || !e["value"].is_number()) return "–";
  auto num = [&](const json& v) { return v.is_number() ? fmt::format(fmt::runtime(spec), scale * v.get<double>()) : std::string("?"); };
  return fmt::format("{} [{}, {}]", num(e["value"]), num(e["ci_low"]), num(e["ci_high"]));
}

}  // namespace

nlohmann::json analyse_sweep(const AnalysisInputs& in) {
  json out;
  json tables = json::array();
  for (const auto& name : sim::kSelectionNames) tables.push_back(analyse_selection(in, std::string(name)));
  out = tables[0];  // the default meaning of "above the bed" at the top level
  out["samples"] = out["points"].empty() ? 0 : out["points"][0]["samples"].get<int>();
  out["figure1_shear_velocity"] = 1.2;
  out["tables"] = tables;
  if (!in.dt_check.empty()) {
    json checks = json::array();
    for (const auto& p : in.dt_check) {
      json half = analyse_point(in, p, std::string(sim::kSelectionNames[0]), in.bootstrap_seed + 1000);
      json ref;
      for (const auto& q : out["points"])
        if (std::abs(q["shear_velocity"].get<double>() - p.shear_velocity) < 1e-9) ref = q;
      json c{{"shear_velocity", p.shear_velocity}, {"half_step", half}};
      if (!ref.is_null() && half["saturation_fit"]["status"] == "converged" &&
          ref["saturation_fit"]["status"] == "converged") {
        const double a = ref["saturation_fit"]["L_s"]["value"], b = half["saturation_fit"]["L_s"]["value"];
        const auto& ba = ref["saturation_fit"]["bootstrap"];
        const auto& bb = half["saturation_fit"]["bootstrap"];
        c["L_s_default"] = a;
        c["L_s_half_step"] = b;
        c["difference"] = b - a;
        if (ba["status"] == "ok" && bb["status"] == "ok") {
          const double err = std::hypot(ba["std"].get<double>(), bb["std"].get<double>());
          c["combined_bootstrap_std"] = err;
          c["within_error"] = std::abs(b - a) < 1.96 * err;
        }
      }
      checks.push_back(c);
    }
    out["time_step_check"] = checks;
  }
  return out;
}

void write_summaries(const std::filesystem::path& folder, const nlohmann::json& fits, const nlohmann::json& run_info) {
  std::ofstream csv(folder / "summary.csv");
  csv << "selection,shear_velocity,M_s,M_s_lo,M_s_hi,V_s,V_s_lo,V_s_hi,Q_s,Q_s_lo,Q_s_hi,L_s,L_s_lo,L_s_hi,"
         "L_s_boot_lo,L_s_boot_hi,c_v,grains_aloft,fit_status,plateau\n";
  auto v = [](const json& e, const char* k) {
    return e.is_object() && e.contains(k) && e[k].is_number() ? fmt::format("{:.6g}", e[k].get<double>()) : std::string("");
  };
  for (const auto& table : fits["tables"]) {
    for (const auto& p : table["points"]) {
      const auto& f = p["saturation_fit"];
      const json ls = f.contains("L_s") ? f["L_s"] : json();
      csv << table["selection"].get<std::string>() << "," << p["shear_velocity"].get<double>() << ","
          << v(p["M_s"], "value") << "," << v(p["M_s"], "ci_low") << "," << v(p["M_s"], "ci_high") << ","
          << v(p["V_s"], "value") << "," << v(p["V_s"], "ci_low") << "," << v(p["V_s"], "ci_high") << ","
          << v(p["Q_s"], "value") << "," << v(p["Q_s"], "ci_low") << "," << v(p["Q_s"], "ci_high") << ","
          << v(ls, "value") << "," << v(ls, "ci_low") << "," << v(ls, "ci_high") << ","
          << v(f["bootstrap"], "low") << "," << v(f["bootstrap"], "high") << "," << v(p["c_v"], "value") << ","
          << fmt::format("{:.1f}", p["grains_aloft"].get<double>()) << "," << f["status"].get<std::string>() << ","
          << p["plateau"]["verdict"].get<std::string>() << "\n";
    }
  }
  std::ofstream md(folder / "summary.md");
  md << "# Reproduction of Pähtz et al. (GRL 2015), Figures 1–2\n\n";
  md << "Produced by `" << run_info.value("command", "") << "` at commit `" << run_info.value("git_commit", "")
     << "`, " << run_info.value("finished", "") << "; wall time " << fmt::format("{:.0f}", run_info.value("wall_seconds", 0.0))
     << " s on " << run_info.value("threads", 0) << " threads. Intervals are 95 %: the fit's t-interval "
     << "(as the paper), and for L_s also the bootstrap over samples (model.md §9). Units: M_s kg/m², V_s m/s, "
     << "Q_s kg/(m s), L_s mm.\n";
  for (const auto& table : fits["tables"]) {
    md << "\n## \"Above the bed\" = " << table["selection"].get<std::string>()
       << (table["selection"] == fits["selection"] ? " (default)" : "") << "\n\n";
    md << "| u* [m/s] | M_s | V_s | Q_s | L_s [mm] (fit) | L_s bootstrap [mm] | c_v | grains aloft | fit | plateau |\n";
    md << "|---|---|---|---|---|---|---|---|---|---|\n";
    for (const auto& p : table["points"]) {
      const auto& f = p["saturation_fit"];
      const auto& b = f["bootstrap"];
      md << fmt::format("| {:.2f} | {} | {} | {} | {} | {} | {} | {:.1f} | {} | {} |\n", p["shear_velocity"].get<double>(),
                        fmt_est(p["M_s"]), fmt_est(p["V_s"]), fmt_est(p["Q_s"]),
                        f.contains("L_s") ? fmt_est(f["L_s"], 1e3, "{:.2f}") : "–",
                        b["status"] == "ok" ? fmt::format("[{:.2f}, {:.2f}]", 1e3 * b["low"].get<double>(), 1e3 * b["high"].get<double>()) : "–",
                        fmt_est(p["c_v"], 1.0, "{:.3f}"), p["grains_aloft"].get<double>(),
                        f["status"].get<std::string>(), p["plateau"]["verdict"].get<std::string>());
    }
    const auto& s = table["sweep"];
    md << "\nSweep-level fits:\n\n";
    const std::string range = s["threshold_fit_max_shear_velocity"].is_number()
                                  ? fmt::format("u* ≤ {} m/s", s["threshold_fit_max_shear_velocity"].get<double>())
                                  : std::string("all u*");
    md << "- u_t (Q_s = A (u*² − u_t²), " << range << ", " << s["flux_threshold"]["points"].get<int>()
       << " points) = " << fmt_est(s.value("u_t", json())) << " m/s; from all "
       << s["flux_threshold_all_points"]["points"].get<int>() << " points: " << fmt_est(s.value("u_t_all_points", json()))
       << " m/s\n";
    md << "- μ (M_s = ρ_f (u*² − u_t²)/(μ g), " << range << ") = " << fmt_est(s.value("mu", json())) << "\n";
    md << "- a (L_s = a u*²/g − b) = " << fmt_est(s.value("a", json())) << ", b = " << fmt_est(s.value("b", json()), 1e3, "{:.3g}") << " mm\n";
    md << "- c (L_s = c u*²/g) = " << fmt_est(s.value("c", json())) << "\n";
    md << "- α (L_s = α V_s²/g) = " << fmt_est(s.value("alpha", json())) << "\n";
    for (const char* k : {"line_affine", "line_proportional", "line_velocity"})
      if (s.contains(k))
        md << fmt::format("- {}: {} points (u* > 4 u_t), R² = {:.3f}, reduced χ² = {:.3g}\n", s[k]["equation"].get<std::string>(),
                          s[k]["points"].get<int>(), s[k]["r_squared"].is_number() ? s[k]["r_squared"].get<double>() : NAN,
                          s[k]["reduced_chi_square"].is_number() ? s[k]["reduced_chi_square"].get<double>() : NAN);
  }
  if (fits.contains("time_step_check")) {
    md << "\n## Time-step check (model.md §3)\n\n";
    for (const auto& c : fits["time_step_check"]) {
      md << fmt::format("- u* = {:.2f} m/s: L_s = {} mm with the default time step, {} mm with half of it",
                        c["shear_velocity"].get<double>(),
                        c.contains("L_s_default") ? fmt::format("{:.2f}", 1e3 * c["L_s_default"].get<double>()) : "–",
                        c.contains("L_s_half_step") ? fmt::format("{:.2f}", 1e3 * c["L_s_half_step"].get<double>()) : "–");
      if (c.contains("within_error"))
        md << fmt::format("; difference {:.2f} mm against a combined bootstrap std of {:.2f} mm: {}",
                          1e3 * c["difference"].get<double>(), 1e3 * c["combined_bootstrap_std"].get<double>(),
                          c["within_error"].get<bool>() ? "within the error bar" : "NOT within the error bar");
      md << "\n";
    }
  }
}

}  // namespace saltation::app
