// SPDX-License-Identifier: GPL-3.0-or-later
#include "tiltrotor/analysis/nlp.hpp"

#include <fmt/format.h>

#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>
#include <IpUtils.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <exception>
#include <limits>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <type_traits>
#include <utility>
#include <vector>

// ---- Ipopt's phase timers --------------------------------------------------------------------------
// Ipopt 3.11 times every phase of every iteration (its TimedTask, nested, several per iteration), each
// start and end reading the process CPU and system time with a getrusage(RUSAGE_SELF) system call
// each: a third of the default corridor's CPU time, in the system call and the kernel's sum
// over the threads (docs/PERFORMANCE.md). 3.11 cannot switch the timers off (`timing_statistics` is
// Ipopt ≥ 3.13). Those two clocks feed only Ipopt's timing statistics, which this adapter neither
// prints nor returns, and the `max_cpu_time` limit. libipopt calls them through its PLT, so these
// definitions, linked into the program with this file, replace its own for its calls too: a vDSO
// monotonic clock (no system call) for the "CPU" time and 0 for the system time. Consequence: a
// `max_cpu_time` given in NlpOptions::ipopt_options limits elapsed time instead of CPU time.
namespace Ipopt {
Number CpuTime() { return std::chrono::duration<Number>(std::chrono::steady_clock::now().time_since_epoch()).count(); }
Number SysTime() { return 0; }
}  // namespace Ipopt

// ---- MUMPS's save-size estimate --------------------------------------------------------------------
// MUMPS 5.5 ends every call (analysis, factorisation, solve) by computing the size a saved instance
// (JOB = 7) would have: DMUMPS_COMPUTE_MEMORY_SAVE walks the instance's 221 components through Fortran
// string SELECT CASEs, ≈ 35 µs per call, a quarter of the default corridor's CPU time once the timers
// above are gone (≈ 19 000 MUMPS calls; docs/PERFORMANCE.md). Its only outputs are those two sizes (in
// RINFO(7:8), RINFOG(17:18), KEEP8(55:58)), which JOB = 7 recomputes; Ipopt never saves an instance nor
// reads them. MUMPS calls this module procedure through its PLT, so this definition replaces it and
// reports 0 bytes. CMake enables it only for the MUMPS version it was checked against (5.5's
// dmumps_save_restore.F: the instance and two INTEGER(8) by reference), see src/CMakeLists.txt.
#if defined(TILTROTOR_MUMPS_SKIP_SAVE_SIZE)
extern "C" void __dmumps_save_restore_MOD_dmumps_compute_memory_save(void* /*id*/, std::int64_t* total_file_size,
                                                                     std::int64_t* total_struc_size) {
  *total_file_size = 0;
  *total_struc_size = 0;
}
#endif

namespace tiltrotor {
namespace {

using Ipopt::Index;
using Ipopt::Number;
using VectorMap = Eigen::Map<Eigen::VectorXd>;
using ConstVectorMap = Eigen::Map<const Eigen::VectorXd>;

/// Held around every Ipopt call that can reach MUMPS (a solve, and releasing an application, whose
/// MUMPS instance is terminated then). MUMPS 5.5 (the only linear solver of Debian's Ipopt 3.11) is
/// not thread-safe even with one instance per thread: concurrent solves aborted in this project's
/// thread test ("PB allocation in DMUMPS_LOAD_INIT", then MPI_ABORT or a segmentation fault), as
/// reported upstream (coin-or/Ipopt#733; Ipopt ≥ 3.14 serialises its MUMPS calls itself). It also
/// covers Ipopt 3.11's process-wide banner flag. Recursive: a problem function may itself solve an
/// NLP on the same thread.
std::recursive_mutex& IpoptMutex() {
  static std::recursive_mutex mutex;
  return mutex;
}

/// Ipopt treats a bound at or beyond ±1e19 as absent (`nlp_lower_bound_inf`, `nlp_upper_bound_inf`).
constexpr double kIpoptInfinity = 1e19;

bool IsLowerBound(double b) { return b > -kIpoptInfinity; }
bool IsUpperBound(double b) { return b < kIpoptInfinity; }

/// What Ipopt fixes when it first sees a problem (TNLPAdapter: variable and constraint spaces,
/// fixed variables, which bounds exist, equality or inequality; derivative structures). Two solves
/// with equal structures can share Ipopt's algorithm objects (ReOptimizeTNLP).
struct Structure {
  int n = 0, m = 0;
  bool exact_hessian = false;
  /// Per bound pair (x then g): bit 0 lower bound, bit 1 upper bound, bit 2 lower = upper.
  std::vector<unsigned char> pattern;
  /// The values of the fixed variables (x_L = x_U), which Ipopt stores with the structure.
  std::vector<double> fixed_values;
  bool operator==(const Structure&) const = default;
};

unsigned char BoundPattern(double lower, double upper) {
  return static_cast<unsigned char>((IsLowerBound(lower) ? 1 : 0) | (IsUpperBound(upper) ? 2 : 0) |
                                    (lower == upper ? 4 : 0));
}

Structure StructureOf(int n, int m, bool exact_hessian, const NlpBounds& b) {
  Structure s{n, m, exact_hessian, {}, {}};
  s.pattern.reserve(static_cast<std::size_t>(n + m));
  for (int i = 0; i < n; ++i) {
    s.pattern.push_back(BoundPattern(b.x_lower[i], b.x_upper[i]));
    if (b.x_lower[i] == b.x_upper[i]) s.fixed_values.push_back(b.x_lower[i]);
  }
  for (int i = 0; i < m; ++i) s.pattern.push_back(BoundPattern(b.g_lower[i], b.g_upper[i]));
  return s;
}

/// Ipopt's view of an NlpProblem: dense Jacobian (column-major triplets, so Ipopt's value array is
/// the m×n matrix itself) and dense lower-triangular Hessian. One adapter lives as long as its
/// solver (ReOptimizeTNLP needs the same TNLP object); Begin() points it at each solve's data.
/// Exceptions from the problem are caught here (they must not unwind through Ipopt), stop the
/// solve (intermediate_callback returns false) and are rethrown by NlpSolver::Solve.
class Adapter final : public Ipopt::TNLP {
 public:
  struct Final {
    bool set = false;
    Ipopt::SolverReturn status = Ipopt::UNASSIGNED;
    Eigen::VectorXd x, z_lower, z_upper, lambda;
    int iterations = 0;
  };

  void Begin(NlpProblem& problem, const NlpBounds& bounds, const Eigen::VectorXd& x0, const NlpMultipliers* warm,
             bool exact_hessian) {
    problem_ = &problem;
    bounds_ = &bounds;
    x0_ = &x0;
    warm_ = warm;
    exact_hessian_ = exact_hessian;
    n_ = problem.NumVariables();
    m_ = problem.NumConstraints();
    hess_.setZero(exact_hessian ? n_ : 0, exact_hessian ? n_ : 0);
    no_lambda_.setZero(m_);
    error_ = nullptr;
    evaluations_ = {};
    final_ = {};
    last_iteration_ = 0;
  }
  /// Drops the pointers to the caller's data.
  void End() {
    problem_ = nullptr;
    bounds_ = nullptr;
    x0_ = nullptr;
    warm_ = nullptr;
  }

  std::exception_ptr error() const { return error_; }
  const NlpEvaluations& evaluations() const { return evaluations_; }
  const Final& final() const { return final_; }
  int last_iteration() const { return last_iteration_; }

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag, IndexStyleEnum& index_style) override {
    n = n_;
    m = m_;
    nnz_jac_g = n_ * m_;
    nnz_h_lag = exact_hessian_ ? n_ * (n_ + 1) / 2 : 0;
    index_style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l, Number* g_u) override {
    const auto clip = [](double b) { return std::clamp(b, -2 * kIpoptInfinity, 2 * kIpoptInfinity); };
    for (Index i = 0; i < n; ++i) {
      x_l[i] = clip(bounds_->x_lower[i]);
      x_u[i] = clip(bounds_->x_upper[i]);
    }
    for (Index i = 0; i < m; ++i) {
      g_l[i] = clip(bounds_->g_lower[i]);
      g_u[i] = clip(bounds_->g_upper[i]);
    }
    return true;
  }

  bool get_starting_point(Index n, bool init_x, Number* x, bool init_z, Number* z_L, Number* z_U, Index m,
                          bool init_lambda, Number* lambda) override {
    if (init_x) VectorMap(x, n) = *x0_;
    if ((init_z || init_lambda) && warm_ == nullptr) return false;  // only asked for in a warm start
    if (init_z) {
      VectorMap(z_L, n) = warm_->z_lower;
      VectorMap(z_U, n) = warm_->z_upper;
    }
    if (init_lambda) VectorMap(lambda, m) = warm_->lambda;
    return true;
  }

  bool eval_f(Index n, const Number* x, bool /*new_x*/, Number& obj_value) override {
    return Guard([&] {
      ++evaluations_.objective;
      obj_value = problem_->Objective(ConstVectorMap(x, n));
    });
  }

  bool eval_grad_f(Index n, const Number* x, bool /*new_x*/, Number* grad_f) override {
    return Guard([&] {
      ++evaluations_.gradient;
      problem_->Gradient(ConstVectorMap(x, n), VectorMap(grad_f, n));
    });
  }

  bool eval_g(Index n, const Number* x, bool /*new_x*/, Index m, Number* g) override {
    if (m == 0) return true;
    return Guard([&] {
      ++evaluations_.constraints;
      problem_->Constraints(ConstVectorMap(x, n), VectorMap(g, m));
    });
  }

  bool eval_jac_g(Index n, const Number* x, bool /*new_x*/, Index m, Index /*nele_jac*/, Index* iRow, Index* jCol,
                  Number* values) override {
    if (values == nullptr) {  // structure: dense, column-major
      Index k = 0;
      for (Index j = 0; j < n; ++j)
        for (Index i = 0; i < m; ++i, ++k) {
          iRow[k] = i;
          jCol[k] = j;
        }
      return true;
    }
    if (m == 0) return true;
    return Guard([&] {
      ++evaluations_.jacobian;
      Eigen::Map<Eigen::MatrixXd> jac(values, m, n);
      problem_->Jacobian(ConstVectorMap(x, n), jac);
    });
  }

  bool eval_h(Index n, const Number* x, bool /*new_x*/, Number obj_factor, Index m, const Number* lambda,
              bool /*new_lambda*/, Index /*nele_hess*/, Index* iRow, Index* jCol, Number* values) override {
    if (values == nullptr) {  // structure: the lower triangle, column by column
      Index k = 0;
      for (Index j = 0; j < n; ++j)
        for (Index i = j; i < n; ++i, ++k) {
          iRow[k] = i;
          jCol[k] = j;
        }
      return true;
    }
    return Guard([&] {
      ++evaluations_.hessian;
      hess_.setZero();
      if (lambda != nullptr)
        problem_->Hessian(ConstVectorMap(x, n), obj_factor, ConstVectorMap(lambda, m), hess_);
      else
        problem_->Hessian(ConstVectorMap(x, n), obj_factor, no_lambda_, hess_);
      Index k = 0;
      for (Index j = 0; j < n; ++j)
        for (Index i = j; i < n; ++i) values[k++] = hess_(i, j);
    });
  }

  void finalize_solution(Ipopt::SolverReturn status, Index n, const Number* x, const Number* z_L, const Number* z_U,
                         Index m, const Number* /*g*/, const Number* lambda, Number /*obj_value*/,
                         const Ipopt::IpoptData* /*ip_data*/, Ipopt::IpoptCalculatedQuantities* /*ip_cq*/) override {
    final_.set = true;
    final_.status = status;
    final_.x = ConstVectorMap(x, n);
    final_.z_lower = z_L ? Eigen::VectorXd(ConstVectorMap(z_L, n)) : Eigen::VectorXd::Zero(n);
    final_.z_upper = z_U ? Eigen::VectorXd(ConstVectorMap(z_U, n)) : Eigen::VectorXd::Zero(n);
    final_.lambda = lambda ? Eigen::VectorXd(ConstVectorMap(lambda, m)) : Eigen::VectorXd::Zero(m);
  }

  bool intermediate_callback(Ipopt::AlgorithmMode /*mode*/, Index iter, Number /*obj_value*/, Number /*inf_pr*/,
                             Number /*inf_du*/, Number /*mu*/, Number /*d_norm*/, Number /*regularization_size*/,
                             Number /*alpha_du*/, Number /*alpha_pr*/, Index /*ls_trials*/,
                             const Ipopt::IpoptData* /*ip_data*/,
                             Ipopt::IpoptCalculatedQuantities* /*ip_cq*/) override {
    last_iteration_ = std::max(last_iteration_, static_cast<int>(iter));
    return error_ == nullptr;
  }

 private:
  /// Runs one evaluation; false (Ipopt: "cannot evaluate here") once a problem function has thrown.
  template <class F>
  bool Guard(F&& f) {
    if (error_) return false;
    try {
      f();
      return true;
    } catch (...) {
      error_ = std::current_exception();
      return false;
    }
  }

  NlpProblem* problem_ = nullptr;
  const NlpBounds* bounds_ = nullptr;
  const Eigen::VectorXd* x0_ = nullptr;
  const NlpMultipliers* warm_ = nullptr;
  bool exact_hessian_ = false;
  Index n_ = 0, m_ = 0;
  Eigen::MatrixXd hess_;
  Eigen::VectorXd no_lambda_;  ///< zeros (m), should Ipopt pass no multipliers
  std::exception_ptr error_;
  NlpEvaluations evaluations_;
  Final final_;
  int last_iteration_ = 0;
};

NlpStatus StatusOf(Ipopt::ApplicationReturnStatus s) {
  switch (s) {
    case Ipopt::Solve_Succeeded:
    case Ipopt::Feasible_Point_Found:  // a square problem: the feasible point is the solution
      return NlpStatus::kConverged;
    case Ipopt::Solved_To_Acceptable_Level: return NlpStatus::kConvergedAcceptable;
    case Ipopt::Infeasible_Problem_Detected: return NlpStatus::kInfeasible;
    case Ipopt::Search_Direction_Becomes_Too_Small: return NlpStatus::kStepTooSmall;
    case Ipopt::Diverging_Iterates: return NlpStatus::kDiverging;
    case Ipopt::Maximum_Iterations_Exceeded: return NlpStatus::kMaxIterations;
    case Ipopt::Restoration_Failed: return NlpStatus::kRestorationFailed;
    case Ipopt::Error_In_Step_Computation: return NlpStatus::kNumericalError;
    case Ipopt::Not_Enough_Degrees_Of_Freedom: return NlpStatus::kTooFewDegreesOfFreedom;
    case Ipopt::Invalid_Number_Detected: return NlpStatus::kEvaluationError;
    default: return NlpStatus::kFailed;
  }
}

/// What each status means, for the result's message.
const char* Describe(NlpStatus s) {
  switch (s) {
    case NlpStatus::kConverged: return "converged";
    case NlpStatus::kConvergedAcceptable: return "converged to Ipopt's acceptable (looser) optimality tolerance";
    case NlpStatus::kInfeasible: return "locally infeasible: Ipopt converged to a minimiser of the constraint violation";
    case NlpStatus::kMaxIterations: return "stopped at the iteration limit";
    case NlpStatus::kStepTooSmall: return "stopped: the search direction became too small";
    case NlpStatus::kDiverging: return "stopped: the iterates diverge";
    case NlpStatus::kRestorationFailed: return "stopped: the feasibility restoration phase failed";
    case NlpStatus::kTooFewDegreesOfFreedom:
      return "not solved: more equality constraints and fixed variables than variables";
    case NlpStatus::kEvaluationError: return "stopped: a problem function returned a non-finite value";
    case NlpStatus::kNumericalError: return "stopped: Ipopt could not compute a search direction";
    case NlpStatus::kFailed: break;
  }
  return "failed";
}

const char* IpoptReturnName(Ipopt::ApplicationReturnStatus s) {
  switch (s) {
    case Ipopt::Solve_Succeeded: return "Solve_Succeeded";
    case Ipopt::Solved_To_Acceptable_Level: return "Solved_To_Acceptable_Level";
    case Ipopt::Infeasible_Problem_Detected: return "Infeasible_Problem_Detected";
    case Ipopt::Search_Direction_Becomes_Too_Small: return "Search_Direction_Becomes_Too_Small";
    case Ipopt::Diverging_Iterates: return "Diverging_Iterates";
    case Ipopt::User_Requested_Stop: return "User_Requested_Stop";
    case Ipopt::Feasible_Point_Found: return "Feasible_Point_Found";
    case Ipopt::Maximum_Iterations_Exceeded: return "Maximum_Iterations_Exceeded";
    case Ipopt::Restoration_Failed: return "Restoration_Failed";
    case Ipopt::Error_In_Step_Computation: return "Error_In_Step_Computation";
    case Ipopt::Maximum_CpuTime_Exceeded: return "Maximum_CpuTime_Exceeded";
    case Ipopt::Not_Enough_Degrees_Of_Freedom: return "Not_Enough_Degrees_Of_Freedom";
    case Ipopt::Invalid_Problem_Definition: return "Invalid_Problem_Definition";
    case Ipopt::Invalid_Option: return "Invalid_Option";
    case Ipopt::Invalid_Number_Detected: return "Invalid_Number_Detected";
    case Ipopt::Unrecoverable_Exception: return "Unrecoverable_Exception";
    case Ipopt::NonIpopt_Exception_Thrown: return "NonIpopt_Exception_Thrown";
    case Ipopt::Insufficient_Memory: return "Insufficient_Memory";
    case Ipopt::Internal_Error: return "Internal_Error";
  }
  return "unknown";
}

void CheckSize(const char* field, Eigen::Index size, int expected) {
  if (size != expected)
    throw std::invalid_argument(fmt::format("{}: expected size {}, got {}", field, expected, size));
}

/// Bounds of one kind (x or g): sizes, no NaN, lower ≤ upper, not lower = +inf or upper = −inf.
void CheckBounds(const char* lower_name, const char* upper_name, const Eigen::VectorXd& lower,
                 const Eigen::VectorXd& upper, int expected) {
  CheckSize(lower_name, lower.size(), expected);
  CheckSize(upper_name, upper.size(), expected);
  for (int i = 0; i < expected; ++i) {
    const double l = lower[i], u = upper[i];
    if (std::isnan(l)) throw std::invalid_argument(fmt::format("{}[{}]: is NaN", lower_name, i));
    if (std::isnan(u)) throw std::invalid_argument(fmt::format("{}[{}]: is NaN", upper_name, i));
    if (l >= kIpoptInfinity)
      throw std::invalid_argument(fmt::format("{}[{}] = {}: a lower bound must be < +infinity", lower_name, i, l));
    if (u <= -kIpoptInfinity)
      throw std::invalid_argument(fmt::format("{}[{}] = {}: an upper bound must be > -infinity", upper_name, i, u));
    if (l > u)
      throw std::invalid_argument(
          fmt::format("{}[{}] = {} > {}[{}] = {}: lower bound above upper bound", lower_name, i, l, upper_name, i, u));
  }
}

/// Largest violation of lower ≤ v ≤ upper (NaN if an entry is NaN), and where (−1: none).
std::pair<double, int> MaxViolation(const Eigen::VectorXd& v, const Eigen::VectorXd& lower,
                                    const Eigen::VectorXd& upper) {
  double worst = 0;
  int where = -1;
  for (int i = 0; i < static_cast<int>(v.size()); ++i) {
    if (std::isnan(v[i])) return {std::numeric_limits<double>::quiet_NaN(), i};
    const double e = std::max({lower[i] - v[i], v[i] - upper[i], 0.0});
    if (e > worst) {
      worst = e;
      where = i;
    }
  }
  return {worst, where};
}

}  // namespace

// ---- problem, bounds, enums ------------------------------------------------------------------------

void NlpProblem::Hessian(const Eigen::Ref<const Eigen::VectorXd>& /*x*/, double /*sigma*/,
                         const Eigen::Ref<const Eigen::VectorXd>& /*lambda*/, Eigen::Ref<Eigen::MatrixXd> /*hess*/) {
  throw std::logic_error("NlpProblem::Hessian called on a problem without a Hessian (HasHessian() is false)");
}

NlpBounds NlpBounds::Unbounded(int n, int m) {
  if (n < 0 || m < 0) throw std::invalid_argument(fmt::format("NlpBounds::Unbounded: n = {}, m = {} must be ≥ 0", n, m));
  const double inf = std::numeric_limits<double>::infinity();
  return {Eigen::VectorXd::Constant(n, -inf), Eigen::VectorXd::Constant(n, inf), Eigen::VectorXd::Constant(m, -inf),
          Eigen::VectorXd::Constant(m, inf)};
}

const char* ToString(NlpHessian h) {
  switch (h) {
    case NlpHessian::kAuto: return "auto";
    case NlpHessian::kExact: return "exact";
    case NlpHessian::kLimitedMemory: return "limited-memory";
  }
  return "?";
}

const char* ToString(NlpBarrier b) {
  switch (b) {
    case NlpBarrier::kMonotone: return "monotone";
    case NlpBarrier::kAdaptive: return "adaptive";
  }
  return "?";
}

const char* ToString(NlpStatus s) {
  switch (s) {
    case NlpStatus::kConverged: return "converged";
    case NlpStatus::kConvergedAcceptable: return "converged_acceptable";
    case NlpStatus::kInfeasible: return "infeasible";
    case NlpStatus::kMaxIterations: return "max_iterations";
    case NlpStatus::kStepTooSmall: return "step_too_small";
    case NlpStatus::kDiverging: return "diverging";
    case NlpStatus::kRestorationFailed: return "restoration_failed";
    case NlpStatus::kTooFewDegreesOfFreedom: return "too_few_degrees_of_freedom";
    case NlpStatus::kEvaluationError: return "evaluation_error";
    case NlpStatus::kNumericalError: return "numerical_error";
    case NlpStatus::kFailed: return "failed";
  }
  return "?";
}

void NlpOptions::Validate() const {
  const auto positive = [](const char* field, double v) {
    if (!(std::isfinite(v) && v > 0))
      throw std::invalid_argument(fmt::format("NlpOptions::{}: value {} must be a finite number > 0", field, v));
  };
  positive("tolerance", tolerance);
  positive("constraint_tolerance", constraint_tolerance);
  positive("dual_tolerance", dual_tolerance);
  positive("complementarity_tolerance", complementarity_tolerance);
  positive("mu_init", mu_init);
  positive("warm_start.mult_bound_push", warm_start.mult_bound_push);
  positive("warm_start.mu_init", warm_start.mu_init);
  if (!(warm_start.bound_push > 0 && warm_start.bound_push < 0.5))
    throw std::invalid_argument(
        fmt::format("NlpOptions::warm_start.bound_push: value {} must be in (0, 0.5)", warm_start.bound_push));
  if (max_iterations < 0)
    throw std::invalid_argument(fmt::format("NlpOptions::max_iterations: value {} must be >= 0", max_iterations));
  if (print_level < 0 || print_level > 12)
    throw std::invalid_argument(fmt::format("NlpOptions::print_level: value {} must be in [0, 12]", print_level));
  for (const auto& [name, value] : ipopt_options)
    if (name.empty()) throw std::invalid_argument("NlpOptions::ipopt_options: empty option name");
}

// ---- solver ----------------------------------------------------------------------------------------

struct NlpSolver::Impl {
  NlpOptions options;
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app;
  Ipopt::SmartPtr<Adapter> adapter;
  /// The structure Ipopt's algorithm objects were built for (none before the first solve).
  std::optional<Structure> built_for;

  explicit Impl(const NlpOptions& o) : options(o) {
    options.Validate();
    const std::lock_guard<std::recursive_mutex> lock(IpoptMutex());
    // No console journal: Ipopt never writes to stdout.
    app = new Ipopt::IpoptApplication(/*create_console_out=*/false);
    SetString("sb", "yes");  // no banner
    SetInteger("print_level", options.print_level);
    SetNumeric("tol", options.tolerance);
    SetNumeric("constr_viol_tol", options.constraint_tolerance);
    SetNumeric("dual_inf_tol", options.dual_tolerance);
    SetNumeric("compl_inf_tol", options.complementarity_tolerance);
    // An "acceptable" stop keeps the constraint tolerance (Ipopt's default there is 1e-2).
    SetNumeric("acceptable_constr_viol_tol", options.constraint_tolerance);
    // Ipopt 3.11 relaxes every bound by 1e-8 relative while iterating and projects x back onto the
    // original bounds at the end: an active bound then moved x by up to 1e-8·|bound| after the
    // convergence test, which left equality residuals of 2e-8–4e-7 on HS71 at the returned x. Without
    // the relaxation the interior point stays strictly inside the bounds and the constraint
    // tolerance holds where x is returned.
    SetNumeric("bound_relax_factor", 0);
    SetInteger("max_iter", options.max_iterations);
    // MUMPS workspace: Ipopt's default estimate + 1000 % made MUMPS 5.5 allocate (and the kernel
    // page in) ≈ 4 MB per factorisation of a 15×15 KKT matrix, a third of a warm-started trim's time
    // (bench/bench_nlp.cpp, config ipopt-defaults). Ipopt doubles it whenever MUMPS reports too
    // little memory (INFO(1) = −8, −9; 20 attempts), so a small value costs nothing in robustness.
    SetInteger("mumps_mem_percent", 10);
    // No iterative refinement unless the linear solve's residual asks for it (Ipopt still refines
    // then): 18 % less time per warm-started trim (bench/bench_nlp.cpp), same iterations.
    SetInteger("min_refinement_steps", 0);
    SetString("mu_strategy", ToString(options.barrier));
    SetString("nlp_scaling_method", options.scaling ? "gradient-based" : "none");
    SetNumeric("warm_start_bound_push", options.warm_start.bound_push);
    SetNumeric("warm_start_bound_frac", options.warm_start.bound_push);
    SetNumeric("warm_start_slack_bound_push", options.warm_start.bound_push);
    SetNumeric("warm_start_slack_bound_frac", options.warm_start.bound_push);
    SetNumeric("warm_start_mult_bound_push", options.warm_start.mult_bound_push);
    for (const auto& [name, value] : options.ipopt_options) {
      // Debian's Ipopt registers the HSL, Pardiso and WSMP solvers but ships only MUMPS: the others
      // fail with Invalid_Option, and "ma97" aborts the process (its loader cannot find libhsl.so).
      if (name == "linear_solver" && !(std::holds_alternative<std::string>(value) &&
                                       std::get<std::string>(value) == "mumps"))
        throw std::invalid_argument(
            "NlpOptions::ipopt_options: \"linear_solver\" can only be \"mumps\" (Debian's Ipopt 3.11 ships no other; "
            "\"ma97\" would abort the process)");
      const bool ok = std::visit(
          [&, n = name](const auto& v) {
            using T = std::decay_t<decltype(v)>;
            if constexpr (std::is_same_v<T, std::string>) return app->Options()->SetStringValue(n, v);
            else if constexpr (std::is_same_v<T, double>) return app->Options()->SetNumericValue(n, v);
            else return app->Options()->SetIntegerValue(n, v);
          },
          value);
      if (!ok)
        throw std::invalid_argument(fmt::format(
            "NlpOptions::ipopt_options: Ipopt rejects option \"{}\" = {} (unknown name, wrong type or value out of range)",
            name, std::visit([](const auto& v) { return fmt::format("{}", v); }, value)));
    }
    // "": no options file (Ipopt would otherwise read ./ipopt.opt).
    if (app->Initialize(std::string()) != Ipopt::Solve_Succeeded)
      throw std::invalid_argument("NlpOptions: Ipopt rejected the options at initialisation");
    if (options.print_level > 0)
      app->Jnlst()->AddFileJournal("tiltrotor-stderr", "stderr", static_cast<Ipopt::EJournalLevel>(options.print_level));
    adapter = new Adapter();
  }

  ~Impl() {
    const std::lock_guard<std::recursive_mutex> lock(IpoptMutex());
    app = nullptr;  // terminates the MUMPS instance
    adapter = nullptr;
  }
  Impl(const Impl&) = delete;
  Impl& operator=(const Impl&) = delete;

  void SetString(const char* name, const std::string& v) { Require(app->Options()->SetStringValue(name, v), name); }
  void SetNumeric(const char* name, double v) { Require(app->Options()->SetNumericValue(name, v), name); }
  void SetInteger(const char* name, int v) { Require(app->Options()->SetIntegerValue(name, v), name); }
  static void Require(bool ok, const char* name) {
    if (!ok) throw std::invalid_argument(fmt::format("NlpOptions: Ipopt rejects the value of its option \"{}\"", name));
  }

  NlpResult Solve(NlpProblem& problem, const NlpBounds& bounds, const Eigen::VectorXd& x0,
                  const NlpMultipliers* warm);
};

NlpResult NlpSolver::Impl::Solve(NlpProblem& problem, const NlpBounds& bounds, const Eigen::VectorXd& x0,
                                 const NlpMultipliers* warm) {
  // ---- check the input
  const int n = problem.NumVariables(), m = problem.NumConstraints();
  if (n < 1) throw std::invalid_argument(fmt::format("NlpProblem::NumVariables(): {} must be >= 1", n));
  if (m < 0) throw std::invalid_argument(fmt::format("NlpProblem::NumConstraints(): {} must be >= 0", m));
  CheckSize("x0", x0.size(), n);
  for (int i = 0; i < n; ++i)
    if (!std::isfinite(x0[i])) throw std::invalid_argument(fmt::format("x0[{}] = {}: must be finite", i, x0[i]));
  CheckBounds("bounds.x_lower", "bounds.x_upper", bounds.x_lower, bounds.x_upper, n);
  CheckBounds("bounds.g_lower", "bounds.g_upper", bounds.g_lower, bounds.g_upper, m);
  if (warm) {
    CheckSize("warm_start.lambda", warm->lambda.size(), m);
    CheckSize("warm_start.z_lower", warm->z_lower.size(), n);
    CheckSize("warm_start.z_upper", warm->z_upper.size(), n);
    if (!warm->lambda.allFinite()) throw std::invalid_argument("warm_start.lambda: all values must be finite");
    for (const auto& [name, z] : {std::pair{"warm_start.z_lower", &warm->z_lower}, {"warm_start.z_upper", &warm->z_upper}})
      for (int i = 0; i < n; ++i)
        if (!(std::isfinite((*z)[i]) && (*z)[i] >= 0))
          throw std::invalid_argument(fmt::format("{}[{}] = {}: must be finite and >= 0", name, i, (*z)[i]));
  }
  bool exact = false;
  switch (options.hessian) {
    case NlpHessian::kAuto: exact = problem.HasHessian(); break;
    case NlpHessian::kExact:
      if (!problem.HasHessian())
        throw std::invalid_argument("NlpOptions::hessian: exact requested, but the problem has no Hessian (HasHessian() "
                                    "is false)");
      exact = true;
      break;
    case NlpHessian::kLimitedMemory: exact = false; break;
  }

  // ---- per-solve options (a raw ipopt_options entry of the same name wins)
  const auto per_solve = [this](const char* name, auto value) {
    if (options.ipopt_options.count(name)) return;
    if constexpr (std::is_same_v<decltype(value), double>) SetNumeric(name, value);
    else if constexpr (std::is_same_v<decltype(value), int>) SetInteger(name, value);
    else SetString(name, value);
  };
  per_solve("max_iter", options.max_iterations);
  per_solve("hessian_approximation", exact ? "exact" : "limited-memory");
  per_solve("warm_start_init_point", warm ? "yes" : "no");
  per_solve("mu_init", warm ? options.warm_start.mu_init : options.mu_init);

  // ---- solve
  Structure structure = StructureOf(n, m, exact, bounds);
  adapter->Begin(problem, bounds, x0, warm, exact);
  Ipopt::ApplicationReturnStatus ret;
  double elapsed = 0;
  {
    const std::lock_guard<std::recursive_mutex> lock(IpoptMutex());
    const auto t0 = std::chrono::steady_clock::now();
    const Ipopt::SmartPtr<Ipopt::TNLP> tnlp = Ipopt::GetRawPtr(adapter);
    if (options.reuse_structure && built_for && *built_for == structure) {
      ret = app->ReOptimizeTNLP(tnlp);
    } else {
      built_for.reset();
      ret = app->OptimizeTNLP(tnlp);
      // Algorithm objects exist only if the problem got past Ipopt's set-up.
      if (adapter->final().set) built_for = std::move(structure);
    }
    elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  adapter->End();
  if (adapter->error()) std::rethrow_exception(adapter->error());

  // ---- the result
  NlpResult r;
  r.status = StatusOf(ret);
  r.solve_time_s = elapsed;
  r.warm_started = warm != nullptr;
  const Adapter::Final& fin = adapter->final();
  if (fin.set) {
    r.x = fin.x;
    r.multipliers = {fin.lambda, fin.z_lower, fin.z_upper};
  } else {
    r.x = x0;
    r.multipliers = {Eigen::VectorXd::Zero(m), Eigen::VectorXd::Zero(n), Eigen::VectorXd::Zero(n)};
  }
  // x is inside the bounds (interior point, no bound relaxation); clamp against rounding anyway, and
  // evaluate f and g at the x returned.
  r.x = r.x.cwiseMax(bounds.x_lower).cwiseMin(bounds.x_upper);
  const Ipopt::SmartPtr<Ipopt::SolveStatistics> stats = app->Statistics();
  r.iterations = Ipopt::IsValid(stats) ? static_cast<int>(stats->IterationCount()) : adapter->last_iteration();
  r.evaluations = adapter->evaluations();
  r.f = problem.Objective(r.x);
  ++r.evaluations.objective;
  r.g.resize(m);
  if (m > 0) {
    problem.Constraints(r.x, r.g);
    ++r.evaluations.constraints;
  }
  const auto [violation, worst] = MaxViolation(r.g, bounds.g_lower, bounds.g_upper);
  r.constraint_violation = violation;

  r.message = fmt::format("{} after {} iteration{} (f = {:.10g}, constraint violation {:.3g})", Describe(r.status),
                          r.iterations, r.iterations == 1 ? "" : "s", r.f, r.constraint_violation);
  if (!r.converged()) {
    if (worst >= 0)
      r.message += fmt::format("; most violated: constraint {} (g = {:.6g}, bounds [{:.6g}, {:.6g}])", worst,
                               r.g[worst], bounds.g_lower[worst], bounds.g_upper[worst]);
    r.message += fmt::format(" [Ipopt: {}]", IpoptReturnName(ret));
  }
  return r;
}

NlpSolver::NlpSolver(const NlpOptions& options) : impl_(std::make_unique<Impl>(options)) {}
NlpSolver::~NlpSolver() = default;
NlpSolver::NlpSolver(NlpSolver&&) noexcept = default;
NlpSolver& NlpSolver::operator=(NlpSolver&&) noexcept = default;

NlpResult NlpSolver::Solve(NlpProblem& problem, const NlpBounds& bounds, const Eigen::VectorXd& x0) {
  return impl_->Solve(problem, bounds, x0, nullptr);
}

NlpResult NlpSolver::Solve(NlpProblem& problem, const NlpBounds& bounds, const Eigen::VectorXd& x0,
                           const NlpMultipliers& warm_start) {
  return impl_->Solve(problem, bounds, x0, &warm_start);
}

const NlpOptions& NlpSolver::options() const { return impl_->options; }

void NlpSolver::set_max_iterations(int max_iterations) {
  if (max_iterations < 0)
    throw std::invalid_argument(fmt::format("NlpSolver::set_max_iterations: value {} must be >= 0", max_iterations));
  impl_->options.max_iterations = max_iterations;
}

}  // namespace tiltrotor
