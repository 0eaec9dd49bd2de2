#pragma once
// A dense strictly convex quadratic program and its solver (private to planner/): the QP
// subproblem of the active-set SQP backend (nlp_solver_sqp.cpp).
//
//   min ½ xᵀHx + gᵀx   s.t.   c_l ≤ C x ≤ c_u,   x_l ≤ x ≤ x_u
//
// Solved by the dual active-set method of Goldfarb and Idnani (Math. Programming 27, 1983): it
// starts at the unconstrained minimum and adds the most violated constraint at a time, keeping
// the factorisation Jᵀ N = [R; 0] (J = L⁻ᵀQ, H = LLᵀ) up to date (a Householder reflection per
// added constraint, Givens rotations per dropped one), so a QP with n variables and q active
// constraints costs O(n³ + q n²) — no more than the Cholesky
// factorisation for the few active rows of an SQP step. Infinite bounds (|bound| ≥ 1e19) are
// absent; c_l = c_u is an equality.

#include <Eigen/Core>
#include <vector>

namespace vleader {

struct DenseQp {
  Eigen::MatrixXd H;  ///< n × n, symmetric positive definite
  Eigen::VectorXd g;  ///< n
  Eigen::MatrixXd C;  ///< m × n
  Eigen::VectorXd c_l, c_u;
  Eigen::VectorXd x_l, x_u;
  /// Optional guess of the variable bounds active at the solution (n entries: −1 lower, +1 upper,
  /// 0 neither; empty: none), e.g. the previous SQP iteration's. The guessed variables are held at
  /// their bounds and the smaller QP of the others is solved; its solution is the QP's when every
  /// held bound's multiplier has the sign of an active bound (strict convexity: the KKT point is
  /// unique), else the wrong ones are released and the QP solved again (at worst in full).
  std::vector<signed char> bound_guess;
  /// Optional guess of the rows active at the solution (m entries: −1 at c_l, +1 at c_u, 0
  /// neither; empty: none), e.g. the previous SQP iteration's. The QP whose guessed rows (and
  /// equalities) hold as equalities is solved directly; its solution is the QP's when every other
  /// row and bound is met and every guessed row's multiplier has its side's sign (strict
  /// convexity: the KKT point is unique), else the dual method solves the QP from its start.
  std::vector<signed char> row_guess;
};

enum class DenseQpStatus { Optimal, Infeasible, NotConvex, MaxIterations };

struct DenseQpResult {
  DenseQpStatus status = DenseQpStatus::Infeasible;
  Eigen::VectorXd x;
  /// Multipliers with H x + g = Cᵀ y + z: y_i ≥ 0 at an active lower bound of row i, ≤ 0 at an
  /// active upper bound, 0 for inactive rows; z likewise for the variable bounds.
  Eigen::VectorXd y, z;
  int iterations = 0;  ///< constraints added or dropped
};

/// `feasibility_tolerance`: a constraint violated by less than this counts as met.
DenseQpResult solveDenseQp(const DenseQp& qp, double feasibility_tolerance = 1e-9, int max_iterations = 0);

}  // namespace vleader
