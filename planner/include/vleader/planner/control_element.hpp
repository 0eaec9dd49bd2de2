#pragma once
// One element of the extended MPC vector (thesis 5.2, figure 8): a rotation maneuver α executed
// at the element's start, then constant controls (v_t, v_n, ω) held for Δt.

#include <Eigen/Core>
#include <vector>

namespace vleader {

struct ControlElement {
  double alpha = 0.0;  ///< rotation maneuver [rad], 0 = none
  double vt = 0.0;     ///< tangential (horizontal forward) speed [m/s]
  double vn = 0.0;     ///< vertical speed [m/s]
  double omega = 0.0;  ///< yaw rate [rad/s]
  double dt = 0.0;     ///< duration [s]
};

/// Index of each variable inside an element's block of the decision vector.
enum ElementVar : int { kAlpha = 0, kVt = 1, kVn = 2, kOmega = 3, kDt = 4, kElementVars = 5 };

/// A robot's pose: position and yaw about +Z (0 along +X).
struct Pose {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  double yaw = 0.0;
};

/// Packs elements as [α, v_t, v_n, ω, Δt] blocks.
Eigen::VectorXd packElements(const std::vector<ControlElement>& elements);
std::vector<ControlElement> unpackElements(const Eigen::VectorXd& x);

/// Total duration Σ Δt_j (without hover times).
double totalDuration(const std::vector<ControlElement>& elements);

}  // namespace vleader
