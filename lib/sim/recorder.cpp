#include "sim/recorder.hpp"

#include <cmath>
#include <fmt/core.h>


namespace saltation::sim {

void TimeSeries::append(const std::string& name, double value, const std::string& unit) {
  auto [it, inserted] = columns.try_emplace(name);
  if (inserted) {
    names.push_back(name);
    units[name] = unit;
  }
  it->second.push_back(value);
}

void SlabSeries::append(const std::string& name, std::vector<double> row, const std::string& unit) {
  auto [it, inserted] = rows.try_emplace(name);
  if (inserted) {
    names.push_back(name);
    units[name] = unit;
  }
  it->second.push_back(std::move(row));
}

std::size_t TimeSeries::length() const {
  return names.empty() ? 0 : columns.at(names.front()).size();
}

Recorder::Recorder(const SimulationConfig& config)
    : config_(config),
      profile_bins_(static_cast<std::size_t>(
          std::ceil(config.measurement.profile_top_diameters / config.measurement.profile_bin_diameters))) {
  profiles_.bin_height = config.measurement.profile_bin_diameters * config.grains.sizes.mean_diameter;
  for (const auto name : kSelectionNames) selections_.emplace_back(name);
  for (const double k : config.measurement.height_offsets_diameters) {
    selections_.push_back(offset_selection_name(k));
    offsets_.push_back(k * config.grains.sizes.mean_diameter);
  }
  for (const double v : config.measurement.speed_thresholds) selections_.push_back(speed_selection_name(v));
  const double length_d = resolve_geometry(config.geometry).length_x_diameters;
  const std::size_t slabs = config.space.slab_count(length_d);
  if (slabs > 1) {
    slabs_.slab_length = length_d * config.grains.sizes.mean_diameter / static_cast<double>(slabs);
    for (std::size_t j = 0; j < slabs; ++j) slabs_.x.push_back((static_cast<double>(j) + 0.5) * slabs_.slab_length);
    slabs_.shear_velocity = config.space.slab_shear_velocities(config.wind.shear_velocity, length_d);
  }
}

namespace {
void append_transport(TimeSeries& series, const std::string& name, const Transport& t) {
  series.append("M_" + name, t.mass, "kg/m^2");
  series.append("Q_" + name, t.flux, "kg/(m s)");
  series.append("V_" + name, t.mass > 0 ? t.flux / t.mass : 0.0, "m/s");
  series.append("Mvx2_" + name, t.second_moment, "kg/s^2");
  series.append("grains_" + name, static_cast<double>(t.grains), "1");
}
}  // namespace

void Recorder::sample(Simulation& sim) {
  const auto& state = sim.state();
  const auto& box = sim.box();
  const double d = config_.grains.sizes.mean_diameter;
  const StepDiagnostics diag = sim.take_diagnostics();
  const auto heights = sim.bed_heights_all_definitions();

  series_.append("time", sim.time(), "s");
  series_.append("bed_height", sim.bed_height(), "m");
  for (int k = 0; k < kSelectionCount; ++k) {
    const std::string name(kSelectionNames[static_cast<std::size_t>(k)]);
    const bool fast = (k == static_cast<int>(Selection::Fast));
    // "Fast" grains are counted above the bed the dynamics use, with a speed threshold.
    const double h = fast ? sim.bed_height() : heights[static_cast<std::size_t>(k)];
    const Transport t = measure_transport(state, box, h,
                                          fast ? config_.measurement.fast_grain_threshold : 0.0);
    if (!fast) series_.append("bed_height_" + name, h, "m");
    // heights[] ran the bottom-up solve just now; 1 marks an unreliable wind-based h.
    if (k == static_cast<int>(Selection::Wind))
      series_.append("bed_height_wind_round_off", sim.wind_height_at_round_off() ? 1.0 : 0.0, "1");
    append_transport(series_, name, t);
  }
  // The counting family (model.md §8.1), above the dynamics' h, in one pass over the grains.
  const CountingFamily family = measure_counting_family(state, box, sim.bed_height(), offsets_,
                                                        config_.measurement.speed_thresholds);
  std::size_t next = kSelectionCount;
  for (const auto& t : family.above) {
    const std::string& name = selections_[next++];
    append_transport(series_, name, t);
    // What the transport base is found from (docs/transport-base.md).
    series_.append("Mvz2_" + name, t.vertical_second_moment, "kg/s^2");
    series_.append("Mz_" + name, t.height_moment, "kg/m");
  }
  for (const auto& t : family.faster) append_transport(series_, selections_[next++], t);
  // M, Q, V without suffix: above the bed height the dynamics use.
  const Transport t = measure_transport(state, box, sim.bed_height(), 0.0);
  series_.append("M", t.mass, "kg/m^2");
  series_.append("Q", t.flux, "kg/(m s)");
  series_.append("V", t.mass > 0 ? t.flux / t.mass : 0.0, "m/s");
  series_.append("grains_above_bed", static_cast<double>(t.grains), "1");

  series_.append("max_overlap_ratio", diag.max_overlap_ratio, "1");
  series_.append("deep_overlaps", static_cast<double>(diag.deep_overlaps), "1");
  series_.append("imaginary_root_cells", static_cast<double>(diag.imaginary_root_cells), "1");
  const double steps = std::max<double>(1.0, static_cast<double>(diag.steps));
  series_.append("wind_sweeps_mean", static_cast<double>(diag.wind_sweeps) / steps, "1");
  series_.append("wind_sweeps_max", static_cast<double>(diag.max_wind_sweeps), "1");
  series_.append("wind_unconverged_steps", static_cast<double>(diag.wind_unconverged_steps), "1");
  series_.append("wind_round_off_steps", static_cast<double>(diag.wind_round_off_steps), "1");
  series_.append("neighbor_rebuilds", static_cast<double>(diag.neighbor_rebuilds), "1");
  // Several slabs: the mean of the slabs' stresses (the wind probes below are slab 0's).
  series_.append("fluid_bed_stress", sim.slab_wind().last_report().fluid_bed_stress, "Pa");
  if (!slabs_.x.empty()) sample_slabs(sim);
  for (const double zd : config_.measurement.wind_probe_diameters) {
    series_.append(fmt::format("wind_at_{:g}d", zd), sim.wind().wind_speed(sim.bed_height() + zd * d),
                   "m/s");
  }
}

void Recorder::sample_slabs(Simulation& sim) {
  // Per slab, the same counting definitions as the box's series, above the slab's own h:
  // M, Q, V above h (offset 0), the counting family above h + each offset and faster than
  // each threshold (model.md §8.1).
  const std::size_t n = slabs_.x.size();
  const double area = slabs_.slab_length * sim.box().length_y;
  std::vector<double> offsets{0.0};
  offsets.insert(offsets.end(), offsets_.begin(), offsets_.end());
  const auto& thresholds = config_.measurement.speed_thresholds;
  std::map<std::string, std::vector<double>> row;
  std::vector<std::pair<std::string, std::string>> order;  // name, unit: recording order
  const auto put = [&](const std::string& name, std::size_t j, double v, const char* unit) {
    auto [it, inserted] = row.try_emplace(name, n, 0.0);
    if (inserted) order.emplace_back(name, unit);
    it->second[j] = v;
  };
  const auto put_transport = [&](const std::string& suffix, std::size_t j, const Transport& t, bool moments) {
    put("M" + suffix, j, t.mass, "kg/m^2");
    put("Q" + suffix, j, t.flux, "kg/(m s)");
    put("V" + suffix, j, t.mass > 0 ? t.flux / t.mass : 0.0, "m/s");
    put("grains" + suffix, j, static_cast<double>(t.grains), "1");
    if (!moments) return;
    put("Mvx2" + suffix, j, t.second_moment, "kg/s^2");
    put("Mvz2" + suffix, j, t.vertical_second_moment, "kg/s^2");
    put("Mz" + suffix, j, t.height_moment, "kg/m");
  };
  const auto heights = sim.slab_bed_heights();
  for (std::size_t j = 0; j < n; ++j) {
    const CountingFamily family = measure_counting_family(sim.state(), sim.slab_partition().members(j), area,
                                                          heights[j], offsets, thresholds);
    put("bed_height", j, heights[j], "m");
    put_transport("", j, family.above[0], false);
    for (std::size_t k = 1; k < offsets.size(); ++k)
      put_transport("_" + selections_[kSelectionCount + k - 1], j, family.above[k], true);
    for (std::size_t k = 0; k < thresholds.size(); ++k)
      put_transport("_" + selections_[kSelectionCount + offsets_.size() + k], j, family.faster[k], false);
    put("fluid_bed_stress", j, sim.slab_wind().slab(j).last_report().fluid_bed_stress, "Pa");
  }
  slabs_.times.push_back(sim.time());
  for (auto& [name, unit] : order) slabs_.append(name, std::move(row[name]), unit);
}

void Recorder::sample_profiles(const Simulation& sim) {
  Profiles p = measure_profiles(sim.state(), sim.box(), profiles_.bin_height, profile_bins_);
  for (std::size_t b = 0; b < profile_bins_; ++b)
    p.wind[b] = sim.wind().wind_speed((static_cast<double>(b) + 0.5) * profiles_.bin_height);
  profiles_.times.push_back(sim.time());
  profiles_.bed_heights.push_back(sim.bed_height());
  profiles_.density.push_back(std::move(p.density));
  profiles_.momentum.push_back(std::move(p.momentum));
  profiles_.second_moment.push_back(std::move(p.second_moment));
  profiles_.wind.push_back(std::move(p.wind));
}

}  // namespace saltation::sim
