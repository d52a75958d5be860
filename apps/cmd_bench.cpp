// `saltation bench`: particle-steps per second of the granular core (gravity, contacts,
// wall; no wind) on one thread and on all cores, on the state LAMMPS's granular package
// runs in ../shared/bench/lammps/ (--lammps-data) or on a bed settled here; and, with
// --state saturated, of the production step (wind on, coupled, default configuration) on
// stored saturated states.
#include <fmt/core.h>

#include <algorithm>
#include <filesystem>
#include <latch>
#include <map>
#include <nlohmann/json.hpp>
#include <thread>

#include "app_support.hpp"
#include "bench_saturated.hpp"
#include "bench_state.hpp"
#include "command_registry.hpp"
#include "config_file.hpp"
#include "core/random.hpp"
#include "integrate/granular_bed.hpp"
#include "lammps_data.hpp"

namespace {
using namespace saltation;
using app::BenchParams;

constexpr double d = 200e-6;  // mean diameter [m] (model.md §1)

struct BenchOptions {
  std::string lammps_data;
  std::uint64_t steps = 20000;
  unsigned threads = std::max(1u, std::thread::hardware_concurrency());
  std::string params;  // "" = lammps for a data file, production otherwise
  std::size_t grains = 1410;
  std::size_t launch = 0;
  double skin_diameters = 0.2;
  double settle_time = 1.0;  // [s]
  std::uint64_t seed = 1;
  bool json = false;
  // --state saturated
  std::string state = "granular";
  std::vector<double> shear_velocities{1.2, 1.8};
  std::string bed = std::string(SALTATION_SOURCE_DIR) + "/results/paper-reproduction/bed.h5";
  std::string states_dir = std::string(SALTATION_SOURCE_DIR) + "/bench/states";
  double spin_up = 0.5;  // [s] from the launch: transport at 1.8 m/s saturates within ~0.3 s
};

// Re-launches the `count` highest grains 2-72 d above the bed at v = (1.9, 0, -0.5) m/s
// (what ../shared/bench/lammps/in.prep does), placed without overlap.
void launch_highest(core::ParticleState& s, const core::PeriodicBox& box, std::size_t count,
                    core::Rng& rng) {
  std::vector<Eigen::Index> order(static_cast<std::size_t>(s.position.cols()));
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<Eigen::Index>(i);
  std::sort(order.begin(), order.end(),
            [&](Eigen::Index a, Eigen::Index b) { return s.position(2, a) > s.position(2, b); });
  count = std::min(count, order.size());
  const double surface = count < order.size() ? s.position(2, order[count]) : 0.0;
  for (std::size_t k = 0; k < count; ++k) {
    const Eigen::Index i = order[k];
    for (int attempt = 0;; ++attempt) {
      const Eigen::Vector3d x(core::uniform(rng, 0, box.length_x), core::uniform(rng, 0, box.length_y),
                              surface + core::uniform(rng, 2.0, 72.0) * d);
      bool free = true;
      for (Eigen::Index j = 0; j < s.position.cols() && free; ++j)
        free = j == i || box.minimum_image(x - s.position.col(j)).norm() > s.radius[i] + s.radius[j];
      if (free) {
        s.position.col(i) = x;
        s.velocity.col(i) = Eigen::Vector3d(1.9, 0.0, -0.5);
        break;
      }
      if (attempt > 100000) throw std::runtime_error("bench: no free place to launch a grain");
    }
  }
}

app::BenchSetup make_setup(const BenchOptions& o) {
  app::BenchSetup setup;
  setup.skin = o.skin_diameters * d;
  const std::map<std::string, BenchParams> names{{"lammps", BenchParams::Lammps},
                                                 {"production", BenchParams::Production}};
  std::string params = o.params;
  if (params.empty()) params = o.lammps_data.empty() ? "production" : "lammps";
  const BenchParams which = names.at(params);
  if (!o.lammps_data.empty()) {
    app::LammpsData data = app::read_lammps_data(o.lammps_data);
    setup.box = data.box;
    setup.state = std::move(data.state);
    // LAMMPS calibrates gamma_n for the mean pair of d = 200 um (params.lmp: mref).
    set_bench_law(setup, which, core::sphere_mass(d, 2650.0), setup.state.mass.minCoeff());
    setup.source = o.lammps_data;
    return setup;
  }
  setup.box = core::PeriodicBox{.length_x = 50 * d, .length_y = 7.5 * d, .height = 400 * d};
  integrate::BedParams bed;
  bed.grains = o.grains;
  bed.skin = setup.skin;
  bed.max_settle_time = o.settle_time;
  const double d_min = d * (1.0 - bed.sizes.max_deviation());
  set_bench_law(setup, which, core::sphere_mass(d, bed.density), core::sphere_mass(d_min, bed.density));
  core::Rng rng(o.seed);
  integrate::SettledBed settled = integrate::rain_and_settle(setup.box, setup.law, setup.time_step, bed, rng);
  setup.state = std::move(settled.state);
  launch_highest(setup.state, setup.box, o.launch, rng);
  setup.source = fmt::format("bed of {} grains settled here for {:.3f} s (KE/(N m g d) = {:.2g}), "
                             "{} highest re-launched, seed {}",
                             o.grains, settled.settle_time, settled.kinetic_energy_ratio, o.launch, o.seed);
  return setup;
}

void run_bench(const BenchOptions& o) {
  const app::BenchSetup setup = make_setup(o);
  const double n = static_cast<double>(setup.state.size());
  const app::BenchRun one = app::run_bench_copy(setup, o.steps);
  std::vector<app::BenchRun> runs(o.threads);
  {
    std::latch start(static_cast<std::ptrdiff_t>(o.threads));
    std::vector<std::thread> pool;
    for (unsigned t = 0; t < o.threads; ++t)
      pool.emplace_back([&, t] {
        start.arrive_and_wait();
        runs[t] = app::run_bench_copy(setup, o.steps);
      });
    for (auto& th : pool) th.join();
  }
  double slowest = 0.0;
  bool identical = true;
  for (const auto& r : runs) {
    slowest = std::max(slowest, r.seconds);
    identical = identical && r.position_checksum == one.position_checksum;
  }
  const double steps = static_cast<double>(o.steps);
  const double rate_one = n * steps / one.seconds;
  const double rate_all = static_cast<double>(o.threads) * n * steps / slowest;
  const double rate_one_cpu = n * steps / one.cpu_seconds;
  const double contacts_per_step = static_cast<double>(one.stats.contacts) / steps;
  const char* note = "all cores = one independent copy of the state per thread, run concurrently "
                     "(how ensembles use cores); rate = threads * grains * steps / slowest thread";
  if (o.json) {
    nlohmann::json j{{"source", setup.source},
                     {"grains", setup.state.size()},
                     {"steps", o.steps},
                     {"time_step_s", setup.time_step},
                     {"skin_m", setup.skin},
                     {"stiffness_N_per_m", setup.law.stiffness},
                     {"dashpot_direction", contact::to_string(setup.law.dashpot_direction)},
                     {"damping_scheme", contact::to_string(setup.law.damping_scheme)},
                     {"particle_steps_per_s_one_thread", rate_one},
                     {"threads", o.threads},
                     {"particle_steps_per_s_all_cores", rate_all},
                     {"particle_steps_per_s_per_core_all_cores", rate_all / o.threads},
                     {"seconds_one_thread", one.seconds},
                     {"cpu_seconds_one_thread", one.cpu_seconds},
                     {"particle_steps_per_cpu_s_one_thread", rate_one_cpu},
                     {"candidate_pairs_per_step", one.mean_pairs},
                     {"neighbor_rebuilds", one.rebuilds},
                     {"contacts_per_step", contacts_per_step},
                     {"wall_contacts_per_step", static_cast<double>(one.stats.wall_contacts) / steps},
                     {"max_overlap_ratio", one.stats.max_overlap_ratio},
                     {"deep_overlaps", one.stats.deep_overlaps},
                     {"final_kinetic_energy_J", one.kinetic_energy},
                     {"copies_bit_identical", identical},
                     {"note", note}};
    fmt::print("{}\n", j.dump(2));
    return;
  }
  fmt::print("state: {} ({} grains)\n", setup.source, setup.state.size());
  fmt::print("law: k = {} N/m, dashpot {}, damping {}, dt = {:.4g} s, skin = {:.3g} m; {} steps\n",
             setup.law.stiffness, contact::to_string(setup.law.dashpot_direction),
             contact::to_string(setup.law.damping_scheme), setup.time_step, setup.skin, o.steps);
  fmt::print("one thread:  {:.4g} particle-steps/s ({:.3f} s wall; per CPU-second of the thread "
             "{:.4g})\n", rate_one, one.seconds, rate_one_cpu);
  fmt::print("work:        {} neighbour rebuilds, {:.1f} candidate pairs and {:.1f} contacts per step, "
             "max overlap {:.3g} d\n",
             one.rebuilds, one.mean_pairs, contacts_per_step, one.stats.max_overlap_ratio);
  fmt::print("end state:   kinetic energy {:.8g} J, {} deep overlaps\n", one.kinetic_energy,
             one.stats.deep_overlaps);
  fmt::print("all cores:   {:.4g} particle-steps/s with {} threads ({:.4g} per core){}\n", rate_all,
             o.threads, rate_all / o.threads, identical ? "" : "  WARNING: copies differ");
  fmt::print("({})\n", note);
  fmt::print("bench_particle_steps_per_s={:.6g}\n", rate_one);
}

void run_saturated_bench(const BenchOptions& o) {
  nlohmann::json all = nlohmann::json::array();
  for (const double u : o.shear_velocities) {
    const sim::SimulationConfig config =
        app::config_from("", {fmt::format("wind.shear_velocity={}", u)});
    const auto file = std::filesystem::path(o.states_dir) /
                      fmt::format("saturated_u{:.2f}_spinup{:g}s.h5", u, o.spin_up);
    const app::SaturatedState state =
        app::saturated_state(config, o.bed, file, o.spin_up, app::make_provenance(config));
    const app::SaturatedRun r = app::run_saturated_copy(state, o.steps);
    const double ps = static_cast<double>(r.grains) * static_cast<double>(r.steps);
    const nlohmann::json j{{"shear_velocity_m_per_s", u},
                           {"state_file", state.file.string()},
                           {"state_generated_now", state.generated},
                           {"state_time_s", state.checkpoint.resume.time},
                           {"grains", r.grains},
                           {"steps", r.steps},
                           {"seconds", r.seconds},
                           {"cpu_seconds", r.cpu_seconds},
                           {"particle_steps_per_s", ps / r.seconds},
                           {"particle_steps_per_cpu_s", ps / r.cpu_seconds},
                           {"grains_above_bed_mean", r.mean_grains_aloft},
                           {"wind_sweeps_per_step", r.mean_wind_sweeps},
                           {"neighbor_rebuilds", r.neighbor_rebuilds},
                           {"final_kinetic_energy_J", r.kinetic_energy},
                           {"position_checksum_m", r.position_checksum}};
    all.push_back(j);
    if (!o.json) {
      fmt::print("u* = {:.2f} m/s: state {} (t = {:.3f} s{}), {} grains, {:.1f} above the bed\n", u,
                 state.file.string(), state.checkpoint.resume.time,
                 state.generated ? ", made now" : "", r.grains, r.mean_grains_aloft);
      fmt::print("  production step: {:.4g} particle-steps/s ({:.3f} s wall; per CPU-second {:.4g}); "
                 "{} steps, {:.2f} wind sweeps per step, {:.0f} neighbour rebuilds\n",
                 ps / r.seconds, r.seconds, ps / r.cpu_seconds, r.steps, r.mean_wind_sweeps,
                 r.neighbor_rebuilds);
      fmt::print("bench_saturated_u{:.2f}_particle_steps_per_cpu_s={:.6g}\n", u, ps / r.cpu_seconds);
    }
  }
  if (o.json) fmt::print("{}\n", nlohmann::json{{"state", "saturated"}, {"runs", all}}.dump(2));
}

void register_bench(CLI::App& parent) {
  auto* cmd = parent.add_subcommand("bench", "Particle-steps per second of the granular core "
                                             "(gravity + contacts, no wind)");
  auto o = std::make_shared<BenchOptions>();
  cmd->add_option("--lammps-data", o->lammps_data,
                  "start state: LAMMPS data file (atom style sphere), e.g. ../shared/bench/lammps/bench.data");
  cmd->add_option("--steps", o->steps, "steps to time")->capture_default_str()->check(CLI::PositiveNumber);
  cmd->add_option("--threads", o->threads, "concurrent copies for the all-cores figure")
      ->capture_default_str()->check(CLI::Range(1u, 1024u));
  cmd->add_option("--params", o->params,
                  "lammps (the LAMMPS bench's contacts and dt) | production (the model's defaults); "
                  "default: lammps with --lammps-data, production otherwise")
      ->check(CLI::IsMember({"lammps", "production"}));
  cmd->add_option("--grains", o->grains, "grains of a bed settled here")->capture_default_str();
  cmd->add_option("--launch", o->launch, "re-launch this many of the highest grains (own bed)")
      ->capture_default_str();
  cmd->add_option("--skin", o->skin_diameters, "Verlet skin [d]")->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->add_option("--settle-time", o->settle_time, "max settling time of an own bed [s]")->capture_default_str();
  cmd->add_option("--seed", o->seed, "seed of an own bed")->capture_default_str();
  cmd->add_option("--state", o->state,
                  "granular (a bed or --lammps-data, no wind) | saturated (the production step: "
                  "default configuration, wind on, from a stored saturated state)")
      ->capture_default_str()->check(CLI::IsMember({"granular", "saturated"}));
  cmd->add_option("--shear-velocity", o->shear_velocities, "saturated: u* [m/s] (repeatable)")
      ->capture_default_str()->check(CLI::Range(0.01, 10.0));
  cmd->add_option("--bed", o->bed, "saturated: prepared bed the states are spun up from")
      ->capture_default_str();
  cmd->add_option("--states-dir", o->states_dir,
                  "saturated: where the states are cached (made by a spin-up run if missing or "
                  "if the configuration changed)")->capture_default_str();
  cmd->add_option("--spin-up", o->spin_up, "saturated: run time from the launch to the stored state [s]")
      ->capture_default_str()->check(CLI::Range(0.005, 10.0));
  cmd->add_flag("--json", o->json, "Print as JSON");
  cmd->callback([o] {
    if (o->state == "saturated")
      run_saturated_bench(*o);
    else
      run_bench(*o);
  });
}
const saltation::app::CommandRegistration reg{"bench", register_bench};
}  // namespace
