#pragma once
// An independent first-order optimality check for any NlpProblem: how far x is from being a KKT
// point, whatever a solver says about it. Used to hold the backends to their "success".

#include <Eigen/Core>

#include "vleader/planner/nlp.hpp"

namespace vleader::test {

struct KktCheck {
  /// ‖∇f − Σ λ_i ∇c_i‖∞ / max(1, ‖∇f‖∞) with the best sign-correct multipliers of the active
  /// constraints and bounds: 0 at a KKT point, 1 when the active set explains none of ∇f.
  double stationarity = 0.0;
  int active = 0;  ///< active rows and bounds (an equality counts once)
};

/// Rows and bounds within `active_tolerance` · max(1, |bound|) of a finite bound are active
/// (equalities always); multipliers of inequalities keep their sign (λ ≥ 0 for g ≥ g_l, ≤ 0 for
/// g ≤ g_u), those of equalities are free. Feasibility is not judged here (maxViolation does).
KktCheck checkKkt(const NlpProblem& problem, const Eigen::VectorXd& x, double active_tolerance = 1e-4);

/// min ‖A λ − b‖₂ subject to λ ≥ 0 (Lawson & Hanson, "Solving Least Squares Problems", 1974,
/// the active-set algorithm NNLS).
Eigen::VectorXd nonNegativeLeastSquares(const Eigen::MatrixXd& A, const Eigen::VectorXd& b);

}  // namespace vleader::test
