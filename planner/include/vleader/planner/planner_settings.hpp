#pragma once
// Settings of the leader and follower problems (thesis 4.4, 4.5, 5.3).
// Every field has the default documented in docs/scenario-format.md.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "vleader/planner/nlp.hpp"

namespace vleader {

/// Limits of the control inputs (thesis 4.3) shared by leader and followers.
struct MotionLimits {
  double vt_min = 0.0;  ///< tangential speed [m/s]
  double vt_max = 1.0;
  double vn_max = 0.5;           ///< |vertical speed| [m/s]
  double omega_max = 1.0;        ///< |yaw rate| [rad/s]
  double accel_max = 1.0;        ///< |Δv_t|, |Δv_n| per second between consecutive elements [m/s^2]
  double omega_accel_max = 2.0;  ///< |Δω| per second between consecutive elements [rad/s^2]
};

/// Rotation maneuver penalty of thesis 5.3: ln(|bα|+1) inside (-α_min, α_min), else
/// |α|/c + ln(|b α_min|+1).
struct RotationPenaltyParams {
  double b = 1000.0;
  double c = 20.0;
  double alpha_min = 0.7;
};

struct LeaderWeights {
  double obstacle = 1.0;
  double curvature = 0.5;
  double length = 0.1;
  double time = 1.0;
  double goal = 10.0;
  double rotation = 75.0;  ///< thesis 6.6 recommended value
  /// Σ of squared changes of (v_t, v_n, ω, Δt) between consecutive elements. Not in the thesis: a
  /// small regulariser that makes the optimum unique (otherwise any split of a straight leg among
  /// elements is equally good) so the solver converges.
  double smoothness = 0.05;
};

struct LeaderSettings {
  int horizon_fixed = 6;      ///< N elements of fixed duration (the MPC step)
  int horizon_variable = 10;  ///< M elements of variable duration
  /// A bounded horizon for long flights: a re-plan optimises at most this many variable elements.
  /// When the initial trajectory has more, the leader plans to the initial trajectory's point at
  /// the end of the first ones (an intermediate goal) and, as elements are flown, the next ones
  /// join the plan and the intermediate goal moves on, so each re-plan's cost stays bounded.
  int max_variable_elements = 20;
  double dt = 0.25;           ///< MPC step = fixed element duration [s]
  double dt_min = 0.1;        ///< bounds of the variable durations [s]
  double dt_max = 2.0;
  int samples_per_element = 8;      ///< obstacle samples per element
  double detection_distance = 1.5;  ///< obstacle penalty is 0 beyond this clearance [m]
  LeaderWeights weights;
  RotationPenaltyParams rotation_penalty;
  double migration_time = 0.5;        ///< time the virtual leader takes to migrate [s] (hover time)
  bool include_followers = true;      ///< obstacle term at the followers' desired positions too
  bool try_arc_for_maneuver = false;  ///< also try each maneuver replaced by an arc (docs/architecture.md)
  /// false: the initial trajectory's maneuvers are flown with their α as given (everything else
  /// is optimised); true: α is a decision variable in every element (thesis 5.2, figure 8).
  bool optimize_maneuvers = true;
  /// Global plans and re-plans after a discovery: where the plan turns by α_min or more, a rotation
  /// maneuver in place of the turn is tried too, and the cheaper feasible plan wins (the rotation
  /// penalty's funnel at α = 0 keeps a gradient method from creating a maneuver by itself).
  bool insert_maneuvers = true;
  /// vleader's SQP keeps every accepted iterate feasible for the inequality rows it has met once
  /// (thesis 4.2: CFSQP's property).
  bool feasible_iterates = false;
  double max_alpha_step = 0.25;  ///< [rad] the largest change of an α in one SQP iteration
  /// The followers' desired positions get obstacle rows too: the formation may deform (thesis 6.2)
  /// but no desired position comes more than `formation_deformation` inside the safety distance.
  /// Off by default: the rows make global plans 4–7× slower, and the followers' own problems hold
  /// the shipped flights' formations as well without them (docs/performance.md).
  bool formation_rows = false;
  double formation_deformation = 0.3;  ///< [m]
  /// The leader's solver (docs/scenario-format.md `planner.solver`): vleader's SQP, 20–80× faster
  /// than Ipopt on the thesis scenarios at equal or lower cost (docs/performance.md).
  NlpAlgorithm algorithm = NlpAlgorithm::Sqp;
  int max_iterations = 200;
  double tolerance = 1e-6;
  /// Per solve [s]. A safety net only: results must not depend on the speed of the machine, so the
  /// iteration caps normally end a solve (runs are byte-identical run to run).
  double max_cpu_time = 600.0;
};

struct FollowerWeights {
  double obstacle = 1.0;
  double formation = 10.0;  ///< deviation from the desired position
  double curvature = 0.1;
  double control = 1.0;  ///< difference from the leader's (offset-adapted) control
};

struct FollowerSettings {
  int horizon = 6;                  ///< N elements of the MPC step
  double max_deviation = 0.5;       ///< bound on |position - desired| [m] (lets the formation deform, 6.2)
  double detection_distance = 1.0;  ///< [m]
  FollowerWeights weights;
  /// Small dense problems (3N variables): SLSQP, ~50× faster than Ipopt here (performance.md).
  NlpAlgorithm algorithm = NlpAlgorithm::Slsqp;
  int max_iterations = 100;
};

}  // namespace vleader
