#pragma once
// How the commands that run samples through the sweep machinery (study, space) end when
// samples failed or a stop was requested: one error listing every failed sample, or exit
// status 130 with a word on how to continue.
#include <CLI/CLI.hpp>
#include <fmt/core.h>

#include <string>
#include <vector>

#include "ensemble/parallel_session.hpp"

namespace saltation::app {

/// Throws ensemble::CollectiveError listing `errors`, or, if `interrupted`, says so on rank 0
/// (as `command`) and throws CLI::RuntimeError(130). Returns when neither.
inline void throw_unless_finished(const char* command, const std::vector<std::string>& errors, bool interrupted,
                                  const ensemble::Communicator& comm) {
  if (!errors.empty()) {
    std::string msg = fmt::format("{} sample(s) failed:", errors.size());
    for (const auto& e : errors) msg += "\n  - " + e;
    throw ensemble::CollectiveError(msg);
  }
  if (interrupted) {
    if (comm.rank() == 0)
      fmt::print(stderr, "{}: interrupted: finished samples are kept; run the same command again to continue\n", command);
    throw CLI::RuntimeError(130);
  }
}

}  // namespace saltation::app
