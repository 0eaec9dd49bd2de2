#pragma once
// The chain rule of a sampled trajectory (thesis 4.3, 5.2.2), factored: the one implementation
// behind sampleTrajectory (the followers, tests) and the leader problem's evaluation. Internal to
// planner/.
//
// Sample s of element j has d(x, y, z, yaw)_s/dx = J4(s) · Jpost(j) + (its own columns): J4 the
// first four columns of propagate's Jacobian at the sample, Jpost(j) the state's Jacobian after
// element j's migration (4 × (5j + 1): the state at element j's start depends on elements 0..j−1
// and on α_j), the own columns propagate's last four, in element j's (v_t, v_n, ω, Δt) columns
// (Δt's scaled by the sample's fraction k/K of the element). Keeping the factors instead of the
// product lets the leader contract with J4 first (a 4-vector per sample, then one pass over
// Jpost(j) per element instead of one per sample); sampleTrajectory multiplies them out.

#include <Eigen/Core>
#include <cmath>
#include <cstddef>
#include <vector>

#include "vleader/planner/control_element.hpp"
#include "vleader/planner/kinematics.hpp"

namespace vleader {

/// R(a), the plane rotation by a, and dR/da (the migration, thesis 5.2.2; the followers' offsets,
/// thesis 5.2.3).
inline Eigen::Matrix2d rot2(double a) {
  Eigen::Matrix2d r;
  r << std::cos(a), -std::sin(a), std::sin(a), std::cos(a);
  return r;
}
inline Eigen::Matrix2d drot2(double a) {
  Eigen::Matrix2d r;
  r << -std::sin(a), -std::cos(a), std::cos(a), -std::sin(a);
  return r;
}

/// Start of element j's Jpost (4 × (5j + 1), column-major) in TrajectoryChain::jac_post.
/// The k-th sample after the start (k < 0: the start) as a fraction of its element's duration:
/// (k mod K + 1) / K, 0 for the start.
inline double sampleFraction(int k, int samples_per_element) {
  return k < 0 ? 0.0 : static_cast<double>(k % samples_per_element + 1) / samples_per_element;
}

inline size_t postOffset(int j) { return 4 * (static_cast<size_t>(kElementVars) * j * (j - 1) / 2 + j); }

struct ChainOptions {
  int samples_per_element = 4;  ///< K: samples at τ = Δt·k/K, k = 1..K
  bool include_start = true;    ///< the start (after element 0's migration) is sample 0, J4 = I
  bool migrations = true;       ///< α at element starts (the leader); followers have none
  bool jacobian = true;
};

/// The samples and the factors of their Jacobian. The buffers are resized, never shrunk, so one
/// object reused across evaluations allocates once.
struct TrajectoryChain {
  std::vector<Pose> poses;        ///< per sample
  std::vector<Pose> post_poses;   ///< per element: its start after its migration
  std::vector<char> migrates;     ///< per element: α ≠ 0 (and migrations on)
  std::vector<double> alpha_sum;  ///< per sample: Σ α of elements 0..element(s)
  std::vector<double> jp;         ///< per sample: propagate's 4 × 8 Jacobian, column-major
  std::vector<double> jac_post;   ///< per element j at postOffset(j): Jpost(j)
  std::vector<double> jac_state;  ///< 4 × n: the running state Jacobian (columns past the element 0)
  int samples_per_element = 0;
  bool include_start = true;
  /// Sample s's element and its fraction k/K of the element (the start sample: element 0, 0).
  int elementOf(int s) const {
    const int k = include_start ? s - 1 : s;
    return k < 0 ? 0 : k / samples_per_element;
  }
  double fractionOf(int s) const { return sampleFraction(include_start ? s - 1 : s, samples_per_element); }
  const double* jpOf(int s) const { return jp.data() + 32 * static_cast<size_t>(s); }
  const double* postOf(int j) const { return jac_post.data() + postOffset(j); }
};

/// Samples `elements` from `start` into `chain` (poses, Σα and, with options.jacobian, the factors).
void sampleChain(const Pose& start, const std::vector<ControlElement>& elements, const MigrationModel& migration,
                 const ChainOptions& options, TrajectoryChain& chain);

}  // namespace vleader
