#include "analysis/nonlinear_fit.hpp"

#include <gsl/gsl_blas.h>
#include <gsl/gsl_cdf.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_multifit_nlinear.h>
#include <gsl/gsl_vector.h>

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <exception>
#include <fmt/core.h>
#include <limits>
#include <memory>
#include <mutex>
#include <stdexcept>

namespace saltation::analysis {
namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

// GSL's default handler aborts the process; a fit that fails must be a status instead.
// gsl_set_error_handler_off writes a global, so it happens exactly once.
void disable_gsl_abort() {
  static std::once_flag once;
  std::call_once(once, [] { gsl_set_error_handler_off(); });
}

struct Problem {
  const FitModel* model;
  std::span<const double> x, y;
  std::size_t p;
  std::vector<double> weight;  // 1/σ_i, computed once (empty: unweighted)
  std::string error;  // first exception thrown by the model (C frames must not unwind)
  // With model->batch: the values and Jacobian at `cached_at` (the last residual evaluation).
  std::vector<double> cached_at, values, jacobian;
};

// Fills the batch cache at `b` unless it already holds it.
void evaluate_batch(Problem& pr, std::span<const double> b) {
  if (!pr.cached_at.empty() && std::equal(b.begin(), b.end(), pr.cached_at.begin())) return;
  pr.cached_at.clear();  // invalid while the model runs (it may throw)
  pr.values.resize(pr.x.size());
  pr.jacobian.resize(pr.x.size() * pr.p);
  pr.model->batch(b, pr.x, pr.values, pr.jacobian);
  pr.cached_at.assign(b.begin(), b.end());
}

double inverse_sigma(const Problem& pr, std::size_t i) {
  return pr.weight.empty() ? 1.0 : pr.weight[i];
}

// Weighted residual r_i = (f(x_i) − y_i)/σ_i. The weights are applied here, not through
// gsl_multifit_nlinear_winit, so that f, J and the covariance all see the same scaling.
int residual_callback(const gsl_vector* params, void* data, gsl_vector* f) {
  auto& pr = *static_cast<Problem*>(data);
  const std::span<const double> b(params->data, pr.p);
  // Written through the data pointer: gsl_vector_set is an out-of-line call with a range
  // check per element (a tenth of the analysis' time, measured), for the same values.
  double* out = f->data;
  const std::size_t stride = f->stride;
  try {
    if (pr.model->batch) {
      evaluate_batch(pr, b);
      for (std::size_t i = 0; i < pr.x.size(); ++i) out[i * stride] = (pr.values[i] - pr.y[i]) * inverse_sigma(pr, i);
      return GSL_SUCCESS;
    }
    for (std::size_t i = 0; i < pr.x.size(); ++i)
      out[i * stride] = (pr.model->value(b, pr.x[i]) - pr.y[i]) * inverse_sigma(pr, i);
  } catch (const std::exception& e) {
    if (pr.error.empty()) pr.error = e.what();
    return GSL_EBADFUNC;
  }
  return GSL_SUCCESS;
}

int jacobian_callback(const gsl_vector* params, void* data, gsl_matrix* jac) {
  auto& pr = *static_cast<Problem*>(data);
  const std::span<const double> b(params->data, pr.p);
  std::vector<double> grad(pr.p);
  double* out = jac->data;  // row i at i * tda, as in residual_callback
  const std::size_t tda = jac->tda;
  try {
    if (pr.model->batch) {
      evaluate_batch(pr, b);
      for (std::size_t i = 0; i < pr.x.size(); ++i) {
        const double w = inverse_sigma(pr, i);
        for (std::size_t k = 0; k < pr.p; ++k) out[i * tda + k] = pr.jacobian[i * pr.p + k] * w;
      }
      return GSL_SUCCESS;
    }
    for (std::size_t i = 0; i < pr.x.size(); ++i) {
      pr.model->gradient(b, pr.x[i], grad);
      const double w = inverse_sigma(pr, i);
      for (std::size_t k = 0; k < pr.p; ++k) out[i * tda + k] = grad[k] * w;
    }
  } catch (const std::exception& e) {
    if (pr.error.empty()) pr.error = e.what();
    return GSL_EBADFUNC;
  }
  return GSL_SUCCESS;
}

const gsl_multifit_nlinear_trs* trust_region(TrustRegionMethod m) {
  switch (m) {
    case TrustRegionMethod::levenberg_marquardt: return gsl_multifit_nlinear_trs_lm;
    case TrustRegionMethod::levenberg_marquardt_geodesic: return gsl_multifit_nlinear_trs_lmaccel;
    case TrustRegionMethod::dogleg: return gsl_multifit_nlinear_trs_dogleg;
    case TrustRegionMethod::double_dogleg: return gsl_multifit_nlinear_trs_ddogleg;
    case TrustRegionMethod::subspace_2d: return gsl_multifit_nlinear_trs_subspace2D;
  }
  return gsl_multifit_nlinear_trs_lm;
}

const gsl_multifit_nlinear_solver* linear_solver(LinearSolver s) {
  switch (s) {
    case LinearSolver::qr: return gsl_multifit_nlinear_solver_qr;
    case LinearSolver::cholesky: return gsl_multifit_nlinear_solver_cholesky;
    case LinearSolver::mcholesky: return gsl_multifit_nlinear_solver_mcholesky;
    case LinearSolver::svd: return gsl_multifit_nlinear_solver_svd;
  }
  return gsl_multifit_nlinear_solver_qr;
}

struct WorkspaceDeleter {
  void operator()(gsl_multifit_nlinear_workspace* w) const { gsl_multifit_nlinear_free(w); }
};

std::string check_input(const FitModel& model, std::span<const double> x,
                        std::span<const double> y, std::span<const double> sigma,
                        std::span<const double> initial) {
  if (!model.value) return "model.value is empty";
  if (initial.empty()) return "initial has no parameters (need at least 1)";
  if (x.size() != y.size())
    return fmt::format("x has {} points but y has {} (must match)", x.size(), y.size());
  if (!sigma.empty() && sigma.size() != y.size())
    return fmt::format("sigma has {} entries but y has {} (must match, or be empty)",
                       sigma.size(), y.size());
  if (x.size() <= initial.size())
    return fmt::format("{} points for {} parameters (need more points than parameters)",
                       x.size(), initial.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!std::isfinite(x[i]) || !std::isfinite(y[i]))
      return fmt::format("point {} is not finite (x = {}, y = {})", i, x[i], y[i]);
    if (!sigma.empty() && !(sigma[i] > 0.0 && std::isfinite(sigma[i])))
      return fmt::format("sigma[{}] = {} (must be finite and > 0)", i, sigma[i]);
  }
  for (std::size_t k = 0; k < initial.size(); ++k)
    if (!std::isfinite(initial[k])) return fmt::format("initial[{}] = {} (must be finite)", k, initial[k]);
  return {};
}

bool all_finite(const gsl_matrix* m) {
  for (std::size_t i = 0; i < m->size1; ++i)
    for (std::size_t k = 0; k < m->size2; ++k)
      if (!std::isfinite(gsl_matrix_get(m, i, k))) return false;
  return true;
}

bool same_position(const gsl_vector* a, std::span<const double> b) {
  for (std::size_t k = 0; k < b.size(); ++k)
    if (gsl_vector_get(a, k) != b[k]) return false;
  return true;
}

enum class DriverEnd { gsl_status, stuck_non_finite };

// gsl_multifit_nlinear_driver's loop (iterate, then test; no progress on the first
// iteration ends it; otherwise until a test passes or max_iterations), with one addition:
// it stops once the position is stuck on a non-finite Jacobian. Every trial step from
// there is NaN (it solves with J) and is rejected, so the position can never change again
// and GSL's driver would burn the remaining iterations at ~16 residual evaluations each
// (measured: 90 % of the bootstrap time of the reduced reproduction). The estimates are
// the same either way; only the iteration count and the status (non_finite instead of
// max_iterations) differ.
DriverEnd drive(std::size_t max_iterations, const FitOptions& o, int& status, int& info,
                gsl_multifit_nlinear_workspace* w) {
  std::vector<double> before(gsl_multifit_nlinear_position(w)->size);
  for (std::size_t iter = 0; iter < max_iterations;) {
    const gsl_vector* x = gsl_multifit_nlinear_position(w);
    for (std::size_t k = 0; k < before.size(); ++k) before[k] = gsl_vector_get(x, k);
    status = gsl_multifit_nlinear_iterate(w);
    if (status == GSL_ENOPROG && iter == 0) {
      info = status;
      status = GSL_EMAXITER;  // as GSL's driver: no step found at all
      return DriverEnd::gsl_status;
    }
    ++iter;
    status = gsl_multifit_nlinear_test(o.step_tolerance, o.gradient_tolerance, o.function_tolerance, &info, w);
    if (status == GSL_ETOLF || status == GSL_ETOLX || status == GSL_ETOLG) {
      info = status;  // converged to machine precision (tolerance below it)
      status = GSL_SUCCESS;
    }
    if (status != GSL_CONTINUE) return DriverEnd::gsl_status;
    if (same_position(gsl_multifit_nlinear_position(w), before) && !all_finite(gsl_multifit_nlinear_jac(w)))
      return DriverEnd::stuck_non_finite;
  }
  status = GSL_EMAXITER;
  return DriverEnd::gsl_status;
}

}  // namespace

const char* to_string(FitStatus status) {
  switch (status) {
    case FitStatus::converged: return "converged";
    case FitStatus::max_iterations: return "max_iterations";
    case FitStatus::no_progress: return "no_progress";
    case FitStatus::singular_jacobian: return "singular_jacobian";
    case FitStatus::non_finite: return "non_finite";
    case FitStatus::model_error: return "model_error";
    case FitStatus::invalid_input: return "invalid_input";
  }
  return "unknown";
}

std::vector<std::string> FitOptions::validate() const {
  std::vector<std::string> problems;
  if (max_iterations < 1)
    problems.push_back(fmt::format("max_iterations = {} (must be >= 1)", max_iterations));
  if (!(step_tolerance > 0.0 && step_tolerance < 1.0))
    problems.push_back(fmt::format("step_tolerance = {} (must be in (0, 1))", step_tolerance));
  if (!(gradient_tolerance > 0.0 && gradient_tolerance < 1.0))
    problems.push_back(fmt::format("gradient_tolerance = {} (must be in (0, 1))", gradient_tolerance));
  if (!(function_tolerance >= 0.0 && function_tolerance < 1.0))
    problems.push_back(fmt::format("function_tolerance = {} (must be in [0, 1))", function_tolerance));
  if (!(confidence_level > 0.0 && confidence_level < 1.0))
    problems.push_back(fmt::format("confidence_level = {} (must be in (0, 1))", confidence_level));
  if (!(singular_tolerance > 0.0 && singular_tolerance < 1.0))
    problems.push_back(fmt::format("singular_tolerance = {} (must be in (0, 1))", singular_tolerance));
  return problems;
}

Estimate parameter_estimate(const FitSummary& fit, std::size_t k) {
  if (k >= fit.estimates.size()) return {nan, nan, nan, nan};
  const bool has_errors = k < fit.standard_errors.size();
  return {fit.estimates[k], has_errors ? fit.standard_errors[k] : nan,
          has_errors ? fit.lower[k] : nan, has_errors ? fit.upper[k] : nan};
}

double student_t_quantile(double level, int dof) {
  if (dof < 1 || !(level > 0.0 && level < 1.0)) return nan;
  return gsl_cdf_tdist_Pinv(0.5 + 0.5 * level, static_cast<double>(dof));
}

FitSummary fit_curve(const FitModel& model, std::span<const double> x, std::span<const double> y,
                     std::span<const double> sigma, std::span<const double> initial,
                     const FitOptions& options) {
  if (const auto problems = options.validate(); !problems.empty()) {
    std::string all = "invalid FitOptions:";
    for (const auto& p : problems) all += " " + p + ";";
    throw std::invalid_argument(all);
  }
  disable_gsl_abort();

  FitSummary s;
  s.confidence_level = options.confidence_level;
  s.estimates.assign(initial.begin(), initial.end());
  s.points = static_cast<int>(x.size());
  s.dof = static_cast<int>(x.size()) - static_cast<int>(initial.size());
  if (auto msg = check_input(model, x, y, sigma, initial); !msg.empty()) {
    s.status = FitStatus::invalid_input;
    s.message = std::move(msg);
    return s;
  }

  const std::size_t n = x.size(), p = initial.size();
  Problem pr{&model, x, y, p, {}, {}, {}, {}, {}};
  pr.weight.resize(sigma.size());
  for (std::size_t i = 0; i < sigma.size(); ++i) pr.weight[i] = 1.0 / sigma[i];
  gsl_multifit_nlinear_fdf fdf{};
  fdf.f = residual_callback;
  fdf.df = model.gradient ? jacobian_callback : nullptr;
  fdf.fvv = nullptr;
  fdf.n = n;
  fdf.p = p;
  fdf.params = &pr;

  gsl_multifit_nlinear_parameters params = gsl_multifit_nlinear_default_parameters();
  params.trs = trust_region(options.method);
  params.solver = linear_solver(options.solver);
  params.fdtype = GSL_MULTIFIT_NLINEAR_CTRDIFF;
  std::unique_ptr<gsl_multifit_nlinear_workspace, WorkspaceDeleter> w(
      gsl_multifit_nlinear_alloc(gsl_multifit_nlinear_trust, &params, n, p));
  if (!w) {
    s.status = FitStatus::invalid_input;
    s.message = "GSL could not allocate the workspace";
    return s;
  }
  gsl_vector_const_view x0 = gsl_vector_const_view_array(initial.data(), p);
  int status = gsl_multifit_nlinear_init(&x0.vector, &fdf, w.get());
  int info = 0;
  // A zero residual at the start is already the solution; GSL's trust region would reject
  // every (zero) step as non-decreasing and run to max_iterations.
  const bool exact_start =
      status == GSL_SUCCESS && gsl_blas_dnrm2(gsl_multifit_nlinear_residual(w.get())) == 0.0;
  if (exact_start) info = 1;
  DriverEnd end = DriverEnd::gsl_status;
  if (status == GSL_SUCCESS && !exact_start)
    end = drive(static_cast<std::size_t>(options.max_iterations), options, status, info, w.get());
  s.iterations = static_cast<int>(gsl_multifit_nlinear_niter(w.get()));
  s.function_evaluations = static_cast<int>(fdf.nevalf);
  s.jacobian_evaluations = static_cast<int>(fdf.nevaldf);
  const gsl_vector* b = gsl_multifit_nlinear_position(w.get());
  for (std::size_t k = 0; k < p; ++k) s.estimates[k] = gsl_vector_get(b, k);

  if (!pr.error.empty()) {
    s.status = FitStatus::model_error;
    s.message = "the model threw: " + pr.error;
    return s;
  }
  if (end == DriverEnd::stuck_non_finite) {
    s.status = FitStatus::non_finite;
    s.message = fmt::format("the Jacobian is not finite at the parameters reached after {} iterations: "
                            "no further step is possible", s.iterations);
  } else if (status == GSL_EMAXITER) {
    s.status = FitStatus::max_iterations;
    s.message = fmt::format("no convergence within max_iterations = {}", options.max_iterations);
  } else if (status == GSL_ENOPROG) {
    s.status = FitStatus::no_progress;
    s.message = "the trust region found no step that decreases the residual";
  } else if (status != GSL_SUCCESS) {
    s.status = FitStatus::non_finite;
    s.message = fmt::format("GSL: {}", gsl_strerror(status));
  } else {
    s.status = FitStatus::converged;
    s.message = info == 1 ? "converged: small step" : "converged: small gradient";
  }

  // Residuals and χ² at the final point, recomputed from the model, unweighted and weighted.
  s.residuals.resize(n);
  const std::span<const double> best(s.estimates);
  double chi2 = 0.0, rss = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double r = y[i] - model.value(best, x[i]);
    s.residuals[i] = r;
    rss += r * r;
    const double rw = r * inverse_sigma(pr, i);
    chi2 += rw * rw;
  }
  s.chi_square = chi2;
  s.residual_sum_of_squares = rss;
  s.residual_std = std::sqrt(chi2 / s.dof);
  s.t_quantile = student_t_quantile(options.confidence_level, s.dof);
  // A residual at the rounding level of the data is a solution even when GSL's trust region
  // stalled on it (every step of a zero-residual problem looks non-decreasing).
  double data_norm2 = 0.0;
  for (std::size_t i = 0; i < n; ++i) data_norm2 += std::pow(y[i] * inverse_sigma(pr, i), 2);
  constexpr double rounding_level = 1e-24;  // (1e-12 relative)²
  if ((s.status == FitStatus::max_iterations || s.status == FitStatus::no_progress) &&
      chi2 <= rounding_level * data_norm2) {
    s.status = FitStatus::converged;
    s.message = "converged: residual at rounding level";
  }
  if (!std::isfinite(chi2)) {
    s.status = FitStatus::non_finite;
    s.message = "the model is not finite at the final parameters";
  }

  // Covariance from the weighted Jacobian at the solution, by SVD so that a rank-deficient
  // problem is detected rather than inverted: C = V Σ⁻² Vᵀ (× s² when scaled).
  s.covariance = Eigen::MatrixXd::Constant(static_cast<Eigen::Index>(p), static_cast<Eigen::Index>(p), nan);
  s.standard_errors.assign(p, nan);
  s.lower.assign(p, nan);
  s.upper.assign(p, nan);
  const gsl_matrix* jac = gsl_multifit_nlinear_jac(w.get());
  Eigen::MatrixXd J(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(p));
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t k = 0; k < p; ++k)
      J(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(k)) = gsl_matrix_get(jac, i, k);
  if (!J.allFinite()) {
    if (s.status == FitStatus::converged) {
      s.status = FitStatus::non_finite;
      s.message = "the Jacobian is not finite at the final parameters";
    }
    return s;
  }
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(J, Eigen::ComputeThinV);
  const auto& sv = svd.singularValues();
  if (!(sv(sv.size() - 1) > options.singular_tolerance * sv(0))) {
    if (s.status == FitStatus::converged) {
      s.status = FitStatus::singular_jacobian;
      s.message = fmt::format("JᵀWJ is singular (singular values {} .. {}): parameters not identifiable",
                              sv(0), sv(sv.size() - 1));
    }
    return s;
  }
  const Eigen::MatrixXd V = svd.matrixV();
  const Eigen::VectorXd inv2 = sv.array().square().inverse();
  s.covariance = V * inv2.asDiagonal() * V.transpose();
  if (options.covariance == CovarianceScaling::residual_variance)
    s.covariance *= chi2 / s.dof;
  for (std::size_t k = 0; k < p; ++k) {
    const auto kk = static_cast<Eigen::Index>(k);
    s.standard_errors[k] = std::sqrt(s.covariance(kk, kk));
    s.lower[k] = s.estimates[k] - s.t_quantile * s.standard_errors[k];
    s.upper[k] = s.estimates[k] + s.t_quantile * s.standard_errors[k];
  }
  return s;
}

}  // namespace saltation::analysis
