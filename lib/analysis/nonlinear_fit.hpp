#pragma once
// Nonlinear least squares on GSL's trust-region solver (gsl_multifit_nlinear), with the
// statistics a fitted number needs to be reported: covariance, standard errors and
// t-quantile confidence intervals with n - p degrees of freedom (model.md §9).
//
// Shaped after ceres' TinySolver: FitOptions in, FitSummary out, and not converging is a
// FitStatus, never an exception or an abort. GSL's abort-on-error handler is switched off
// once per process (std::call_once), and every call owns its own GSL workspace, so fits
// may run concurrently from several threads (ensembles fit in parallel).
#include <Eigen/Core>
#include <functional>
#include <span>
#include <string>
#include <vector>

namespace saltation::analysis {

/// Model value f(params, x) at one abscissa.
using ModelFunction = std::function<double(std::span<const double> params, double x)>;
/// Model gradient ∂f/∂params at one abscissa, written into `gradient` (size = params).
using ModelGradient =
    std::function<void(std::span<const double> params, double x, std::span<double> gradient)>;

/// Values at every abscissa, and the Jacobian (row-major, points × params) into `jacobian`.
using ModelBatch = std::function<void(std::span<const double> params, std::span<const double> x,
                                      std::span<double> values, std::span<double> jacobian)>;

/// A model to fit. Without a gradient the Jacobian comes from central finite differences
/// (second order, so standard errors keep about ten digits; forward differences keep ~7).
struct FitModel {
  ModelFunction value;
  ModelGradient gradient;  ///< optional
  /// Optional: value and gradient at all points in one call, giving exactly their bits (without
  /// a gradient only its values are used, and the Jacobian comes from finite differences of
  /// them). The fit then evaluates the model once per point and trial parameters: GSL
  /// asks for the Jacobian at the point whose residuals it has just accepted, and a model
  /// whose value and gradient share a factor (an exponential) computed it twice (the
  /// bootstraps' fits spent a third of their time in exp and in per-point calls).
  ModelBatch batch;
};

/// GSL's trust-region subproblem methods (gsl_multifit_nlinear_trs_*).
enum class TrustRegionMethod {
  levenberg_marquardt,           ///< lm (default)
  levenberg_marquardt_geodesic,  ///< lmaccel: LM with geodesic acceleration
  dogleg,
  double_dogleg,
  subspace_2d,
};

/// GSL's linear solver for the trust-region step (gsl_multifit_nlinear_solver_*).
enum class LinearSolver {
  qr,          ///< QR with column pivoting of J (default: stable for ill-conditioned J)
  cholesky,    ///< Cholesky of JᵀJ: no factorisation of the n × p Jacobian; squares the condition number
  mcholesky,   ///< modified Cholesky of JᵀJ: as cholesky, and tolerates a near-singular JᵀJ
  svd,         ///< SVD of J: the most robust, the slowest
};

/// How the parameter covariance is scaled.
enum class CovarianceScaling {
  /// C = s² (JᵀWJ)⁻¹ with s² = χ²/(n − p): the errors are taken as relative weights and
  /// their overall size is estimated from the scatter (NIST StRD, the paper's fits).
  residual_variance,
  /// C = (JᵀWJ)⁻¹: the supplied σ are absolute one-standard-deviation errors.
  absolute_errors,
};

struct FitOptions {
  TrustRegionMethod method = TrustRegionMethod::levenberg_marquardt;
  LinearSolver solver = LinearSolver::qr;
  int max_iterations = 1000;   ///< [-] trust-region iterations
  /// [-] step tolerance: converged when |δp_i| ≤ xtol (|p_i| + xtol) for all i.
  double step_tolerance = 1e-12;
  /// [-] gradient tolerance (GSL's scaled gradient test).
  double gradient_tolerance = 1e-12;
  /// [-] relative change of the residual norm; 0 disables this test (it stops too early on
  /// flat valleys such as MGH09).
  double function_tolerance = 0.0;
  double confidence_level = 0.95;  ///< [-] of the reported intervals, in (0, 1)
  CovarianceScaling covariance = CovarianceScaling::residual_variance;
  /// [-] relative singular-value cut below which JᵀWJ counts as singular.
  double singular_tolerance = 1e-13;

  /// All problems with these options, each naming field, value and allowed range.
  [[nodiscard]] std::vector<std::string> validate() const;
};

enum class FitStatus {
  converged,           ///< a tolerance test was met
  max_iterations,      ///< iteration limit reached first
  no_progress,         ///< the trust region could not find a decreasing step
  singular_jacobian,   ///< converged, but JᵀWJ is singular: no covariance
  non_finite,          ///< the model returned NaN/Inf at the solution
  model_error,         ///< the model callable threw; its message is kept
  invalid_input,       ///< sizes, non-finite data, non-positive σ, too few points
};

[[nodiscard]] const char* to_string(FitStatus status);

struct FitSummary {
  FitStatus status = FitStatus::invalid_input;
  std::string message;  ///< human-readable reason for the status

  std::vector<double> estimates;        ///< fitted parameters [model units]
  std::vector<double> standard_errors;  ///< sqrt(diag C) [model units]
  std::vector<double> lower;            ///< estimate − t·SE [model units]
  std::vector<double> upper;            ///< estimate + t·SE [model units]
  Eigen::MatrixXd covariance;           ///< C [model units²]
  std::vector<double> residuals;        ///< y_i − f(x_i) (unweighted) [y units]

  double chi_square = 0.0;          ///< Σ ((y − f)/σ)² (= RSS when unweighted) [-] or [y²]
  double residual_sum_of_squares = 0.0;  ///< Σ (y − f)², unweighted [y units²]
  double residual_std = 0.0;        ///< sqrt(χ²/dof): NIST's residual standard deviation
  double t_quantile = 0.0;          ///< [-] two-sided, at confidence_level, dof
  double confidence_level = 0.95;   ///< [-]
  int points = 0;                   ///< [-] n
  int dof = 0;                      ///< [-] n − p
  int iterations = 0;               ///< [-]
  int function_evaluations = 0;     ///< [-]
  int jacobian_evaluations = 0;     ///< [-] (0 with finite differences)

  /// True when estimates, covariance and intervals are all usable.
  [[nodiscard]] bool ok() const { return status == FitStatus::converged; }
};

/// One fitted number with its standard error and confidence interval.
struct Estimate {
  double value = 0.0;           ///< [quantity's unit]
  double standard_error = 0.0;  ///< [quantity's unit]
  double lower = 0.0;           ///< interval's lower end [quantity's unit]
  double upper = 0.0;           ///< interval's upper end [quantity's unit]
};

/// Parameter k of a fit as an Estimate (NaN error and interval when there is no covariance).
[[nodiscard]] Estimate parameter_estimate(const FitSummary& fit, std::size_t k);

/// Fits y ≈ f(params, x) from `initial`. `sigma` holds per-point one-standard-deviation
/// errors (weighted fit, minimising Σ((y − f)/σ)²) or is empty (unweighted).
/// Never throws for numerical trouble; throws std::invalid_argument only for invalid
/// options (a programming error: see FitOptions::validate()).
[[nodiscard]] FitSummary fit_curve(const FitModel& model, std::span<const double> x,
                                   std::span<const double> y, std::span<const double> sigma,
                                   std::span<const double> initial, const FitOptions& options = {});

/// Two-sided Student-t quantile: P(|T| ≤ t) = level for dof degrees of freedom.
[[nodiscard]] double student_t_quantile(double level, int dof);

}  // namespace saltation::analysis
