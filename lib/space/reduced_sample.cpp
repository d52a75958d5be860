#include "space/reduced_sample.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <stdexcept>

#include "analysis/spatial_saturation.hpp"
#include "io/h5_file.hpp"
#include "io/h5_tree.hpp"
#include "space/slab_rows.hpp"

namespace saltation::space {

std::filesystem::path reduced_file(const std::filesystem::path& run_file) {
  const auto label = run_file.parent_path();
  return label.parent_path().parent_path() / "reduced" / label.filename() / run_file.filename();
}

std::vector<std::filesystem::path> reduced_files(const ensemble::SweepPlan& plan, const ensemble::SweepPoint& point) {
  std::vector<std::filesystem::path> out;
  for (const auto& f : ensemble::sample_files(plan, point)) out.push_back(reduced_file(f));
  return out;
}

std::vector<std::string> kept_series(const std::string& selection) {
  std::vector<std::string> kept{"Q", "M", "bed_height", "Q_above_1d"};
  for (const char* q : {"Q_", "M_"})
    if (!selection.empty() && std::find(kept.begin(), kept.end(), q + selection) == kept.end()) kept.push_back(q + selection);
  return kept;
}

void write_reduced_file(const std::filesystem::path& run_file, const std::filesystem::path& reduced,
                        const std::string& selection, double window_begin, double window_end) {
  const io::H5File in = io::H5File::open_read(run_file);
  if (!in.exists("/slabs")) throw std::runtime_error(fmt::format("{}: no /slabs (a run with one slab)", run_file.string()));
  const auto kept = kept_series(selection);
  for (const auto& name : kept)
    if (!in.exists("/slabs/" + name))
      throw std::runtime_error(fmt::format("{}: no /slabs/{} (another counting selection?)", run_file.string(), name));
  const std::vector<double> times = in.read_vector("/slabs/time");

  std::filesystem::create_directories(reduced.parent_path());
  io::H5File out = io::H5File::create(reduced);
  io::copy_tree(in, out, "/provenance");
  out.create_group("/slabs");
  io::copy_attributes(in, out, "/slabs");
  out.set_attribute("/slabs", "reduced_from", run_file.filename().string());
  out.create_group("/slabs_window_mean");
  out.set_attribute("/slabs_window_mean", "window_begin", window_begin);
  out.set_attribute("/slabs_window_mean", "window_end", window_end);
  for (const std::string& name : in.list("/slabs")) {
    const std::string path = "/slabs/" + name;
    if (in.dataset_shape(path).size() != 2) {  // x, time, the slabs' u*: small, kept whole
      io::copy_dataset(in, out, path);
      continue;
    }
    if (std::find(kept.begin(), kept.end(), name) != kept.end()) io::copy_dataset(in, out, path);
    const std::string mean_path = "/slabs_window_mean/" + name;
    out.write(mean_path, analysis::window_mean(times, read_rows(in, path), window_begin, window_end));
    if (in.has_attribute(path, "units")) out.set_attribute(mean_path, "units", in.attribute_string(path, "units"));
  }
  out.commit();
}

}  // namespace saltation::space
