#include "movie.hpp"

#include <fmt/core.h>

#include <cstdlib>
#include <stdexcept>

#include "config_file.hpp"
#include "ensemble/sweep.hpp"
#include "io/h5_file.hpp"
#include "sim/simulation.hpp"

namespace saltation::app {

void render_movie(const std::filesystem::path& run_h5, const std::filesystem::path& out_mp4,
                  const MovieOptions& options) {
  if (!(options.fps >= 1 && options.fps <= 120))
    throw std::invalid_argument(fmt::format("--fps = {} is out of range: allowed [1, 120]", options.fps));
  sim::SimulationConfig config;
  {
    const io::H5File f = io::H5File::open_read(run_h5);
    if (!f.exists("/snapshots"))
      throw std::runtime_error(fmt::format("{}: no particle snapshots; run with --set "
                                           "time.snapshot_interval=0.005 (for example)", run_h5.string()));
    config = parse_config(f.read_string("/provenance/config"), run_h5.string() + ":/provenance/config");
  }
  const core::PeriodicBox box = sim::make_box(config);
  std::string cmd = fmt::format("/usr/bin/python3 '{}/scripts/render_movie.py' '{}' '{}' --box-x {} --box-z {} "
                                "--diameter {} --fps {}",
                                SALTATION_SOURCE_DIR, run_h5.string(), out_mp4.string(), box.length_x,
                                box.height, config.grains.sizes.mean_diameter, options.fps);
  if (options.until) cmd += fmt::format(" --until {}", *options.until);
  if (options.still_time) cmd += fmt::format(" --still {} '{}'", *options.still_time, options.still_png.string());
  // Debian's interpreter and ffmpeg: matplotlib's FFMpegWriter pipes the frames to ffmpeg. What
  // the script says goes to stderr: stdout is the command's own (--json).
  cmd += " 1>&2";
  if (std::system(cmd.c_str()) != 0)
    throw std::runtime_error(fmt::format("rendering the movie failed: {} (are python3-matplotlib, python3-h5py "
                                         "and ffmpeg installed? bash ci/install-deps.sh)", cmd));
}

void add_movie_snapshots(ensemble::SweepPlan& plan) {
  for (auto& p : plan.points)
    if (p.config.wind.shear_velocity == kMovieShearVelocity)
      p.sample_overrides[0] = [](sim::SimulationConfig& c) { c.time.snapshot_interval = kMovieFrameInterval; };
}

void render_reproduction_movie(const ensemble::SweepPlan& plan, const std::filesystem::path& folder) {
  for (const auto& p : plan.points) {
    if (p.config.wind.shear_velocity != kMovieShearVelocity) continue;
    const auto run = ensemble::sample_files(plan, p).front();
    if (!std::filesystem::exists(run) || !io::H5File::open_read(run).exists("/snapshots")) {
      fmt::print(stderr, "reproduce: no movie: {} has no snapshots (it was run before the movie was added; "
                         "delete it to rerun that sample)\n", run.string());
      return;
    }
    MovieOptions options;
    options.until = kMovieEndTime;
    options.still_time = kMovieEndTime;
    options.still_png = folder / "movie_still.png";
    render_movie(run, folder / "movie.mp4", options);
    return;
  }
  fmt::print(stderr, "reproduce: no movie: u* = {} m/s is not in the sweep\n", kMovieShearVelocity);
}

}  // namespace saltation::app
