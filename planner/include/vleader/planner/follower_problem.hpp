#pragma once
// A follower's short problem (thesis 4.5): N elements of fixed Δt with
// controls (v_t, v_n, ω) — no α, followers do not migrate. Decision vector: [v_t, v_n, ω] per
// element (3N).

#include <Eigen/Core>
#include <vector>

#include "vleader/planner/control_element.hpp"
#include "vleader/planner/flight_volume.hpp"
#include "vleader/planner/nlp.hpp"
#include "vleader/planner/planner_settings.hpp"

namespace vleader {

class DistanceField;

struct FollowerProblemSetup {
  Pose start;              ///< the follower's pose now
  ControlElement current;  ///< controls flown just before (acceleration limits of element 0)
  int horizon = 6;         ///< N
  double dt = 0.25;        ///< Δt of every element (the MPC step)
  /// Desired positions at t = Δt·k, k = 1..N, from the leader's current plan and this follower's
  /// curvilinear offset (thesis 4.5).
  std::vector<Eigen::Vector3d> desired;
  /// The leader's controls adapted to this follower's offset, per element (reference of the
  /// control-difference term: on a curve of curvature κ, v_t(1 − qκ); thesis 4.5).
  std::vector<ControlElement> reference;
  const DistanceField* field = nullptr;  ///< known obstacles (must outlive the problem)
  /// Other robots' predicted positions at t = Δt·k, k = 1..N: others[i][k-1].
  std::vector<std::vector<Eigen::Vector3d>> others;
  FollowerSettings settings;
  MotionLimits limits;
  double robot_radius = 0.15;
  double safety_distance = 0.2;
  double min_separation = 0.3;
  FlightVolume flight_volume;  ///< the box the follower's body stays in (flight_volume.hpp)
  int samples_per_element = 2;  ///< obstacle samples per element (at τ = Δt·k/K, k = 1..K)
};

struct FollowerTerms {
  double obstacle = 0, formation = 0, curvature = 0, control = 0;
  double total = 0;
};

/// Objective: w_o · (smooth max of obstacle penalties over the samples, where the other robots'
/// predicted positions count as obstacles too) + w_f · Σ_k |P_k − D_k|² + w_c · Σ |ω_k| Δt
/// + w_u · Σ_k ((v_t − v_t,ref)² + (v_n − v_n,ref)² + (ω − ω_ref)²).
/// Constraints: obstacle clearance ≥ safety distance at every sample; |P_k − O_ik| ≥ min
/// separation for every other robot i and k; |P_k − D_k|² ≤ max_deviation²; acceleration limits
/// between consecutive elements (and from `current`).
class FollowerProblem : public NlpProblem {
 public:
  explicit FollowerProblem(FollowerProblemSetup setup);
  int numVariables() const override;
  int numConstraints() const override;
  void bounds(Eigen::VectorXd& x_l, Eigen::VectorXd& x_u, Eigen::VectorXd& g_l,
              Eigen::VectorXd& g_u) const override;
  const std::vector<std::pair<int, int>>& jacobianStructure() const override;
  void evaluate(const Eigen::VectorXd& x, bool derivatives, NlpEvaluation& out) const override;
  FollowerTerms terms(const Eigen::VectorXd& x) const;
  /// The smallest obstacle clearance minus the safety distance over the samples (< 0: too close).
  double clearanceMargin(const Eigen::VectorXd& x) const;
  const FollowerProblemSetup& setup() const { return setup_; }

  /// Elements (α = 0, Δt = setup.dt) from a decision vector, and back.
  std::vector<ControlElement> elements(const Eigen::VectorXd& x) const;
  Eigen::VectorXd pack(const std::vector<ControlElement>& elements) const;

 private:
  FollowerProblemSetup setup_;
  std::vector<std::pair<int, int>> structure_;
};

/// The controls of `current` brought to zero as fast as the acceleration limits allow, over n
/// elements of Δt (thesis 5.2.1: "forces ... to a hover as soon as possible").
std::vector<ControlElement> brakingPlan(const ControlElement& current, const MotionLimits& limits, int n,
                                        double dt);

/// When no plan meets every constraint: the one that keeps clearance best (obstacles are the hard
/// rule, thesis 4.5), among those the one closest to feasible; the first of equals.
std::vector<ControlElement> safestPlan(const FollowerProblem& problem,
                                       const std::vector<std::vector<ControlElement>>& plans);

}  // namespace vleader
