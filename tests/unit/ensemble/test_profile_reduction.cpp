// The ensemble's profiles against hand-computed means and spreads (issue 12 §1): the mean
// and sample spread at every profile time, and the saturated profile, each sample averaged
// over the plateau window first, with the spread of those per-sample averages.
#include <gtest/gtest.h>

#include <cmath>

#include "analysis/plateau.hpp"
#include "ensemble/profile_reduction.hpp"
#include "ensemble/reduction.hpp"
#include "io/h5_file.hpp"
#include "temp_dir.hpp"

using namespace saltation;

namespace {

// Means and spreads of small integers: exact but for a few ulps of the divisions.
constexpr double kUlps = 1e-14;

// Series at t = 0, 1, ..., 8 s (9 points: the late third is t = 6, 7, 8 s) and profiles at
// t = 0, 4, 6, 8 s of two bins, so the plateau window holds the profiles at 6 and 8 s.
const std::vector<double> kSeriesTime{0, 1, 2, 3, 4, 5, 6, 7, 8};
const std::vector<double> kProfileTime{0, 4, 6, 8};

struct Sample {
  Eigen::MatrixXd density;          // profile times x bins
  std::vector<double> bed_height;   // per profile time
};

void write_sample(const std::filesystem::path& path, const Sample& s) {
  io::H5File f = io::H5File::create(path);
  f.set_attribute("/", "kind", "saltation-run");
  const std::vector<double> ones(kSeriesTime.size(), 1.0);
  f.write("/timeseries/time", kSeriesTime, "s");
  f.write("/timeseries/M", ones, "kg/m^2");
  f.write("/timeseries/Q", ones, "kg/(m s)");
  f.write("/timeseries/V", ones, "m/s");
  f.set_attribute("/timeseries", "order", "time,M,Q,V");
  f.write("/profiles/z", std::vector<double>{0.5e-4, 1.5e-4}, "m");
  f.set_attribute("/profiles", "bin_height", 1e-4);
  f.write("/profiles/time", kProfileTime, "s");
  f.write("/profiles/bed_height", s.bed_height, "m");
  f.write_matrix("/profiles/density", s.density, {.units = "kg/m^3"});
  f.write_matrix("/profiles/momentum", 0.5 * s.density, {.units = "kg/(m^2 s)"});
  f.write_matrix("/profiles/second_moment", 0.25 * s.density, {.units = "kg/(m s^2)"});
  f.write_matrix("/profiles/wind", 2.0 * s.density, {.units = "m/s"});
  f.commit();
}

Eigen::MatrixXd rows(std::initializer_list<std::initializer_list<double>> r) {
  Eigen::MatrixXd m(static_cast<Eigen::Index>(r.size()), 2);
  Eigen::Index i = 0;
  for (const auto& row : r) {
    Eigen::Index j = 0;
    for (double v : row) m(i, j++) = v;
    ++i;
  }
  return m;
}

}  // namespace

TEST(ProfileReduction, MeansSpreadsAndTheSaturatedProfileMatchHandComputedValues) {
  const io::testing::TempDir dir;
  const std::vector<Sample> samples{
      {rows({{1, 1}, {2, 2}, {4, 0}, {2, 2}}), {0.1, 0.1, 0.1, 0.1}},
      {rows({{1, 1}, {4, 2}, {6, 2}, {6, 4}}), {0.1, 0.2, 0.2, 0.4}},
      {rows({{1, 1}, {6, 2}, {2, 6}, {4, 6}}), {0.1, 0.3, 0.3, 0.1}}};
  std::vector<std::filesystem::path> files;
  for (std::size_t k = 0; k < samples.size(); ++k) {
    files.push_back(dir / ("sample_" + std::to_string(k) + ".h5"));
    write_sample(files.back(), samples[k]);
  }
  ensemble::reduce_samples(files, dir / "ensemble.h5", sim::Provenance{});
  const auto f = io::H5File::open_read(dir / "ensemble.h5");
  const auto c = io::H5File::open_read(dir / "ensemble.samples.h5");  // the time-resolved profiles

  // At every profile time: means {1,1}, {4,2}, {4,8/3}, {4,4}; at t = 4 s the spread of
  // 2, 4, 6 is 2 and of 2, 2, 2 is 0; at t = 6 s of 4, 6, 2 it is 2 and of 0, 2, 6 sqrt(28/3).
  const Eigen::MatrixXd mean = c.read_matrix("/profiles/density"), spread = c.read_matrix("/profiles_std/density");
  ASSERT_EQ(mean.rows(), 4);
  const Eigen::MatrixXd expected_mean = rows({{1, 1}, {4, 2}, {4, 8.0 / 3.0}, {4, 4}});
  EXPECT_LT((mean - expected_mean).cwiseAbs().maxCoeff(), kUlps);
  EXPECT_NEAR(spread(0, 0), 0.0, kUlps);
  EXPECT_NEAR(spread(1, 0), 2.0, kUlps);
  EXPECT_NEAR(spread(1, 1), 0.0, kUlps);
  EXPECT_NEAR(spread(2, 0), 2.0, kUlps);
  EXPECT_NEAR(spread(2, 1), std::sqrt(28.0 / 3.0), kUlps);
  EXPECT_EQ(f.read_vector("/profiles/time"), kProfileTime);

  // Saturated: the late third begins at t = 6 s, so each sample averages its profiles at 6
  // and 8 s: {3, 1}, {6, 3}, {3, 6}. Mean {4, 10/3}; spread sqrt(3) (3, 6, 3) and
  // sqrt(57)/3 (1, 3, 6). Averaging the means over the window would give the same mean
  // but not this spread: the spread is of the per-sample plateau averages.
  EXPECT_EQ(f.attribute_double("/profiles_saturated", "begin_time"), 6.0);
  EXPECT_EQ(f.attribute_int("/profiles_saturated", "profiles"), 2);
  EXPECT_EQ(f.attribute_double("/profiles_saturated", "first_profile_time"), 6.0);
  EXPECT_EQ(f.attribute_double("/profiles_saturated", "last_profile_time"), 8.0);
  const auto sat = f.read_vector("/profiles_saturated/density");
  const auto sat_spread = f.read_vector("/profiles_saturated_std/density");
  ASSERT_EQ(sat.size(), 2u);
  EXPECT_NEAR(sat[0], 4.0, kUlps);
  EXPECT_NEAR(sat[1], 10.0 / 3.0, kUlps);
  EXPECT_NEAR(sat_spread[0], std::sqrt(3.0), kUlps);
  EXPECT_NEAR(sat_spread[1], std::sqrt(57.0) / 3.0, kUlps);
  // Every profile is reduced alike: the scaled copies give the scaled results.
  EXPECT_NEAR(f.read_vector("/profiles_saturated/momentum")[1], 0.5 * 10.0 / 3.0, kUlps);
  EXPECT_NEAR(f.read_vector("/profiles_saturated_std/wind")[0], 2.0 * std::sqrt(3.0), kUlps);
  EXPECT_NEAR(c.read_matrix("/profiles/second_moment")(1, 0), 0.25 * 4.0, kUlps);

  // The dynamics' h: at each time the mean of the samples; saturated per sample 0.1, 0.3,
  // 0.2 (mean 0.2, spread 0.1).
  const auto h = f.read_vector("/profiles/bed_height");
  EXPECT_NEAR(h[1], 0.2, kUlps);
  EXPECT_NEAR(f.read_vector("/profiles_std/bed_height")[1], 0.1, kUlps);
  EXPECT_NEAR(f.attribute_double("/profiles_saturated", "bed_height"), 0.2, kUlps);
  EXPECT_NEAR(f.attribute_double("/profiles_saturated", "bed_height_std"), 0.1, kUlps);
}

TEST(ProfileReduction, TheSaturatedWindowIsThePlateauOfTheAnalysis) {
  EXPECT_EQ(ensemble::kSaturatedTailFraction, analysis::PlateauOptions{}.tail_fraction);
  for (const std::size_t n : {2u, 3u, 9u, 10u, 601u, 602u}) {
    analysis::TransportSeries s;
    for (std::size_t i = 0; i < n; ++i) {
      s.time.push_back(0.005 * static_cast<double>(i));
      s.mass.push_back(1.0);
      s.flux.push_back(1.0);
    }
    const std::vector<analysis::TransportSeries> one{s};
    if (std::ceil(static_cast<double>(n) / 3.0) < 2) continue;  // the plateau needs 2 points
    EXPECT_EQ(ensemble::plateau_begin_time(s.time), analysis::estimate_plateau(one).begin_time) << n;
  }
}

TEST(ProfileReduction, DifferentProfileTimesAreRefusedNamingTheFile) {
  const io::testing::TempDir dir;
  write_sample(dir / "a.h5", {rows({{1, 1}, {2, 2}, {4, 0}, {2, 2}}), {0.1, 0.1, 0.1, 0.1}});
  {
    // The same sample with one profile fewer (an old file, or another schedule).
    io::H5File f = io::H5File::create(dir / "b.h5");
    const auto a = io::H5File::open_read(dir / "a.h5");
    for (const char* name : {"time", "M", "Q", "V"})
      f.write(std::string("/timeseries/") + name, a.read_vector(std::string("/timeseries/") + name),
              a.attribute_string(std::string("/timeseries/") + name, "units"));
    f.set_attribute("/timeseries", "order", "time,M,Q,V");
    f.write("/profiles/z", a.read_vector("/profiles/z"), "m");
    f.write("/profiles/time", std::vector<double>{0, 4, 6}, "s");
    f.commit();
  }
  try {
    ensemble::reduce_samples({dir / "a.h5", dir / "b.h5"}, dir / "e.h5", sim::Provenance{});
    FAIL() << "differing profile times must be refused";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("b.h5"), std::string::npos) << e.what();
  }
}
