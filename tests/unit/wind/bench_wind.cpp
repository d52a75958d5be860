// Per-step cost of the coupled wind (not a ctest test): a saltating cloud above 1400 resting
// bed grains, stepped with the DEM's time step so that the warm start is realistic.
//   build/<dir>/tests/unit/wind/bench_wind [steps]
#include <cstdio>
#include <cstdlib>

#include "cloud_run.hpp"

int main(int argc, char** argv) {
  using namespace saltation::wind;
  const int steps = argc > 1 ? std::atoi(argv[1]) : 20000;
  const double dt = 4.6e-6;  // model.md §3
  std::printf("%8s %8s %12s %12s %10s %10s\n", "aloft", "steps", "us/step", "sweeps/step", "max_sweeps", "max_tau_b");
  for (int extra : {-10, 0, 40, 190}) {
    const int launched = extra < 0 ? 0 : 10, others = extra < 0 ? 0 : extra;
    double seconds = 0.0;
    const auto stats = test::run_cloud(WindParams{}, launched, others, dt, steps, 7, {}, 1400, &seconds);
    std::printf("%8d %8d %12.3f %12.3f %10d %10.3f\n", launched + others, stats.steps, 1e6 * seconds / stats.steps,
                double(stats.total_sweeps) / stats.steps, stats.max_sweeps, stats.max_bed_stress_ratio);
  }
  return 0;
}
