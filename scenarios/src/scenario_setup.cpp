#include "vleader/scenarios/scenario_setup.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "vleader/common/input_error.hpp"
#include "vleader/planner/auto_path.hpp"
#include "vleader/planner/initial_trajectory.hpp"
#include "vleader/common/constants.hpp"

namespace vleader {

namespace {
InputError errorAt(const Scenario& s, const std::string& key, const std::string& what) {
  return InputError(s.where(key), what);
}
std::string num(double v) {
  std::ostringstream o;
  o.precision(3);
  o << v;
  return o.str();
}
std::string fmt(const Eigen::Vector3d& p) {
  std::ostringstream o;
  o.precision(3);
  o << "(" << p.x() << ", " << p.y() << ", " << p.z() << ")";
  return o.str();
}

// Every element of the initial trajectory is a variable of the leader's problem, whose matrices
// are dense: their memory grows with the square of the elements and a solver iteration's work
// faster still (500 elements: ~0.65 GB, ~10 s an iteration; 1250 — a goal 2 km away at the
// default speed — took more than 3.6 GB). The bound keeps a long or slow flight from taking
// gigabytes before it is refused; the shipped flights need at most 23.
constexpr double kMaxInitialElements = 500;

void checkElementCount(const Scenario& s, const std::vector<ControlElement>& legs) {
  double n = s.planner.horizon_fixed;
  for (const auto& leg : legs) n += std::ceil(std::max(leg.dt, s.planner.dt_min) / s.planner.dt_max - 1e-9);
  if (n <= kMaxInitialElements) return;
  std::ostringstream m;
  m << "the initial trajectory would need " << n << " elements of at most planner.dt_max " << s.planner.dt_max
    << " s, more than the " << kMaxInitialElements
    << " allowed: raise initial.speed (or limits.vt_max) or planner.dt_max, or bring the goal nearer";
  throw errorAt(s, "initial", m.str());
}

// The auto path's search bounds: the obstacles' bounds a few metres wider, clipped in z around
// start and goal, and to the flight volume (its bounds less what the formation needs around the
// path's centre: the leader's and followers' bodies and their heights above it).
Aabb autoPathBounds(const Scenario& s, const DistanceField& field, const Eigen::Vector3d& from, double clearance) {
  Aabb box;
  for (const auto& ob : field.obstacles()) box.extend(bounds(ob));
  const Eigen::Vector3d pad = Eigen::Vector3d::Constant(clearance + 3.0);
  for (const Eigen::Vector3d& p : {from, s.goal}) {
    box.extend(p - pad);
    box.extend(p + pad);
  }
  box.min.head<2>() -= Eigen::Vector2d::Constant(3.0);
  box.max.head<2>() += Eigen::Vector2d::Constant(3.0);
  const double zspan = clearance + 1.0;
  box.min.z() = std::min(from.z(), s.goal.z()) - zspan;
  box.max.z() = std::max(from.z(), s.goal.z()) + zspan;
  if (s.flight_volume) {
    const FlightVolume& v = *s.flight_volume;
    double below = 0.0, above = 0.0;
    for (const auto& f : s.formation.followers) {
      below = std::max(below, -f.r);
      above = std::max(above, f.r);
    }
    box.min = box.min.cwiseMax(v.min + Eigen::Vector3d(s.robot_radius, s.robot_radius, s.robot_radius + below));
    box.max = box.max.cwiseMin(v.max - Eigen::Vector3d(s.robot_radius, s.robot_radius, s.robot_radius + above));
  }
  return box;
}

// `initial: auto` (docs/scenario-format.md): a collision-free polyline for the formation. With
// maneuver corners the intermediate waypoints are corners of the formation centre's path, so the
// path starts at the centre; with arcs the leader itself follows it. The path keeps the sphere
// around the nominal formation where it passes; through a narrower gap (a door) it keeps the
// clearance of the formation squeezed to its narrowest shape (thesis 6.2), and the width left
// over is a preference (planFormationPath), not a bound.
std::vector<Eigen::Vector3d> autoPath(const Scenario& s, const FormationGeometry& formation,
                                      const DistanceField& field, AutoPathReport* report) {
  PathClearance c;
  c.preferred = formation.bounding_radius + s.robot_radius + s.safety_distance + s.initial.auto_margin;
  c.required = std::min(c.preferred, squeezedFormationClearance(formation.offsets, s.robot_radius,
                                                                s.safety_distance, s.min_separation,
                                                                s.follower.max_deviation));
  const double single = s.robot_radius + s.safety_distance;
  if (s.initial.corners == CornerMode::Maneuver)
    c.corner = formation.migration.center_offset.norm() + s.robot_radius + s.safety_distance;
  // With `start.yaw: auto` the search starts at the leader, which does not move with the yaw:
  // from the centre, a path round an obstacle straight ahead went round the other side each time
  // the yaw turned to one (the centre then lies on the other). Facing the path's first leg, the
  // centre is on that leg's line behind the leader.
  const bool from_centre = s.initial.corners == CornerMode::Maneuver && !s.start.yaw_auto;
  Eigen::Vector3d from = s.start.position;
  if (from_centre) {
    const double co = std::cos(s.start.yaw), sn = std::sin(s.start.yaw);
    const Eigen::Vector2d& off = formation.migration.center_offset;
    from.head<2>() += Eigen::Vector2d(co * off.x() - sn * off.y(), sn * off.x() + co * off.y());
  }
  const auto clear = [&](const Eigen::Vector3d& p, const std::string& key, const std::string& what) {
    const DistanceResult d = field.query(p, c.required);
    if (d.obstacle >= 0 && d.distance <= 0.0)
      throw errorAt(s, key,
                    "the " + what + " " + fmt(p) + " is closer than the squeezed formation's clearance (" +
                        num(c.required) + " m) to obstacle '" + field.obstacles()[d.obstacle].name + "' (" +
                        num(d.distance + c.required) + " m away); no collision-free path can start there");
  };
  clear(from, "start.position", from_centre ? "formation centre at the start" : "start");
  clear(s.goal, "goal.position", "goal");
  const Aabb box = autoPathBounds(s, field, from, c.preferred);
  const FormationPathPlan plan = planFormationPath(field, from, s.goal, c, single, box, s.initial.auto_time_limit,
                                                   static_cast<unsigned>(s.simulation.seed));
  if (!plan.found()) {
    std::ostringstream m;
    m << "no collision-free path for the formation (clearance " << num(c.preferred) << " m nominal, "
      << num(c.required) << " m squeezed to its narrowest shape) found within " << s.initial.auto_time_limit
      << " s from " << fmt(from) << " to the goal " << fmt(s.goal) << ": the search came nearest to the goal at "
      << fmt(plan.nearest_approach) << ", " << num(plan.nearest_goal_distance) << " m from it, with "
      << num(plan.nearest_free) << " m free around it; ";
    if (plan.widest_available > 0.0)
      m << "a single robot (clearance " << num(single) << " m) finds a way whose narrowest gap is at "
        << fmt(plan.widest_narrowest_at) << " with " << num(plan.widest_available)
        << " m clearance there, less than the " << num(c.required) << " m the formation needs";
    else
      m << "not even a single robot (clearance " << num(single) << " m) finds a way";
    throw errorAt(s, "initial", m.str());
  }
  if (report) {
    report->clearance = plan.clearance;
    report->required = c.required;
    report->preferred = c.preferred;
    report->narrowest = plan.narrowest;
    report->narrowest_at = plan.narrowest_at;
  }
  return plan.path;
}
}  // namespace

std::string autoPathLine(const AutoPathReport& r) {
  std::ostringstream o;
  o << "initial path: auto, clearance " << num(r.clearance) << " m ("
    << (r.clearance < r.preferred ? "the formation squeezed to its narrowest shape; nominal "
                                  : "the nominal formation's sphere; squeezed ")
    << num(r.clearance < r.preferred ? r.preferred : r.required) << " m), narrowest point " << fmt(r.narrowest_at)
    << " with " << num(r.narrowest) << " m to the nearest obstacle";
  return o.str();
}

std::vector<Obstacle> obstaclesKnownAtStart(const Scenario& s) {
  std::vector<Obstacle> known;
  for (const auto& o : s.obstacles)
    if (o.knownFromStart()) known.push_back(o);
  return known;
}

std::vector<Obstacle> obstaclesInFlightVolume(const Scenario& s, std::vector<Obstacle> obstacles) {
  if (!s.flight_volume) return obstacles;
  const FlightVolume& v = *s.flight_volume;
  std::vector<Obstacle> kept;
  for (auto& o : obstacles) {
    const Aabb b = bounds(o);
    if ((b.max.array() > v.min.array()).all() && (b.min.array() < v.max.array()).all()) kept.push_back(std::move(o));
  }
  return kept;
}

std::vector<ControlElement> scenarioInitialTrajectory(const Scenario& s, const FormationGeometry& formation,
                                                      const DistanceField& field, int* variable_elements,
                                                      AutoPathReport* report) {
  std::vector<ControlElement> legs;
  const Pose start{s.start.position, s.start.yaw};
  switch (s.initial.kind) {
    case InitialKind::Controls:
      for (const auto& c : s.initial.controls) legs.push_back({c.alpha, c.vt, c.vn, c.omega, c.dt});
      break;
    case InitialKind::Waypoints:
    case InitialKind::Auto: {
      std::vector<Eigen::Vector3d> wps = s.initial.waypoints;
      if (s.initial.kind == InitialKind::Auto) {
        const std::vector<Eigen::Vector3d> path = autoPath(s, formation, field, report);
        wps.assign(path.begin() + 1, path.end());  // interior points, then the goal
      }
      if (wps.empty() || (wps.back() - s.goal).norm() > 1e-9) wps.push_back(s.goal);
      WaypointOptions o;
      o.corners = s.initial.corners == CornerMode::Arc ? CornerStyle::Arc : CornerStyle::Maneuver;
      o.speed = s.initial.speed;
      o.arc_radius = s.initial.arc_radius;
      o.limits = s.limits;
      o.dt_min = s.planner.dt_min;
      legs = legsThroughWaypoints(start, wps, formation.migration, o);
      break;
    }
  }
  (void)field;
  if (legs.empty()) throw errorAt(s, "initial", "the initial trajectory is empty");
  checkElementCount(s, legs);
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
  if (s.flight_volume) p.flight_volume = *s.flight_volume;
  return p;
}

double startYawFacingFirstLeg(const Scenario& s) {
  Eigen::Vector3d towards = s.goal;
  if (s.initial.kind == InitialKind::Waypoints)
    for (const auto& w : s.initial.waypoints)
      if ((w - s.start.position).head<2>().norm() > 1e-6) {
        towards = w;
        break;
      }
  Scenario t = s;
  t.start.yaw = std::atan2(towards.y() - s.start.position.y(), towards.x() - s.start.position.x());
  if (s.initial.kind == InitialKind::Controls) return t.start.yaw;
  try {
    const FormationGeometry g = prepareFormation(s.formation);
    const DistanceField known(obstaclesKnownAtStart(s));
    // The first element's α turns the leader onto its first leg (thesis 5.2.2: the heading after a
    // migration is θ + α); with maneuver corners the legs start at the formation's centre, which
    // turns with the yaw, so a second build refines the first. An auto path is then searched from
    // the leader's own start, which does not move with the yaw (scenarioInitialTrajectory).
    for (int k = 0; k < 4; ++k) {
      int M = 0;
      const auto legs = scenarioInitialTrajectory(t, g, known, &M);
      if (legs.empty() || legs.front().alpha == 0.0) break;
      t.start.yaw = std::remainder(t.start.yaw + legs.front().alpha, 2 * kPi);
    }
  } catch (const InputError&) {
  } catch (const std::invalid_argument&) {
  }
  return t.start.yaw;
}

// checkStartAndGoal, checkInitialTrajectory and scenarioFormation: scenario_checks.cpp (the same
// rules as `vleader validate`).

}  // namespace vleader
