// The ensemble reduction against hand-computed numbers: three sample files with known
// series and profiles, their means and sample standard deviations worked out below, and
// V = <Q>/<M> from the averaged M and Q rather than the mean of the samples' V.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>

#include "ensemble/reduction.hpp"
#include "io/h5_file.hpp"

using namespace saltation;

namespace {

struct Sample {
  std::vector<double> M, Q;  // [kg/m^2], [kg/(m s)]
  double density_scale;      // the profile of this sample is density_scale * {1, 2}
};

void write_sample(const std::filesystem::path& path, const Sample& s, std::vector<double> time) {
  io::H5File f = io::H5File::create(path);
  f.set_attribute("/", "kind", "saltation-run");
  f.create_group("/timeseries");
  f.write("/timeseries/time", time, "s");
  f.write("/timeseries/M", s.M, "kg/m^2");
  f.write("/timeseries/Q", s.Q, "kg/(m s)");
  std::vector<double> v(s.M.size());
  for (std::size_t t = 0; t < v.size(); ++t) v[t] = s.Q[t] / s.M[t];
  f.write("/timeseries/V", v, "m/s");
  f.set_attribute("/timeseries", "order", "time,M,Q,V");
  f.create_group("/profiles");
  f.write("/profiles/z", std::vector<double>{0.5e-4, 1.5e-4}, "m");
  f.write("/profiles/time", std::vector<double>{0.0}, "s");
  Eigen::MatrixXd rho(1, 2);
  rho << s.density_scale, 2.0 * s.density_scale;
  for (const char* name : {"density", "momentum", "second_moment", "wind"})
    f.write_matrix(std::string("/profiles/") + name, rho, {.units = "1"});
  f.commit();
}

std::filesystem::path scratch() {
  const auto d = std::filesystem::temp_directory_path() /
                 ("saltation-ensemble-" + std::to_string(::getpid()) + "-" +
                  ::testing::UnitTest::GetInstance()->current_test_info()->name());
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

// Means and spreads below are exact in binary to within a few ulps.
constexpr double kUlps = 1e-15;

}  // namespace

TEST(Reduction, MeansSpreadsAndVelocityMatchHandComputedValues) {
  const auto dir = scratch();
  // Two times; at t = 1 the samples' M are 1, 2, 6 and Q 1, 4, 4.
  const std::vector<Sample> samples{{{1.0, 1.0}, {1.0, 1.0}, 1.0},
                                    {{2.0, 2.0}, {4.0, 4.0}, 2.0},
                                    {{3.0, 6.0}, {1.0, 4.0}, 6.0}};
  std::vector<std::filesystem::path> files;
  for (std::size_t k = 0; k < samples.size(); ++k) {
    files.push_back(dir / ("sample_" + std::to_string(k) + ".h5"));
    write_sample(files.back(), samples[k], {0.0, 1.0});
  }
  sim::Provenance p;
  p.config_toml = "ensemble test";
  ensemble::reduce_samples(files, dir / "ensemble.h5", p);

  const auto f = io::H5File::open_read(dir / "ensemble.h5");
  EXPECT_EQ(f.attribute_int("/", "samples"), 3);
  // <M> = (1+2+3)/3 = 2, (1+2+6)/3 = 3; <Q> = 2, 3.
  const auto m = f.read_vector("/timeseries/M"), q = f.read_vector("/timeseries/Q");
  EXPECT_NEAR(m[0], 2.0, kUlps * 2.0);
  EXPECT_NEAR(m[1], 3.0, kUlps * 3.0);
  EXPECT_NEAR(q[0], 2.0, kUlps * 2.0);
  EXPECT_NEAR(q[1], 3.0, kUlps * 3.0);
  // Sample standard deviation (n - 1): M at t = 0: sqrt((1+0+1)/2) = 1; at t = 1:
  // sqrt((4+1+9)/2) = sqrt(7); Q at t = 0: sqrt((1+4+1)/2) = sqrt(3); at t = 1: sqrt(3).
  const auto sm = f.read_vector("/timeseries_std/M"), sq = f.read_vector("/timeseries_std/Q");
  EXPECT_NEAR(sm[0], 1.0, kUlps);
  EXPECT_NEAR(sm[1], std::sqrt(7.0), kUlps * 3.0);
  EXPECT_NEAR(sq[0], std::sqrt(3.0), kUlps * 2.0);
  EXPECT_NEAR(sq[1], std::sqrt(3.0), kUlps * 2.0);
  // V = <Q>/<M> = 1 at both times; the mean of the samples' V would be (1 + 2 + 1/3)/3 = 10/9
  // at t = 0 and (1 + 2 + 2/3)/3 = 11/9 at t = 1.
  const auto v = f.read_vector("/timeseries/V");
  EXPECT_NEAR(v[0], 1.0, kUlps);
  EXPECT_NEAR(v[1], 1.0, kUlps);
  // The per-sample curves the bootstrap resamples, one row per sample in the given order,
  // and the time-resolved profiles, in the companion; the ensemble file names it.
  EXPECT_FALSE(f.exists("/samples"));
  EXPECT_FALSE(f.exists("/profiles/density"));
  EXPECT_EQ(f.attribute_int("/", "format_version"), ensemble::kEnsembleFormatVersion);
  EXPECT_EQ(f.attribute_string("/", "samples_file"), "ensemble.samples.h5");
  const auto c = io::H5File::open_read(dir / "ensemble.samples.h5");
  EXPECT_EQ(c.attribute_string("/", "kind"), "saltation-ensemble-samples");
  EXPECT_EQ(c.attribute_int("/", "samples"), 3);
  EXPECT_EQ(c.read_string("/provenance/config"), "ensemble test");
  const Eigen::MatrixXd rows = c.read_matrix("/samples/M");
  ASSERT_EQ(rows.rows(), 3);
  EXPECT_EQ(rows(2, 1), 6.0);
  EXPECT_EQ(rows(0, 0), 1.0);
  // Mean profiles: (1 + 2 + 6)/3 * {1, 2} = {3, 6}.
  const Eigen::MatrixXd rho = c.read_matrix("/profiles/density");
  EXPECT_NEAR(rho(0, 0), 3.0, kUlps * 3.0);
  EXPECT_NEAR(rho(0, 1), 6.0, kUlps * 6.0);
  EXPECT_EQ(f.read_string("/provenance/config"), "ensemble test");
  std::filesystem::remove_all(dir);
}

TEST(Reduction, OneSampleHasZeroSpreadAndDifferentTimeGridsAreRefused) {
  const auto dir = scratch();
  write_sample(dir / "a.h5", {{1.0, 2.0}, {3.0, 4.0}, 1.0}, {0.0, 1.0});
  write_sample(dir / "b.h5", {{1.0, 2.0}, {3.0, 4.0}, 1.0}, {0.0, 2.0});
  sim::Provenance p;
  ensemble::reduce_samples({dir / "a.h5"}, dir / "one.h5", p);
  const auto f = io::H5File::open_read(dir / "one.h5");
  EXPECT_EQ(f.read_vector("/timeseries_std/M"), (std::vector<double>{0.0, 0.0}));
  EXPECT_EQ(f.read_vector("/timeseries/V"), (std::vector<double>{3.0, 2.0}));
  EXPECT_THROW(ensemble::reduce_samples({dir / "a.h5", dir / "b.h5"}, dir / "two.h5", p),
               std::runtime_error);
  std::filesystem::remove_all(dir);
}

TEST(Reduction, TheSamplesAreFoundInTheCompanionOrInAnOlderSingleFile) {
  const auto dir = scratch();
  EXPECT_EQ(ensemble::samples_file(dir / "ensemble" / "ustar_1.20.h5"), dir / "ensemble" / "ustar_1.20.samples.h5");
  write_sample(dir / "a.h5", {{1.0, 2.0}, {3.0, 4.0}, 1.0}, {0.0, 1.0});
  ensemble::reduce_samples({dir / "a.h5"}, dir / "split.h5", sim::Provenance{});
  EXPECT_EQ(ensemble::open_samples(dir / "split.h5").read_matrix("/samples/M")(0, 1), 2.0);

  // A format-1 file kept /samples itself (the folders committed before the split).
  {
    auto old = io::H5File::create(dir / "old.h5");
    old.set_attribute("/", "format_version", std::int64_t{1});
    old.write_matrix("/samples/M", Eigen::MatrixXd::Constant(1, 2, 5.0));
    old.commit();
  }
  EXPECT_EQ(ensemble::open_samples(dir / "old.h5").read_matrix("/samples/M")(0, 0), 5.0);

  // Without its companion a split file cannot be reanalysed, and the error names what is missing.
  std::filesystem::remove(dir / "split.samples.h5");
  try {
    (void)ensemble::open_samples(dir / "split.h5");
    ADD_FAILURE() << "no error for a missing companion";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("split.samples.h5"), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(dir);
}
