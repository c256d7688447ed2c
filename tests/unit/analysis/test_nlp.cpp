// SPDX-License-Identifier: GPL-3.0-or-later
// NlpSolver (Ipopt): textbook problems with known solutions — Hock–Schittkowski 71, an
// equality-constrained quadratic against its closed-form KKT solution, Rosenbrock with a binding
// bound (and its multiplier) — every failure status, warm starts, reuse of the Ipopt application,
// threads, silence on stdout, the overhead replacements of nlp.cpp and every input check.
//
// Tolerances: unless a test says otherwise the solver runs with tol = 1e-10 and Ipopt's stopping
// test then bounds the unscaled dual residual by dual_tolerance (1e-6) and the constraint
// violation by constraint_tolerance (1e-9). HS71's published solution has 8 significant digits
// (rounding ≤ 5e-8); its solution is a regular KKT point, so x and f are compared to 1e-6. The
// closed-form problems are compared to 1e-8 (their KKT matrices have condition numbers < 1e2).
#include <dlfcn.h>
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "tiltrotor/analysis/nlp.hpp"

namespace tiltrotor {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
using Eigen::MatrixXd;
using Eigen::VectorXd;
using Vec = Eigen::Ref<const VectorXd>;

/// Hock–Schittkowski problem 71: min x1 x4 (x1 + x2 + x3) + x3 s.t. x1 x2 x3 x4 ≥ product,
/// x1² + x2² + x3² + x4² = sum_sq, 1 ≤ x ≤ 5 (HS: product = 25, sum_sq = 40), with the exact Hessian.
class Hs71 : public NlpProblem {
 public:
  explicit Hs71(double sum_sq = 40, bool hessian = true) : sum_sq_(sum_sq), hessian_(hessian) {}
  int NumVariables() const override { return 4; }
  int NumConstraints() const override { return 2; }
  double Objective(const Vec& x) override { return x[0] * x[3] * (x[0] + x[1] + x[2]) + x[2]; }
  void Gradient(const Vec& x, Eigen::Ref<VectorXd> g) override {
    g << x[3] * (2 * x[0] + x[1] + x[2]), x[0] * x[3], x[0] * x[3] + 1, x[0] * (x[0] + x[1] + x[2]);
  }
  void Constraints(const Vec& x, Eigen::Ref<VectorXd> g) override {
    g << x.prod(), x.squaredNorm();
  }
  void Jacobian(const Vec& x, Eigen::Ref<MatrixXd> j) override {
    j.row(0) << x[1] * x[2] * x[3], x[0] * x[2] * x[3], x[0] * x[1] * x[3], x[0] * x[1] * x[2];
    j.row(1) = 2 * x.transpose();
  }
  bool HasHessian() const override { return hessian_; }
  void Hessian(const Vec& x, double s, const Vec& l, Eigen::Ref<MatrixXd> h) override {
    // Lower triangle of σ∇²f + λ₁∇²g₁ + λ₂∇²g₂.
    h(0, 0) = s * 2 * x[3] + 2 * l[1];
    h(1, 1) = h(2, 2) = h(3, 3) = 2 * l[1];
    h(1, 0) = s * x[3] + l[0] * x[2] * x[3];
    h(2, 0) = s * x[3] + l[0] * x[1] * x[3];
    h(3, 0) = s * (2 * x[0] + x[1] + x[2]) + l[0] * x[1] * x[2];
    h(2, 1) = l[0] * x[0] * x[3];
    h(3, 1) = s * x[0] + l[0] * x[0] * x[2];
    h(3, 2) = s * x[0] + l[0] * x[0] * x[1];
  }
  static NlpBounds Bounds(double product = 25, double sum_sq = 40) {
    return {VectorXd::Constant(4, 1), VectorXd::Constant(4, 5), Eigen::Vector2d(product, sum_sq),
            Eigen::Vector2d(kInf, sum_sq)};
  }
  static VectorXd Start() { return Eigen::Vector4d(1, 5, 5, 1); }

 private:
  double sum_sq_;
  bool hessian_;
};

/// Rosenbrock's (1 − x)² + 100 (y − x²)², no constraints, exact Hessian.
class Rosenbrock : public NlpProblem {
 public:
  int NumVariables() const override { return 2; }
  int NumConstraints() const override { return 0; }
  double Objective(const Vec& x) override { return std::pow(1 - x[0], 2) + 100 * std::pow(x[1] - x[0] * x[0], 2); }
  void Gradient(const Vec& x, Eigen::Ref<VectorXd> g) override {
    g << -2 * (1 - x[0]) - 400 * x[0] * (x[1] - x[0] * x[0]), 200 * (x[1] - x[0] * x[0]);
  }
  void Constraints(const Vec&, Eigen::Ref<VectorXd>) override { ADD_FAILURE() << "called with m = 0"; }
  void Jacobian(const Vec&, Eigen::Ref<MatrixXd>) override { ADD_FAILURE() << "called with m = 0"; }
  bool HasHessian() const override { return true; }
  void Hessian(const Vec& x, double s, const Vec&, Eigen::Ref<MatrixXd> h) override {
    h(0, 0) = s * (2 - 400 * (x[1] - 3 * x[0] * x[0]));
    h(1, 0) = s * (-400 * x[0]);
    h(1, 1) = s * 200;
  }
};

/// min ½ xᵀQx + cᵀx s.t. A x = b (n = 6, m = 3): Q symmetric positive definite, A full row rank.
class EqualityQp : public NlpProblem {
 public:
  static constexpr int kN = 6, kM = 3;
  EqualityQp() : Q_(kN, kN), A_(kM, kN), c_(kN), b_(kM) {
    for (int i = 0; i < kN; ++i) {
      for (int j = 0; j < kN; ++j) Q_(i, j) = 1.0 / (1 + std::abs(i - j)) + (i == j ? 2.0 : 0.0);
      c_[i] = std::sin(1.0 + i);
    }
    for (int i = 0; i < kM; ++i)
      for (int j = 0; j < kN; ++j) A_(i, j) = std::cos(1.0 + i + 2.0 * j) + (i == j ? 1.0 : 0.0);
    b_ << 1, -2, 0.5;
  }
  int NumVariables() const override { return kN; }
  int NumConstraints() const override { return kM; }
  double Objective(const Vec& x) override { return 0.5 * x.dot(Q_ * x) + c_.dot(x); }
  void Gradient(const Vec& x, Eigen::Ref<VectorXd> g) override { g = Q_ * x + c_; }
  void Constraints(const Vec& x, Eigen::Ref<VectorXd> g) override { g = A_ * x; }
  void Jacobian(const Vec&, Eigen::Ref<MatrixXd> j) override { j = A_; }
  bool HasHessian() const override { return true; }
  void Hessian(const Vec&, double s, const Vec&, Eigen::Ref<MatrixXd> h) override { h = s * Q_; }
  NlpBounds Bounds() const {
    NlpBounds bd = NlpBounds::Unbounded(kN, kM);
    bd.g_lower = bd.g_upper = b_;
    return bd;
  }
  /// The KKT system [Q Aᵀ; A 0] [x; λ] = [−c; b] (Ipopt's sign: ∇f + Aᵀλ = 0).
  VectorXd KktSolution() const {
    MatrixXd K = MatrixXd::Zero(kN + kM, kN + kM);
    K.topLeftCorner(kN, kN) = Q_;
    K.topRightCorner(kN, kM) = A_.transpose();
    K.bottomLeftCorner(kM, kN) = A_;
    VectorXd rhs(kN + kM);
    rhs << -c_, b_;
    return K.fullPivLu().solve(rhs);
  }

 private:
  MatrixXd Q_, A_;
  VectorXd c_, b_;
};

/// ∞-norm of the stationarity residual ∇f + Jᵀλ − z_L + z_U at the result.
double StationarityResidual(NlpProblem& p, const NlpResult& r) {
  const int n = p.NumVariables(), m = p.NumConstraints();
  VectorXd grad(n);
  p.Gradient(r.x, grad);
  VectorXd res = grad - r.multipliers.z_lower + r.multipliers.z_upper;
  if (m > 0) {
    MatrixXd J(m, n);
    p.Jacobian(r.x, J);
    res += J.transpose() * r.multipliers.lambda;
  }
  return res.lpNorm<Eigen::Infinity>();
}

NlpOptions Tight() {
  NlpOptions o;
  o.tolerance = 1e-10;
  return o;
}

const Eigen::Vector4d kHs71X(1.0, 4.7429994, 3.8211503, 1.3794082);
constexpr double kHs71F = 17.0140173;

void ExpectHs71(Hs71& p, const NlpResult& r, double tol) {
  ASSERT_EQ(r.status, NlpStatus::kConverged) << r.message;
  EXPECT_NEAR(r.f, kHs71F, tol);
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(r.x[i], kHs71X[i], tol) << "x[" << i << "]";
  // g: the product bound is active (≥ 25 up to the constraint tolerance), the sum of squares is 40.
  EXPECT_GE(r.g[0], 25 - 1e-9);
  EXPECT_NEAR(r.g[0], 25, 1e-7);
  EXPECT_NEAR(r.g[1], 40, 1e-9);
  EXPECT_LE(r.constraint_violation, 1e-9);
  EXPECT_LE(StationarityResidual(p, r), 1e-6);
  // Active: x1 at its lower bound (z_L[0] > 0) and g1 at its lower bound (λ₁ < 0).
  EXPECT_GT(r.multipliers.z_lower[0], 0.1);
  EXPECT_LT(r.multipliers.lambda[0], -0.1);
  EXPECT_GT(r.iterations, 0);
  EXPECT_GT(r.evaluations.jacobian, 0);
}

TEST(NlpHs71, ExactHessian) {
  Hs71 p;
  NlpSolver solver(Tight());
  const NlpResult r = solver.Solve(p, Hs71::Bounds(), Hs71::Start());
  ExpectHs71(p, r, 1e-6);
  EXPECT_GT(r.evaluations.hessian, 0);
  EXPECT_FALSE(r.warm_started);
  EXPECT_NE(r.message.find("converged"), std::string::npos) << r.message;
}

TEST(NlpHs71, LimitedMemoryHessian) {
  Hs71 p(40, /*hessian=*/false);
  NlpSolver solver(Tight());  // kAuto: the problem has no Hessian
  const NlpResult r = solver.Solve(p, Hs71::Bounds(), Hs71::Start());
  ExpectHs71(p, r, 1e-6);
  EXPECT_EQ(r.evaluations.hessian, 0);

  // kLimitedMemory ignores a Hessian the problem has.
  Hs71 with_hessian;
  NlpOptions o = Tight();
  o.hessian = NlpHessian::kLimitedMemory;
  NlpSolver lbfgs(o);
  const NlpResult r2 = lbfgs.Solve(with_hessian, Hs71::Bounds(), Hs71::Start());
  ExpectHs71(with_hessian, r2, 1e-6);
  EXPECT_EQ(r2.evaluations.hessian, 0);
}

TEST(NlpHs71, FixedVariable) {
  // x1 = 1 at the solution: fixing it (x_L = x_U = 1) leaves the solution unchanged. Ipopt removes a
  // fixed variable from the problem; only its x and the other multipliers are checked.
  Hs71 p;
  NlpBounds b = Hs71::Bounds();
  b.x_upper[0] = 1;
  NlpSolver solver(Tight());
  const NlpResult r = solver.Solve(p, b, Hs71::Start());
  ASSERT_EQ(r.status, NlpStatus::kConverged) << r.message;
  EXPECT_EQ(r.x[0], 1.0);
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(r.x[i], kHs71X[i], 1e-6) << "x[" << i << "]";
  EXPECT_NEAR(r.f, kHs71F, 1e-6);
}

TEST(NlpEqualityQp, MatchesClosedFormKkt) {
  EqualityQp p;
  const VectorXd kkt = p.KktSolution();
  const VectorXd x_star = kkt.head(EqualityQp::kN), lambda_star = kkt.tail(EqualityQp::kM);
  for (NlpHessian h : {NlpHessian::kExact, NlpHessian::kLimitedMemory}) {
    SCOPED_TRACE(ToString(h));
    NlpOptions o = Tight();
    o.hessian = h;
    NlpSolver solver(o);
    const NlpResult r = solver.Solve(p, p.Bounds(), VectorXd::Zero(EqualityQp::kN));
    ASSERT_EQ(r.status, NlpStatus::kConverged) << r.message;
    // L-BFGS stops on the dual tolerance 1e-6 of the stopping test, not at the exact solution.
    const double tol = h == NlpHessian::kExact ? 1e-8 : 1e-5;
    EXPECT_LE((r.x - x_star).lpNorm<Eigen::Infinity>(), tol);
    EXPECT_LE((r.multipliers.lambda - lambda_star).lpNorm<Eigen::Infinity>(), tol);
    EXPECT_NEAR(r.f, p.Objective(x_star), tol);
    EXPECT_LE(r.constraint_violation, 1e-9);
    EXPECT_EQ(r.multipliers.z_lower, VectorXd::Zero(EqualityQp::kN));  // no bounds, no bound multipliers
    EXPECT_EQ(r.multipliers.z_upper, VectorXd::Zero(EqualityQp::kN));
  }
}

TEST(NlpRosenbrock, BindingUpperBound) {
  // With x ≤ 0.5 the minimum is at x = 0.5, y = x² = 0.25 (f = 0.25), where ∂f/∂x = −2(1 − x) = −1,
  // so stationarity ∇f + z_U = 0 gives the bound multiplier z_U = 1.
  Rosenbrock p;
  NlpBounds b = NlpBounds::Unbounded(2, 0);
  b.x_upper[0] = 0.5;
  NlpSolver solver(Tight());
  const NlpResult r = solver.Solve(p, b, Eigen::Vector2d(-1.2, 1));
  ASSERT_EQ(r.status, NlpStatus::kConverged) << r.message;
  EXPECT_LE(r.x[0], 0.5);
  EXPECT_NEAR(r.x[0], 0.5, 1e-8);
  EXPECT_NEAR(r.x[1], 0.25, 1e-8);
  EXPECT_NEAR(r.f, 0.25, 1e-8);
  EXPECT_NEAR(r.multipliers.z_upper[0], 1.0, 1e-6);
  EXPECT_EQ(r.multipliers.z_lower[0], 0.0);  // no lower bound
  EXPECT_EQ(r.multipliers.z_upper[1], 0.0);  // no upper bound on y
  EXPECT_EQ(r.g.size(), 0);
  EXPECT_EQ(r.evaluations.constraints, 0);
  EXPECT_LE(StationarityResidual(p, r), 1e-6);
}

TEST(NlpRosenbrock, UnboundedMinimum) {
  Rosenbrock p;
  NlpSolver solver(Tight());
  const NlpResult r = solver.Solve(p, NlpBounds::Unbounded(2, 0), Eigen::Vector2d(-1.2, 1));
  ASSERT_EQ(r.status, NlpStatus::kConverged) << r.message;
  EXPECT_NEAR(r.x[0], 1, 1e-7);
  EXPECT_NEAR(r.x[1], 1, 1e-7);
}

TEST(NlpStatus, MaxIterations) {
  Rosenbrock p;
  NlpOptions o;
  o.max_iterations = 3;
  NlpSolver solver(o);
  const NlpResult r = solver.Solve(p, NlpBounds::Unbounded(2, 0), Eigen::Vector2d(-1.2, 1));
  EXPECT_EQ(r.status, NlpStatus::kMaxIterations) << r.message;
  EXPECT_EQ(r.iterations, 3);
  EXPECT_FALSE(r.converged());
  EXPECT_NE(r.message.find("iteration limit"), std::string::npos) << r.message;
  EXPECT_TRUE(r.x.allFinite());
}

/// x² + y² ≤ 1 and x + y ≥ 3: the disc and the half plane are disjoint.
class DisjointSets : public NlpProblem {
 public:
  int NumVariables() const override { return 2; }
  int NumConstraints() const override { return 2; }
  double Objective(const Vec& x) override { return x.sum(); }
  void Gradient(const Vec&, Eigen::Ref<VectorXd> g) override { g.setOnes(); }
  void Constraints(const Vec& x, Eigen::Ref<VectorXd> g) override { g << x.squaredNorm(), x.sum(); }
  void Jacobian(const Vec& x, Eigen::Ref<MatrixXd> j) override { j << 2 * x[0], 2 * x[1], 1, 1; }
  static NlpBounds Bounds() {
    return {VectorXd::Constant(2, -kInf), VectorXd::Constant(2, kInf), Eigen::Vector2d(-kInf, 3),
            Eigen::Vector2d(1, kInf)};
  }
};

TEST(NlpStatus, Infeasible) {
  DisjointSets p;
  NlpSolver solver;
  // Twice: the second solve reuses the first one's Ipopt objects, restoration phase included.
  for (int k = 0; k < 2; ++k) {
    SCOPED_TRACE(k);
    const NlpResult r = solver.Solve(p, DisjointSets::Bounds(), Eigen::Vector2d(0.2, -0.1));
    EXPECT_EQ(r.status, NlpStatus::kInfeasible) << r.message;
    EXPECT_FALSE(r.converged());
    // max(|x|² − 1, 3 − x − y) ≥ 1 everywhere (least at x = y = 1).
    EXPECT_GE(r.constraint_violation, 1 - 1e-6);
    EXPECT_NE(r.message.find("infeasible"), std::string::npos) << r.message;
    EXPECT_NE(r.message.find("most violated: constraint"), std::string::npos) << r.message;
  }
  // The solver then still solves a feasible problem of the same structure.
  NlpBounds feasible = DisjointSets::Bounds();
  feasible.g_lower[1] = 1;  // x + y ≥ 1 meets the unit disc
  const NlpResult ok = solver.Solve(p, feasible, Eigen::Vector2d(0.2, -0.1));
  ASSERT_EQ(ok.status, NlpStatus::kConverged) << ok.message;
  EXPECT_NEAR(ok.f, 1, 1e-7);  // min x + y subject to x + y ≥ 1
}

TEST(NlpStatus, TooFewDegreesOfFreedom) {
  // Three independent equalities on two variables.
  class Overdetermined : public NlpProblem {
   public:
    int NumVariables() const override { return 2; }
    int NumConstraints() const override { return 3; }
    double Objective(const Vec& x) override { return x.squaredNorm(); }
    void Gradient(const Vec& x, Eigen::Ref<VectorXd> g) override { g = 2 * x; }
    void Constraints(const Vec& x, Eigen::Ref<VectorXd> g) override { g << x[0], x[1], x[0] * x[1]; }
    void Jacobian(const Vec& x, Eigen::Ref<MatrixXd> j) override { j << 1, 0, 0, 1, x[1], x[0]; }
  } p;
  NlpBounds b = NlpBounds::Unbounded(2, 3);
  b.g_lower.setLinSpaced(3, 1, 3);  // g = [1, 2, 3]
  b.g_upper = b.g_lower;
  NlpSolver solver;
  const NlpResult r = solver.Solve(p, b, Eigen::Vector2d(0, 0));
  EXPECT_EQ(r.status, NlpStatus::kTooFewDegreesOfFreedom) << r.message;
}

TEST(NlpStatus, NonFiniteObjectiveAtStart) {
  class LogBarrier : public NlpProblem {  // log(x) at x0 = 0 is −inf
   public:
    int NumVariables() const override { return 1; }
    int NumConstraints() const override { return 0; }
    double Objective(const Vec& x) override { return x[0] - std::log(x[0]); }
    void Gradient(const Vec& x, Eigen::Ref<VectorXd> g) override { g[0] = 1 - 1 / x[0]; }
    void Constraints(const Vec&, Eigen::Ref<VectorXd>) override {}
    void Jacobian(const Vec&, Eigen::Ref<MatrixXd>) override {}
  } p;
  NlpSolver solver;
  const NlpResult r = solver.Solve(p, NlpBounds::Unbounded(1, 0), VectorXd::Zero(1));
  EXPECT_EQ(r.status, NlpStatus::kEvaluationError) << r.message;
  // The same problem from x0 = 3 converges to x = 1.
  const NlpResult ok = solver.Solve(p, NlpBounds::Unbounded(1, 0), VectorXd::Constant(1, 3));
  ASSERT_EQ(ok.status, NlpStatus::kConverged) << ok.message;
  EXPECT_NEAR(ok.x[0], 1, 1e-6);
}

TEST(NlpWarmStart, ReducesIterationsAlongAContinuation) {
  // HS71 with the sum of squares stepped 40 → 40.4: each solve warm-started from the previous
  // solution's x and multipliers, against a cold start from the same x.
  NlpSolver solver(Tight());
  Hs71 p0;
  NlpResult prev = solver.Solve(p0, Hs71::Bounds(), Hs71::Start());
  ASSERT_EQ(prev.status, NlpStatus::kConverged) << prev.message;
  for (double sum_sq : {40.1, 40.2, 40.3, 40.4}) {
    SCOPED_TRACE(sum_sq);
    Hs71 p(sum_sq);
    const NlpBounds b = Hs71::Bounds(25, sum_sq);
    const NlpResult cold = solver.Solve(p, b, prev.x);
    const NlpResult warm = solver.Solve(p, b, prev.x, prev.multipliers);
    ASSERT_EQ(cold.status, NlpStatus::kConverged) << cold.message;
    ASSERT_EQ(warm.status, NlpStatus::kConverged) << warm.message;
    EXPECT_TRUE(warm.warm_started);
    EXPECT_LT(warm.iterations, cold.iterations);
    EXPECT_LE(warm.iterations, cold.iterations / 2) << "cold " << cold.iterations << ", warm " << warm.iterations;
    EXPECT_LE((warm.x - cold.x).lpNorm<Eigen::Infinity>(), 1e-7);
    EXPECT_NEAR(warm.g[1], sum_sq, 1e-9);
    EXPECT_LE(StationarityResidual(p, warm), 1e-6);
    prev = warm;
  }
}

TEST(NlpSolverReuse, SameResultsAsAFreshSolver) {
  // A solver that solved other problems (same structure: Ipopt's objects are reused; and a different
  // structure in between) gives bit-identical results to a new solver.
  NlpSolver reused(Tight());
  Hs71 hs40;
  ExpectHs71(hs40, reused.Solve(hs40, Hs71::Bounds(), Hs71::Start()), 1e-6);
  Rosenbrock rb;
  ASSERT_TRUE(reused.Solve(rb, NlpBounds::Unbounded(2, 0), Eigen::Vector2d(-1.2, 1)).converged());
  ExpectHs71(hs40, reused.Solve(hs40, Hs71::Bounds(), Hs71::Start()), 1e-6);

  // Same structure, other values: sum of squares 38 and x ≤ 4.5 (which binds: x2* = 4.74 above).
  Hs71 hs38(38);
  NlpBounds b38 = Hs71::Bounds(25, 38);
  b38.x_upper.setConstant(4.5);
  const NlpResult a = reused.Solve(hs38, b38, Hs71::Start().cwiseMin(4.5));
  NlpSolver fresh(Tight());
  const NlpResult f = fresh.Solve(hs38, b38, Hs71::Start().cwiseMin(4.5));
  ASSERT_EQ(a.status, NlpStatus::kConverged) << a.message;
  EXPECT_EQ(a.iterations, f.iterations);
  EXPECT_EQ(a.x, f.x);
  EXPECT_EQ(a.multipliers.lambda, f.multipliers.lambda);
  EXPECT_EQ(a.multipliers.z_upper, f.multipliers.z_upper);
  EXPECT_NEAR(a.g[1], 38, 1e-9);
  EXPECT_LE(a.x.maxCoeff(), 4.5);

  // A fixed variable at another value (same pattern of bounds): x1 = 1.2 instead of 1.
  NlpBounds fixed = Hs71::Bounds();
  fixed.x_upper[0] = 1;
  ASSERT_TRUE(reused.Solve(hs40, fixed, Hs71::Start()).converged());
  fixed.x_lower[0] = fixed.x_upper[0] = 1.2;
  const NlpResult fx = reused.Solve(hs40, fixed, Hs71::Start());
  ASSERT_EQ(fx.status, NlpStatus::kConverged) << fx.message;
  EXPECT_EQ(fx.x[0], 1.2);
  EXPECT_NEAR(fx.g[1], 40, 1e-9);
  NlpSolver fresh_fixed(Tight());
  EXPECT_EQ(fresh_fixed.Solve(hs40, fixed, Hs71::Start()).x, fx.x);

  // The reuse switch changes nothing but time.
  NlpOptions o = Tight();
  o.reuse_structure = false;
  NlpSolver rebuilt(o);
  ASSERT_TRUE(rebuilt.Solve(hs40, Hs71::Bounds(), Hs71::Start()).converged());
  const NlpResult c = rebuilt.Solve(hs38, b38, Hs71::Start().cwiseMin(4.5));
  EXPECT_EQ(c.x, f.x);
  EXPECT_EQ(c.iterations, f.iterations);
}

TEST(NlpSolverThreads, OneSolverPerThreadMatchesSerial) {
  // Each thread runs its own continuation (warm starts) with its own solver; the results must be
  // bit-identical to the same continuation run serially.
  constexpr int kThreads = 4, kSteps = 6;
  const auto run = [](int t) {
    NlpSolver solver(Tight());
    std::vector<NlpResult> out;
    Hs71 p0(38 + t);
    out.push_back(solver.Solve(p0, Hs71::Bounds(25, 38 + t), Hs71::Start()));
    for (int k = 1; k < kSteps; ++k) {
      const double s = 38 + t + 0.2 * k;
      Hs71 p(s);
      out.push_back(solver.Solve(p, Hs71::Bounds(25, s), out.back().x, out.back().multipliers));
    }
    return out;
  };
  std::vector<std::vector<NlpResult>> serial, parallel(kThreads);
  for (int t = 0; t < kThreads; ++t) serial.push_back(run(t));
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t) threads.emplace_back([&, t] { parallel[t] = run(t); });
  for (std::thread& th : threads) th.join();
  for (int t = 0; t < kThreads; ++t)
    for (int k = 0; k < kSteps; ++k) {
      SCOPED_TRACE(::testing::Message() << "thread " << t << " step " << k);
      ASSERT_EQ(serial[t][k].status, NlpStatus::kConverged) << serial[t][k].message;
      EXPECT_EQ(parallel[t][k].status, serial[t][k].status);
      EXPECT_EQ(parallel[t][k].iterations, serial[t][k].iterations);
      EXPECT_EQ(parallel[t][k].x, serial[t][k].x);
      EXPECT_EQ(parallel[t][k].multipliers.lambda, serial[t][k].multipliers.lambda);
    }
}

TEST(NlpOutput, SilentByDefaultAndNeverOnStdout) {
  Hs71 p;
  {
    NlpSolver solver;
    ::testing::internal::CaptureStdout();
    ::testing::internal::CaptureStderr();
    const NlpResult r = solver.Solve(p, Hs71::Bounds(), Hs71::Start());
    const std::string out = ::testing::internal::GetCapturedStdout();
    const std::string err = ::testing::internal::GetCapturedStderr();
    EXPECT_TRUE(r.converged());
    EXPECT_EQ(out, "");
    EXPECT_EQ(err, "");
  }
  {
    NlpOptions o;
    o.print_level = 5;
    NlpSolver solver(o);
    ::testing::internal::CaptureStdout();
    ::testing::internal::CaptureStderr();
    const NlpResult r = solver.Solve(p, Hs71::Bounds(), Hs71::Start());
    const std::string out = ::testing::internal::GetCapturedStdout();
    const std::string err = ::testing::internal::GetCapturedStderr();
    EXPECT_TRUE(r.converged());
    EXPECT_EQ(out, "");
    EXPECT_NE(err.find("EXIT: Optimal Solution Found"), std::string::npos) << err;
    EXPECT_EQ(err.find("Ipopt is released as open source"), std::string::npos) << "banner printed";
  }
}

/// The library file that the process-wide symbol lookup binds `name` to (libipopt's and MUMPS's own
/// calls of it bind the same way), or "" if none defines it.
std::string BoundIn(const char* name) {
  Dl_info info{};
  void* f = dlsym(RTLD_DEFAULT, name);
  return f && dladdr(f, &info) && info.dli_fname ? info.dli_fname : "";
}

TEST(NlpOverheads, IpoptAndMumpsCallTheProgramsReplacements) {
  // nlp.cpp replaces Ipopt's getrusage clocks and MUMPS 5.5's per-call save-size estimate (the
  // corridor's main overheads); libipopt and MUMPS call them through their PLTs, so the replacements
  // work only while the program exports them ahead of the libraries (a hidden-visibility or
  // --exclude-libs link would silently bring the overheads back).
  for (const char* name : {"_ZN5Ipopt7CpuTimeEv", "_ZN5Ipopt7SysTimeEv"}) {
    const std::string where = BoundIn(name);
    EXPECT_NE(where, "") << name;
    EXPECT_EQ(where.find("libipopt"), std::string::npos) << name << " binds to " << where;
  }
  // Replaced only for MUMPS 5.5.x (Debian 12's libdmumps_seq-5.5.so; src/CMakeLists.txt).
  const std::string mumps = BoundIn("__dmumps_save_restore_MOD_dmumps_compute_memory_save");
  EXPECT_EQ(mumps.find("-5.5."), std::string::npos) << "MUMPS 5.5's own estimate is called: " << mumps;
}

TEST(NlpCallbacks, ExceptionReachesTheCallerAndTheSolverStaysUsable) {
  class Throws : public Hs71 {
   public:
    void Jacobian(const Vec& x, Eigen::Ref<MatrixXd> j) override {
      if (++calls_ == 3) throw std::runtime_error("model evaluation failed");
      Hs71::Jacobian(x, j);
    }
    int calls_ = 0;
  } bad;
  NlpSolver solver(Tight());
  try {
    solver.Solve(bad, Hs71::Bounds(), Hs71::Start());
    ADD_FAILURE() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "model evaluation failed");
  }
  EXPECT_EQ(bad.calls_, 3);  // no call after the throw
  Hs71 good;
  ExpectHs71(good, solver.Solve(good, Hs71::Bounds(), Hs71::Start()), 1e-6);
}

/// Expects std::invalid_argument whose message contains `what`.
template <class F>
void ExpectInvalid(F&& f, const std::string& what) {
  try {
    f();
    ADD_FAILURE() << "no exception; expected one mentioning \"" << what << "\"";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
  }
}

TEST(NlpInput, BadSizesBoundsAndStartsAreRejected) {
  Hs71 p;
  NlpSolver solver;
  const NlpBounds good = Hs71::Bounds();
  const VectorXd x0 = Hs71::Start();
  ExpectInvalid([&] { solver.Solve(p, good, VectorXd::Ones(3)); }, "x0: expected size 4, got 3");
  VectorXd nan_x0 = x0;
  nan_x0[2] = std::nan("");
  ExpectInvalid([&] { solver.Solve(p, good, nan_x0); }, "x0[2]");
  VectorXd inf_x0 = x0;
  inf_x0[1] = kInf;
  ExpectInvalid([&] { solver.Solve(p, good, inf_x0); }, "x0[1]");

  NlpBounds b = good;
  b.x_lower.resize(3);
  ExpectInvalid([&] { solver.Solve(p, b, x0); }, "bounds.x_lower: expected size 4, got 3");
  b = good;
  b.g_upper.resize(1);
  ExpectInvalid([&] { solver.Solve(p, b, x0); }, "bounds.g_upper: expected size 2, got 1");
  b = good;
  b.x_lower[1] = 6;
  ExpectInvalid([&] { solver.Solve(p, b, x0); }, "bounds.x_lower[1] = 6 > bounds.x_upper[1] = 5");
  b = good;
  b.g_lower[1] = 41;
  ExpectInvalid([&] { solver.Solve(p, b, x0); }, "bounds.g_lower[1]");
  b = good;
  b.x_upper[3] = std::nan("");
  ExpectInvalid([&] { solver.Solve(p, b, x0); }, "bounds.x_upper[3]: is NaN");
  b = good;
  b.x_lower[0] = kInf;
  ExpectInvalid([&] { solver.Solve(p, b, x0); }, "a lower bound must be < +infinity");
  b = good;
  b.g_upper[0] = -kInf;
  ExpectInvalid([&] { solver.Solve(p, b, x0); }, "an upper bound must be > -infinity");

  NlpMultipliers w{VectorXd::Zero(2), VectorXd::Zero(4), VectorXd::Zero(4)};
  NlpMultipliers bad = w;
  bad.lambda.resize(3);
  ExpectInvalid([&] { solver.Solve(p, good, x0, bad); }, "warm_start.lambda: expected size 2, got 3");
  bad = w;
  bad.z_upper.resize(2);
  ExpectInvalid([&] { solver.Solve(p, good, x0, bad); }, "warm_start.z_upper: expected size 4, got 2");
  bad = w;
  bad.z_lower[2] = -1;
  ExpectInvalid([&] { solver.Solve(p, good, x0, bad); }, "warm_start.z_lower[2] = -1");
  bad = w;
  bad.lambda[0] = std::nan("");
  ExpectInvalid([&] { solver.Solve(p, good, x0, bad); }, "warm_start.lambda");

  Hs71 no_hessian(40, false);
  NlpOptions o;
  o.hessian = NlpHessian::kExact;
  NlpSolver exact(o);
  ExpectInvalid([&] { exact.Solve(no_hessian, good, x0); }, "NlpOptions::hessian");

  class Empty : public Rosenbrock {
   public:
    int NumVariables() const override { return 0; }
  } empty;
  ExpectInvalid([&] { solver.Solve(empty, NlpBounds::Unbounded(0, 0), VectorXd()); }, "NumVariables");

  // Nothing was solved: the solver still works.
  ExpectHs71(p, solver.Solve(p, good, x0), 1e-6);
}

TEST(NlpInput, OptionsValidateNamesTheField) {
  const auto check = [](auto mutate, const std::string& field, bool validate = true) {
    NlpOptions o;
    mutate(o);
    if (validate) ExpectInvalid([&] { o.Validate(); }, field);
    ExpectInvalid([&] { NlpSolver s(o); }, field);
  };
  check([](NlpOptions& o) { o.tolerance = 0; }, "NlpOptions::tolerance");
  check([](NlpOptions& o) { o.tolerance = std::nan(""); }, "NlpOptions::tolerance");
  check([](NlpOptions& o) { o.constraint_tolerance = -1; }, "NlpOptions::constraint_tolerance");
  check([](NlpOptions& o) { o.dual_tolerance = 0; }, "NlpOptions::dual_tolerance");
  check([](NlpOptions& o) { o.complementarity_tolerance = kInf; }, "NlpOptions::complementarity_tolerance");
  check([](NlpOptions& o) { o.max_iterations = -1; }, "NlpOptions::max_iterations");
  check([](NlpOptions& o) { o.mu_init = 0; }, "NlpOptions::mu_init");
  check([](NlpOptions& o) { o.warm_start.bound_push = 0.5; }, "NlpOptions::warm_start.bound_push");
  check([](NlpOptions& o) { o.warm_start.mult_bound_push = 0; }, "NlpOptions::warm_start.mult_bound_push");
  check([](NlpOptions& o) { o.warm_start.mu_init = -1; }, "NlpOptions::warm_start.mu_init");
  check([](NlpOptions& o) { o.print_level = 13; }, "NlpOptions::print_level");
  // Raw Ipopt options are checked by Ipopt, when the solver is made.
  check([](NlpOptions& o) { o.ipopt_options["no_such_option"] = 1.0; }, "\"no_such_option\"", false);
  check([](NlpOptions& o) { o.ipopt_options["linear_solver"] = std::string("nonsense"); }, "\"linear_solver\"",
        false);
  check([](NlpOptions& o) { o.ipopt_options["linear_solver"] = std::string("ma97"); }, "can only be \"mumps\"", false);
  check([](NlpOptions& o) { o.ipopt_options["max_iter"] = 1.5; }, "\"max_iter\"", false);  // an integer option
  check([](NlpOptions& o) { o.ipopt_options[""] = 1; }, "empty option name");
  EXPECT_NO_THROW(NlpOptions().Validate());

  // Valid raw options are applied: max_iter 2 ends the solve at two iterations.
  NlpOptions o;
  o.ipopt_options["max_iter"] = 2;
  o.ipopt_options["linear_solver"] = std::string("mumps");
  NlpSolver solver(o);
  Rosenbrock p;
  const NlpResult r = solver.Solve(p, NlpBounds::Unbounded(2, 0), Eigen::Vector2d(-1.2, 1));
  EXPECT_EQ(r.status, NlpStatus::kMaxIterations);
  EXPECT_EQ(r.iterations, 2);
}

TEST(NlpNames, EveryEnumHasAName) {
  EXPECT_STREQ(ToString(NlpStatus::kConverged), "converged");
  EXPECT_STREQ(ToString(NlpStatus::kInfeasible), "infeasible");
  EXPECT_STREQ(ToString(NlpStatus::kMaxIterations), "max_iterations");
  EXPECT_STREQ(ToString(NlpHessian::kLimitedMemory), "limited-memory");
  EXPECT_STREQ(ToString(NlpBarrier::kAdaptive), "adaptive");
}

}  // namespace
}  // namespace tiltrotor
