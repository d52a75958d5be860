// The fitter against independent references: NIST StRD certified results, the closed-form
// weighted straight line, and seeded synthetic data with a known answer.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "analysis/nonlinear_fit.hpp"
#include "core/random.hpp"

using namespace saltation::analysis;
namespace core = saltation::core;

namespace {

struct NistProblem {
  std::vector<double> start1, start2, certified, certified_se, x, y;
  double rss = 0, rsd = 0;
  int dof = 0;
};

NistProblem read_nist(const std::string& name) {
  std::ifstream in(std::string(SALTATION_ANALYSIS_TEST_DATA) + "/" + name);
  if (!in) throw std::runtime_error("cannot open NIST data file " + name);
  NistProblem p;
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream ls(line);
    std::string key;
    if (!(ls >> key) || key[0] == '#') continue;
    double a = 0, b = 0;
    if (key == "start1") while (ls >> a) p.start1.push_back(a);
    if (key == "start2") while (ls >> a) p.start2.push_back(a);
    if (key == "certified" && ls >> a >> b) { p.certified.push_back(a); p.certified_se.push_back(b); }
    if (key == "rss") ls >> p.rss;
    if (key == "rsd") ls >> p.rsd;
    if (key == "dof") ls >> p.dof;
    if (key == "data" && ls >> a >> b) { p.y.push_back(a); p.x.push_back(b); }
  }
  return p;
}

// Log relative error: the number of correct significant digits (NIST's LRE).
double digits(double value, double certified) {
  const double rel = std::abs(value - certified) / std::abs(certified);
  return rel == 0.0 ? 15.0 : std::min(15.0, -std::log10(rel));
}

// NIST's own benchmark reading: a solver is doing well with ≥ 6 digits in the estimates and
// ≥ 4 in the standard errors (certified values carry 11). We ask for more where we reach it.
constexpr double min_estimate_digits = 7.0;
constexpr double min_error_digits = 5.0;
constexpr double min_rss_digits = 9.0;

void check_nist(const std::string& file, const FitModel& model, const std::vector<double>& start,
                const std::string& label, TrustRegionMethod method = TrustRegionMethod::levenberg_marquardt,
                LinearSolver solver = LinearSolver::qr) {
  const NistProblem p = read_nist(file);
  ASSERT_EQ(p.certified.size(), start.size());
  FitOptions opt;
  opt.method = method;
  opt.solver = solver;
  const FitSummary s = fit_curve(model, p.x, p.y, {}, start, opt);
  ASSERT_TRUE(s.ok()) << label << ": " << to_string(s.status) << " " << s.message;
  EXPECT_EQ(s.dof, p.dof);
  double worst_b = 15, worst_se = 15;
  for (std::size_t k = 0; k < start.size(); ++k) {
    worst_b = std::min(worst_b, digits(s.estimates[k], p.certified[k]));
    worst_se = std::min(worst_se, digits(s.standard_errors[k], p.certified_se[k]));
  }
  const double d_rss = digits(s.residual_sum_of_squares, p.rss);
  const double d_rsd = digits(s.residual_std, p.rsd);
  std::printf("[NIST] %-22s iterations %3d  digits: estimates %.1f  std errors %.1f  RSS %.1f  rsd %.1f\n",
              label.c_str(), s.iterations, worst_b, worst_se, d_rss, d_rsd);
  EXPECT_GE(worst_b, min_estimate_digits) << label;
  EXPECT_GE(worst_se, min_error_digits) << label;
  EXPECT_GE(d_rss, min_rss_digits) << label;
  EXPECT_GE(d_rsd, min_rss_digits) << label;
}

FitModel misra1a_model(bool analytic) {
  FitModel m;
  m.value = [](std::span<const double> b, double x) { return b[0] * (1.0 - std::exp(-b[1] * x)); };
  if (analytic)
    m.gradient = [](std::span<const double> b, double x, std::span<double> g) {
      g[0] = 1.0 - std::exp(-b[1] * x);
      g[1] = b[0] * x * std::exp(-b[1] * x);
    };
  return m;
}

FitModel mgh09_model() {
  FitModel m;
  m.value = [](std::span<const double> b, double x) {
    return b[0] * (x * x + x * b[1]) / (x * x + x * b[2] + b[3]);
  };
  m.gradient = [](std::span<const double> b, double x, std::span<double> g) {
    const double num = x * x + x * b[1], den = x * x + x * b[2] + b[3];
    g[0] = num / den;
    g[1] = b[0] * x / den;
    g[2] = -b[0] * num * x / (den * den);
    g[3] = -b[0] * num / (den * den);
  };
  return m;
}

FitModel eckerle4_model() {
  FitModel m;
  m.value = [](std::span<const double> b, double x) {
    const double z = (x - b[2]) / b[1];
    return b[0] / b[1] * std::exp(-0.5 * z * z);
  };
  return m;  // finite differences on purpose: the higher-difficulty FD path
}

FitModel thurber_model() {
  FitModel m;
  m.value = [](std::span<const double> b, double x) {
    return (b[0] + x * (b[1] + x * (b[2] + x * b[3]))) / (1.0 + x * (b[4] + x * (b[5] + x * b[6])));
  };
  return m;
}

}  // namespace

TEST(NistStrd, Misra1aLowerDifficultyAnalyticJacobian) {
  const auto p = read_nist("misra1a.txt");
  check_nist("misra1a.txt", misra1a_model(true), p.start1, "Misra1a start 1 (J)");
  check_nist("misra1a.txt", misra1a_model(true), p.start2, "Misra1a start 2 (J)");
}

TEST(NistStrd, Misra1aLowerDifficultyFiniteDifferences) {
  const auto p = read_nist("misra1a.txt");
  check_nist("misra1a.txt", misra1a_model(false), p.start1, "Misra1a start 1 (FD)");
  check_nist("misra1a.txt", misra1a_model(false), p.start2, "Misra1a start 2 (FD)");
}

TEST(NistStrd, Mgh09HigherDifficulty) {
  const auto p = read_nist("mgh09.txt");
  check_nist("mgh09.txt", mgh09_model(), p.start1, "MGH09 start 1 (J)");
  check_nist("mgh09.txt", mgh09_model(), p.start2, "MGH09 start 2 (J)");
}

TEST(NistStrd, Eckerle4HigherDifficulty) {
  const auto p = read_nist("eckerle4.txt");
  check_nist("eckerle4.txt", eckerle4_model(), p.start1, "Eckerle4 start 1 (FD)");
  check_nist("eckerle4.txt", eckerle4_model(), p.start2, "Eckerle4 start 2 (FD)");
}

TEST(NistStrd, ThurberHigherDifficulty) {
  const auto p = read_nist("thurber.txt");
  check_nist("thurber.txt", thurber_model(), p.start1, "Thurber start 1 (FD)");
  check_nist("thurber.txt", thurber_model(), p.start2, "Thurber start 2 (FD)");
}

namespace {

// y = A exp(−x/τ) + B: a nonlinear model with a known answer.
FitModel decay_model() {
  FitModel m;
  m.value = [](std::span<const double> b, double x) { return b[0] * std::exp(-x / b[1]) + b[2]; };
  return m;
}
constexpr double decay_truth[3] = {2.0, 3.0, 0.5};
constexpr double decay_noise = 0.05;  // [y units] one standard deviation

void synthetic_decay(std::uint64_t seed, std::vector<double>& x, std::vector<double>& y) {
  core::Rng rng(seed);
  x.clear();
  y.clear();
  for (int i = 0; i < 25; ++i) {
    const double xi = 0.4 * i;
    x.push_back(xi);
    y.push_back(decay_truth[0] * std::exp(-xi / decay_truth[1]) + decay_truth[2] +
                decay_noise * core::standard_normal(rng));
  }
}

}  // namespace

TEST(NonlinearFit, RecoversKnownAnswerWithinInterval) {
  const std::uint64_t seed = 20150101;
  std::vector<double> x, y;
  synthetic_decay(seed, x, y);
  const std::vector<double> start{1.0, 1.0, 0.0};
  const FitSummary s = fit_curve(decay_model(), x, y, {}, start);
  ASSERT_TRUE(s.ok()) << s.message;
  for (int k = 0; k < 3; ++k) {
    EXPECT_LE(s.lower[k], decay_truth[k]) << "seed " << seed << " parameter " << k;
    EXPECT_GE(s.upper[k], decay_truth[k]) << "seed " << seed << " parameter " << k;
  }
  // The residual standard deviation estimates the noise: with 22 dof its relative
  // standard error is about 1/sqrt(2·22) = 15 %; allow three of them.
  EXPECT_NEAR(s.residual_std, decay_noise, 3 * 0.15 * decay_noise) << "seed " << seed;
  EXPECT_NEAR(s.t_quantile, 2.0738730679040, 1e-9);  // t_{0.975, 22} from tables
}

TEST(NonlinearFit, NinetyFivePercentIntervalsCoverTheTruth) {
  const int trials = 400;
  int covered[3] = {0, 0, 0};
  std::vector<double> x, y;
  const std::vector<double> start{1.0, 1.0, 0.0};
  for (int t = 0; t < trials; ++t) {
    const std::uint64_t seed = core::derive_seed(777, static_cast<std::uint64_t>(t));
    synthetic_decay(seed, x, y);
    const FitSummary s = fit_curve(decay_model(), x, y, {}, start);
    ASSERT_TRUE(s.ok()) << "seed " << seed << ": " << s.message;
    for (int k = 0; k < 3; ++k) covered[k] += (s.lower[k] <= decay_truth[k] && decay_truth[k] <= s.upper[k]);
  }
  // Binomial(400, 0.95): mean 380, standard deviation 4.36; accept ±3.5 sd (a linearised
  // nonlinear model at this noise level is within ~1 % of nominal coverage).
  const double sd = std::sqrt(trials * 0.95 * 0.05);
  for (int k = 0; k < 3; ++k) {
    std::printf("[coverage] parameter %d: %d / %d\n", k, covered[k], trials);
    EXPECT_NEAR(covered[k], 0.95 * trials, 3.5 * sd) << "parameter " << k << " base seed 777";
  }
}

TEST(NonlinearFit, WeightedStraightLineMatchesClosedForm) {
  // Weighted least squares y = a + b x has a closed form (e.g. Bevington §6.4): an
  // independent check of weights, estimates and both covariance scalings.
  core::Rng rng(99);
  std::vector<double> x, y, sigma;
  for (int i = 0; i < 12; ++i) {
    const double s = 0.1 + 0.05 * i;
    x.push_back(i);
    sigma.push_back(s);
    y.push_back(1.5 - 0.7 * i + s * core::standard_normal(rng));
  }
  double S = 0, Sx = 0, Sy = 0, Sxx = 0, Sxy = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double w = 1 / (sigma[i] * sigma[i]);
    S += w; Sx += w * x[i]; Sy += w * y[i]; Sxx += w * x[i] * x[i]; Sxy += w * x[i] * y[i];
  }
  const double D = S * Sxx - Sx * Sx;
  const double a = (Sxx * Sy - Sx * Sxy) / D, b = (S * Sxy - Sx * Sy) / D;
  const double var_a = Sxx / D, var_b = S / D;
  FitModel line;
  line.value = [](std::span<const double> p, double xi) { return p[0] + p[1] * xi; };
  FitOptions opt;
  opt.covariance = CovarianceScaling::absolute_errors;
  const std::vector<double> start{0.0, 0.0};
  const FitSummary s = fit_curve(line, x, y, sigma, start, opt);
  ASSERT_TRUE(s.ok()) << s.message;
  constexpr double tight = 1e-9;  // a linear problem: agreement to rounding of the FD Jacobian
  EXPECT_NEAR(s.estimates[0], a, tight * std::abs(a));
  EXPECT_NEAR(s.estimates[1], b, tight * std::abs(b));
  EXPECT_NEAR(s.standard_errors[0], std::sqrt(var_a), 1e-7 * std::sqrt(var_a));
  EXPECT_NEAR(s.standard_errors[1], std::sqrt(var_b), 1e-7 * std::sqrt(var_b));
  double chi2 = 0;
  for (std::size_t i = 0; i < x.size(); ++i) chi2 += std::pow((y[i] - a - b * x[i]) / sigma[i], 2);
  EXPECT_NEAR(s.chi_square, chi2, 1e-9 * chi2);
  // Scaled covariance = absolute × χ²/dof.
  opt.covariance = CovarianceScaling::residual_variance;
  const FitSummary r = fit_curve(line, x, y, sigma, start, opt);
  EXPECT_NEAR(r.standard_errors[1], std::sqrt(var_b * chi2 / 10), 1e-7 * std::sqrt(var_b));
}

TEST(NonlinearFit, NotConvergingIsAStatus) {
  std::vector<double> x, y;
  synthetic_decay(5, x, y);
  FitOptions opt;
  opt.max_iterations = 1;
  const std::vector<double> start{1.0, 1.0, 0.0};
  const FitSummary s = fit_curve(decay_model(), x, y, {}, start, opt);
  EXPECT_EQ(s.status, FitStatus::max_iterations);
  EXPECT_FALSE(s.ok());
  EXPECT_FALSE(s.message.empty());
}

TEST(NonlinearFit, RedundantParametersAreSingular) {
  FitModel m;  // only a + b is identifiable
  m.value = [](std::span<const double> p, double xi) { return (p[0] + p[1]) * xi; };
  const std::vector<double> x{1, 2, 3, 4}, y{2, 4.1, 5.9, 8}, start{1.0, 1.0};
  const FitSummary s = fit_curve(m, x, y, {}, start);
  EXPECT_EQ(s.status, FitStatus::singular_jacobian) << s.message;
  EXPECT_TRUE(std::isnan(s.standard_errors[0]));
}

TEST(NonlinearFit, ThrowingModelIsAStatus) {
  FitModel m;
  m.value = [](std::span<const double>, double) -> double { throw std::runtime_error("boom"); };
  const std::vector<double> x{1, 2, 3}, y{1, 2, 3}, start{1.0};
  const FitSummary s = fit_curve(m, x, y, {}, start);
  EXPECT_EQ(s.status, FitStatus::model_error);
  EXPECT_NE(s.message.find("boom"), std::string::npos);
}

TEST(NonlinearFit, NonFiniteModelIsAStatus) {
  FitModel m;
  m.value = [](std::span<const double> p, double xi) { return std::log(-1.0 - p[0] * p[0]) * xi; };
  const std::vector<double> x{1, 2, 3}, y{1, 2, 3}, start{1.0};
  const FitSummary s = fit_curve(m, x, y, {}, start);
  EXPECT_FALSE(s.ok());
  EXPECT_EQ(s.status, FitStatus::non_finite) << to_string(s.status) << " " << s.message;
}

TEST(NonlinearFit, StuckOnANonFiniteJacobianStopsAtOnce) {
  // The first step reaches b = 2 (finite residuals, accepted), where the gradient is NaN:
  // every later trial step is NaN and rejected. GSL's driver would spend all
  // max_iterations there (~16 evaluations each, what made the reproduction's bootstrap
  // slow); the fit stops instead, at the same position.
  FitModel m;
  m.value = [](std::span<const double> p, double) { return p[0]; };
  m.gradient = [](std::span<const double> p, double, std::span<double> g) {
    g[0] = p[0] > 1.0 ? std::nan("") : 1.0;
  };
  const std::vector<double> x{1, 2, 3}, y{2, 2, 2}, start{0.5};
  const FitSummary s = fit_curve(m, x, y, {}, start);
  EXPECT_EQ(s.status, FitStatus::non_finite) << to_string(s.status) << " " << s.message;
  // Where the first (accepted) step went: what GSL's driver also ends with.
  FitOptions one_step;
  one_step.max_iterations = 1;
  const FitSummary first = fit_curve(m, x, y, {}, start, one_step);
  EXPECT_GT(first.estimates[0], 1.0);
  EXPECT_EQ(s.estimates[0], first.estimates[0]);
  EXPECT_LE(s.iterations, 3);
  EXPECT_LT(s.function_evaluations, 100);  // not max_iterations × 16
  EXPECT_TRUE(std::isfinite(s.chi_square));
}

TEST(NonlinearFit, InvalidInputIsAStatusAndOptionsListEveryProblem) {
  const std::vector<double> x{1, 2}, y{1, 2, 3}, start{1.0};
  const FitSummary s = fit_curve(decay_model(), x, y, {}, start);
  EXPECT_EQ(s.status, FitStatus::invalid_input);
  EXPECT_NE(s.message.find("x has 2 points"), std::string::npos) << s.message;
  const std::vector<double> x3{1, 2, 3}, bad_sigma{1, 0, 1};
  EXPECT_EQ(fit_curve(decay_model(), x3, y, bad_sigma, start).status, FitStatus::invalid_input);
  FitOptions opt;
  opt.max_iterations = 0;
  opt.confidence_level = 1.5;
  const auto problems = opt.validate();
  ASSERT_EQ(problems.size(), 2u);
  EXPECT_NE(problems[0].find("max_iterations = 0"), std::string::npos);
  EXPECT_NE(problems[1].find("confidence_level = 1.5"), std::string::npos);
  EXPECT_THROW((void)fit_curve(decay_model(), x3, y, {}, start, opt), std::invalid_argument);
}

TEST(NonlinearFit, ParallelFitsAreIdenticalToSequentialOnes) {
  const int n = 8;
  std::vector<FitSummary> sequential(n), parallel(n);
  const std::vector<double> start{1.0, 1.0, 0.0};
  auto run = [&](int i, std::vector<FitSummary>& out) {
    std::vector<double> x, y;
    synthetic_decay(static_cast<std::uint64_t>(1000 + i), x, y);
    out[i] = fit_curve(decay_model(), x, y, {}, start);
  };
  for (int i = 0; i < n; ++i) run(i, sequential);
  std::vector<std::thread> threads;
  for (int i = 0; i < n; ++i) threads.emplace_back(run, i, std::ref(parallel));
  for (auto& t : threads) t.join();
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ(sequential[i].estimates[k], parallel[i].estimates[k]);  // bit for bit
      EXPECT_EQ(sequential[i].standard_errors[k], parallel[i].standard_errors[k]);
    }
}

TEST(NistStrd, EveryLinearSolverReachesTheCertifiedValues) {
  const auto lm = TrustRegionMethod::levenberg_marquardt;
  for (const auto& [solver, name] : {std::pair{LinearSolver::cholesky, "cholesky"},
                                    std::pair{LinearSolver::mcholesky, "mcholesky"}, std::pair{LinearSolver::svd, "svd"}}) {
    const std::string tag = std::string(" ") + name;
    for (const auto& [file, model] : {std::pair{"misra1a.txt", misra1a_model(true)}, std::pair{"mgh09.txt", mgh09_model()},
                                      std::pair{"eckerle4.txt", eckerle4_model()}, std::pair{"thurber.txt", thurber_model()}}) {
      const auto p = read_nist(file);
      check_nist(file, model, p.start1, file + std::string(" start 1") + tag, lm, solver);
      check_nist(file, model, p.start2, file + std::string(" start 2") + tag, lm, solver);
    }
  }
}

namespace {
// decay_model with its analytic gradient, and the same as one batch that counts its calls.
FitModel decay_model_with_gradient() {
  FitModel m = decay_model();
  m.gradient = [](std::span<const double> b, double x, std::span<double> g) {
    const double e = std::exp(-x / b[1]);
    g[0] = e;
    g[1] = b[0] * e * x / (b[1] * b[1]);
    g[2] = 1.0;
  };
  return m;
}
FitModel decay_model_batched(int& calls) {
  FitModel m = decay_model_with_gradient();
  m.batch = [&calls, value = m.value, gradient = m.gradient](std::span<const double> b, std::span<const double> x,
                                                              std::span<double> values, std::span<double> jacobian) {
    ++calls;
    for (std::size_t i = 0; i < x.size(); ++i) {
      values[i] = value(b, x[i]);
      gradient(b, x[i], jacobian.subspan(3 * i, 3));
    }
  };
  return m;
}
}  // namespace

TEST(NonlinearFit, BatchedModelGivesThePointwiseFitBitForBitWithOneEvaluationPerTrial) {
  std::vector<double> x, y;
  synthetic_decay(20150101, x, y);
  std::vector<double> sigma(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) sigma[i] = decay_noise * (1.0 + 0.1 * static_cast<double>(i % 3));
  const std::vector<double> start{1.0, 1.0, 0.0};
  int calls = 0;
  for (const auto& s : {std::vector<double>{}, sigma}) {  // unweighted and weighted
    const FitSummary pointwise = fit_curve(decay_model_with_gradient(), x, y, s, start);
    calls = 0;
    const FitSummary batched = fit_curve(decay_model_batched(calls), x, y, s, start);
    ASSERT_TRUE(pointwise.ok()) << pointwise.message;
    ASSERT_EQ(batched.status, pointwise.status) << batched.message;
    EXPECT_EQ(batched.iterations, pointwise.iterations);
    EXPECT_EQ(batched.chi_square, pointwise.chi_square);
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ(batched.estimates[k], pointwise.estimates[k]) << k;
      EXPECT_EQ(batched.standard_errors[k], pointwise.standard_errors[k]) << k;
    }
    // The Jacobian comes from the residuals' evaluation at the same parameters: at most one
    // batch call per residual evaluation (fewer where GSL asks twice for the same point), and
    // none for the Jacobians.
    EXPECT_LE(calls, batched.function_evaluations);
    EXPECT_GT(batched.jacobian_evaluations, 1);
  }
}

TEST(NonlinearFit, BatchWithoutGradientGivesTheFiniteDifferenceFitBitForBit) {
  std::vector<double> x, y;
  synthetic_decay(20150101, x, y);
  const std::vector<double> start{1.0, 1.0, 0.0};
  int calls = 0;
  FitModel batched = decay_model_batched(calls);
  batched.gradient = nullptr;  // only the batch's values are used
  const FitSummary pointwise = fit_curve(decay_model(), x, y, {}, start);
  const FitSummary b = fit_curve(batched, x, y, {}, start);
  ASSERT_TRUE(pointwise.ok()) << pointwise.message;
  ASSERT_EQ(b.status, pointwise.status) << b.message;
  EXPECT_EQ(b.jacobian_evaluations, 0);  // finite differences
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(b.estimates[k], pointwise.estimates[k]) << k;
    EXPECT_EQ(b.standard_errors[k], pointwise.standard_errors[k]) << k;
  }
  EXPECT_GT(calls, 0);
}
