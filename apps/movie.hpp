#pragma once
// Renders a run's particle snapshots to a movie with scripts/render_movie.py (issue 16;
// which frames and how: reproduction/movie_plan.hpp). Shared by `saltation movie` and
// `saltation reproduce`.
#include <filesystem>

#include "reproduction/movie_plan.hpp"

namespace saltation::app {

/// Reads the run's configuration (for the box and d) and renders `run_h5` into `out_mp4`.
/// Throws std::runtime_error naming the file when the run has no snapshots or rendering fails.
void render_movie(const std::filesystem::path& run_h5, const std::filesystem::path& out_mp4,
                  const reproduction::MovieOptions& options);

}  // namespace saltation::app
