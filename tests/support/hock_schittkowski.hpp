#pragma once
// Problems 1–119 of Hock & Schittkowski (1981), "Test Examples for Nonlinear Programming Codes",
// as vleader::NlpProblem: an outside test set for the solver backends with published starting
// points, bounds, optimal values and optimal points.
//
// The collection's conventions carry over: inequalities are g(x) ≥ 0 (g_l = 0, g_u = +∞),
// equalities h(x) = 0 (g_l = g_u = 0); rows appear in the order of the book. Absent bounds are
// ±1e20, which every backend reads as infinite (Ipopt from 1e19 on, the SQP and SLSQP likewise).

#include <Eigen/Core>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "vleader/planner/nlp.hpp"

namespace vleader::test {

inline constexpr double kHsInfinity = 1e20;

/// Fills f, ∇f (n), g (m) and the dense Jacobian ∂g/∂x (m × n) at x; the outputs come in zeroed
/// and sized, so a problem sets only its non-zero entries.
using HsEvaluator = std::function<void(const Eigen::VectorXd& x, double& f, Eigen::VectorXd& df,
                                       Eigen::VectorXd& g, Eigen::MatrixXd& dg)>;

/// Fills ∇²f (hf, n × n) and each row's ∇²g_i (hg[i], n × n) at x: the exact second
/// derivatives, derived from the book's formulas. The outputs come in zeroed and sized, so a
/// problem sets only its non-zero entries (both triangles).
using HsHessian =
    std::function<void(const Eigen::VectorXd& x, Eigen::MatrixXd& hf, std::vector<Eigen::MatrixXd>& hg)>;

/// One problem of the collection. Its Jacobian structure is dense (row-major, all m × n entries):
/// the problems are tiny and a dense structure leaves no sparsity pattern to get wrong.
class HockSchittkowskiProblem : public NlpProblem {
 public:
  /// Problem `number` with n variables and m rows, all of them g(x) ≥ 0 until equality() says
  /// otherwise; no variable bounds.
  HockSchittkowskiProblem(int number, int n, int m);

  int numVariables() const override { return n_; }
  int numConstraints() const override { return m_; }
  void bounds(Eigen::VectorXd& x_l, Eigen::VectorXd& x_u, Eigen::VectorXd& g_l,
              Eigen::VectorXd& g_u) const override;
  const std::vector<std::pair<int, int>>& jacobianStructure() const override { return structure_; }
  void evaluate(const Eigen::VectorXd& x, bool derivatives, NlpEvaluation& out) const override;
  /// σ ∇²f + Σ λ_i ∇²g_i from `hessian`; false when it is not set.
  bool lagrangianHessian(const Eigen::VectorXd& x, double sigma, const Eigen::VectorXd& lambda,
                         Eigen::MatrixXd& h) const override;
  /// ∇²f and every ∇²g_i at x (`hessian` set), for the tests of the second derivatives.
  void secondDerivatives(const Eigen::VectorXd& x, Eigen::MatrixXd& hf,
                         std::vector<Eigen::MatrixXd>& hg) const;

  /// Makes row i an equality h_i(x) = 0.
  void equality(int i) { gu[i] = 0.0; }

  int number;
  Eigen::VectorXd x0, xl, xu, gl, gu;
  double f_star = 0.0;     ///< published optimal value
  Eigen::VectorXd x_star;  ///< published optimal point
  /// Relative accuracy of the published f* and x*: 1e-12 where they are exact expressions,
  /// else set from the number of digits the book gives.
  double star_tolerance = 1e-12;
  /// Where the published x* sits off an active row by more than its digits suggest (rows of
  /// order 1e3 and more, x* to 6–7 digits): how far (absolute), on either side. Rows that near
  /// count as active when x* is checked for a KKT point, and a violation that small is allowed.
  double x_star_slack = 0.0;
  /// False where the optimum is no KKT point (a constraint qualification fails there).
  bool kkt_at_star = true;
  /// True where a backend's result may lie below f* without a porting error: the book's x* is no
  /// minimum (47), or a violation too small to count buys a visible decrease (13).
  bool lower_values_possible = false;
  std::string note;  ///< why a problem is special, for the result tables
  HsEvaluator eval;
  HsHessian hessian;  ///< every problem of the collection has one

 private:
  int n_, m_;
  std::vector<std::pair<int, int>> structure_;
};

/// Problems 1 to 60, in order (built once).
const std::vector<HockSchittkowskiProblem>& hockSchittkowskiProblems();

/// Problems 61 to 119, in order, without those hockSchittkowskiSkipped61To119() lists (built
/// once; hock_schittkowski_61_119.cpp). Their derivatives come from a forward-mode evaluation of
/// the book's formulas (exact, no differencing).
const std::vector<HockSchittkowskiProblem>& hockSchittkowskiProblems61To119();

/// The numbers between 61 and 119 not ported, each with the reason.
const std::vector<std::pair<int, std::string>>& hockSchittkowskiSkipped61To119();

}  // namespace vleader::test
