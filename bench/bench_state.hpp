#pragma once
// The work `saltation bench` times: a granular state (gravity, contacts, wall; no wind)
// with its contact law, either read from a LAMMPS data file or settled here.
#include <cstdint>
#include <string>
#include <vector>

#include "contact/contact_law.hpp"
#include "core/particle_state.hpp"
#include "core/periodic_box.hpp"

namespace saltation::bench {

/// Which contact parameters the bench runs.
enum class BenchParams {
  /// ../shared/bench/lammps/params.lmp: kn = k_w = 2000 N/m, normal-only dashpot with
  /// LAMMPS's gamma_n = const * m_eff fixed by e = 0.65 (mean pair) / 0.5 (wall, mean
  /// grain), closed form, attractive force kept, dt = 2e-7 s.
  Lammps,
  /// The production model: ContactParams{} (k = 1 N/m, full-velocity dashpot, per-pair
  /// numerical calibration), dt = time_step_for(..., 30 steps per shortest collision).
  Production,
};

struct BenchSetup {
  core::PeriodicBox box;
  core::ParticleState state;
  contact::ContactLaw law;
  double time_step = 0.0;  ///< [s]
  double skin = 0.0;       ///< [m]
  double gravity = 9.81;   ///< [m/s^2]
  std::string source;      ///< file read, or how the state was made
};

struct BenchRun {
  double seconds = 0.0;              ///< wall time of the step loop [s]
  /// CPU time of the thread running the loop [s]: on a shared machine wall time also counts
  /// the time other processes held the core, CPU time does not.
  double cpu_seconds = 0.0;
  double mean_pairs = 0.0;           ///< candidate pairs in the Verlet list, mean over steps
  std::uint64_t steps = 0;
  std::uint64_t rebuilds = 0;
  contact::ContactStats stats;
  double kinetic_energy = 0.0;       ///< at the end [J]
  double position_checksum = 0.0;    ///< sum of all coordinates at the end [m]
};

/// The contact law and time step of `params` for mean grain mass m̄ and smallest mass.
void set_bench_law(BenchSetup& setup, BenchParams params, double mean_grain_mass,
                   double smallest_grain_mass);

/// CPU time of the calling thread [s].
[[nodiscard]] double thread_cpu_seconds();

/// Steps a private copy of setup.state `steps` times and times the loop.
[[nodiscard]] BenchRun run_bench_copy(const BenchSetup& setup, std::uint64_t steps);

/// The granular state `saltation bench` times, read from a LAMMPS data file or settled here.
struct GranularSpec {
  std::string lammps_data;      ///< LAMMPS data file (lammps_data.hpp); empty: a bed settled here
  std::string params;           ///< "lammps" | "production"; empty: lammps for a data file, else production
  std::size_t grains = 1410;    ///< of a bed settled here
  std::size_t launch = 0;       ///< the highest grains of that bed re-launched
  double skin_diameters = 0.2;  ///< Verlet skin [d]
  double settle_time = 1.0;     ///< max settling time of a bed settled here [s]
  std::uint64_t seed = 1;       ///< of a bed settled here
};

/// Reads or settles the state of `spec` (mean diameter 200 um, model.md §1) with its law.
[[nodiscard]] BenchSetup make_granular_setup(const GranularSpec& spec);

/// `run_bench_copy` once alone, then `threads` copies at once (how ensembles use cores).
struct GranularBench {
  std::size_t grains = 0;        ///< of the state
  BenchRun one;                  ///< alone on one thread
  std::vector<BenchRun> copies;  ///< concurrently, one per thread
  [[nodiscard]] double slowest_copy_seconds() const;
  /// Particle-steps per second of the lone run [1/s]: grains x steps / its wall time, and
  /// per CPU second of its thread.
  [[nodiscard]] double one_thread_rate() const;
  [[nodiscard]] double one_thread_cpu_rate() const;
  /// All cores [1/s]: copies x grains x steps / the slowest copy's wall time.
  [[nodiscard]] double all_cores_rate() const;
  /// Grain-grain and grain-wall contacts of the lone run per step [-].
  [[nodiscard]] double contacts_per_step() const;
  [[nodiscard]] double wall_contacts_per_step() const;
  /// Every copy ended at the lone run's position checksum.
  [[nodiscard]] bool copies_identical() const;
};
[[nodiscard]] GranularBench run_granular_bench(const BenchSetup& setup, std::uint64_t steps, unsigned threads);

}  // namespace saltation::bench
