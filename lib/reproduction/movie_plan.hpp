#pragma once
// The movie of a run's particle snapshots (issue 16): which frames are drawn and how
// (scripts/render_movie.py draws them with matplotlib's ffmpeg writer; the program runs it),
// and the supplement's movie in `saltation reproduce`: which sample takes the snapshots.
#include <filesystem>
#include <optional>
#include <string>

#include "sim/config.hpp"

namespace saltation::ensemble {
struct SweepPlan;
}

namespace saltation::reproduction {

struct MovieOptions {
  std::optional<double> until;   ///< last snapshot time shown [s]; all when empty
  int fps = 20;                  ///< frames per second of the movie
  std::optional<double> still_time;  ///< also save the frame nearest this time [s] ...
  std::filesystem::path still_png;   ///< ... as this PNG
};

/// Throws std::invalid_argument when the fps is outside [1, 120].
void check_movie_options(const MovieOptions& options);

/// The arguments of scripts/render_movie.py that render `run_h5`, made with `config` (for
/// the box and d), into `out_mp4` (check_movie_options first).
[[nodiscard]] std::string render_movie_arguments(const sim::SimulationConfig& config,
                                                 const std::filesystem::path& run_h5,
                                                 const std::filesystem::path& out_mp4, const MovieOptions& options);

/// The supplement's movie in `saltation reproduce`: sample 0 at u* = 0.8 m/s, t = 0 .. 0.35 s.
inline constexpr double kMovieShearVelocity = 0.8;  // [m/s]
inline constexpr double kMovieFrameInterval = 0.005;  // [s]: 70 frames to 0.35 s
inline constexpr double kMovieEndTime = 0.35;  // [s]

/// Gives sample 0 of the plan's point at kMovieShearVelocity (if any) particle snapshots.
void add_movie_snapshots(ensemble::SweepPlan& plan);

/// What `reproduce` renders: that sample into folder/movie.mp4, with folder/movie_still.png
/// (the frame at kMovieEndTime); or, when the point is missing or its sample has no
/// snapshots, no run and why not.
struct ReproductionMovie {
  std::filesystem::path run;  ///< empty: no movie (why_not says why)
  std::filesystem::path movie;
  MovieOptions options;
  std::string why_not;
};
[[nodiscard]] ReproductionMovie reproduction_movie(const ensemble::SweepPlan& plan, const std::filesystem::path& folder);

}  // namespace saltation::reproduction
