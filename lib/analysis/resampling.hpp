#pragma once
// Bootstrap resampling over whole samples (model.md §9), shared by every bootstrap of the
// analysis: replicate r averages the samples picked by core::Rng(core::derive_seed(seed, r)),
// so each replicate is the same whichever thread computes it, and results are reduced in
// replicate order: bit-identical for any thread count.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <span>
#include <vector>

#include "analysis/transport_series.hpp"

namespace saltation::analysis {

/// Calls `replicate(r, averaged)` for r = 0 .. replicates − 1 on `threads` worker threads
/// (>= 1), `averaged` being the average of samples drawn with replacement (uniform indices
/// from core::uniform01). `replicate` may run concurrently for different r: it must write
/// only to its own slot. An exception in any replicate stops the others and is rethrown.
/// If `stop` is given and returns true, no further replicate is started. Returns k: the
/// replicates 0 .. k − 1 were all computed, and no other (k = replicates without a stop);
/// which k depends on the threads' timing, so a caller that stops must reduce a prefix that
/// does not (resample_until_hopeless, below).
std::size_t for_each_resample(std::span<const TransportSeries> samples, std::size_t replicates, std::uint64_t seed,
                              int threads, const std::function<void(std::size_t, const TransportSeries&)>& replicate,
                              const std::function<bool()>& stop = {});

/// The sample indices replicate `replicate` of every bootstrap above draws from n samples
/// (n uniform draws from core::Rng(core::derive_seed(seed, replicate))). Two ensembles of
/// the same size resampled with the same seed pick the same samples in every replicate: when
/// sample k of both is the same launch, the replicates' differences are a paired bootstrap.
[[nodiscard]] std::vector<std::size_t> resample_indices(std::uint64_t seed, std::size_t replicate, std::size_t n);

/// One number per replicate (NaN: undefined there, a failure) from a bootstrap that needs
/// at least `needed` successes of `replicates`: `values` holds value(averaged) for the
/// replicates 0 .. fitted − 1 and NaN after. Fitting stops once the failures leave fewer
/// possible successes than needed; `fitted` then ends at the failure that decided it (all
/// replicates otherwise), which is the same prefix for every thread count.
struct ResampledValues {
  std::vector<double> values;
  std::size_t fitted = 0;
};
ResampledValues resample_until_hopeless(std::span<const TransportSeries> samples, std::size_t replicates,
                                        std::uint64_t seed, int threads, double needed,
                                        const std::function<double(const TransportSeries&)>& value);

}  // namespace saltation::analysis
