// `saltation movie RUN.h5 -o movie.mp4`: the run's particle snapshots as a movie (issue 16).
#include <fmt/core.h>

#include <nlohmann/json.hpp>

#include "command_registry.hpp"
#include "movie.hpp"

namespace {
struct MovieArgs {
  std::string run;
  std::string out = "movie.mp4";
  double until = 0.0;
  int fps = 20;
  double still_time = -1.0;
  std::string still_png;
  bool json = false;
};

void register_movie(CLI::App& parent) {
  auto* cmd = parent.add_subcommand("movie", "Render a run's particle snapshots to a movie (side view, coloured by speed)");
  auto args = std::make_shared<MovieArgs>();
  cmd->add_option("run", args->run, "Run output with snapshots (HDF5)")->required();
  cmd->add_option("-o,--out", args->out, "Movie file (MP4, H.264)")->capture_default_str();
  cmd->add_option("--until", args->until, "Show snapshots up to this time [s] (default: all)");
  cmd->add_option("--fps", args->fps, "Frames per second")->capture_default_str();
  cmd->add_option("--still", args->still_png, "Also save one frame as PNG");
  cmd->add_option("--still-time", args->still_time, "Time of that frame [s] (default: the last shown)");
  cmd->add_flag("--json", args->json, "Print what was written as JSON");
  cmd->callback([args] {
    saltation::reproduction::MovieOptions options;
    if (args->until > 0.0) options.until = args->until;
    options.fps = args->fps;
    if (!args->still_png.empty()) {
      options.still_png = args->still_png;
      options.still_time = args->still_time >= 0.0 ? args->still_time : (args->until > 0.0 ? args->until : 1e300);
    }
    saltation::app::render_movie(args->run, args->out, options);
    if (args->json)
      fmt::print("{}\n", nlohmann::json{{"movie", args->out}, {"still", args->still_png}}.dump(2));
  });
}
const saltation::app::CommandRegistration reg{"movie", register_movie};
}  // namespace
