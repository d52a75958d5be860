// Slow (≈ 4 s release): coverage of the bootstrap interval of L_s against the fit's
// t-interval over 30 independent 15-sample ensembles with correlated noise (model.md §9).
#include <gtest/gtest.h>

#include "analysis/saturation_fit.hpp"
#include "synthetic_saturation.hpp"

using namespace saltation::analysis;
using namespace saltation::analysis::testing;

TEST(BootstrapCoverage, PercentileIntervalCoversFarMoreOftenThanTheFitInterval) {
  const int ensembles = 30;
  int boot = 0, fit = 0, used = 0;
  BootstrapOptions bo;
  bo.replicates = 100;
  for (int e = 0; e < ensembles; ++e) {
    const std::uint64_t seed = core::derive_seed(2015, static_cast<std::uint64_t>(e));
    core::Rng rng(seed);
    std::vector<TransportSeries> samples;
    for (int k = 0; k < 15; ++k) samples.push_back(make_sample(3.0, eq5, 0.05, &rng, 0.05));
    const SaturationFit f = fit_saturation(average_samples(samples));
    bo.seed = seed;
    const BootstrapInterval b = bootstrap_saturation_length(samples, {}, bo);
    if (!f.ok() || !b.ok()) continue;
    ++used;
    fit += f.saturation_length.lower <= true_ls && true_ls <= f.saturation_length.upper;
    boot += b.lower <= true_ls && true_ls <= b.upper;
  }
  std::printf("[coverage] of L_s over %d ensembles: bootstrap %d, fit t-interval %d\n", used, boot, fit);
  ASSERT_GE(used, 28);
  // Percentile bootstrap with 15 samples under-covers a little (nominal 95 %); require 80 %.
  EXPECT_GE(boot, static_cast<int>(0.8 * used)) << "base seed 2015";
  EXPECT_LT(fit, boot) << "base seed 2015";
}
