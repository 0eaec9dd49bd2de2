#pragma once
// The closed loop (docs/architecture.md, thesis 4.1 figure 2, 5.2.1–5.2.4): each MPC step
// discovers obstacles, measures the formation, solves the leader then the followers (each against
// the others' previous plans, in parallel), applies the first elements and logs. A rotation maneuver brings the formation to a
// hover, migrates the virtual leader on the circle of the followers' actual positions, rotates the
// headings and recomputes the offsets. A follower that stays far from its desired position ends
// the flight as formation_broken.

#include <Eigen/Core>
#include <functional>
#include <string>
#include <vector>

#include "vleader/planner/control_element.hpp"
#include "vleader/planner/flight_volume.hpp"
#include "vleader/planner/formation_geometry.hpp"
#include "vleader/planner/planner_settings.hpp"
#include "vleader/results/events_file.hpp"
#include "vleader/results/objectives_file.hpp"
#include "vleader/results/trajectory_file.hpp"
#include "vleader/scene/obstacle.hpp"

namespace vleader {

/// What the flight reports after each step (FlightSetup::on_step), e.g. for a progress line on a
/// terminal; the library itself never prints.
struct FlightProgress {
  int step = 0;                     ///< steps flown
  double t = 0.0;                   ///< simulated time after the step [s]
  double max_time = 0.0;            ///< FlightSetup::max_time [s]
  double leader_solve_ms = 0.0;     ///< the leader's solves in this step (0 when it did not re-solve)
  double followers_solve_ms = 0.0;  ///< the followers' solves in this step, summed
  double min_clearance = 1e300;     ///< followers' smallest surface-to-obstacle distance in the step [m]
  double goal_distance = 0.0;       ///< the leader's distance to the goal [m]
};

struct FlightSetup {
  Pose start;
  Eigen::Vector3d goal = Eigen::Vector3d::Zero();
  double goal_tolerance = 0.3;
  std::vector<Obstacle> obstacles;  ///< all of them; discovery decides what the planners see
  FormationGeometry formation;
  std::vector<ControlElement> initial;  ///< the leader's initial extended vector
  int variable_elements = 0;            ///< M of `initial`
  LeaderSettings leader;
  FollowerSettings follower;
  MotionLimits limits;
  double robot_radius = 0.15;
  double safety_distance = 0.2;
  double min_separation = 0.3;
  FlightVolume flight_volume;  ///< the box the robots' bodies stay in (flight_volume.hpp)
  double max_time = 120.0;
  double settle_speed = 0.05;  ///< hover / "settled" below this speed [m/s]
  /// At the goal the followers must settle in place within this time, else the flight ends
  /// not settled (or formation_broken when one is not in place) [s].
  double settle_time = 10.0;
  /// A follower farther than `break_distance` from its desired position for `break_time` or
  /// longer breaks the formation: the flight ends as formation_broken [m], [s].
  double break_distance = 1.0;
  double break_time = 3.0;
  /// Re-solve the leader every this many steps (and at once after a discovery or a failed check).
  /// The virtual leader flies its plan exactly, so in between the shifted plan stays valid.
  int leader_replan_every = 4;
  int leader_mpc_iterations = 40;  ///< iteration cap of a warm-started leader MPC solve
  double max_hover_time = 8.0;     ///< a hover that does not settle by then migrates anyway [s]
  /// Threads the followers' problems are solved on, each step (0: std::thread::hardware_concurrency).
  /// Every follower sees the others' previous plans (Jacobi), so results do not depend on it.
  /// Ipopt followers are solved on one thread: Ipopt with MUMPS is not thread-safe.
  int threads = 0;
  /// Called after every step (unset: nothing); it only observes, the flight does not depend on it.
  std::function<void(const FlightProgress&)> on_step;
};

/// How a flight ended. ReachedGoal: the leader within the goal tolerance and every follower
/// settled in place. NotSettled: the leader at the goal but the followers still moving after the
/// settle time. FormationBroken: a follower far from its place (FlightSetup::break_distance, or out
/// of place when the settle time ran out).
enum class FlightStatus { ReachedGoal, MaxTime, Collision, FormationBroken, NotSettled };
const char* toString(FlightStatus s);

struct FlightResult {
  FlightStatus status = FlightStatus::MaxTime;
  double time_of_flight = 0.0;
  int steps = 0;
  int rotation_maneuvers = 0;
  /// The logs as the result files hold them (vleader/results): every robot at every step, the
  /// objective of every solve, the events in time order.
  std::vector<TrajectoryRow> rows;
  std::vector<ObjectiveRow> objectives;
  std::vector<Event> events;
  std::vector<double> leader_solve_ms, follower_solve_ms;
  std::vector<double> discovered_at;  ///< per obstacle; +inf when never discovered
  /// Measured on the executed trajectories every Δt/10, against all obstacles (known or not).
  double min_obstacle_distance = 1e300;  ///< robot surface to obstacle, followers [m]
  double min_leader_obstacle_distance = 1e300;
  double min_inter_robot_distance = 1e300;     ///< centre distance between followers [m]
  double curvature = 0.0;                      ///< leader: Σ|ω|Δt flown
  double max_deviation = 0.0;                  ///< largest follower deviation from its desired position [m]
  std::vector<double> follower_max_deviation;  ///< the same per follower (index i − 1) [m]
  double final_leader_goal_distance = 0.0;     ///< |leader − goal| at the end [m]
  /// At the end: the largest distance of a follower from its place with the leader on the goal
  /// (its desired position moved by goal − leader) [m].
  double final_formation_goal_distance = 0.0;
  std::string status_message;  ///< why the flight ended, when it did not reach the goal in formation
  int leader_fallbacks = 0, follower_fallbacks = 0;
  int follower_solver_failures = 0;  ///< solver_failure events
};

FlightResult flyFormation(const FlightSetup& setup);

}  // namespace vleader
