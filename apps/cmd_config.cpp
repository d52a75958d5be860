// `saltation config`: the commented defaults file, and checking a file without running.
#include <fmt/core.h>

#include <nlohmann/json.hpp>

#include "command_registry.hpp"
#include "config_file.hpp"

namespace {
struct ConfigArgs {
  bool defaults = false;
  std::string check;
  std::vector<std::string> overrides;
  bool json = false;
};

void register_config(CLI::App& parent) {
  auto* cmd = parent.add_subcommand("config", "Print the complete commented default configuration, or check a file");
  auto args = std::make_shared<ConfigArgs>();
  cmd->add_flag("--defaults", args->defaults, "Print every key with its default, unit and meaning");
  cmd->add_option("--check", args->check, "Validate this TOML file and print the resolved configuration");
  cmd->add_option("--set", args->overrides, "Override a key, e.g. --set wind.shear_velocity=0.8");
  cmd->add_flag("--json", args->json, "Print as JSON");
  cmd->callback([args] {
    using namespace saltation;
    if (args->check.empty() && !args->defaults)
      throw std::invalid_argument("config: give --defaults or --check FILE");
    const sim::SimulationConfig config = app::config_from(args->check, args->overrides);
    if (args->json) {
      nlohmann::json j{{"valid", true}, {"toml", app::to_toml(config, false)}};
      fmt::print("{}\n", j.dump(2));
    } else {
      fmt::print("{}", app::to_toml(config, args->defaults));
    }
  });
}
const saltation::app::CommandRegistration reg{"config", register_config};
}  // namespace
