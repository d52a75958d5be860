#include "movie.hpp"

#include <fmt/core.h>

#include <stdexcept>

#include "app_support.hpp"
#include "config_file.hpp"
#include "io/h5_file.hpp"

namespace saltation::app {

void render_movie(const std::filesystem::path& run_h5, const std::filesystem::path& out_mp4,
                  const reproduction::MovieOptions& options) {
  reproduction::check_movie_options(options);
  sim::SimulationConfig config;
  {
    const io::H5File f = io::H5File::open_read(run_h5);
    if (!f.exists("/snapshots"))
      throw std::runtime_error(fmt::format("{}: no particle snapshots; run with --set "
                                           "time.snapshot_interval=0.005 (for example)", run_h5.string()));
    config = parse_config(f.read_string("/provenance/config"), run_h5.string() + ":/provenance/config");
  }
  // matplotlib's FFMpegWriter pipes the frames to Debian's ffmpeg.
  run_python_script("render_movie.py", reproduction::render_movie_arguments(config, run_h5, out_mp4, options),
                    "rendering the movie", "python3-matplotlib, python3-h5py and ffmpeg");
}

}  // namespace saltation::app
