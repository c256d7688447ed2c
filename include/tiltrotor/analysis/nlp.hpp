// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Dense small-problem nonlinear programming (NLP) with Ipopt 3.11 (interior point, filter line
/// search; Debian's coinor-libipopt-dev, linear solver MUMPS):
///
///     minimise f(x)  subject to  g_L ≤ g(x) ≤ g_U  and  x_L ≤ x ≤ x_U,   x ∈ ℝⁿ, g(x) ∈ ℝᵐ,
///
/// an equality where g_L = g_U. The caller supplies f, ∇f, g and the dense m×n Jacobian of g (e.g.
/// from exact AutoDiff), optionally the Hessian of the Lagrangian; without it Ipopt uses its
/// limited-memory quasi-Newton (L-BFGS) approximation. Made for the min-power and corridor trims
/// (VTOL_SPEC §5–§6: 9 variables, 6–8 equalities), whose many neighbouring solves warm-start from
/// each other. Ipopt is a private dependency: this header does not include it.
///
/// Multiplier convention (Ipopt's): the Lagrangian is L = f + λᵀg − z_Lᵀ(x − x_L) + z_Uᵀ(x − x_U)
/// with z_L, z_U ≥ 0, so at a solution ∇f + Jᵀλ − z_L + z_U = 0; λ_i > 0 where g_i is held at its
/// upper bound, λ_i < 0 at its lower bound (either sign for an equality).
///
/// Threads: an NlpSolver (and the NlpProblem it is solving) must be used by one thread at a time;
/// distinct NlpSolver objects may be used from different threads. They do not solve concurrently,
/// though: MUMPS 5.5, the only linear solver of Debian's Ipopt build, is not thread-safe even with
/// one instance per solver (concurrent solves crashed in MUMPS; Ipopt ≥ 3.14 serialises MUMPS for
/// that reason), so every Ipopt solve in the process holds one process-wide lock, the problem's
/// functions included. Parallel speed-up needs processes (MPI ranks, shards). A problem function
/// may itself solve an NLP on the same thread (the lock is recursive).
///
/// Overheads: a program that links this library gets, for every Ipopt solve in it, Ipopt's CPU
/// clock replaced by a monotonic clock (no getrusage system call per timed phase; its system-time
/// clock reads 0) and, with MUMPS 5.5, MUMPS's per-call save-size estimate skipped; together they
/// were 55 % of the conversion corridor's time (src/analysis/nlp.cpp, docs/PERFORMANCE.md). Ipopt's
/// timing statistics are then meaningless, and `max_cpu_time` limits elapsed time.
#include <map>
#include <memory>
#include <string>
#include <variant>

#include <Eigen/Core>

namespace tiltrotor {

/// The problem's functions. Derive from it; the solver calls the methods with the current iterate x
/// (size NumVariables()) and writes into caller-owned outputs of the right size. Ipopt usually asks
/// for several quantities at the same x (f and g at a trial point, then ∇f and J once it is
/// accepted): a problem whose functions share work (one AutoDiff pass of the model gives g and J)
/// can cache on x. An abstract class rather than a set of std::function: the functions of one
/// problem share that cache and its parameters (airspeed, tilt), and the sizes and the optional
/// Hessian belong to the same object. Methods may throw: the solve stops and the exception reaches
/// the caller of NlpSolver::Solve (the solver stays usable). They must not return non-finite
/// values where the problem is meant to be defined (Ipopt then cuts the step back, or reports
/// NlpStatus::kEvaluationError at the starting point).
class NlpProblem {
 public:
  virtual ~NlpProblem() = default;

  /// n ≥ 1.
  virtual int NumVariables() const = 0;
  /// m ≥ 0.
  virtual int NumConstraints() const = 0;

  /// f(x).
  virtual double Objective(const Eigen::Ref<const Eigen::VectorXd>& x) = 0;
  /// ∇f(x) (n).
  virtual void Gradient(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> grad) = 0;
  /// g(x) (m). Not called when m = 0.
  virtual void Constraints(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> g) = 0;
  /// J(x) = ∂g/∂x (m×n, dense; every entry must be written). Not called when m = 0.
  virtual void Jacobian(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::MatrixXd> jac) = 0;

  /// Whether Hessian() is implemented. Default false: the solver then uses L-BFGS.
  virtual bool HasHessian() const { return false; }
  /// Hessian of the Lagrangian H = σ ∇²f(x) + Σᵢ λᵢ ∇²gᵢ(x) (n×n). Only the lower triangle is read;
  /// `hess` is zero on entry. Called only if HasHessian() and the solver's Hessian mode allows it.
  /// The default throws std::logic_error.
  virtual void Hessian(const Eigen::Ref<const Eigen::VectorXd>& x, double sigma,
                       const Eigen::Ref<const Eigen::VectorXd>& lambda, Eigen::Ref<Eigen::MatrixXd> hess);
};

/// Bounds of the variables (n each) and of the constraints (m each). A missing bound is ±infinity
/// (so is any |bound| ≥ 1e19, Ipopt's threshold); lower ≤ upper, and lower = upper gives an equality
/// (a fixed variable for x: Ipopt then takes it out of the problem).
struct NlpBounds {
  Eigen::VectorXd x_lower, x_upper;
  Eigen::VectorXd g_lower, g_upper;

  /// Unbounded variables and constraints: all bounds ±infinity.
  static NlpBounds Unbounded(int n, int m);
};

/// Lagrange multipliers (convention in the file comment). As returned in NlpResult, and as given to
/// NlpSolver::Solve for a warm start.
struct NlpMultipliers {
  Eigen::VectorXd lambda;   ///< constraints g (m)
  Eigen::VectorXd z_lower;  ///< lower bounds of x (n), ≥ 0; 0 where there is no lower bound
  Eigen::VectorXd z_upper;  ///< upper bounds of x (n), ≥ 0; 0 where there is no upper bound
};

/// How the second derivatives are obtained.
enum class NlpHessian {
  /// Exact if the problem has a Hessian (NlpProblem::HasHessian()), else limited-memory.
  kAuto,
  /// NlpProblem::Hessian (a problem without one is a std::invalid_argument).
  kExact,
  /// Ipopt's limited-memory BFGS approximation of the Lagrangian's Hessian (never calls Hessian()).
  kLimitedMemory,
};
/// "auto", "exact", "limited-memory".
const char* ToString(NlpHessian h);

/// Ipopt's barrier-parameter (μ) update.
enum class NlpBarrier {
  /// Fiacco–McCormick: μ decreases once the barrier problem is solved to a tolerance (Ipopt default).
  kMonotone,
  /// Mehrotra-type adaptive μ (Ipopt `mu_strategy adaptive`, quality-function oracle).
  kAdaptive,
};
/// "monotone", "adaptive".
const char* ToString(NlpBarrier b);

/// What a warm start (NlpSolver::Solve with multipliers) does: Ipopt's `warm_start_init_point yes`
/// with these push-away-from-the-bounds distances and the initial barrier parameter. Small values
/// keep the iterate where the previous solution left it (on the corridor-like benchmark 1e-9 took
/// 5 % fewer iterations than 1e-6 and 20 % fewer than 1e-4, with no failure); from a poor start a
/// tiny μ₀ can slow Ipopt down, and then a cold start (or μ₀ ≈ 1e-4) is the better choice.
struct NlpWarmStartOptions {
  /// Minimal relative and absolute distance of x and of the slacks to their bounds
  /// (`warm_start_bound_push`, `_bound_frac`, `_slack_bound_push`, `_slack_bound_frac`), in (0, 0.5).
  double bound_push = 1e-9;
  /// Minimal bound multiplier (`warm_start_mult_bound_push`), > 0.
  double mult_bound_push = 1e-9;
  /// Initial barrier parameter μ₀ of a warm-started solve (`mu_init`), > 0.
  double mu_init = 1e-9;
};

/// Solver settings. Every field has Ipopt's meaning; the names of Ipopt's options in backquotes.
/// Besides these, the solver sets (measured or needed, see src/analysis/nlp.cpp): `sb yes` (no
/// banner), `bound_relax_factor 0` (x stays inside its bounds, so g meets the constraint tolerance
/// at the returned x), `acceptable_constr_viol_tol` = constraint_tolerance, `mumps_mem_percent 10`
/// and `min_refinement_steps 0` (speed); ipopt_options can override each.
struct NlpOptions {
  /// `tol`: stop when Ipopt's scaled KKT error (max of the scaled dual infeasibility, constraint
  /// violation and complementarity) is below it, and the three absolute tolerances below hold. > 0.
  double tolerance = 1e-8;
  /// `constr_viol_tol`: largest violation of g_L ≤ g ≤ g_U (and of the bounds of x) accepted at
  /// the solution, in g's units (unscaled). > 0. (VTOL_SPEC §5 asks residual ≤ 1e-9.)
  double constraint_tolerance = 1e-9;
  /// `dual_inf_tol`: largest ‖∇f + Jᵀλ − z_L + z_U‖∞ accepted (unscaled). > 0.
  double dual_tolerance = 1e-6;
  /// `compl_inf_tol`: largest complementarity violation accepted (unscaled). > 0.
  double complementarity_tolerance = 1e-6;
  /// `max_iter`: Ipopt iterations per solve. ≥ 0 (0 only evaluates the starting point).
  int max_iterations = 200;
  /// Exact or limited-memory second derivatives.
  NlpHessian hessian = NlpHessian::kAuto;
  /// `mu_strategy`.
  NlpBarrier barrier = NlpBarrier::kMonotone;
  /// `mu_init`: initial barrier parameter of a cold start. > 0.
  double mu_init = 0.1;
  /// `nlp_scaling_method gradient-based` (true, Ipopt's default: f and each gᵢ scaled so that their
  /// gradients at x0 are ≤ 100) or `none`. Scaling is decided at each solve's x0.
  bool scaling = true;
  /// Warm starts (NlpSolver::Solve with multipliers).
  NlpWarmStartOptions warm_start;
  /// Reuse Ipopt's algorithm objects from the previous solve when the new problem has the same
  /// structure (same n, m, Hessian mode, pattern of finite and equal bounds and fixed-variable
  /// values: `ReOptimizeTNLP`) instead of rebuilding them. The results are bit-identical (tested);
  /// the saving is small (bench/bench_nlp.cpp: BM_NlpTrimWarm reuse 0 vs 1).
  bool reuse_structure = true;
  /// 0 (default): silent. 1–12: Ipopt's `print_level`, written to stderr (never to stdout).
  int print_level = 0;
  /// Expert: further Ipopt options by name (a string, a number or an integer, as Ipopt registers
  /// the option), applied after the fields above (they win over them). An unknown name or a bad value makes the
  /// NlpSolver constructor throw std::invalid_argument. E.g. {"linear_solver", "mumps"}.
  std::map<std::string, std::variant<std::string, double, int>> ipopt_options;

  /// Throws std::invalid_argument naming the field, the value and the constraint.
  void Validate() const;
};

/// How a solve ended.
enum class NlpStatus {
  kConverged,            ///< all tolerances met: a local solution (KKT point)
  kConvergedAcceptable,  ///< Ipopt's looser "acceptable" tolerances met for several iterations
  kInfeasible,           ///< Ipopt converged to a stationary point of the constraint violation: locally infeasible
  kMaxIterations,        ///< NlpOptions::max_iterations reached
  kStepTooSmall,         ///< the search direction became too small to make progress
  kDiverging,            ///< the iterates diverged (|x| beyond Ipopt's `diverging_iterates_tol`)
  kRestorationFailed,    ///< the feasibility restoration phase failed
  kTooFewDegreesOfFreedom,  ///< more equality constraints (and fixed variables) than variables
  kEvaluationError,      ///< a non-finite f, g or derivative (at the starting point, or where no step cut helped)
  kNumericalError,       ///< Ipopt could not compute a step (singular KKT system, even when regularised)
  kFailed,               ///< any other Ipopt failure (internal error, memory, time limit); see the message
};
/// "converged", "converged_acceptable", "infeasible", "max_iterations", "step_too_small",
/// "diverging", "restoration_failed", "too_few_degrees_of_freedom", "evaluation_error",
/// "numerical_error", "failed".
const char* ToString(NlpStatus s);

/// Number of calls of each problem function during one solve.
struct NlpEvaluations {
  int objective = 0, gradient = 0, constraints = 0, jacobian = 0, hessian = 0;
};

/// The outcome of one solve. x, f, g and the multipliers are Ipopt's final iterate whatever the
/// status (the best it had: look at the status before trusting them).
struct NlpResult {
  NlpStatus status = NlpStatus::kFailed;
  /// Human-readable: the status, iterations, final constraint violation and, when not converged,
  /// which constraint or bound is violated most.
  std::string message;
  Eigen::VectorXd x;                ///< final iterate (n), inside [x_L, x_U]
  double f = 0;                     ///< f(x)
  Eigen::VectorXd g;                ///< g(x) (m)
  NlpMultipliers multipliers;       ///< at x (convention in the file comment)
  int iterations = 0;               ///< Ipopt iterations (restoration phase included)
  /// max over i of the violation of g_L ≤ g(x) ≤ g_U (in g's units; 0 when satisfied).
  double constraint_violation = 0;
  NlpEvaluations evaluations;       ///< calls of the problem's functions
  double solve_time_s = 0;          ///< wall-clock time of the solve [s]
  bool warm_started = false;        ///< started from given multipliers
  /// status is kConverged or kConvergedAcceptable.
  bool converged() const { return status == NlpStatus::kConverged || status == NlpStatus::kConvergedAcceptable; }
};

/// An Ipopt solver. Construction validates the options and sets up one Ipopt application, which
/// every Solve reuses (creating an application registers Ipopt's ~300 options: see
/// bench/bench_nlp.cpp for the cost). Not copyable; movable. One thread at a time (file comment).
class NlpSolver {
 public:
  /// Throws std::invalid_argument for invalid options (NlpOptions::Validate, or an ipopt_options
  /// entry Ipopt rejects: the name and value are in the message).
  explicit NlpSolver(const NlpOptions& options = {});
  ~NlpSolver();
  NlpSolver(NlpSolver&&) noexcept;
  NlpSolver& operator=(NlpSolver&&) noexcept;
  NlpSolver(const NlpSolver&) = delete;
  NlpSolver& operator=(const NlpSolver&) = delete;

  /// Cold start from x0 (n, finite; Ipopt moves it strictly inside the bounds first). Throws
  /// std::invalid_argument naming the field for a bad size, a non-finite x0, NaN or crossed bounds
  /// (lower > upper, lower = +inf or upper = −inf), m < 0 or n < 1; whatever the problem's
  /// functions throw. Never throws for a solve that fails: that is the result's status.
  NlpResult Solve(NlpProblem& problem, const NlpBounds& bounds, const Eigen::VectorXd& x0);
  /// Warm start from x0 and multipliers (e.g. a neighbouring solution's x and multipliers), with
  /// NlpOptions::warm_start. Also throws for multipliers of the wrong size, non-finite or negative
  /// bound multipliers.
  NlpResult Solve(NlpProblem& problem, const NlpBounds& bounds, const Eigen::VectorXd& x0,
                  const NlpMultipliers& warm_start);

  const NlpOptions& options() const;
  /// Change NlpOptions::max_iterations for the following solves (≥ 0; std::invalid_argument otherwise).
  void set_max_iterations(int max_iterations);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace tiltrotor
