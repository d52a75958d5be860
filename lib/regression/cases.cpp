#include "regression/cases.hpp"

#include <fmt/core.h>

#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "analysis/saturation_fit.hpp"
#include "contact/contact_law.hpp"
#include "core/grain_sizes.hpp"
#include "core/random.hpp"
#include "ensemble/job_runner.hpp"
#include "ensemble/reduction.hpp"
#include "integrate/dem_step.hpp"
#include "io/h5_file.hpp"
#include "io/h5_tree.hpp"
#include "sim/placement.hpp"
#include "sim/provenance_file.hpp"
#include "sim/run.hpp"
#include "sim/simulation.hpp"
#include "wind/wind_profile.hpp"

namespace saltation::regression {
namespace {

namespace fs = std::filesystem;

// /provenance in the layout sim's run files use, and the file marked as the result of
// `case_name` (attribute "regression_case" on "/").
void write_case_provenance(io::H5File& f, const std::string& case_name, const sim::Provenance& p) {
  f.set_attribute("/", "regression_case", case_name);
  sim::write_provenance(f, p);
}

// ---- perturbation (the --jitter measurement) ----

// Moves every coordinate by up to kJitterUlps units in the last place, from stream `jitter`:
// the size of the change a different (valid) summation order makes in one step.
constexpr double kJitterUlps = 4.0;

void jitter_matrix(Eigen::Matrix3Xd& m, std::uint64_t jitter) {
  if (jitter == 0) return;
  core::Rng rng(core::derive_seed(jitter, 0x4a17));
  for (Eigen::Index j = 0; j < m.cols(); ++j)
    for (Eigen::Index i = 0; i < 3; ++i)
      m(i, j) += m(i, j) * std::numeric_limits<double>::epsilon() * core::uniform(rng, -kJitterUlps, kJitterUlps);
}

void jitter_values(std::vector<double>& v, std::uint64_t jitter) {
  if (jitter == 0) return;
  core::Rng rng(core::derive_seed(jitter, 0x4a18));
  for (double& x : v) x += x * std::numeric_limits<double>::epsilon() * core::uniform(rng, -kJitterUlps, kJitterUlps);
}

// ---- DEM set-up shared by the collision, bounce and box cases ----

struct Dem {
  core::PeriodicBox box;
  contact::ContactLaw law;
  double dt = 0.0;
  double d = 0.0;  // mean diameter [m]
};

// The production contact law and time step of the configuration (as the Simulation builds
// them), in a box of the given size in mean diameters.
Dem make_dem(const sim::SimulationConfig& c, double lx, double ly, double h) {
  Dem dem;
  dem.d = c.grains.sizes.mean_diameter;
  dem.dt = sim::time_step_of(c);
  dem.law = contact::make_contact_law(c.contact, dem.dt, core::sphere_mass(dem.d, c.grains.density));
  dem.box = core::PeriodicBox{.length_x = lx * dem.d, .length_y = ly * dem.d, .height = h * dem.d};
  return dem;
}

double kinetic_energy(const core::ParticleState& s) {
  double e = 0.0;
  for (std::size_t i = 0; i < s.size(); ++i) e += 0.5 * s.mass[i] * s.velocity.col(i).squaredNorm();
  return e;
}

double potential_energy(const core::ParticleState& s, double g) {
  double e = 0.0;
  for (std::size_t i = 0; i < s.size(); ++i) e += s.mass[i] * g * s.position(2, i);
  return e;
}

// Energy stored in the springs: 0.5 k delta^2 over touching pairs (all pairs, minimum
// image, independent of the neighbour list) and 0.5 k_w delta^2 over wall contacts.
double elastic_energy(const core::ParticleState& s, const Dem& dem) {
  double e = 0.0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    for (std::size_t j = i + 1; j < s.size(); ++j) {
      const Eigen::Vector3d r = dem.box.minimum_image(s.position.col(i) - s.position.col(j));
      const double delta = s.radius[i] + s.radius[j] - r.norm();
      if (delta > 0) e += 0.5 * dem.law.stiffness * delta * delta;
    }
    const double wall = s.radius[i] - s.position(2, i);
    if (wall > 0) e += 0.5 * dem.law.wall_stiffness * wall * wall;
  }
  return e;
}

// Steps a state with the real force loops, Verlet list and integrator (integrate::step_dem),
// after moving it by the --jitter perturbation; counts the contacts it evaluates.
class DemStepper {
 public:
  DemStepper(core::ParticleState& state, const Dem& dem, double gravity, std::uint64_t jitter)
      : state_(state), neighbors_(0.2 * dem.d), in_{dem.box, dem.law, Eigen::Vector3d(0, 0, -gravity), dem.dt} {
    jitter_matrix(state_.position, jitter);
    jitter_matrix(state_.velocity, jitter == 0 ? 0 : jitter + 1);
    integrate::compute_dem_forces(state_, neighbors_, in_, stats_);
  }
  void step() { integrate::step_dem(state_, neighbors_, in_, stats_); }
  [[nodiscard]] const contact::ContactStats& stats() const { return stats_; }

 private:
  core::ParticleState& state_;
  neighbor::VerletList neighbors_;
  integrate::DemStepInput in_;
  contact::ContactStats stats_;
};

// Rows of 3-vectors as a (T, 3) matrix.
Eigen::MatrixXd rows_of(const std::vector<Eigen::Vector3d>& rows) {
  Eigen::MatrixXd m(static_cast<Eigen::Index>(rows.size()), 3);
  for (std::size_t r = 0; r < rows.size(); ++r) m.row(static_cast<Eigen::Index>(r)) = rows[r].transpose();
  return m;
}

// ---- case: binary collision ----

// An oblique collision of two unequal grains without gravity, through contact and well
// past separation: exercises the normal spring, the full-velocity dashpot (tangential part
// too) and the integrator; momentum is conserved, energy only falls.
void compute_binary_collision(const CaseContext& ctx, const fs::path& out) {
  const Dem dem = make_dem(ctx.config, 20, 20, 40);
  const double d = dem.d, rho = ctx.config.grains.density;
  const double d0 = 0.9 * d, d1 = 1.15 * d;
  const double reach = 0.5 * (d0 + d1);
  const double impact = 0.4 * reach;  // impact parameter: oblique
  core::ParticleState s;
  const Eigen::Vector3d centre(10 * d, 10 * d, 20 * d);
  s.add_grain(centre, d0, rho);
  s.add_grain(centre + Eigen::Vector3d(-(std::sqrt(reach * reach - impact * impact) + 0.05 * d), 0.0, impact),
              d1, rho);
  s.velocity.col(0) = Eigen::Vector3d(-0.3, 0.05, 0.0);
  s.velocity.col(1) = Eigen::Vector3d(0.7, 0.0, -0.1);
  DemStepper stepper(s, dem, 0.0, ctx.jitter);
  constexpr int kSteps = 150;  // contact lasts ~30 steps (time.steps_per_collision)
  std::vector<double> time, overlap, energy;
  std::vector<Eigen::Vector3d> x0, x1, v0, v1, momentum;
  auto record = [&](int step) {
    time.push_back(step * dem.dt);
    x0.push_back(s.position.col(0));
    x1.push_back(s.position.col(1));
    v0.push_back(s.velocity.col(0));
    v1.push_back(s.velocity.col(1));
    momentum.push_back(s.mass[0] * s.velocity.col(0) + s.mass[1] * s.velocity.col(1));
    overlap.push_back(std::max(0.0, s.radius[0] + s.radius[1] - (s.position.col(0) - s.position.col(1)).norm()));
    energy.push_back(kinetic_energy(s) + elastic_energy(s, dem));
  };
  record(0);
  for (int step = 1; step <= kSteps; ++step) {
    stepper.step();
    record(step);
  }
  io::H5File f = io::H5File::create(out);
  write_case_provenance(f, "binary_collision", ctx.provenance);
  f.write("/trajectory/time", time, "s");
  f.write_matrix("/trajectory/position_0", rows_of(x0), {.units = "m"});
  f.write_matrix("/trajectory/position_1", rows_of(x1), {.units = "m"});
  f.write_matrix("/trajectory/velocity_0", rows_of(v0), {.units = "m/s"});
  f.write_matrix("/trajectory/velocity_1", rows_of(v1), {.units = "m/s"});
  f.write_matrix("/trajectory/momentum", rows_of(momentum), {.units = "kg m/s"});
  f.write("/trajectory/overlap", overlap, "m");
  f.write("/trajectory/energy", energy, "J");
  f.set_attribute("/", "time_step", dem.dt);
  f.set_attribute("/", "contacts_evaluated", static_cast<std::int64_t>(stepper.stats().contacts));
  f.commit();
}

// ---- case: wall bounce ----

// One grain thrown obliquely at the wall under gravity; it bounces several times and ends
// sliding and resting on the wall: the wall law (normal and tangential dashpot) and gravity.
void compute_wall_bounce(const CaseContext& ctx, const fs::path& out) {
  const Dem dem = make_dem(ctx.config, 20, 20, 40);
  const double d = dem.d, g = ctx.config.grains.gravity;
  core::ParticleState s;
  s.add_grain(Eigen::Vector3d(10 * d, 10 * d, 2 * d), d, ctx.config.grains.density);
  s.velocity.col(0) = Eigen::Vector3d(0.3, -0.1, -0.6);
  DemStepper stepper(s, dem, g, ctx.jitter);
  constexpr double kDuration = 0.04;  // [s] several bounces (e_w = 0.5), then resting contact
  constexpr int kEvery = 5;           // record every 5th step
  const int steps = static_cast<int>(std::ceil(kDuration / dem.dt));
  std::vector<double> time, energy, wall_overlap;
  std::vector<Eigen::Vector3d> x, v;
  for (int step = 0; step <= steps; ++step) {
    if (step > 0) stepper.step();
    if (step % kEvery != 0) continue;
    time.push_back(step * dem.dt);
    x.push_back(s.position.col(0));
    v.push_back(s.velocity.col(0));
    wall_overlap.push_back(std::max(0.0, s.radius[0] - s.position(2, 0)));
    energy.push_back(kinetic_energy(s) + potential_energy(s, g) + elastic_energy(s, dem));
  }
  io::H5File f = io::H5File::create(out);
  write_case_provenance(f, "wall_bounce", ctx.provenance);
  f.write("/trajectory/time", time, "s");
  f.write_matrix("/trajectory/position", rows_of(x), {.units = "m"});
  f.write_matrix("/trajectory/velocity", rows_of(v), {.units = "m/s"});
  f.write("/trajectory/wall_overlap", wall_overlap, "m");
  f.write("/trajectory/energy", energy, "J");
  f.set_attribute("/", "time_step", dem.dt);
  f.set_attribute("/", "wall_contacts_evaluated", static_cast<std::int64_t>(stepper.stats().wall_contacts));
  f.commit();
}

// ---- case: periodic box ----

// About 100 grains of the configured size distribution, placed without overlap with random
// velocities in a small periodic box over the wall, stepped under gravity for a few hundred
// steps: many simultaneous contacts, periodic images, the Verlet list and the wall.
void compute_periodic_box(const CaseContext& ctx, const fs::path& out) {
  const Dem dem = make_dem(ctx.config, 10, 10, 30);
  const double d = dem.d, g = ctx.config.grains.gravity;
  constexpr std::size_t kGrains = 100;
  constexpr int kSteps = 400;
  constexpr int kSnapshotEvery = 100;
  constexpr double kSpeed = 0.5;  // [m/s] standard deviation of each initial velocity component
  core::Rng rng(core::derive_seed(ctx.config.run.seed, 0xb0c5));
  core::ParticleState s;
  const auto diameters = core::sample_diameters(ctx.config.grains.sizes, kGrains, rng);
  sim::place_without_overlap(s, dem.box, diameters, ctx.config.grains.density, 0.7 * d, 12 * d, rng);
  for (std::size_t i = 0; i < s.size(); ++i)
    for (int k = 0; k < 3; ++k) s.velocity(k, static_cast<Eigen::Index>(i)) = kSpeed * core::standard_normal(rng);
  DemStepper stepper(s, dem, g, ctx.jitter);
  std::vector<double> time, kinetic, potential, elastic;
  io::H5File f = io::H5File::create(out);
  write_case_provenance(f, "periodic_box", ctx.provenance);
  for (int step = 0; step <= kSteps; ++step) {
    if (step > 0) stepper.step();
    time.push_back(step * dem.dt);
    kinetic.push_back(kinetic_energy(s));
    potential.push_back(potential_energy(s, g));
    elastic.push_back(elastic_energy(s, dem));
    if (step % kSnapshotEvery == 0) {
      const std::string group = fmt::format("/positions/step_{:04d}", step);
      f.write_matrix(group, s.position.transpose(), {.units = "m"});
    }
  }
  f.write("/energy/time", time, "s");
  f.write("/energy/kinetic", kinetic, "J");
  f.write("/energy/potential", potential, "J");
  f.write("/energy/elastic", elastic, "J");
  f.write_matrix("/final_state/velocity", s.velocity.transpose(), {.units = "m/s"});
  f.write("/final_state/radius", std::span<const double>(s.radius.data(), s.size()), "m");
  f.set_attribute("/", "time_step", dem.dt);
  f.set_attribute("/", "contacts_evaluated", static_cast<std::int64_t>(stepper.stats().contacts));
  f.set_attribute("/", "wall_contacts_evaluated", static_cast<std::int64_t>(stepper.stats().wall_contacts));
  f.commit();
}

// ---- case: wind profile under a prescribed particle stress ----

// Eq. (1) (model.md §5) for three prescribed stresses: none (the log law), an exponentially
// decaying one below rho_f u*^2, and one exceeding rho_f u*^2 near the bed (the
// imaginary-root branch).
void compute_wind_profile(const CaseContext& ctx, const fs::path& out) {
  const wind::WindParams& w = ctx.config.wind;
  const double d = ctx.config.grains.sizes.mean_diameter;
  const double h = 10 * d;
  const double top = h + 100 * d;
  const double scale = w.drag.fluid_density * w.shear_velocity * w.shear_velocity;  // rho_f u*^2
  constexpr double kDecayDiameters = 5.0;
  constexpr int kHeights = 400;
  std::vector<double> z(kHeights);
  for (int i = 0; i < kHeights; ++i)  // geometric spacing from just above h + z_0 to 200 d
    z[static_cast<std::size_t>(i)] = h + w.roughness_length * std::pow(200 * d / w.roughness_length,
                                                                       (i + 0.5) / kHeights);
  jitter_values(z, ctx.jitter);
  io::H5File f = io::H5File::create(out);
  write_case_provenance(f, "wind_profile", ctx.provenance);
  f.write("/profile/z", z, "m");
  const std::array<std::pair<const char*, double>, 3> cases{
      {{"clear_air", 0.0}, {"decaying_stress", 0.6}, {"overloaded_stress", 1.3}}};
  for (const auto& [name, peak] : cases) {
    const double tau0 = peak * scale;
    const auto stress = [&](double zz) { return tau0 * std::exp(-(zz - h) / (kDecayDiameters * d)); };
    const wind::WindProfile profile = wind::prescribed_stress_profile(w, h, stress, top);
    std::vector<double> u(z.size()), tau(z.size());
    profile.sample(z, u);
    for (std::size_t i = 0; i < z.size(); ++i) tau[i] = profile.particle_stress(z[i]);
    f.write(fmt::format("/profile/u_{}", name), u, "m/s");
    f.write(fmt::format("/profile/tau_p_{}", name), tau, "Pa");
    f.set_attribute(fmt::format("/profile/u_{}", name), "imaginary_root_cells",
                    static_cast<std::int64_t>(profile.imaginary_root_cells()));
  }
  f.set_attribute("/", "bed_height", h);
  f.commit();
}

// ---- case: saltation run from the small stored bed ----

sim::PreparedBed load_small_bed(const CaseContext& ctx) {
  sim::PreparedBed bed = sim::load_bed(ctx.inputs_dir / "small_bed.h5");
  jitter_matrix(bed.state.position, ctx.jitter);
  return bed;
}

void compute_saltation_run(const CaseContext& ctx, const fs::path& out) {
  const sim::PreparedBed bed = load_small_bed(ctx);
  sim::RunOptions options;
  options.output = out;
  options.checkpoint = ctx.work_dir / "saltation_run.checkpoint.h5";
  options.provenance = ctx.provenance;
  if (sim::run_sample(ctx.config, bed, options) != sim::RunOutcome::Completed)
    throw std::runtime_error("saltation_run: the run did not complete");
}

// ---- case: three-sample mini-ensemble and the saturation fit ----

constexpr int kEnsembleSamples = 3;

void write_fit(io::H5File& f, const std::string& group, const analysis::SaturationFit& fit) {
  f.create_group(group);
  f.set_attribute(group, "status", std::string(analysis::to_string(fit.status)));
  f.set_attribute(group, "window_points", static_cast<std::int64_t>(fit.window_points));
  f.set_attribute(group, "window_iterations", static_cast<std::int64_t>(fit.window_iterations));
  if (!fit.ok()) return;
  const auto estimate = [](const analysis::Estimate& e) {
    return std::vector<double>{e.value, e.standard_error, e.lower, e.upper};
  };
  f.write(group + "/saturated_flux", estimate(fit.saturated_flux), "kg/(m s)");
  f.write(group + "/offset", estimate(fit.offset), "m");
  f.write(group + "/saturation_length", estimate(fit.saturation_length), "m");
  for (const char* name : {"saturated_flux", "offset", "saturation_length"})
    f.set_attribute(group + "/" + name, "fields", "value, standard_error, lower, upper");
  f.write(group + "/distance", fit.distance, "m");
}

void compute_mini_ensemble(const CaseContext& ctx, const fs::path& out) {
  const sim::PreparedBed bed = load_small_bed(ctx);
  std::vector<ensemble::Job> jobs;
  std::vector<fs::path> files;
  for (int k = 0; k < kEnsembleSamples; ++k) {
    ensemble::Job job{.config = ctx.config, .output = ctx.work_dir / fmt::format("sample_{}.h5", k),
                      .provenance = ctx.provenance, .start_from = {}};
    job.config.run.sample = static_cast<std::uint64_t>(k);
    job.provenance.config_toml = ctx.provenance.config_toml + fmt::format("# sample {}\n", k);
    fs::remove(job.output);  // run_jobs skips finished outputs
    files.push_back(job.output);
    jobs.push_back(std::move(job));
  }
  // Two threads: the reduction must not depend on which sample finishes first.
  ensemble::JobsOptions job_options;
  job_options.threads = 2;
  const ensemble::JobsResult ran = ensemble::run_jobs(jobs, bed, job_options);
  if (!ran.errors.empty()) throw std::runtime_error("mini_ensemble: " + ran.errors.front());
  const fs::path reduced = ctx.work_dir / "ensemble.h5";
  ensemble::reduce_samples(files, reduced, ctx.provenance);

  io::H5File f = io::H5File::create(out);
  const io::H5File in = io::H5File::open_read(reduced);
  io::copy_tree(in, f, "/");
  // The companion's per-sample curves and time-resolved profiles, so that the reference
  // holds the whole reduction.
  const io::H5File samples = io::H5File::open_read(ensemble::samples_file(reduced));
  for (const char* group : {"/samples", "/profiles", "/profiles_std"}) io::copy_tree(samples, f, group);
  // The reducer wrote the full provenance (sim::write_provenance).
  f.set_attribute("/", "regression_case", "mini_ensemble");

  // The ensemble's own fit: 0.02 s is far too short to saturate, so a status is expected.
  const auto time = in.read_vector("/timeseries/time");
  write_fit(f, "/fit_ensemble",
            analysis::fit_saturation(time, in.read_vector("/timeseries/V"), in.read_vector("/timeseries/Q")));
  // Eq. (5) on the stored synthetic curve (known Q_s, x_0, L_s plus seeded noise).
  const io::H5File curve = io::H5File::open_read(ctx.inputs_dir / "synthetic_curve.h5");
  std::vector<double> q = curve.read_vector("/timeseries/Q");
  jitter_values(q, ctx.jitter);
  write_fit(f, "/fit_synthetic",
            analysis::fit_saturation(curve.read_vector("/timeseries/time"), curve.read_vector("/timeseries/V"), q));
  f.commit();
}

// ---- stored inputs ----

const std::vector<std::string> kSmallBedSettings{
    "geometry.preset=\"custom\"", "geometry.length_x_diameters=8.0", "geometry.length_y_diameters=4.0",
    "geometry.height_diameters=200.0", "geometry.bed_grains=60"};

void create_small_bed(const sim::SimulationConfig& config, const sim::Provenance& provenance,
                      const fs::path& out) {
  sim::save_bed(out, sim::prepare_bed(config), provenance);
}

// Q = Q_s (1 - exp(-(X - x_0)/L_s)) with X = ∫V dt for V = V_s (1 - a exp(-t/tau)), times
// independent normal noise of relative size kNoise: a curve whose answer is known.
void create_synthetic_curve(const sim::SimulationConfig& config, const sim::Provenance& provenance,
                            const fs::path& out) {
  constexpr double kQs = 0.02, kX0 = -0.1, kLs = 0.5;          // [kg/(m s)], [m], [m]
  constexpr double kVs = 2.0, kA = 0.5, kTau = 0.3;            // [m/s], [-], [s]
  constexpr double kNoise = 0.01, kDt = 0.005, kEnd = 3.0;     // [-], [s], [s]
  core::Rng rng(core::derive_seed(config.run.seed, 0x5e5));
  std::vector<double> t, v, q, m;
  for (int i = 0; i * kDt <= kEnd + 1e-12; ++i) {
    const double ti = i * kDt;
    const double x = kVs * (ti - kA * kTau * (1.0 - std::exp(-ti / kTau)));
    t.push_back(ti);
    v.push_back(kVs * (1.0 - kA * std::exp(-ti / kTau)));
    q.push_back(kQs * (1.0 - std::exp(-(x - kX0) / kLs)) * (1.0 + kNoise * core::standard_normal(rng)));
    m.push_back(q.back() / v.back());
  }
  io::H5File f = io::H5File::create(out);
  write_case_provenance(f, "synthetic_curve", provenance);
  f.write("/timeseries/time", t, "s");
  f.write("/timeseries/V", v, "m/s");
  f.write("/timeseries/Q", q, "kg/(m s)");
  f.write("/timeseries/M", m, "kg/m^2");
  f.set_attribute("/timeseries", "true_saturated_flux", kQs);
  f.set_attribute("/timeseries", "true_offset", kX0);
  f.set_attribute("/timeseries", "true_saturation_length", kLs);
  f.set_attribute("/timeseries", "relative_noise", kNoise);
  f.commit();
}

std::vector<std::string> with(std::vector<std::string> base, const std::vector<std::string>& more) {
  base.insert(base.end(), more.begin(), more.end());
  return base;
}

}  // namespace

const std::vector<StoredInput>& stored_inputs() {
  static const std::vector<StoredInput> inputs{
      {"small_bed.h5", "60 grains rained and relaxed in 8 d x 4 d x 200 d (sim::prepare_bed, seed 1)",
       kSmallBedSettings, create_small_bed},
      {"synthetic_curve.h5",
       "Eq. (5) curve: Q_s = 0.02 kg/(m s), x_0 = -0.1 m, L_s = 0.5 m, 1 % noise, 601 points",
       {}, create_synthetic_curve},
  };
  return inputs;
}

namespace {

// ---- physics-tier tolerances ----
// Each is set from a measurement: `saltation regression --jitter K` (K = 1..5) moves the
// initial state by up to 4 ulps, the size of the change a different (valid) summation order
// makes in one step; the deviation that carries to the output is in reference_data/README.md.
// A reordering perturbs every step, not only the first, so the tolerances sit 10^3-10^5
// above the measured jitter deviations (more for the many-body cases, whose deviations grow
// with time), and still far below any physically meaningful change (a grain diameter is
// 2e-4 m, grain speeds are ~1 m/s).

// The "wind" meaning of "above the bed" (model.md §6) counts whole grains above the height
// where the profile solved from z = 0 first reaches 0.1 u*. That solve is converged only to
// wind.tolerance, and the profile is nearly flat inside the bed, so a 4-ulp perturbation of
// the bed moves that height by up to 2.5e-5 m (0.12 d) and one bed grain across it
// (measured over K = 1..24: in 14 of the 24 streams the same grain, 1.1e-2 kg/m^2, crossed in
// a sample, never two at once). Its curves therefore get the tolerance of one grain crossing,
// the heaviest of the small bed, in one sample; the other three meanings carry the tight
// physics check. For scale, runs with other launches (run.seed = 2..9) differ from the
// references by up to 1.9e-2 kg/m^2 in M_wind of saltation_run (4.3e-2 in a sample of the
// ensemble, 1.8e-2 in its mean) and by 0.12 relative in V_wind (0.21, 0.095): one grain is
// as much as another launch moves a run's V_wind, less than it moves the rest.
//
// The heaviest grain of inputs/small_bed.h5 (1.22 d) over its 8 d x 4 d footprint [kg/m^2],
// and the least mass above the wind-based height in any sample of the references (13 grains).
constexpr double kHeaviestGrain = 1.6e-2;
constexpr double kLeastMassAboveWind = 0.107;
// V_wind of the ensemble's 0.02 s samples stays below this [m/s] (0.94 in the references).
constexpr double kEnsembleSpeedAboveWind = 1.0;

// `averaged`: how many samples /timeseries/ is the mean of (1 for one run). A grain crossing
// in one sample moves a sample's curve by one grain, the mean of n by 1/n of it, and the
// standard deviation over n samples by at most 1/sqrt(n) of it (the centred vector moves by
// at most sqrt(1 - 1/n) of the change, over sqrt(n - 1)).
std::vector<ToleranceRule> run_rules(int averaged) {
  const char* grains = "whole grains cross the wind-based bed height under round-off (see above)";
  std::vector<ToleranceRule> r;
  for (const char* group : {"/timeseries/", "/samples/", "/timeseries_std/"}) {
    const std::string g = group;
    const bool std_dev = g == "/timeseries_std/";
    const double n = g == "/timeseries/" ? static_cast<double>(averaged) : 1.0;
    const double share = std_dev ? 1.0 / std::sqrt(static_cast<double>(kEnsembleSamples)) : 1.0 / n;  // of one grain
    const double mass = share * kHeaviestGrain;                       // [kg/m^2]
    // V = Q/M, and a resting grain leaving M takes no Q with it: V grows by m/(M - m).
    const double speed = kHeaviestGrain / n / (kLeastMassAboveWind - kHeaviestGrain / n);
    // Diagnostic, not physics: whether the wind height's root find ended at round-off (0/1 per
    // sample) flips with the root's path (measured: in 7 of 24 jitter streams, one sample).
    r.push_back({g + "bed_height_wind_round_off", 1.0, 0.0, "0/1 per sample: whether the root find ended at round-off"});
    r.push_back({g + "bed_height_wind", 5e-5, 0.0, "0.25 d: 2x the 0.12 d jump measured under jitter (K = 1..24)"});
    r.push_back({g + "M_wind", mass, 0.0,
                 std_dev ? "one heaviest grain in one of 3 samples: 1/sqrt(3) of 1.6e-2 kg/m^2; measured 4.6e-3"
                 : n > 1 ? "one heaviest grain in one of 3 samples: 1.6e-2/3 kg/m^2; measured 3.7e-3"
                         : "one heaviest grain (1.6e-2 kg/m^2) crossing; measured 1.1e-2 (one grain)"});
    r.push_back({g + "Q_wind", share * kHeaviestGrain * 1e-3, 0.0,
                 "that grain resting (< 1 mm/s) as it crosses; measured 1.8e-7 kg/(m s)"});
    if (std_dev)
      r.push_back({g + "V_wind", speed * kEnsembleSpeedAboveWind * share, 0.0,
                   "one sample's V_wind moved by 0.18 of <= 1 m/s, over sqrt(3); measured 6.9e-3 m/s"});
    else
      r.push_back({g + "V_wind", 0.0, speed,
                   n > 1 ? "M of the mean less a third of the heaviest grain: 0.0053/(0.107 - 0.0053); measured 0.030"
                         : "M_wind >= 0.107 kg/m^2 less the heaviest grain: 0.016/(0.107 - 0.016); measured 0.091"});
    r.push_back({g + "grains_wind", share + 1e-9, 0.0, grains});
    r.push_back({g + "Mvx2_wind", 1e-12, 1e-8, "resting grains carry no x-momentum; measured 2.8e-12 + 2.5e-11 rel"});
    // Solver work, not physics: how many sweeps the root find takes to reach wind.tolerance
    // and when the Verlet list is rebuilt depend on the path round-off takes.
    r.push_back({g + "wind_sweeps", 2.0, 0.5, "root-finder sweeps per step: path-dependent work count"});
    r.push_back({g + "neighbor_rebuilds", 2.0, 0.0, "Verlet rebuilds per sample interval: work count"});
  }
  r.push_back({"/final_state/force", 1e-15, 1e-8,
               "1e-8 m g: resting grains' net forces are round-off of cancelling contacts (measured 5e-19 N)"});
  r.push_back({"/", 1e-12, 1e-8,
               "measured <= 6.7e-11 rel (wind probes and bed stress, limited by the root finder) and "
               "<= 3e-14 rel for M, Q, V, h; 1e-12 absolute is negligible in every unit here"});
  return r;
}

}  // namespace

const std::vector<RegressionCase>& all_cases() {
  static const std::vector<RegressionCase> cases = [] {
    std::vector<RegressionCase> c;
    c.push_back({"binary_collision",
                 "oblique collision of a 0.9 d and a 1.15 d grain, no gravity, 150 steps",
                 {},
                 compute_binary_collision,
                 {{"/trajectory/position", 1e-13, 0.0, "m; jitter 5.0e-17 m, 150 steps"},
                  {"/trajectory/velocity", 1e-10, 0.0, "m/s; jitter 2.9e-14 m/s"},
                  {"/trajectory/momentum", 1e-20, 0.0, "kg m/s, 1e-12 of a grain's; jitter 1.7e-23"},
                  {"/trajectory/overlap", 1e-15, 0.0, "m, 1e-10 of the peak overlap; jitter 2.9e-18 m"},
                  {"/trajectory/energy", 1e-22, 1e-10, "J; jitter 2.4e-14 rel"}}});
    c.push_back({"wall_bounce", "one grain thrown at the wall under gravity, 0.04 s", {},
                 compute_wall_bounce,
                 {{"/trajectory/position", 1e-12, 0.0, "m; jitter 2.2e-17 m, 8700 steps"},
                  {"/trajectory/velocity", 1e-10, 0.0, "m/s; jitter 3.9e-15 m/s"},
                  {"/trajectory/wall_overlap", 1e-14, 0.0, "m; jitter 3.3e-19 m"},
                  {"/trajectory/energy", 1e-22, 1e-9, "J; jitter 8.4e-15 rel"}}});
    c.push_back({"periodic_box", "100 grains with random velocities in a 10 d x 10 d periodic box, 400 steps",
                 {}, compute_periodic_box,
                 {{"/positions", 1e-11, 0.0, "m; jitter grows 2e-18 -> 1.2e-16 m over 400 steps (many-body)"},
                  {"/final_state/velocity", 1e-8, 0.0, "m/s; jitter 4.4e-13 m/s"},
                  {"/energy/kinetic", 0.0, 1e-9, "jitter 7.5e-15 rel"},
                  {"/energy/potential", 0.0, 1e-11, "jitter 8.9e-16 rel"},
                  {"/energy/elastic", 1e-17, 1e-8, "J; jitter 1.4e-21 J"}}});
    c.push_back({"wind_profile", "Eq. (1) at u* = 0.8 m/s under no, decaying and overloaded particle stress",
                 {"wind.shear_velocity=0.8"}, compute_wind_profile,
                 {{"/profile/u_", 1e-11, 1e-10, "m/s; jitter 5.1e-13 m/s: sums of <= 400 log segments"},
                  {"/profile/tau_p_", 0.0, 1e-12, "exp() of the heights; jitter 1e-15 rel"},
                  {"/profile/z", 0.0, 1e-14, "pow() of the grid; a few ulps"}}});
    c.push_back({"saltation_run", "0.05 s at u* = 0.8 m/s from the small stored bed",
                 with(kSmallBedSettings, {"wind.shear_velocity=0.8", "time.end_time=0.05",
                                          "time.sample_interval=0.0025", "time.profile_interval=0.025",
                                          "time.checkpoint_interval=1.0"}),
                 compute_saltation_run, run_rules(1)});
    std::vector<ToleranceRule> ensemble_rules{
        {"/fit_synthetic/distance", 0.0, 1e-12, "a cumulative trapezoid sum; jitter 0 (V is not jittered)"},
        {"/fit_synthetic", 1e-15, 1e-8, "the fit converges to its own tolerance; jitter 2.9e-14 rel"}};
    for (auto& rule : run_rules(kEnsembleSamples)) ensemble_rules.push_back(rule);
    c.push_back({"mini_ensemble",
                 "three 0.02 s samples at u* = 0.8 m/s from the small bed, reduced; Eq. (5) fits",
                 with(kSmallBedSettings, {"wind.shear_velocity=0.8", "time.end_time=0.02",
                                          "time.sample_interval=0.0025", "time.profile_interval=0.01",
                                          "time.checkpoint_interval=1.0"}),
                 compute_mini_ensemble, ensemble_rules});
    return c;
  }();
  return cases;
}

}  // namespace saltation::regression
