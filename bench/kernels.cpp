// Kernel benchmarks on the LAMMPS benchmark state (kn = 2000 N/m, dt = 2e-7 s, normal-only,
// LAMMPS's damping; see bench/bench_state.hpp) and on a small production-parameter bed.
// Items processed = grains (or candidate pairs for the pair loop), so the rates compare
// directly with `saltation bench`'s particle-steps/s.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <optional>

#include "bench_state.hpp"
#include "contact/pair_kernel.hpp"
#include "integrate/dem_step.hpp"
#include "integrate/granular_bed.hpp"
#include "integrate/verlet.hpp"
#include "lammps_data.hpp"
#include "neighbor/cell_list.hpp"

namespace {
using namespace saltation;

const bench::BenchSetup& lammps_setup() {
  static const bench::BenchSetup setup = [] {
    const char* env = std::getenv("SALTATION_BENCH_DATA");
    bench::LammpsData data = bench::read_lammps_data(env ? env : SALTATION_DEFAULT_BENCH_DATA);
    bench::BenchSetup s;
    s.box = data.box;
    s.state = std::move(data.state);
    s.skin = 0.2 * 200e-6;
    bench::set_bench_law(s, bench::BenchParams::Lammps, core::sphere_mass(200e-6, 2650.0),
                       s.state.mass.minCoeff());
    return s;
  }();
  return setup;
}

// A 300-grain bed settled with the production contacts (k = 1 N/m, overlaps ~20 % d).
const bench::BenchSetup& production_setup() {
  static const bench::BenchSetup setup = [] {
    bench::BenchSetup s;
    s.box = core::PeriodicBox{.length_x = 4e-3, .length_y = 1.5e-3, .height = 0.08};
    s.skin = 0.2 * 200e-6;
    bench::set_bench_law(s, bench::BenchParams::Production, core::sphere_mass(200e-6, 2650.0),
                       core::sphere_mass(140e-6, 2650.0));
    integrate::BedParams bed;
    bed.grains = 300;
    bed.max_settle_time = 0.3;
    core::Rng rng(3);
    s.state = integrate::rain_and_settle(s.box, s.law, s.time_step, bed, rng).state;
    return s;
  }();
  return setup;
}

// With `kernel`, one variant of the pair loop (contact/pair_kernel.hpp) instead of the one
// accumulate_contact_forces picks.
void contact_forces(benchmark::State& bm, const bench::BenchSetup& setup,
                    std::optional<contact::detail::PairKernel> kernel = std::nullopt) {
  if (kernel && !contact::detail::pair_kernel_supported(*kernel)) {
    bm.SkipWithError("this CPU lacks the instruction set");
    return;
  }
  core::ParticleState s = setup.state;
  neighbor::VerletList list(setup.skin);
  list.update(s, setup.box);
  contact::ContactStats stats;
  for (auto _ : bm) {
    s.force.setZero();
    if (kernel)
      contact::detail::accumulate_pair_forces(*kernel, s, s.velocity, list.pairs(), setup.box,
                                              setup.law, s.force, stats);
    else
      contact::accumulate_contact_forces(s, s.velocity, list.pairs(), setup.box, setup.law, s.force, stats);
    benchmark::DoNotOptimize(s.force.data());
  }
  bm.SetItemsProcessed(bm.iterations() * static_cast<std::int64_t>(list.pairs().size()));
  bm.counters["pairs"] = static_cast<double>(list.pairs().size());
  bm.counters["contacts"] = static_cast<double>(stats.contacts) / static_cast<double>(bm.iterations());
}
void BM_ContactForces_Lammps(benchmark::State& bm) { contact_forces(bm, lammps_setup()); }
void BM_ContactForces_Production(benchmark::State& bm) { contact_forces(bm, production_setup()); }
BENCHMARK(BM_ContactForces_Lammps);
BENCHMARK(BM_ContactForces_Production);
void BM_ContactForcesKernel_Lammps(benchmark::State& bm, contact::detail::PairKernel kernel) {
  contact_forces(bm, lammps_setup(), kernel);
}
BENCHMARK_CAPTURE(BM_ContactForcesKernel_Lammps, portable, contact::detail::PairKernel::Portable);
BENCHMARK_CAPTURE(BM_ContactForcesKernel_Lammps, avx2, contact::detail::PairKernel::Avx2);
BENCHMARK_CAPTURE(BM_ContactForcesKernel_Lammps, avx512, contact::detail::PairKernel::Avx512);

void BM_WallForces(benchmark::State& bm) {
  const auto& setup = lammps_setup();
  core::ParticleState s = setup.state;
  contact::ContactStats stats;
  for (auto _ : bm) {
    contact::accumulate_wall_forces(s, s.velocity, setup.box, setup.law, s.force, stats);
    benchmark::DoNotOptimize(s.force.data());
  }
  bm.SetItemsProcessed(bm.iterations() * static_cast<std::int64_t>(s.size()));
}
BENCHMARK(BM_WallForces);

void BM_VerletRebuild(benchmark::State& bm) {
  const auto& setup = lammps_setup();
  neighbor::VerletList list(setup.skin);
  for (auto _ : bm) {
    list.force_rebuild();
    list.update(setup.state, setup.box);
    benchmark::DoNotOptimize(list.pairs().first.data());
  }
  bm.SetItemsProcessed(bm.iterations() * static_cast<std::int64_t>(setup.state.size()));
}
BENCHMARK(BM_VerletRebuild);

// The cell search alone, with the periodic image from the cell offset (find_pairs) and
// chosen pair by pair (the same pairs in the same order), side by side.
void find_pairs(benchmark::State& bm, bool shifted) {
  const auto& setup = lammps_setup();
  neighbor::CellList cells;
  cells.build(setup.state.position, setup.box, 2.0 * setup.state.radius.maxCoeff() + setup.skin);
  neighbor::PairList pairs;
  for (auto _ : bm) {
    benchmark::DoNotOptimize(shifted ? cells.find_pairs(setup.state.position, setup.state.radius, setup.box, setup.skin, pairs)
                                     : cells.find_pairs_minimum_image(setup.state.position, setup.state.radius,
                                                                      setup.box, setup.skin, pairs));
    benchmark::DoNotOptimize(pairs.first.data());
  }
  bm.SetItemsProcessed(bm.iterations() * static_cast<std::int64_t>(setup.state.size()));
}
BENCHMARK_CAPTURE(find_pairs, shifted, true);
BENCHMARK_CAPTURE(find_pairs, minimum_image, false);

void BM_VerletCheck(benchmark::State& bm) {
  const auto& setup = lammps_setup();
  neighbor::VerletList list(setup.skin);
  list.update(setup.state, setup.box);
  for (auto _ : bm) benchmark::DoNotOptimize(list.update(setup.state, setup.box));
  bm.SetItemsProcessed(bm.iterations() * static_cast<std::int64_t>(setup.state.size()));
}
BENCHMARK(BM_VerletCheck);

void BM_KickDriftKick(benchmark::State& bm) {
  const auto& setup = lammps_setup();
  core::ParticleState s = setup.state;
  s.force.setConstant(1e-12);
  for (auto _ : bm) {
    integrate::kick(s.velocity, s.force, s.inv_mass, 1e-7);
    integrate::drift(s.position, s.velocity, 1e-12);
    integrate::kick(s.velocity, s.force, s.inv_mass, -1e-7);
    benchmark::DoNotOptimize(s.position.data());
  }
  bm.SetItemsProcessed(bm.iterations() * static_cast<std::int64_t>(s.size()));
}
BENCHMARK(BM_KickDriftKick);

void full_step(benchmark::State& bm, const bench::BenchSetup& setup) {
  core::ParticleState s = setup.state;
  neighbor::VerletList list(setup.skin);
  const integrate::DemStepInput in{setup.box, setup.law, Eigen::Vector3d(0, 0, -9.81), setup.time_step};
  contact::ContactStats stats;
  integrate::compute_dem_forces(s, list, in, stats);
  for (auto _ : bm) integrate::step_dem(s, list, in, stats);
  bm.SetItemsProcessed(bm.iterations() * static_cast<std::int64_t>(s.size()));
  bm.counters["rebuild_every"] = static_cast<double>(bm.iterations()) / static_cast<double>(list.rebuild_count());
}
void BM_StepDem_Lammps(benchmark::State& bm) { full_step(bm, lammps_setup()); }
void BM_StepDem_Production(benchmark::State& bm) { full_step(bm, production_setup()); }
BENCHMARK(BM_StepDem_Lammps)->MinTime(1.0);
BENCHMARK(BM_StepDem_Production)->MinTime(1.0);

}  // namespace

BENCHMARK_MAIN();
