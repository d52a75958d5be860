#include "ensemble/rank_threads.hpp"

#include <sched.h>

#include <algorithm>
#include <fmt/core.h>
#include <stdexcept>
#include <thread>

#include "sim/run_files.hpp"

namespace saltation::ensemble {

int threads_for_rank(const std::vector<std::string>& keys, int rank, int cpus) {
  if (rank < 0 || rank >= static_cast<int>(keys.size()))
    throw std::invalid_argument(fmt::format("threads_for_rank: rank = {}: allowed [0, {})", rank, keys.size()));
  const auto sharing = std::count(keys.begin(), keys.end(), keys[static_cast<std::size_t>(rank)]);
  return std::max(1, cpus / static_cast<int>(sharing));
}

int default_rank_threads(Communicator& comm) {
  cpu_set_t mask;
  CPU_ZERO(&mask);
  int cpus = 0;
  std::string key;
  if (sched_getaffinity(0, sizeof mask, &mask) == 0) {
    cpus = CPU_COUNT(&mask);
    for (int c = 0; c < CPU_SETSIZE; ++c) key += CPU_ISSET(c, &mask) ? '1' : '0';
  } else {
    cpus = static_cast<int>(std::thread::hardware_concurrency());
  }
  return threads_for_rank(comm.all_gather(sim::host_name() + "|" + key), comm.rank(), std::max(1, cpus));
}

}  // namespace saltation::ensemble
