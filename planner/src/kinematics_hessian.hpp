#pragma once
// Second derivatives of the sampled trajectory's two maps (thesis 4.3's closed-form motion, thesis
// 5.2.2's migration), contracted with a covector: what the leader's exact Lagrangian Hessian
// chains through (leader_hessian.cpp). Internal to planner/.

#include <Eigen/Core>

#include "vleader/planner/control_element.hpp"
#include "vleader/planner/kinematics.hpp"

namespace vleader {

/// S''(φ) and C''(φ) of sincTerms' S(φ) = sin φ/φ, C(φ) = (1 − cos φ)/φ (series near 0, where the
/// closed forms lose digits to cancellation as ε/φ³).
void sincSecondTerms(double phi, double& S2, double& C2);

/// Σ_r μ_r ∇² propagate_r: the second derivative of μ · (x, y, z, yaw) after holding (v_t, v_n, ω)
/// for τ from `start`, in propagate's Jacobian variables (x0, y0, z0, yaw0, v_t, v_n, ω, τ).
Eigen::Matrix<double, 8, 8> propagateHessian(const Pose& start, double vt, double vn, double omega, double tau,
                                             const double* mu);

/// c · ∇² of the migrated position P' = P + (I − R(α)) R(θ) c (thesis 5.2.2) in (θ, α): the only
/// second derivatives of the migration (z is untouched, θ' = θ + α is linear). `c_xy` is the
/// covector on P'.xy.
Eigen::Matrix2d migrateHessian(double yaw, double alpha, const MigrationModel& model, const Eigen::Vector2d& c_xy);

}  // namespace vleader
