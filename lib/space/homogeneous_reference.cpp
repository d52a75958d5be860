#include "space/homogeneous_reference.hpp"

#include <fmt/core.h>
#include <fmt/ranges.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <stdexcept>

#include "sim/results_folder.hpp"

namespace saltation::space {

namespace {
double number(const nlohmann::json& j, const char* key) {
  return j.contains(key) && j[key].is_number() ? j[key].get<double>() : std::numeric_limits<double>::quiet_NaN();
}
}  // namespace

std::string homogeneous_table(const std::string& selection) { return selection.empty() ? "solid_fraction" : selection; }

bool differs_by_construction(const std::string& key) {
  // measurement.* and the output intervals choose what is recorded, not the physics of the
  // flux that is compared; the bed's preparation and every model key are compared.
  for (const char* prefix : {"geometry.", "space.", "measurement."})
    if (key.rfind(prefix, 0) == 0) return true;
  for (const char* k : {"launch.grains", "time.end_time", "wind.shear_velocity", "run.sample", "time.checkpoint_interval",
                        "time.profile_interval", "time.snapshot_interval"})
    if (key == k) return true;
  return false;
}

const HomogeneousPoint* HomogeneousReference::at(double shear_velocity) const {
  for (const auto& p : points)
    if (std::abs(p.shear_velocity - shear_velocity) < 1e-9) return &p;
  return nullptr;
}

const HomogeneousPoint* HomogeneousReference::step(double from, double shear_velocity) const {
  for (const auto& p : steps)
    if (std::abs(p.shear_velocity - shear_velocity) < 1e-9 && std::abs(p.from_shear_velocity - from) < 1e-9) return &p;
  return nullptr;
}

HomogeneousReference read_homogeneous_reference(const std::filesystem::path& folder, const std::string& selection,
                                                const std::string& space_config_toml) {
  HomogeneousReference r;
  r.file = folder / "fits.json";
  r.table = homogeneous_table(selection);
  std::ifstream in(r.file);
  if (!in) throw std::runtime_error(fmt::format("--homogeneous {}: no {} (a `saltation reproduce` folder's fits)",
                                                folder.string(), r.file.string()));
  nlohmann::json fits;
  try {
    fits = nlohmann::json::parse(in);
  } catch (const std::exception& e) {
    throw std::runtime_error(fmt::format("{}: not JSON ({})", r.file.string(), e.what()));
  }
  if (!fits.contains("config") || !fits["config"].is_string())
    throw std::runtime_error(fmt::format("{}: no config (the configuration its runs were made with)", r.file.string()));
  const nlohmann::json* table = nullptr;
  std::vector<std::string> names;
  if (!fits.contains("tables") || !fits["tables"].is_array())
    throw std::runtime_error(fmt::format("{}: no tables (one per counting selection)", r.file.string()));
  for (const auto& t : fits["tables"]) {
    names.push_back(t.value("selection", ""));
    if (names.back() == r.table) table = &t;
  }
  if (table == nullptr)
    throw std::runtime_error(fmt::format("{}: no table of the selection \"{}\" (it has: {})", r.file.string(), r.table,
                                         fmt::join(names, ", ")));
  const auto read_point = [&](const nlohmann::json& p) {
    HomogeneousPoint h;
    h.shear_velocity = p.at("shear_velocity").get<double>();
    const auto estimate = [&](const char* key) {
      const auto& q = p.value(key, nlohmann::json::object());
      return analysis::Estimate{number(q, "value"), number(q, "se"), number(q, "ci_low"), number(q, "ci_high")};
    };
    if (!p.contains("Q_s")) throw std::runtime_error(fmt::format("{}: a point of \"{}\" without Q_s", r.file.string(), r.table));
    h.saturated_flux = estimate("Q_s");
    h.saturated_mass = estimate("M_s");
    h.saturated_velocity = estimate("V_s");
    h.saturation_fit = p.value("saturation_fit", nlohmann::json::object());
    h.from_shear_velocity = number(p, "from_shear_velocity");
    return h;
  };
  for (const auto& p : (*table)["points"]) r.points.push_back(read_point(p));
  if (table->contains("step_response") && (*table)["step_response"].is_array())
    for (const auto& p : (*table)["step_response"]) r.steps.push_back(read_point(p));
  std::vector<std::string> differences;
  for (const auto& d : sim::config_differences(fits["config"].get<std::string>(), space_config_toml))
    if (!differs_by_construction(d.key)) differences.push_back(fmt::format("{} = {} (this run: {})", d.key, d.found, d.wanted));
  if (!differences.empty())
    throw std::runtime_error(fmt::format("--homogeneous {}: its runs are another model, made with {}", folder.string(),
                                         fmt::join(differences, "; ")));
  return r;
}

}  // namespace saltation::space
