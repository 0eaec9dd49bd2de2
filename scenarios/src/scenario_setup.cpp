#include "vleader/scenarios/scenario_setup.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "vleader/common/input_error.hpp"
#include "vleader/planner/initial_trajectory.hpp"

namespace vleader {

namespace {
InputError errorAt(const Scenario& s, const std::string& key, const std::string& what) {
  return InputError(InputLocation{s.source_file, key, 0, 0}, what);
}
std::string fmt(const Eigen::Vector3d& p) {
  std::ostringstream o;
  o.precision(3);
  o << "(" << p.x() << ", " << p.y() << ", " << p.z() << ")";
  return o.str();
}
}  // namespace

FormationGeometry scenarioFormation(const Scenario& s) {
  try {
    return prepareFormation(s.formation);
  } catch (const std::invalid_argument& e) {
    throw errorAt(s, "formation", e.what());
  }
}

std::vector<ControlElement> scenarioInitialTrajectory(const Scenario& s, const FormationGeometry& formation,
                                                      const DistanceField& field, int* variable_elements) {
  std::vector<ControlElement> legs;
  const Pose start{s.start.position, s.start.yaw};
  switch (s.initial.kind) {
    case InitialKind::Controls:
      for (const auto& c : s.initial.controls) legs.push_back({c.alpha, c.vt, c.vn, c.omega, c.dt});
      break;
    case InitialKind::Waypoints:
    case InitialKind::Auto: {
      std::vector<Eigen::Vector3d> wps = s.initial.waypoints;
      if (s.initial.kind == InitialKind::Auto)
        throw errorAt(s, "initial.type",
                      "'auto' needs the OMPL path planner, which this build does not have yet");
      if (wps.empty() || (wps.back() - s.goal).norm() > 1e-9) wps.push_back(s.goal);
      WaypointOptions o;
      o.corners = s.initial.corners == CornerMode::Arc ? CornerStyle::Arc : CornerStyle::Maneuver;
      o.speed = s.initial.speed;
      o.arc_radius = s.initial.arc_radius;
      legs = legsThroughWaypoints(start, wps, formation.migration, o);
      break;
    }
  }
  (void)field;
  if (legs.empty()) throw errorAt(s, "initial", "the initial trajectory is empty");
  return layOutExtendedVector(legs, s.planner, s.limits, variable_elements);
}

LeaderProblemSetup scenarioLeaderSetup(const Scenario& s, const FormationGeometry& formation,
                                       const DistanceField& field, int variable_elements) {
  LeaderProblemSetup p;
  p.start = Pose{s.start.position, s.start.yaw};
  p.current = ControlElement{};
  p.goal = s.goal;
  p.goal_tolerance = s.goal_tolerance;
  p.fixed_elements = s.planner.horizon_fixed;
  p.variable_elements = variable_elements;
  p.field = &field;
  p.formation = formation;
  p.settings = s.planner;
  p.limits = s.limits;
  p.robot_radius = s.robot_radius;
  p.safety_distance = s.safety_distance;
  return p;
}

void checkStartAndGoal(const Scenario& s, const DistanceField& field) {
  const auto& obs = field.obstacles();
  const DistanceResult a = field.query(s.start.position, s.robot_radius);
  if (a.obstacle >= 0 && a.distance < s.safety_distance)
    throw errorAt(s, "start.position",
                  "the start " + fmt(s.start.position) + " is " +
                      (a.distance < 0 ? "inside" : "within the safety distance of") + " obstacle '" +
                      obs[a.obstacle].name + "'");
  const DistanceResult b = field.query(s.goal, s.robot_radius);
  if (b.obstacle >= 0 && b.distance < s.safety_distance)
    throw errorAt(s, "goal.position",
                  "the goal " + fmt(s.goal) + " is " +
                      (b.distance < 0 ? "inside" : "within the safety distance of") + " obstacle '" +
                      obs[b.obstacle].name + "'");
}

void checkInitialTrajectory(const Scenario& s, const FormationGeometry& formation, const DistanceField& field,
                            const std::vector<ControlElement>& elements) {
  const Pose start{s.start.position, s.start.yaw};
  const ClearanceReport r = checkClearance(start, elements, formation.migration, field, s.robot_radius, 0.05);
  if (r.obstacle >= 0 && r.min_clearance < s.safety_distance) {
    std::ostringstream o;
    o.precision(3);
    o << "the initial trajectory is infeasible: at t = " << r.time << " s it passes " << fmt(r.where)
      << " with " << r.min_clearance << " m clearance to obstacle '" << field.obstacles()[r.obstacle].name
      << "' (safety distance " << s.safety_distance << " m)";
    throw errorAt(s, "initial", o.str());
  }
}

}  // namespace vleader
