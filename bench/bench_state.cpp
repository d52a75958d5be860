#include "bench_state.hpp"

#include <time.h>

#include <fmt/core.h>

#include <algorithm>
#include <chrono>
#include <latch>
#include <map>
#include <stdexcept>
#include <thread>

#include "core/random.hpp"
#include "integrate/dem_step.hpp"
#include "integrate/granular_bed.hpp"
#include "integrate/verlet.hpp"
#include "lammps_data.hpp"

namespace saltation::bench {
namespace {

constexpr double d = 200e-6;  // mean diameter [m] (model.md §1)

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

}  // namespace

void set_bench_law(BenchSetup& setup, BenchParams params, double mean_grain_mass,
                   double smallest_grain_mass) {
  contact::ContactParams p;
  if (params == BenchParams::Lammps) {
    p.stiffness = p.wall_stiffness = 2000.0;
    p.restitution = 0.65;
    p.wall_restitution = 0.5;
    p.dashpot_direction = contact::DashpotDirection::NormalOnly;
    p.damping_scheme = contact::DampingScheme::MassProportional;
    p.calibration = contact::Calibration::ClosedForm;
    setup.time_step = 2e-7;
  } else {
    setup.time_step = integrate::time_step_for(p, smallest_grain_mass);
  }
  setup.law = contact::make_contact_law(p, setup.time_step, mean_grain_mass);
}

double thread_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

BenchRun run_bench_copy(const BenchSetup& setup, std::uint64_t steps) {
  core::ParticleState s = setup.state;
  neighbor::VerletList neighbors(setup.skin);
  const integrate::DemStepInput in{setup.box, setup.law, Eigen::Vector3d(0, 0, -setup.gravity),
                                   setup.time_step};
  BenchRun out;
  integrate::compute_dem_forces(s, neighbors, in, out.stats);
  const std::uint64_t rebuilds0 = neighbors.rebuild_count();
  out.stats = contact::ContactStats{};
  double pair_sum = 0.0;
  const double c0 = thread_cpu_seconds();
  const auto t0 = std::chrono::steady_clock::now();
  for (std::uint64_t i = 0; i < steps; ++i) {
    integrate::step_dem(s, neighbors, in, out.stats);
    pair_sum += static_cast<double>(neighbors.pairs().size());
  }
  const auto t1 = std::chrono::steady_clock::now();
  out.cpu_seconds = thread_cpu_seconds() - c0;
  out.seconds = std::chrono::duration<double>(t1 - t0).count();
  out.mean_pairs = pair_sum / static_cast<double>(std::max<std::uint64_t>(steps, 1));
  out.steps = steps;
  out.rebuilds = neighbors.rebuild_count() - rebuilds0;
  out.kinetic_energy = 0.5 * s.velocity.colwise().squaredNorm().dot(s.mass.transpose());
  out.position_checksum = s.position.sum();
  return out;
}

BenchSetup make_granular_setup(const GranularSpec& o) {
  BenchSetup setup;
  setup.skin = o.skin_diameters * d;
  const std::map<std::string, BenchParams> names{{"lammps", BenchParams::Lammps},
                                                 {"production", BenchParams::Production}};
  std::string params = o.params;
  if (params.empty()) params = o.lammps_data.empty() ? "production" : "lammps";
  const BenchParams which = names.at(params);
  if (!o.lammps_data.empty()) {
    LammpsData data = read_lammps_data(o.lammps_data);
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

double GranularBench::slowest_copy_seconds() const {
  double slowest = 0.0;
  for (const auto& r : copies) slowest = std::max(slowest, r.seconds);
  return slowest;
}

double GranularBench::one_thread_rate() const {
  return static_cast<double>(grains) * static_cast<double>(one.steps) / one.seconds;
}

double GranularBench::one_thread_cpu_rate() const {
  return static_cast<double>(grains) * static_cast<double>(one.steps) / one.cpu_seconds;
}

double GranularBench::all_cores_rate() const {
  return static_cast<double>(copies.size()) * static_cast<double>(grains) * static_cast<double>(one.steps) /
         slowest_copy_seconds();
}

double GranularBench::contacts_per_step() const {
  return static_cast<double>(one.stats.contacts) / static_cast<double>(one.steps);
}

double GranularBench::wall_contacts_per_step() const {
  return static_cast<double>(one.stats.wall_contacts) / static_cast<double>(one.steps);
}

bool GranularBench::copies_identical() const {
  return std::all_of(copies.begin(), copies.end(),
                     [&](const BenchRun& r) { return r.position_checksum == one.position_checksum; });
}

GranularBench run_granular_bench(const BenchSetup& setup, std::uint64_t steps, unsigned threads) {
  GranularBench out;
  out.grains = setup.state.size();
  out.one = run_bench_copy(setup, steps);
  out.copies.resize(threads);
  std::latch start(static_cast<std::ptrdiff_t>(threads));
  std::vector<std::thread> pool;
  for (unsigned t = 0; t < threads; ++t)
    pool.emplace_back([&, t] {
      start.arrive_and_wait();
      out.copies[t] = run_bench_copy(setup, steps);
    });
  for (auto& th : pool) th.join();
  return out;
}

}  // namespace saltation::bench
