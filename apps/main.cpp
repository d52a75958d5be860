// saltation: DEM simulation of wind-blown sand and its saturation (Pähtz et al., GRL 2015).
// Commands throw on error; main() reports the message and exits non-zero.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>

#include "app_support.hpp"
#include "command_registry.hpp"

int main(int argc, char** argv) {
  CLI::App app{"saltation: grain-by-grain simulation of wind-blown sand and its saturation"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string(SALTATION_VERSION) + " (" + saltation::app::git_commit() + ")");
  saltation::app::set_command_line(argc, argv);
  saltation::app::add_registered_commands(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "saltation: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
