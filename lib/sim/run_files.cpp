#include "sim/run_files.hpp"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <ctime>
#include <fmt/core.h>
#include <stdexcept>

#include "io/h5_file.hpp"
#include "sim/provenance_file.hpp"
#include "io/snapshots.hpp"

namespace saltation::sim {
namespace {

// File kinds, stored as /format attributes so that a bed file is never read as a run.
constexpr const char* kBedKind = "saltation-bed";
constexpr const char* kCheckpointKind = "saltation-checkpoint";
constexpr const char* kRunKind = "saltation-run";
constexpr std::int64_t kFormatVersion = 1;

std::string join_names(const std::vector<std::string>& names);

void write_file_header(io::H5File& f, const Provenance& p, const char* kind) {
  f.set_attribute("/", "kind", kind);
  f.set_attribute("/", "format_version", kFormatVersion);
  write_provenance(f, p);
}

void require_kind(const io::H5File& f, const std::filesystem::path& path, const char* kind) {
  if (!f.has_attribute("/", "kind") || f.attribute_string("/", "kind") != kind) {
    throw std::runtime_error(fmt::format("{}: not a {} file (its root attribute 'kind' is {})",
                                         path.string(), kind,
                                         f.has_attribute("/", "kind")
                                             ? "'" + f.attribute_string("/", "kind") + "'"
                                             : "missing"));
  }
}

void write_state(io::H5File& f, const std::string& group, const core::ParticleState& s) {
  f.write_matrix(group + "/position", s.position.transpose(), {.units = "m"});
  f.write_matrix(group + "/velocity", s.velocity.transpose(), {.units = "m/s"});
  f.write_matrix(group + "/force", s.force.transpose(), {.units = "N"});
  f.write(group + "/radius", std::span<const double>(s.radius.data(), s.size()), "m");
  f.write(group + "/mass", std::span<const double>(s.mass.data(), s.size()), "kg");
}

core::ParticleState read_state(const io::H5File& f, const std::string& group) {
  core::ParticleState s;
  const Eigen::MatrixXd position = f.read_matrix(group + "/position");
  const auto radius = f.read_vector(group + "/radius");
  const auto mass = f.read_vector(group + "/mass");
  const auto n = static_cast<Eigen::Index>(radius.size());
  if (position.rows() != n || position.cols() != 3 || static_cast<Eigen::Index>(mass.size()) != n)
    throw std::runtime_error(fmt::format("{}: inconsistent grain arrays ({} radii, {} masses, "
                                         "positions {}x{})", group, n, mass.size(),
                                         position.rows(), position.cols()));
  s.resize(radius.size());
  s.position = position.transpose();
  s.velocity = f.read_matrix(group + "/velocity").transpose();
  s.force = f.exists(group + "/force") ? Eigen::Matrix3Xd(f.read_matrix(group + "/force").transpose())
                                       : Eigen::Matrix3Xd::Zero(3, n);
  for (Eigen::Index i = 0; i < n; ++i) {
    s.radius[i] = radius[static_cast<std::size_t>(i)];
    s.mass[i] = mass[static_cast<std::size_t>(i)];
    if (!(s.radius[i] > 0.0) || !(s.mass[i] > 0.0))
      throw std::runtime_error(fmt::format("{}: grain {} has radius {} m and mass {} kg; both "
                                           "must be positive", group, i, s.radius[i], s.mass[i]));
    s.inv_mass[i] = 1.0 / s.mass[i];
  }
  return s;
}

void write_series(io::H5File& f, const std::string& group, const TimeSeries& series) {
  f.create_group(group);
  for (const auto& name : series.names)
    f.write(group + "/" + name, series.columns.at(name), series.units.at(name));
}

TimeSeries read_series(const io::H5File& f, const std::string& group) {
  TimeSeries series;
  // The recording order is kept in an attribute so that a resumed run appends in order.
  const std::string order = f.attribute_string(group, "order");
  std::size_t start = 0;
  while (start < order.size()) {
    const auto end = order.find(',', start);
    const std::string name = order.substr(start, end == std::string::npos ? end : end - start);
    series.names.push_back(name);
    series.columns[name] = f.read_vector(group + "/" + name);
    series.units[name] = f.attribute_string(group + "/" + name, "units");
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return series;
}

Eigen::MatrixXd rows_to_matrix(const std::vector<std::vector<double>>& rows) {
  if (rows.empty()) return {};
  Eigen::MatrixXd m(static_cast<Eigen::Index>(rows.size()), static_cast<Eigen::Index>(rows[0].size()));
  for (std::size_t r = 0; r < rows.size(); ++r)
    for (std::size_t c = 0; c < rows[r].size(); ++c)
      m(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c)) = rows[r][c];
  return m;
}

std::vector<std::vector<double>> matrix_to_rows(const Eigen::MatrixXd& m) {
  std::vector<std::vector<double>> rows(static_cast<std::size_t>(m.rows()));
  for (Eigen::Index r = 0; r < m.rows(); ++r)
    rows[static_cast<std::size_t>(r)].assign(m.row(r).begin(), m.row(r).end());
  return rows;
}

void write_profiles(io::H5File& f, const ProfileSeries& p) {
  f.create_group("/profiles");
  f.set_attribute("/profiles", "bin_height", p.bin_height);
  f.write("/profiles/time", p.times, "s");
  f.write("/profiles/bed_height", p.bed_heights, "m");
  std::vector<double> z;
  const std::size_t bins = p.density.empty() ? 0 : p.density[0].size();
  for (std::size_t b = 0; b < bins; ++b) z.push_back((static_cast<double>(b) + 0.5) * p.bin_height);
  f.write("/profiles/z", z, "m");
  f.write_matrix("/profiles/density", rows_to_matrix(p.density), {.units = "kg/m^3"});
  f.write_matrix("/profiles/momentum", rows_to_matrix(p.momentum), {.units = "kg/(m^2 s)"});
  f.write_matrix("/profiles/second_moment", rows_to_matrix(p.second_moment), {.units = "kg/(m s^2)"});
  f.write_matrix("/profiles/wind", rows_to_matrix(p.wind), {.units = "m/s"});
}

ProfileSeries read_profiles(const io::H5File& f) {
  ProfileSeries p;
  p.bin_height = f.attribute_double("/profiles", "bin_height");
  p.times = f.read_vector("/profiles/time");
  p.bed_heights = f.read_vector("/profiles/bed_height");
  if (!p.times.empty()) {
    p.density = matrix_to_rows(f.read_matrix("/profiles/density"));
    p.momentum = matrix_to_rows(f.read_matrix("/profiles/momentum"));
    p.second_moment = matrix_to_rows(f.read_matrix("/profiles/second_moment"));
    p.wind = matrix_to_rows(f.read_matrix("/profiles/wind"));
  }
  return p;
}

// Several slabs only (model.md §11): a homogeneous run's file has no /slabs, as before.
void write_slabs(io::H5File& f, const SlabSeries& s) {
  if (s.x.empty()) return;
  f.create_group("/slabs");
  f.set_attribute("/slabs", "slab_length", s.slab_length);
  f.set_attribute("/slabs", "order", join_names(s.names));
  f.write("/slabs/x", s.x, "m");
  f.write("/slabs/shear_velocity", s.shear_velocity, "m/s");
  f.write("/slabs/time", s.times, "s");
  for (const auto& name : s.names)
    f.write_matrix("/slabs/" + name, rows_to_matrix(s.rows.at(name)), {.units = s.units.at(name)});
}

SlabSeries read_slabs(const io::H5File& f) {
  SlabSeries s;
  if (!f.exists("/slabs")) return s;
  s.slab_length = f.attribute_double("/slabs", "slab_length");
  s.x = f.read_vector("/slabs/x");
  s.shear_velocity = f.read_vector("/slabs/shear_velocity");
  s.times = f.read_vector("/slabs/time");
  const std::string order = f.attribute_string("/slabs", "order");
  for (std::size_t start = 0; start < order.size();) {
    const auto end = order.find(',', start);
    const std::string name = order.substr(start, end == std::string::npos ? end : end - start);
    s.names.push_back(name);
    s.rows[name] = s.times.empty() ? std::vector<std::vector<double>>{} : matrix_to_rows(f.read_matrix("/slabs/" + name));
    s.units[name] = f.attribute_string("/slabs/" + name, "units");
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return s;
}

void write_snapshots(io::H5File& f, const std::vector<Snapshot>& snapshots) {
  for (std::size_t k = 0; k < snapshots.size(); ++k)
    io::write_snapshot(f, k, snapshots[k].state, snapshots[k].time);
}

std::vector<Snapshot> read_snapshots(const io::H5File& f) {
  std::vector<Snapshot> out;
  if (!f.exists("/snapshots")) return out;
  for (const auto& name : f.list("/snapshots")) {
    const std::string g = "/snapshots/" + name;
    Snapshot s;
    s.time = f.attribute_double(g, "time");
    const Eigen::MatrixXd x = f.read_matrix(g + "/position");
    const auto d = f.read_vector(g + "/diameter");
    s.state.resize(d.size());
    s.state.position = x.transpose();
    s.state.velocity = f.read_matrix(g + "/velocity").transpose();
    for (std::size_t i = 0; i < d.size(); ++i) s.state.radius[static_cast<Eigen::Index>(i)] = 0.5 * d[i];
    out.push_back(std::move(s));
  }
  return out;
}

std::string join_names(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ",") + n;
  return s;
}

}  // namespace

void write_provenance(io::H5File& f, const Provenance& p) {
  f.create_group("/provenance");
  f.write_string("/provenance/config", p.config_toml);
  f.set_attribute("/provenance", "version", p.version);
  f.set_attribute("/provenance", "git_commit", p.git_commit);
  f.set_attribute("/provenance", "compiler", p.compiler);
  f.set_attribute("/provenance", "build_type", p.build_type);
  f.set_attribute("/provenance", "compile_flags", p.compile_flags);
  f.set_attribute("/provenance", "command_line", p.command_line);
  // int64 like every integer of the files; run.seed's range (config_ranges.cpp) keeps it below 2^63.
  f.set_attribute("/provenance", "seed", static_cast<std::int64_t>(p.seed));
  f.set_attribute("/provenance", "hostname", p.hostname);
  const double wall = p.started ? std::chrono::duration<double>(std::chrono::steady_clock::now() - *p.started).count() : NAN;
  f.set_attribute("/provenance", "wall_time", wall);
  f.set_attribute("/provenance", "start_time", p.start_time);
  f.set_attribute("/provenance", "end_time", p.end_time);
  if (!p.resumed_from.empty()) f.write("/provenance/resumed_from", p.resumed_from, "s");
}

std::string utc_now() {
  const auto now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm tm{};
  gmtime_r(&now, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

std::string host_name() {
  char host[256] = {};
  if (gethostname(host, sizeof host - 1) != 0) return "";
  return host;
}

void save_bed(const std::filesystem::path& path, const PreparedBed& bed, const Provenance& provenance) {
  io::H5File f = io::H5File::create(path);
  write_file_header(f, provenance, kBedKind);
  write_state(f, "/bed", bed.state);
  f.set_attribute("/bed", "settle_time", bed.settle_time);
  f.set_attribute("/bed", "kinetic_energy_ratio", bed.kinetic_energy_ratio);
  f.set_attribute("/bed", "bed_height", bed.bed_height);
  f.commit();
}

PreparedBed load_bed(const std::filesystem::path& path) {
  const io::H5File f = io::H5File::open_read(path);
  require_kind(f, path, kBedKind);
  PreparedBed bed;
  bed.state = read_state(f, "/bed");
  bed.settle_time = f.attribute_double("/bed", "settle_time");
  bed.kinetic_energy_ratio = f.attribute_double("/bed", "kinetic_energy_ratio");
  bed.bed_height = f.attribute_double("/bed", "bed_height");
  return bed;
}

void prepare_bed_file(const std::filesystem::path& path, const SimulationConfig& config, Provenance provenance,
                      const SettleProgress& progress) {
  if (std::filesystem::exists(path)) return;
  if (!path.parent_path().empty()) std::filesystem::create_directories(path.parent_path());
  const PreparedBed bed = prepare_bed(config, progress);
  provenance.end_time = utc_now();
  const auto partial = path.string() + ".partial-write";
  save_bed(partial, bed, provenance);
  std::filesystem::rename(partial, path);
}

core::ParticleState load_final_state(const std::filesystem::path& path) {
  const io::H5File f = io::H5File::open_read(path);
  require_kind(f, path, kRunKind);
  return read_state(f, "/final_state");
}

void save_checkpoint(const std::filesystem::path& path, const Simulation& sim, const Recorder& recorder,
                     const Provenance& provenance) {
  io::H5File f = io::H5File::create(path);
  write_file_header(f, provenance, kCheckpointKind);
  write_state(f, "/checkpoint/state", sim.state());
  const ResumeState r = sim.resume_state();
  f.set_attribute("/checkpoint", "time", r.time);
  f.set_attribute("/checkpoint", "step", static_cast<std::int64_t>(r.step));
  f.set_attribute("/checkpoint", "bed_height", r.bed_height);
  f.set_attribute("/checkpoint", "next_bed_height_step", static_cast<std::int64_t>(r.next_bed_height_step));
  f.write("/checkpoint/wind_state", r.wind_state);
  f.set_attribute("/checkpoint", "wind_state_layout", std::int64_t{wind::CoupledWind::kStateLayout});
  f.write_matrix("/checkpoint/neighbor_reference", r.neighbor_reference.transpose(), {.units = "m"});
  f.set_attribute("/checkpoint", "neighbor_query_work", static_cast<std::int64_t>(r.neighbor_query_work));
  const std::vector<std::int64_t> fixed(r.fixed_grains.begin(), r.fixed_grains.end());
  f.write("/checkpoint/fixed_grains", std::span<const std::int64_t>(fixed));
  // Several slabs only (model.md §11), so that a homogeneous run's checkpoint is unchanged.
  if (!r.slab_bed_heights.empty()) f.write("/checkpoint/slab_bed_heights", r.slab_bed_heights, "m");
  write_series(f, "/timeseries", recorder.series());
  f.set_attribute("/timeseries", "order", join_names(recorder.series().names));
  f.set_attribute("/timeseries", "selections", join_names(recorder.selections()));
  write_profiles(f, recorder.profiles());
  write_slabs(f, recorder.slabs());
  write_snapshots(f, recorder.snapshots());
  f.commit();
}

Checkpoint load_checkpoint(const std::filesystem::path& path) {
  const io::H5File f = io::H5File::open_read(path);
  require_kind(f, path, kCheckpointKind);
  Checkpoint c;
  c.state = read_state(f, "/checkpoint/state");
  c.resume.time = f.attribute_double("/checkpoint", "time");
  c.resume.step = static_cast<std::uint64_t>(f.attribute_int("/checkpoint", "step"));
  c.resume.bed_height = f.attribute_double("/checkpoint", "bed_height");
  c.resume.next_bed_height_step =
      static_cast<std::uint64_t>(f.attribute_int("/checkpoint", "next_bed_height_step"));
  // An older layout would be misread (its last value taken for the solver's slope), so it is
  // refused; resuming it with a fresh slope would not continue bit-identically either.
  const std::int64_t layout = f.has_attribute("/checkpoint", "wind_state_layout")
                                  ? f.attribute_int("/checkpoint", "wind_state_layout")
                                  : 1;
  if (layout != wind::CoupledWind::kStateLayout)
    throw std::runtime_error(fmt::format(
        "{}: /checkpoint/wind_state has layout {}, this build reads layout {} (layout 2 added the "
        "wind root finder's remembered slope); delete the checkpoint to start the run afresh",
        path.string(), layout, wind::CoupledWind::kStateLayout));
  c.resume.wind_state = f.read_vector("/checkpoint/wind_state");
  c.resume.neighbor_reference = f.read_matrix("/checkpoint/neighbor_reference").transpose();
  c.resume.neighbor_query_work = static_cast<std::uint64_t>(f.attribute_int("/checkpoint", "neighbor_query_work"));
  if (!f.exists("/checkpoint/fixed_grains"))
    throw std::runtime_error(fmt::format("{}: no /checkpoint/fixed_grains (a checkpoint of an older "
                                         "format); delete it to start afresh", path.string()));
  for (const std::int64_t i : f.read_int_vector("/checkpoint/fixed_grains")) {
    if (i < 0 || i >= static_cast<std::int64_t>(c.state.size()))
      throw std::runtime_error(fmt::format("{}: /checkpoint/fixed_grains holds grain {}, outside "
                                           "[0, {})", path.string(), i, c.state.size()));
    c.resume.fixed_grains.push_back(static_cast<std::uint32_t>(i));
  }
  if (f.exists("/checkpoint/slab_bed_heights")) c.resume.slab_bed_heights = f.read_vector("/checkpoint/slab_bed_heights");
  c.series = read_series(f, "/timeseries");
  c.profiles = read_profiles(f);
  c.slabs = read_slabs(f);
  c.snapshots = read_snapshots(f);
  c.config_toml = f.read_string("/provenance/config");
  if (f.exists("/provenance/resumed_from")) c.resumed_from = f.read_vector("/provenance/resumed_from");
  return c;
}

void write_run_output(const std::filesystem::path& path, const Simulation& sim,
                      const Recorder& recorder, const Provenance& provenance) {
  io::H5File f = io::H5File::create(path);
  write_file_header(f, provenance, kRunKind);
  write_series(f, "/timeseries", recorder.series());
  f.set_attribute("/timeseries", "order", join_names(recorder.series().names));
  f.set_attribute("/timeseries", "selections", join_names(recorder.selections()));
  write_profiles(f, recorder.profiles());
  write_slabs(f, recorder.slabs());
  write_state(f, "/final_state", sim.state());
  f.set_attribute("/final_state", "time", sim.time());
  f.set_attribute("/", "time_step", sim.time_step());
  f.set_attribute("/", "steps", static_cast<std::int64_t>(sim.step_count()));
  write_snapshots(f, recorder.snapshots());
  f.commit();
  if (!recorder.snapshots().empty()) io::write_xdmf(path, io::xdmf_path_for(path));
}

}  // namespace saltation::sim
