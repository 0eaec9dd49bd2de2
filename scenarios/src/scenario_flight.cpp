#include "vleader/scenarios/scenario_flight.hpp"

#include <algorithm>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "vleader/scenarios/scenario_checks.hpp"
#include "vleader/scenarios/scenario_setup.hpp"

namespace vleader {

FlightSetup scenarioFlightSetup(const Scenario& s, AutoPathReport* report) {
  // Every rule `vleader validate` checks (scenario_checks.hpp); the initial trajectory avoids the
  // obstacles known at the start.
  PlanningStart p = requirePlannable(s);
  if (report) *report = p.path;
  FlightSetup fs;
  fs.formation = std::move(p.formation);
  fs.initial = std::move(p.initial);
  fs.variable_elements = p.variable_elements;
  fs.start = Pose{s.start.position, s.start.yaw};
  fs.goal = s.goal;
  fs.goal_tolerance = s.goal_tolerance;
  fs.obstacles = obstaclesInFlightVolume(s, s.obstacles);
  if (s.flight_volume) fs.flight_volume = *s.flight_volume;
  fs.leader = s.planner;
  fs.follower = s.follower;
  fs.limits = s.limits;
  fs.robot_radius = s.robot_radius;
  fs.safety_distance = s.safety_distance;
  fs.min_separation = s.min_separation;
  fs.max_time = s.simulation.max_time;
  fs.settle_speed = s.simulation.goal_settle_speed;
  fs.settle_time = s.simulation.goal_settle_time;
  fs.break_distance = s.simulation.formation_break_distance;
  fs.break_time = s.simulation.formation_break_time;
  return fs;
}

FlightMetrics scenarioFlightMetrics(const Scenario& s, const FlightResult& r, const AutoPathReport* report) {
  const bool reached = r.status == FlightStatus::ReachedGoal;
  // Altitudes of the followers' centres; inside the volume: every follower's body (1 cm round-off).
  double zlo = std::numeric_limits<double>::infinity(), zhi = -zlo;
  bool inside = true;
  for (const auto& row : r.rows) {
    if (row.robot == "leader" || row.robot == "initial") continue;
    zlo = std::min(zlo, row.position.z());
    zhi = std::max(zhi, row.position.z());
    if (s.flight_volume && !s.flight_volume->contains(row.position, s.robot_radius, 0.01)) inside = false;
  }
  if (!(zlo <= zhi)) zlo = zhi = s.start.position.z();
  const bool clear = r.min_obstacle_distance >= s.safety_distance - 1e-3 &&
                     r.min_leader_obstacle_distance >= s.safety_distance - 1e-3;
  const bool separated = r.min_inter_robot_distance >= s.min_separation - 1e-3;
  FlightMetrics m;
  m.status = reached && clear && separated && inside
                 ? "success"
                 : (reached ? (!clear ? "clearance_violated" : !separated ? "separation_violated" : "left_flight_volume")
                            : toString(r.status));
  m.min_altitude = zlo;
  m.max_altitude = zhi;
  if (report) m.initial_path_clearance = report->clearance;
  m.status_message = r.status_message;
  // `status` is one word; every other broken rule is added to the message, so a flight that ran
  // out of time with robots too close says both (docs/outputs.md).
  std::vector<std::string> also;
  char buf[160];
  if (!clear && !(reached && m.status == "clearance_violated")) {
    std::snprintf(buf, sizeof buf, "clearance violated (%.3g m from an obstacle, safety distance %.3g m)",
                  std::min(r.min_obstacle_distance, r.min_leader_obstacle_distance), s.safety_distance);
    also.push_back(buf);
  }
  if (!separated && !(reached && m.status == "separation_violated")) {
    std::snprintf(buf, sizeof buf, "separation violated (%.3g m between two followers, minimum %.3g m)",
                  r.min_inter_robot_distance, s.min_separation);
    also.push_back(buf);
  }
  for (const auto& a : also) m.status_message += (m.status_message.empty() ? "" : "; also ") + a;
  m.reached_goal = reached;
  m.time_of_flight = r.time_of_flight;
  m.steps = r.steps;
  m.min_obstacle_distance = r.min_obstacle_distance;
  m.min_leader_obstacle_distance = r.min_leader_obstacle_distance;
  m.min_inter_robot_distance = r.min_inter_robot_distance;
  m.max_deviation = r.follower_max_deviation;
  m.max_formation_deviation = r.max_deviation;
  m.deviation_bound = s.follower.max_deviation;
  m.formation_break_distance = s.simulation.formation_break_distance;
  m.formation_break_time = s.simulation.formation_break_time;
  m.final_leader_goal_distance = r.final_leader_goal_distance;
  m.final_formation_goal_distance = r.final_formation_goal_distance;
  m.rotation_maneuvers = r.rotation_maneuvers;
  m.curvature = r.curvature;
  m.leader_solve_ms = SolveTimes::of(r.leader_solve_ms);
  m.follower_solve_ms = SolveTimes::of(r.follower_solve_ms);
  m.leader_solves = static_cast<int>(r.leader_solve_ms.size());
  m.leader_fallbacks = r.leader_fallbacks;
  m.follower_fallbacks = r.follower_fallbacks;
  m.follower_solver_failures = r.follower_solver_failures;
  m.safety_distance = s.safety_distance;
  m.min_separation = s.min_separation;
  return m;
}

}  // namespace vleader
