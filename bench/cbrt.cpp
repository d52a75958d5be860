// std::cbrt against wind::fast_cbrt on the drag law's inputs: |u_r|^2 uniform in [0, 100]
// m^2/s^2 (|u_r| up to 10 m/s, model.md §4). One array of 4096 values (32 KiB, in L1),
// each call's result stored, so this is throughput per call as in the wind sweeps, where the
// grains' roots are independent.
//   build/<dir>/bench/saltation_kernels --benchmark_filter=cbrt
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "core/random.hpp"
#include "wind/fast_cbrt.hpp"

namespace {
using namespace saltation;

const std::vector<double>& squared_speeds() {
  static const std::vector<double> values = [] {
    core::Rng rng(11);
    std::vector<double> v(4096);
    for (double& x : v) x = core::uniform(rng, 0.0, 100.0);
    return v;
  }();
  return values;
}

template <class Root>
void cube_roots(benchmark::State& bm, Root root) {
  const std::vector<double>& in = squared_speeds();
  std::vector<double> out(in.size());
  for (auto _ : bm) {
    for (std::size_t i = 0; i < in.size(); ++i) out[i] = root(in[i]);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  bm.SetItemsProcessed(static_cast<std::int64_t>(bm.iterations() * in.size()));
}

void BM_cbrt_std(benchmark::State& bm) { cube_roots(bm, [](double x) { return std::cbrt(x); }); }
void BM_fast_cbrt(benchmark::State& bm) { cube_roots(bm, [](double x) { return wind::fast_cbrt(x); }); }
}  // namespace

BENCHMARK(BM_cbrt_std);
BENCHMARK(BM_fast_cbrt);
