#pragma once
// The leader's problem over the extended MPC vector (thesis 4.1, 4.4, 5.2, 5.3; DESIGN §2):
// N elements of fixed duration then M of variable duration, each (α, v_t, v_n, ω, Δt).

#include <Eigen/Core>
#include <vector>

#include "vleader/planner/control_element.hpp"
#include "vleader/planner/formation_geometry.hpp"
#include "vleader/planner/nlp.hpp"
#include "vleader/planner/planner_settings.hpp"

namespace vleader {

class DistanceField;

struct LeaderProblemSetup {
  Pose start;
  ControlElement current;  ///< controls flown just before (acceleration limits of element 0)
  Eigen::Vector3d goal = Eigen::Vector3d::Zero();
  double goal_tolerance = 0.3;
  int fixed_elements = 6;     ///< N (their Δt is settings.dt)
  int variable_elements = 10; ///< M
  const DistanceField* field = nullptr;  ///< the obstacles known now (must outlive the problem)
  FormationGeometry formation;           ///< current offsets and migration model
  LeaderSettings settings;
  MotionLimits limits;
  double robot_radius = 0.15;
  double safety_distance = 0.2;
};

/// The value of every objective term, unweighted (objectives.csv, summaries).
struct LeaderTerms {
  double obstacle = 0, curvature = 0, length = 0, time = 0, goal = 0, rotation = 0;
  double total = 0;  ///< weighted sum = the objective
};

class LeaderProblem : public NlpProblem {
 public:
  explicit LeaderProblem(LeaderProblemSetup setup);

  int numVariables() const override { return kElementVars * numElements(); }
  int numConstraints() const override;
  void bounds(Eigen::VectorXd& x_l, Eigen::VectorXd& x_u, Eigen::VectorXd& g_l,
              Eigen::VectorXd& g_u) const override;
  const std::vector<std::pair<int, int>>& jacobianStructure() const override { return structure_; }
  void evaluate(const Eigen::VectorXd& x, bool derivatives, NlpEvaluation& out) const override;

  int numElements() const { return setup_.fixed_elements + setup_.variable_elements; }
  const LeaderProblemSetup& setup() const { return setup_; }
  LeaderTerms terms(const Eigen::VectorXd& x) const;

  /// Smooth maneuver indicator s(α) = α²/(α² + ε²), ε = 0.05 rad (the counting threshold).
  static double maneuverIndicator(double alpha, double* derivative = nullptr);
  /// Hover time of a maneuver between speeds v_before and v_after (DESIGN §2).
  double hoverTime(double v_before, double v_after) const;

  /// Constraint index ranges (for diagnostics and tests).
  int numObstacleConstraints() const { return num_samples_; }
  int goalConstraintIndex() const { return num_samples_; }

 private:
  void evaluateImpl(const Eigen::VectorXd& x, bool derivatives, NlpEvaluation& out, LeaderTerms* terms) const;

  LeaderProblemSetup setup_;
  int num_samples_ = 0;
  std::vector<std::pair<int, int>> structure_;
  std::vector<int> obstacle_row_cols_;  ///< number of leading columns each obstacle row uses
};

/// Objective penalty of a clearance c (thesis 4.4): 0 beyond the detection distance D, rising
/// as ((D − c)/(D − s))³ towards and past the safety distance s (C² at D).
double obstaclePenalty(double clearance, double detection, double safety, double* derivative = nullptr);

}  // namespace vleader
