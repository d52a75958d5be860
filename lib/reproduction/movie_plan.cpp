#include "reproduction/movie_plan.hpp"

#include <fmt/core.h>

#include <stdexcept>

#include "ensemble/sweep.hpp"
#include "io/h5_file.hpp"
#include "sim/simulation.hpp"

namespace saltation::reproduction {

void check_movie_options(const MovieOptions& options) {
  if (!(options.fps >= 1 && options.fps <= 120))
    throw std::invalid_argument(fmt::format("--fps = {} is out of range: allowed [1, 120]", options.fps));
}

std::string render_movie_arguments(const sim::SimulationConfig& config, const std::filesystem::path& run_h5,
                                   const std::filesystem::path& out_mp4, const MovieOptions& options) {
  check_movie_options(options);
  const core::PeriodicBox box = sim::make_box(config);
  std::string args = fmt::format("'{}' '{}' --box-x {} --box-z {} --diameter {} --fps {}", run_h5.string(),
                                 out_mp4.string(), box.length_x, box.height, config.grains.sizes.mean_diameter,
                                 options.fps);
  if (options.until) args += fmt::format(" --until {}", *options.until);
  if (options.still_time) args += fmt::format(" --still {} '{}'", *options.still_time, options.still_png.string());
  return args;
}

void add_movie_snapshots(ensemble::SweepPlan& plan) {
  for (auto& p : plan.points)
    if (p.config.wind.shear_velocity == kMovieShearVelocity)
      p.sample_overrides[0] = [](sim::SimulationConfig& c) { c.time.snapshot_interval = kMovieFrameInterval; };
}

ReproductionMovie reproduction_movie(const ensemble::SweepPlan& plan, const std::filesystem::path& folder) {
  for (const auto& p : plan.points) {
    if (p.config.wind.shear_velocity != kMovieShearVelocity) continue;
    const auto run = ensemble::sample_files(plan, p).front();
    if (!std::filesystem::exists(run) || !io::H5File::open_read(run).exists("/snapshots"))
      return {.run = {}, .movie = {}, .options = {},
              .why_not = fmt::format("{} has no snapshots (it was run before the movie was added; delete it to "
                                     "rerun that sample)", run.string())};
    MovieOptions options;
    options.until = kMovieEndTime;
    options.still_time = kMovieEndTime;
    options.still_png = folder / "movie_still.png";
    return {.run = run, .movie = folder / "movie.mp4", .options = options, .why_not = {}};
  }
  return {.run = {}, .movie = {}, .options = {},
          .why_not = fmt::format("u* = {} m/s is not in the sweep", kMovieShearVelocity)};
}

}  // namespace saltation::reproduction
