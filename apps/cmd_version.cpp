// `saltation version`: program version and build provenance (also as JSON).
#include <fmt/core.h>

#include <nlohmann/json.hpp>

#include "app_support.hpp"
#include "command_registry.hpp"

namespace {
void register_version(CLI::App& parent) {
  auto* cmd = parent.add_subcommand("version", "Print version, git commit and compiler");
  auto json = std::make_shared<bool>(false);
  cmd->add_flag("--json", *json, "Print as JSON");
  cmd->callback([json] {
    if (*json) {
      nlohmann::json j{{"version", SALTATION_VERSION}, {"git_commit", saltation::app::git_commit()},
                       {"compiler", SALTATION_COMPILER}, {"build_type", SALTATION_BUILD_TYPE}};
      fmt::print("{}\n", j.dump(2));
    } else {
      fmt::print("saltation {} ({})\ncompiler: {}\nbuild: {}\n", SALTATION_VERSION,
                 saltation::app::git_commit(), SALTATION_COMPILER, SALTATION_BUILD_TYPE);
    }
  });
}
const saltation::app::CommandRegistration reg{"version", register_version};
}  // namespace
