#pragma once
// A first-order optimality check of any backend's result (private to planner/): multipliers
// estimated at x from the active rows and bounds, by the least-squares problem
//   min ½ ‖∇f − Aᵀλ‖²  with λ sign-correct for each active inequality (free for equalities),
// solved as a QP by the dense Goldfarb–Idnani solver. Backends that report no multipliers
// (SLSQP) or report them in their own scaling (Ipopt) are judged by it: a `success` far from
// stationarity is not one.

#include <Eigen/Core>

#include "vleader/planner/nlp.hpp"

namespace vleader {

/// The residuals at x, scaled as vleader's SQP scales its own (nlp_solver_sqp.cpp); a row or bound
/// within `active_tolerance` of its bound is active. Complementarity is 0 by construction.
KktResidual estimateKkt(const NlpProblem& problem, const Eigen::VectorXd& x, double active_tolerance);

/// Stationarity above this is not a solution, whatever the backend said (a residual 1000 times
/// the acceptable tolerance: backends scale their own tests differently, so only a gross miss
/// is overruled).
constexpr double kStationarityLimit = 1e-3;

}  // namespace vleader
