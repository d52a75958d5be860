#pragma once
// Subcommands register themselves from their own file (cmd_<name>.cpp), so adding a
// command touches no shared file:
//
//   static const saltation::app::CommandRegistration reg{"collide", register_collide};
//
// main() adds them to the CLI in alphabetical order.
#include <CLI/CLI.hpp>
#include <functional>
#include <string>

namespace saltation::app {

using CommandSetup = std::function<void(CLI::App& parent)>;

struct CommandRegistration {
  CommandRegistration(std::string name, CommandSetup setup);
};

/// Adds every registered subcommand to `app`, sorted by name.
void add_registered_commands(CLI::App& app);

}  // namespace saltation::app
