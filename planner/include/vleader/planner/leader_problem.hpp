#pragma once
// The leader's problem over the extended MPC vector (thesis 4.1, 4.4, 5.2, 5.3):
// N elements of fixed duration then M of variable duration, each (α, v_t, v_n, ω, Δt).

#include <Eigen/Core>
#include <array>
#include <cmath>
#include <memory>
#include <vector>

#include "vleader/planner/control_element.hpp"
#include "vleader/planner/flight_volume.hpp"
#include "vleader/planner/formation_geometry.hpp"
#include "vleader/planner/nlp.hpp"
#include "vleader/planner/planner_settings.hpp"

namespace vleader {

class DistanceField;
class OrientedBox;
class SmoothMax;

/// What one evaluation writes (samples, Jacobian factors, soft-min entries): opaque here,
/// planner/src/leader_data.hpp. Made by LeaderProblem::createData.
struct LeaderData;
struct LeaderDataDeleter {
  void operator()(LeaderData* data) const;
};
using LeaderDataPtr = std::unique_ptr<LeaderData, LeaderDataDeleter>;

/// Half the edge of the goal box the leader's end must reach (thesis 4.4's goal rows): each axis
/// within tolerance/√3, so the box lies inside the tolerance ball.
inline double goalBoxHalfWidth(double goal_tolerance) { return goal_tolerance / std::sqrt(3.0); }

struct LeaderProblemSetup {
  Pose start;
  ControlElement current;  ///< controls flown just before (acceleration limits of element 0)
  Eigen::Vector3d goal = Eigen::Vector3d::Zero();
  double goal_tolerance = 0.3;
  int fixed_elements = 6;                ///< N (their Δt is settings.dt)
  int variable_elements = 10;            ///< M
  const DistanceField* field = nullptr;  ///< the obstacles known now (must outlive the problem)
  FormationGeometry formation;           ///< current offsets and migration model
  LeaderSettings settings;
  MotionLimits limits;
  double robot_radius = 0.15;
  double safety_distance = 0.2;
  /// The box the robots' bodies stay in (flight_volume.hpp); unbounded: no volume rows.
  FlightVolume flight_volume;
  /// Which elements' α is a decision variable; the others are held at 0. The rotation penalty's
  /// ln(|bα|+1) funnel (b = 1000) makes α = 0 a numerically stiff point, so maneuvers are kept or
  /// removed where the initial guess has them (thesis 6.6 behaviour), not invented. Empty: all free.
  std::vector<bool> alpha_free;
  /// α of the elements that are not free (default 0).
  std::vector<double> alpha_fixed;
};

/// The value of every objective term, unweighted (objectives.csv, summaries).
struct LeaderTerms {
  double obstacle = 0, curvature = 0, length = 0, time = 0, goal = 0, rotation = 0;
  double total = 0;  ///< weighted sum = the objective
};

/// Obstacle constraints are one row per (sample, nearby obstacle): the distance to one convex
/// obstacle is smooth, while the distance to the nearest one is not where two are equally near
/// (a corridor's centreline). "Nearby" is decided on a reference trajectory (the initial guess):
/// obstacles within detection distance + `candidate_margin` of its samples (plus the formation's
/// bounding radius for the followers' positions). The planner re-solves with fresh candidates if a
/// result strays near an obstacle that was not one.
///
/// Evaluation is stateless (the model of Crocoddyl's calc/createData): the problem is read-only
/// after construction and an evaluation writes only into a LeaderData, so several threads may
/// evaluate one problem at once. `evaluate(x, d, out, data)` takes the data object explicitly
/// (one per thread, from createData()). The NlpProblem override `evaluate(x, d, out)`, which the
/// three backends call (the interface they share with the follower stays as it is), and
/// `terms(x)` use one data object per thread instead (thread_local in leader_problem.cpp, shared
/// by every LeaderProblem that thread evaluates): an evaluation rewrites every buffer before
/// reading it, so the data object carries nothing from one evaluation, or one problem, to the
/// next, and a solver needs no data of its own. Only a re-entrant call (an evaluation from
/// inside an evaluation on the same thread) would need a data object of its own. The distance
/// field's queries share nothing mutable either (distance_field.cpp).
class LeaderProblem : public NlpProblem {
 public:
  /// `kept_rows`: per element, obstacles that get a constraint row whatever the reference says
  /// (the rows of earlier candidate rounds, so a re-solve cannot slip back into them).
  explicit LeaderProblem(LeaderProblemSetup setup, const std::vector<ControlElement>& reference = {},
                         double candidate_margin = 1.0, const std::vector<std::vector<int>>& kept_rows = {});

  /// Per element, the obstacles with a constraint row (sorted).
  const std::vector<std::vector<int>>& rowObstacles() const { return element_candidates_; }

  int numVariables() const override { return kElementVars * numElements(); }
  int numConstraints() const override;
  void bounds(Eigen::VectorXd& x_l, Eigen::VectorXd& x_u, Eigen::VectorXd& g_l,
              Eigen::VectorXd& g_u) const override;
  const std::vector<std::pair<int, int>>& jacobianStructure() const override { return structure_; }
  /// Evaluates with this thread's data object (the class comment says why that is safe).
  void evaluate(const Eigen::VectorXd& x, bool derivatives, NlpEvaluation& out) const override;
  /// The stateless form: writes only `out` and `data` (one data object per concurrent caller).
  void evaluate(const Eigen::VectorXd& x, bool derivatives, NlpEvaluation& out, LeaderData& data) const;
  /// A data object for evaluate (sized on first use; reusable across evaluations and problems).
  LeaderDataPtr createData() const;
  /// The α entries: the rotation penalty's and the hover time's gradient and convex curvature
  /// (thesis 5.3).
  bool separableTerms(const Eigen::VectorXd& x, Eigen::VectorXd& gradient, Eigen::VectorXd& curvature) const override;
  /// The exact Hessian of σ f + λᵀg (planner/src/leader_hessian.cpp says how, and where a term's
  /// kink gives a one-sided second derivative). Evaluates with derivatives first (this thread's
  /// Hessian workspace), so one call costs about one evaluation plus the second-order sweep.
  bool lagrangianHessian(const Eigen::VectorXd& x, double sigma, const Eigen::VectorXd& lambda,
                         Eigen::MatrixXd& hessian) const override;

  int numElements() const { return setup_.fixed_elements + setup_.variable_elements; }
  const LeaderProblemSetup& setup() const { return setup_; }
  LeaderTerms terms(const Eigen::VectorXd& x) const;
  LeaderTerms terms(const Eigen::VectorXd& x, LeaderData& data) const;
  /// The terms, and the evaluation they came from in `out` (its rows: maxViolation without
  /// evaluating again).
  LeaderTerms terms(const Eigen::VectorXd& x, NlpEvaluation& out) const;
  LeaderTerms terms(const Eigen::VectorXd& x, NlpEvaluation& out, LeaderData& data) const;

  /// Smooth maneuver indicator s(α) = α²/(α² + ε²), ε = 0.05 rad (the counting threshold).
  static double maneuverIndicator(double alpha, double* derivative = nullptr);
  /// Hover time of a maneuver between speeds v_before and v_after (docs/architecture.md).
  double hoverTime(double v_before, double v_after) const;

  /// Constraint index ranges (for diagnostics and tests): obstacle rows, 3 goal rows, 6
  /// acceleration rows per element, then (settings.formation_rows) one formation row per
  /// (element, follower).
  int numObstacleConstraints() const { return num_obstacle_rows_; }
  int goalConstraintIndex() const { return num_obstacle_rows_; }
  int formationConstraintIndex() const { return num_obstacle_rows_ + 3 + 6 * numElements(); }
  int numFormationConstraints() const { return num_formation_rows_; }
  /// Then (a bounded flight volume) three volume rows per element: x, y, z at its end.
  int volumeConstraintIndex() const { return formationConstraintIndex() + num_formation_rows_; }
  int numVolumeConstraints() const { return num_volume_rows_; }
  int numSamples() const { return num_samples_; }

 private:
  friend struct LeaderHessianSweep;  // the second-order sweep reads the row layout (leader_hessian.cpp)
  void evaluateImpl(const Eigen::VectorXd& x, bool derivatives, NlpEvaluation& out, LeaderTerms* terms,
                    LeaderData& data) const;
  // The constructor's parts: candidate obstacles, the rows' widening, the row layout.
  void findCandidates(const std::vector<Pose>& ref_poses, double margin);
  void widenRows(const std::vector<std::vector<int>>& kept_rows, bool have_reference);
  void layOutRows();
  void setUpFormationRows(const std::vector<ControlElement>& reference);
  void setUpVolumeRows(const std::vector<Pose>& ref_poses);
  // The evaluation's parts, in the order evaluateImpl calls them (leader_problem.cpp). Rows are
  // written in structure order; `jv` runs through the Jacobian values; `d` is the evaluation's
  // data (the samples and their Jacobian factors in d.chain).
  int elementOfSample(int s) const { return sample_cols_[s] / kElementVars - 1; }
  void covector(const LeaderData& d, int s, const double* lam, double* u, double* row) const;
  void applyPost(const LeaderData& d, int e, const double* u, double* row) const;
  /// Row `row` (its first `cols` entries) = d(position[axis] of sample s) / dx, sample s in element e.
  void positionRow(const LeaderData& d, int s, int e, int axis, int cols, double* row) const;
  double penaltyPoint(double clearance, SmoothMax& smooth_max) const;
  /// The robot's clearance at p to obstacle oi (queryOne's distance) and its gradient.
  double clearance(int oi, const Eigen::Vector3d& p, Eigen::Vector3d& gradient) const;
  void queryLeaderSample(LeaderData& d, int s, bool deriv, SmoothMax& smooth_max) const;
  void queryFollowers(LeaderData& d, int s, bool deriv, SmoothMax& smooth_max) const;
  void obstacleRows(LeaderData& d, NlpEvaluation& out, bool deriv, size_t& jv) const;
  void obstacleGradient(LeaderData& d, const SmoothMax& smooth_max, NlpEvaluation& out) const;
  double goalRowsAndTerm(LeaderData& d, NlpEvaluation& out, bool deriv, size_t& jv) const;
  void accelerationRows(const std::vector<ControlElement>& elements, NlpEvaluation& out, bool deriv,
                        size_t& jv) const;
  /// Formation rows from the entries the follower loop collected (rows, then Jacobian values).
  void formationRows(LeaderData& d, NlpEvaluation& out, bool deriv, size_t& jv) const;
  void volumeRows(const LeaderData& d, NlpEvaluation& out, bool deriv, size_t& jv) const;
  void elementTerms(const std::vector<ControlElement>& elements, bool deriv, NlpEvaluation& out,
                    LeaderTerms& t) const;
  double smoothnessTerm(const Eigen::VectorXd& x, bool deriv, NlpEvaluation& out) const;

  LeaderProblemSetup setup_;
  int num_samples_ = 0;
  int num_obstacle_rows_ = 0;
  int num_formation_rows_ = 0;
  std::vector<double> formation_lower_;  ///< per formation row: its lower bound
  int num_volume_rows_ = 0;
  std::vector<double> volume_lower_, volume_upper_;  ///< per volume row: its bounds
  std::vector<std::vector<int>> candidates_;  ///< per sample: obstacles queried there
  std::vector<std::vector<char>> penalized_;  ///< per sample and candidate: in the penalty term
  std::vector<std::vector<int>> follower_candidates_;
  std::vector<std::vector<int>> element_candidates_;  ///< per element, sorted: one constraint row each
  std::vector<std::pair<int, int>> structure_;
  std::vector<int> sample_cols_;  ///< number of leading columns each sample depends on
  std::vector<double> sample_fraction_;  ///< per sample: its fraction k/K of its element (0 at the start)
  // Static maps for the evaluation's inner loop (no searches there). A "slot" is one (sample,
  // candidate) pair, numbered sample by sample in candidate order.
  std::vector<int> slot_begin_;                     ///< per sample (+1 at the end): its first slot
  std::vector<std::array<int, 2>> slot_rows_;       ///< per slot: obstacle rows it feeds (−1: none)
  std::vector<int> row_entry_begin_;                ///< per obstacle row (+1): its soft-min entries
  std::vector<int> row_element_;                    ///< per obstacle row: its element
  std::vector<Eigen::Vector3d> box_min_, box_max_;  ///< per obstacle: its axis-aligned bounds
  std::vector<const OrientedBox*> boxes_;           ///< per obstacle: the field's box, nullptr if none
};

/// Objective penalty of a clearance c (thesis 4.4): 0 beyond the detection distance D, rising
/// as ((D − c)/(D − s))³ towards and past the safety distance s (C² at D).
double obstaclePenalty(double clearance, double detection, double safety, double* derivative = nullptr);

}  // namespace vleader
