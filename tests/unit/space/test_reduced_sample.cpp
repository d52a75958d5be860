// A space sample's reduced file (lib/space/reduced_sample.hpp): it keeps what the analysis and
// the figures read with its bits, every per-slab series as its window mean, and the run's
// configuration, so that the analysis of it equals the analysis of the run file.
#include <fmt/core.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>

#include "io/h5_file.hpp"
#include "io/h5_tree.hpp"
#include "sim/results_folder.hpp"
#include "space/reduced_sample.hpp"
#include "space/space_analysis.hpp"
#include "temp_dir.hpp"

namespace saltation::space {
namespace {

using io::testing::TempDir;
constexpr const char* kConfig = "[wind]\nshear_velocity = 1.0\n";

// A run file's /slabs: 3 slabs, 5 rows at t = 0, 0.1, ..., 0.4 s; each series' value is
// distinct per row and slab (and not a round number, so that bits matter).
void write_run_file(const std::filesystem::path& p, bool with_near_bed = true) {
  io::H5File f = io::H5File::create(p);
  f.write_string("/provenance/config", kConfig);
  f.set_attribute("/provenance", "seed", std::int64_t{1});
  f.write("/slabs/x", std::vector<double>{0.5, 1.5, 2.5}, "m");
  f.write("/slabs/shear_velocity", std::vector<double>{1.0, 1.2, 1.2}, "m/s");
  f.write("/slabs/time", std::vector<double>{0.0, 0.1, 0.2, 0.3, 0.4}, "s");
  f.set_attribute("/slabs", "slab_length", 1.0);
  std::vector<std::string> names{"Q", "M", "bed_height", "V", "Q_above_2d", "M_above_2d"};
  if (with_near_bed) names.push_back("Q_above_1d");
  for (std::size_t n = 0; n < names.size(); ++n) {
    Eigen::MatrixXd m(5, 3);
    for (int r = 0; r < 5; ++r)
      for (int c = 0; c < 3; ++c) m(r, c) = (static_cast<double>(n) + 1.0) / 7.0 + 0.1 * r + 0.01 * c;
    f.write_matrix("/slabs/" + names[n], m, {.units = fmt::format("u{}", n)});
  }
  f.commit();
}

bool same_bits(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return a.rows() == b.rows() && a.cols() == b.cols() &&
         std::memcmp(a.data(), b.data(), static_cast<std::size_t>(a.size()) * sizeof(double)) == 0;
}

}  // namespace

TEST(ReducedSample, LivesBesideRunsUnderReduced) {
  EXPECT_EQ(reduced_file("/f/runs/step_1.00_1.20/sample_03.h5"), std::filesystem::path("/f/reduced/step_1.00_1.20/sample_03.h5"));
}

TEST(ReducedSample, KeepsTheAnalysedSeriesOnceEach) {
  EXPECT_EQ(kept_series(""), (std::vector<std::string>{"Q", "M", "bed_height", "Q_above_1d"}));
  EXPECT_EQ(kept_series("above_1d"), (std::vector<std::string>{"Q", "M", "bed_height", "Q_above_1d", "M_above_1d"}));
  EXPECT_EQ(kept_series("above_2d"),
            (std::vector<std::string>{"Q", "M", "bed_height", "Q_above_1d", "Q_above_2d", "M_above_2d"}));
}

TEST(ReducedSample, KeepsTheKeptSeriesBitForBitAndEverySeriesAsItsWindowMean) {
  TempDir dir;
  const auto run = dir / "runs/step_1.00_1.20/sample_00.h5";
  std::filesystem::create_directories(run.parent_path());
  write_run_file(run);
  const auto reduced = reduced_file(run);
  write_reduced_file(run, reduced, "", 0.15, 0.4);
  const io::H5File in = io::H5File::open_read(run), out = io::H5File::open_read(reduced);
  // /slabs: the 1-D datasets and the kept series, nothing else.
  auto names = out.list("/slabs");
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{"M", "Q", "Q_above_1d", "bed_height", "shear_velocity", "time", "x"}));
  for (const char* s : {"Q", "M", "bed_height", "Q_above_1d"}) {
    const std::string p = std::string("/slabs/") + s;
    EXPECT_TRUE(same_bits(out.read_matrix(p), in.read_matrix(p))) << p;
    EXPECT_EQ(out.attribute_string(p, "units"), in.attribute_string(p, "units")) << p;
  }
  EXPECT_EQ(out.attribute_double("/slabs", "slab_length"), 1.0);
  EXPECT_EQ(out.attribute_string("/slabs", "reduced_from"), "sample_00.h5");
  // Every per-slab series' mean over the rows at 0.2, 0.3 and 0.4 s, by hand; V included.
  names = out.list("/slabs_window_mean");
  EXPECT_EQ(names.size(), 7u);
  const Eigen::MatrixXd v = in.read_matrix("/slabs/V");
  const auto mean = out.read_vector("/slabs_window_mean/V");
  ASSERT_EQ(mean.size(), 3u);
  for (int c = 0; c < 3; ++c) EXPECT_DOUBLE_EQ(mean[static_cast<std::size_t>(c)], (v(2, c) + v(3, c) + v(4, c)) / 3.0);
  EXPECT_EQ(out.attribute_string("/slabs_window_mean/V", "units"), "u3");
  EXPECT_EQ(out.attribute_double("/slabs_window_mean", "window_begin"), 0.15);
  // The run's configuration, so that a folder check treats it as the run file.
  EXPECT_EQ(sim::file_config_conflict(reduced, kConfig), "");
  EXPECT_NE(sim::file_config_conflict(reduced, "[wind]\nshear_velocity = 1.2\n"), "");
  EXPECT_EQ(out.attribute_int("/provenance", "seed"), 1);
  // What the analysis reads is the same from either file.
  const SlabRecord a = read_slab_record(run, ""), b = read_slab_record(reduced, "");
  EXPECT_EQ(a.flux, b.flux);
  EXPECT_EQ(a.mass, b.mass);
  EXPECT_EQ(a.bed_height, b.bed_height);
  EXPECT_EQ(a.times, b.times);
  EXPECT_EQ(a.x, b.x);
}

TEST(ReducedSample, ASelectionIsKeptWhole) {
  TempDir dir;
  write_run_file(dir / "run.h5");
  write_reduced_file(dir / "run.h5", dir / "reduced.h5", "above_2d", 0.0, 0.4);
  EXPECT_EQ(read_slab_record(dir / "reduced.h5", "above_2d").flux, read_slab_record(dir / "run.h5", "above_2d").flux);
}

TEST(ReducedSample, AMissingSeriesIsNamedAndNothingIsWritten) {
  TempDir dir;
  write_run_file(dir / "run.h5", /*with_near_bed=*/false);
  try {
    write_reduced_file(dir / "run.h5", dir / "reduced.h5", "", 0.0, 0.4);
    ADD_FAILURE() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/slabs/Q_above_1d"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "reduced.h5"));
}

}  // namespace saltation::space
