#pragma once
// A first-order optimality check of any backend's result (private to planner/): multipliers
// estimated at x for the rows and bounds near enough to matter, by the least-squares problem
//   min ‖∇f − Aᵀλ‖² / (S L_s)² + Σ_k (slack_k λ_k)² / (C L_c)²  with λ sign-correct for each
// inequality (free for equalities), S and C the scales of stationarity and complementarity
// below, L_s and L_c their limits (kStationarityLimit, kComplementarityLimit), solved
// as a QP by the dense Goldfarb–Idnani solver. No distance decides which rows are active: a row
// a little inside its bound may carry a multiplier, and pays for it in complementarity, as an
// interior point's weakly active rows do (slack ≈ μ / multiplier). Backends that report no
// multipliers (SLSQP) or report them in their own scaling (Ipopt) are judged by it: a `success`
// far from stationarity or complementarity is not one.

#include <Eigen/Core>

#include "vleader/planner/nlp.hpp"

namespace vleader {

/// The residuals at x, scaled as vleader's SQP scales its own (nlp_solver_sqp.cpp: stationarity
/// by max(1, |∇f|∞, |Aᵀλ|∞), complementarity by C = max(1, |f|)). A row or bound within
/// `active_tolerance` · max(1, |bound|) of its bound, or within
/// (L_c / L_s) · C · |∇g_i|∞ / max(1, |∇f|∞) (the farthest a multiplier within the
/// complementarity limit can still matter), may carry a multiplier; the others' are 0.
KktResidual estimateKkt(const NlpProblem& problem, const Eigen::VectorXd& x, double active_tolerance);

/// Stationarity above this is not a solution, whatever the backend said (a residual 10 times the
/// default acceptable tolerance: backends scale their own tests differently, so only a gross miss
/// is overruled).
constexpr double kStationarityLimit = 1e-3;
/// Complementarity above this is not a solution either: the level vleader's SQP holds its own
/// `acceptable` to (the default acceptable tolerance). An interior point's weakly active row
/// keeps |λ| · slack ≈ μ, far below it; a larger product means a row well inside its bound
/// carries a multiplier it cannot have at a KKT point.
constexpr double kComplementarityLimit = 1e-4;

}  // namespace vleader
