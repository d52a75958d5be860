// The reproduction's analysis plan on a synthetic sweep with a known answer: ensemble
// files laid out as ensemble::reduce_samples writes them, each selection the same seeded
// Eq. (5) curves, so the plan must recover Q_s, L_s, u_t and the L_s lines and write one
// table row per selection and shear velocity.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>
#include <unistd.h>

#include "core/random.hpp"
#include "io/h5_file.hpp"
#include "reproduction/analysis_plan.hpp"
#include "reproduction/summaries.hpp"
#include "sim/measurements.hpp"

namespace saltation::reproduction {
namespace {

constexpr double kGravity = 9.81;            // [m/s^2]
constexpr double kFluxSlope = 0.1;           // A in Q_s = A (u*^2 - u_t^2) [kg s/m^3]
constexpr double kThreshold = 0.3;           // u_t [m/s]
constexpr double kLengthSlope = 2.0;         // c in L_s = c u*^2/g [-]
constexpr double kSpeedPerShear = 2.0;       // V = 2 u* (constant in time), so alpha = c/4
constexpr double kOffset = -0.02;            // x_0 [m]
constexpr double kNoise = 0.005;             // relative white noise on Q per sample
constexpr double kDuration = 3.0;            // [s]
constexpr double kDt = 0.005;                // [s]
constexpr int kSamples = 5;
// Five samples with 0.5 % noise: the fitted constants land within a few per cent; the
// 95 % intervals must contain the truth.
constexpr double kRelTol = 0.05;

double saturated_flux(double u) { return kFluxSlope * (u * u - kThreshold * kThreshold); }
double saturation_length(double u) { return kLengthSlope * u * u / kGravity; }

void write_ensemble(const std::filesystem::path& file, double u, std::uint64_t seed) {
  const auto n = static_cast<Eigen::Index>(std::llround(kDuration / kDt)) + 1;
  core::Rng rng(seed);
  Eigen::MatrixXd t(kSamples, n), m(kSamples, n), q(kSamples, n), p(kSamples, n);
  const double v = kSpeedPerShear * u;
  for (int s = 0; s < kSamples; ++s)
    for (Eigen::Index i = 0; i < n; ++i) {
      t(s, i) = static_cast<double>(i) * kDt;
      const double x = v * t(s, i);
      const double flux = saturated_flux(u) * std::max(0.0, 1.0 - std::exp(-(x - kOffset) / saturation_length(u))) *
                          (1.0 + kNoise * core::standard_normal(rng));
      q(s, i) = flux;
      m(s, i) = flux / v;
      p(s, i) = flux * v;
    }
  auto f = io::H5File::create(file);
  f.write_matrix("/samples/time", t);
  for (const auto& name : sim::kSelectionNames) {
    const std::string sel(name);
    f.write_matrix("/samples/M_" + sel, m);
    f.write_matrix("/samples/Q_" + sel, q);
    f.write_matrix("/samples/Mvx2_" + sel, p);
    const std::vector<double> grains(static_cast<std::size_t>(n), 7.0);
    f.write("/timeseries/grains_" + sel, grains, "1");
  }
  f.commit();
}

class AnalysisPlanTest : public ::testing::Test {
 protected:
  void SetUp() override {
    folder_ = std::filesystem::temp_directory_path() /
              ("saltation-reproduction-" + std::to_string(::getpid()) + "-" +
               ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(folder_);
    std::filesystem::create_directories(folder_ / "ensemble");
    inputs_.folder = folder_;
    inputs_.gravity = kGravity;
    inputs_.bootstrap_replicates = 40;
    std::uint64_t seed = 11;
    for (const double u : {0.6, 0.8, 1.0, 1.4, 1.6, 1.8}) {
      const std::string label = "ustar_" + std::to_string(u).substr(0, 4);
      const auto rel = std::filesystem::path("ensemble") / (label + ".h5");
      write_ensemble(folder_ / rel, u, seed++);
      inputs_.points.push_back({label, u, rel});
    }
  }
  void TearDown() override { std::filesystem::remove_all(folder_); }

  std::filesystem::path folder_;
  AnalysisInputs inputs_;
};

void expect_in_interval(const nlohmann::json& e, double truth, const std::string& what) {
  ASSERT_TRUE(e.is_object()) << what;
  EXPECT_NEAR(e["value"].get<double>(), truth, kRelTol * std::abs(truth)) << what;
  EXPECT_LE(e["ci_low"].get<double>(), truth) << what;
  EXPECT_GE(e["ci_high"].get<double>(), truth) << what;
}

TEST_F(AnalysisPlanTest, RecoversTheSaturationLengthsAndTheSweepConstants) {
  const auto fits = analyse_sweep(inputs_);
  EXPECT_EQ(fits["format_version"], reproduction::kFitsFormatVersion);
  ASSERT_EQ(fits["tables"].size(), sim::kSelectionNames.size());
  EXPECT_EQ(fits["selection"], std::string(sim::kSelectionNames[0]));
  for (const auto& p : fits["points"]) {
    const double u = p["shear_velocity"];
    const auto& f = p["saturation_fit"];
    ASSERT_EQ(f["status"], "converged") << "u* = " << u << ": " << f["message"];
    EXPECT_NEAR(f["L_s"]["value"].get<double>(), saturation_length(u), kRelTol * saturation_length(u)) << u;
    EXPECT_NEAR(p["Q_s"]["value"].get<double>(), saturated_flux(u), kRelTol * saturated_flux(u)) << u;
    EXPECT_NEAR(p["V_s"]["value"].get<double>(), kSpeedPerShear * u, kRelTol * u) << u;
  }
  const auto& s = fits["sweep"];
  expect_in_interval(s["u_t"], kThreshold, "u_t from u* <= 1 m/s");
  // u* > 4 u_t = 1.2 m/s: the three upper points carry the L_s lines.
  EXPECT_EQ(s["lines_points"].get<int>(), 3);
  expect_in_interval(s["c"], kLengthSlope, "c");
  expect_in_interval(s["alpha"], kLengthSlope / (kSpeedPerShear * kSpeedPerShear), "alpha");
}

TEST_F(AnalysisPlanTest, ReportsProgressOncePerAnalysedPointUpToTheTotal) {
  inputs_.dt_check.push_back(inputs_.points.front());  // the same file stands in for the half step
  std::vector<std::size_t> done;
  std::size_t total = 0;
  std::string last;
  inputs_.progress = [&](std::size_t d, std::size_t t, const std::string& what) {
    done.push_back(d);
    total = t;
    last = what;
  };
  (void)analyse_sweep(inputs_);
  const std::size_t expected = sim::kSelectionNames.size() * inputs_.points.size() + 1;
  EXPECT_EQ(total, expected);
  ASSERT_EQ(done.size(), expected);
  for (std::size_t k = 0; k < done.size(); ++k) EXPECT_EQ(done[k], k + 1);
  EXPECT_EQ(last, "time-step check at " + inputs_.points.front().label);
}

TEST_F(AnalysisPlanTest, WritesOneTableRowPerSelectionAndShearVelocity) {
  const auto fits = analyse_sweep(inputs_);
  write_summaries(folder_, fits, nlohmann::json{{"command", "test"}, {"git_commit", "none"}});
  std::ifstream csv(folder_ / "summary.csv");
  std::string line;
  std::size_t rows = 0;
  std::getline(csv, line);
  EXPECT_EQ(line.rfind("selection,shear_velocity,M_s", 0), 0u);
  while (std::getline(csv, line)) ++rows;
  EXPECT_EQ(rows, sim::kSelectionNames.size() * inputs_.points.size());
  std::ifstream md(folder_ / "summary.md");
  const std::string text((std::istreambuf_iterator<char>(md)), std::istreambuf_iterator<char>());
  for (const auto& name : sim::kSelectionNames)
    EXPECT_NE(text.find("\"Above the bed\" = " + std::string(name)), std::string::npos) << name;
}

}  // namespace
}  // namespace saltation::reproduction
