#pragma once
// Closed-form motion under constant controls (docs/architecture.md, thesis 4.3):
//   θ(τ) = θ0 + ωτ,  x(τ) = x0 + (v_t/ω)(sin θ(τ) − sin θ0),
//   y(τ) = y0 − (v_t/ω)(cos θ(τ) − cos θ0),  z(τ) = z0 + v_n τ.
// Written as x = x0 + v_t τ (cos θ0 S(ωτ) − sin θ0 C(ωτ)) with S(φ) = sin φ/φ and
// C(φ) = (1 − cos φ)/φ, both analytic at φ = 0, so the straight line needs no branch that
// would break derivatives.

#include <Eigen/Core>
#include <vector>

#include "vleader/planner/control_element.hpp"

namespace vleader {

/// Pose after holding (v_t, v_n, ω) for τ from `start`.
Pose propagate(const Pose& start, double vt, double vn, double omega, double tau);

/// Same, with the Jacobian of (x, y, z, yaw) with respect to (x0, y0, z0, yaw0, v_t, v_n, ω, τ).
Pose propagate(const Pose& start, double vt, double vn, double omega, double tau,
               Eigen::Matrix<double, 4, 8>& jacobian);

/// S(φ) = sin φ / φ and C(φ) = (1 − cos φ)/φ with their derivatives, series near 0.
void sincTerms(double phi, double& S, double& C, double& dS, double& dC);

/// The virtual leader's migration on its circle (thesis 5.2.2): a rotation by α about the
/// circle centre F = P + R(θ)c, where c is the centre's offset in the leader frame
/// (forward, left). After it, P' = P + (I − R(α))R(θ)c and θ' = θ + α; c stays the same in the
/// new leader frame, and the followers' desired positions stay where they were.
struct MigrationModel {
  Eigen::Vector2d center_offset = Eigen::Vector2d::Zero();
};

Pose migrate(const Pose& pose, double alpha, const MigrationModel& model);

/// Poses sampled along a sequence of elements, with the Jacobian of every sample's
/// (x, y, z, yaw) with respect to every element variable (forward-mode chain rule: the factored
/// one of planner/src/trajectory_chain.hpp, which the leader problem uses directly, multiplied out).
struct SampledTrajectory {
  std::vector<Pose> poses;
  std::vector<int> element;       ///< element index of each sample
  std::vector<double> time;       ///< time of each sample from the trajectory start [s]
  std::vector<double> alpha_sum;  ///< Σ α up to and including the sample's element
  /// Row block 4*s .. 4*s+3 is d(x, y, z, yaw)_s / d x, columns 5*j + ElementVar.
  Eigen::MatrixXd jacobian;
  bool has_jacobian = false;
};

struct SamplingOptions {
  int samples_per_element = 4;  ///< samples at τ = Δt·k/K, k = 1..K (plus the start if include_start)
  bool include_start = true;    ///< the start pose as sample 0 (after a first-element migration)
  bool jacobian = true;
  bool migrations = true;  ///< apply α at element starts (leader); followers have none
};

SampledTrajectory sampleTrajectory(const Pose& start, const std::vector<ControlElement>& elements,
                                   const MigrationModel& migration, const SamplingOptions& options);

/// Pose at time t after the start (migrations applied at element starts; clamped to the end).
Pose poseAt(const Pose& start, const std::vector<ControlElement>& elements, const MigrationModel& migration,
            double t, bool migrations = true);

/// The end pose of the whole sequence.
Pose endPose(const Pose& start, const std::vector<ControlElement>& elements, const MigrationModel& migration,
             bool migrations = true);

}  // namespace vleader
