#include "analysis/resampling.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <exception>
#include <thread>
#include <vector>

#include "core/random.hpp"

namespace saltation::analysis {

std::vector<std::size_t> resample_indices(std::uint64_t seed, std::size_t replicate, std::size_t n) {
  core::Rng rng(core::derive_seed(seed, replicate));
  std::vector<std::size_t> pick(n);
  for (auto& k : pick) k = std::min(n - 1, static_cast<std::size_t>(core::uniform01(rng) * static_cast<double>(n)));
  return pick;
}

std::size_t for_each_resample(std::span<const TransportSeries> samples, std::size_t replicates, std::uint64_t seed,
                              int threads, const std::function<void(std::size_t, const TransportSeries&)>& replicate,
                              const std::function<bool()>& stop) {
  if (replicates == 0 || samples.empty()) return 0;
  const auto one = [&](std::size_t rep) {
    replicate(rep, average_samples(samples, resample_indices(seed, rep, samples.size())));
  };
  const auto workers = std::min<std::size_t>(static_cast<std::size_t>(std::max(1, threads)), replicates);
  std::atomic<std::size_t> next{0};
  std::vector<std::exception_ptr> errors(workers);
  const auto worker = [&](std::size_t t) {
    try {
      // A replicate is taken (next++) only after the stop was asked, so every one taken is
      // computed: those below the final `next` are exactly the computed ones.
      while (!(stop && stop())) {
        const std::size_t rep = next++;
        if (rep >= replicates) break;
        one(rep);
      }
    } catch (...) {
      errors[t] = std::current_exception();
      next = replicates;  // the others stop at their next replicate
    }
  };
  if (workers == 1) {
    worker(0);
  } else {
    std::vector<std::jthread> pool;
    pool.reserve(workers);
    for (std::size_t t = 0; t < workers; ++t) pool.emplace_back(worker, t);
  }  // joined here
  for (const auto& e : errors)
    if (e) std::rethrow_exception(e);
  return std::min(next.load(), replicates);
}

ResampledValues resample_until_hopeless(std::span<const TransportSeries> samples, std::size_t replicates,
                                        std::uint64_t seed, int threads, double needed,
                                        const std::function<double(const TransportSeries&)>& value) {
  const auto hopeless = [&](std::size_t failures) { return static_cast<double>(replicates - failures) < needed; };
  ResampledValues out;
  out.values.assign(replicates, std::numeric_limits<double>::quiet_NaN());
  std::atomic<std::size_t> failures{0};
  // Each replicate writes only its own slot.
  const std::size_t computed = for_each_resample(
      samples, replicates, seed, threads,
      [&](std::size_t rep, const TransportSeries& averaged) {
        out.values[rep] = value(averaged);
        if (std::isnan(out.values[rep])) ++failures;
      },
      [&] { return hopeless(failures.load()); });
  // The threads may have fitted a few replicates past the deciding failure: cut there.
  out.fitted = computed;
  std::size_t failed = 0;
  for (std::size_t r = 0; r < computed; ++r)
    if (std::isnan(out.values[r]) && hopeless(++failed)) {
      out.fitted = r + 1;
      break;
    }
  for (std::size_t r = out.fitted; r < computed; ++r) out.values[r] = std::numeric_limits<double>::quiet_NaN();
  return out;
}

}  // namespace saltation::analysis
