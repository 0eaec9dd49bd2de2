#include "vleader/scenarios/scenario_checks.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <stdexcept>

#include "vleader/planner/initial_trajectory.hpp"
#include "vleader/planner/leader_problem.hpp"
#include "vleader/scenarios/scenario_setup.hpp"
#include "vleader/scene/distance_field.hpp"

namespace vleader {

namespace {

std::string point(const Eigen::Vector3d& p) {
  char b[96];
  std::snprintf(b, sizeof b, "(%.2f, %.2f, %.2f)", p.x(), p.y(), p.z());
  return b;
}

std::string metres(double v) {
  char b[48];
  std::snprintf(b, sizeof b, "%.3f m", v);
  return b;
}

ScenarioFinding finding(const Scenario& s, const std::string& key, std::string problem, std::string hint,
                        double found = -1.0, double needed = -1.0) {
  return ScenarioFinding{s.where(key), std::move(problem), std::move(hint), found, needed};
}

// --- formation ---------------------------------------------------------------------------

// Followers start at their offsets behind the leader (thesis 4.5): on a straight path two of
// them are as far apart as their offsets are, so the nominal formation must keep min_separation.
void separationFindings(const Scenario& s, std::vector<ScenarioFinding>& out) {
  const auto& f = s.formation.followers;
  for (size_t j = 1; j < f.size(); ++j)
    for (size_t i = 0; i < j; ++i) {
      const double d = std::sqrt(std::pow(f[i].p - f[j].p, 2) + std::pow(f[i].q - f[j].q, 2) +
                                 std::pow(f[i].r - f[j].r, 2));
      const std::string key = "formation.followers[" + std::to_string(j) + "]";
      const std::string a = std::to_string(i + 1), b = std::to_string(j + 1);
      if (d == 0.0)
        out.push_back(finding(s, key,
                              "follower " + b + " has the same offset as follower " + a + " (0 m apart, min_separation " +
                                  metres(s.min_separation) + ")",
                              "give each follower its own offset (p, q, r)", 0.0, s.min_separation));
      else if (d < s.min_separation)
        out.push_back(finding(s, key,
                              "follower " + b + " is " + metres(d) + " from follower " + a +
                                  " in the nominal formation, less than min_separation " +
                                  metres(s.min_separation),
                              "spread the two offsets (p, q, r) by " + metres(s.min_separation - d) +
                                  " more, or lower min_separation",
                              d, s.min_separation));
    }
}

// The leader in front of the formation (thesis 5.1): its distance from the centre of the
// followers' migration circle must exceed the circle's radius (d_max/2), with the centre behind
// it. Only when r_s is derived; a given formation.safety_radius places the leader itself.
void leaderInFrontFindings(const Scenario& s, std::vector<ScenarioFinding>& out) {
  if (s.formation.followers.empty()) return;
  try {
    prepareFormation(s.formation);
  } catch (const std::invalid_argument& e) {
    std::vector<Eigen::Vector3d> planar;
    for (const auto& f : s.formation.followers) planar.emplace_back(-f.p, f.q, 0.0);
    const MigrationCircle c = migrationCircle(planar, 0.0);
    const double distance = c.center.head<2>().norm();
    out.push_back(finding(
        s, "formation.followers",
        std::string("the leader is not in front of the formation (thesis 5.1): it is ") + metres(distance) +
            " from the centre of its migration circle " + (c.center.x() >= 0.0 ? "(ahead of it, not behind) " : "") +
            "and needs more than half the largest follower distance, " + metres(c.radius),
        "move the followers behind the leader (larger p), or give formation.safety_radius to place the leader "
        "d_max/2 + r_s ahead of their centre",
        distance, c.radius));
  }
}

// --- places at the start and at the goal -----------------------------------------------------

// One robot's place: its surface must keep safety_distance from every obstacle (the rule the
// flight's clearance is judged by, docs/outputs.md).
std::optional<ScenarioFinding> placeFinding(const Scenario& s, const DistanceField& field, const Eigen::Vector3d& p,
                                            const std::string& who, const std::string& key,
                                            const std::string& fix) {
  const DistanceResult d = field.query(p, s.robot_radius);
  if (d.obstacle < 0 || d.distance >= s.safety_distance) return std::nullopt;
  const std::string& name = field.obstacles()[d.obstacle].name;
  const std::string what =
      d.distance < 0 ? "inside obstacle '" + name + "' (the robot overlaps it by " + metres(-d.distance) + ")"
                     : metres(d.distance) + " from obstacle '" + name + "' (robot surface to obstacle)";
  return finding(s, key,
                 who + " " + point(p) + " is " + what + "; it needs safety_distance " + metres(s.safety_distance),
                 fix + " at least " + metres(s.safety_distance - d.distance) + " farther from '" + name + "'",
                 d.distance, s.safety_distance);
}

// The leader and every follower's nominal place (thesis 4.5: the offsets behind the leader on a
// straight path) with the leader at `at`: at the start against every obstacle (one discovered
// later is there all the same), at the goal the followers against those known at the start (one
// found later is the flight's to deal with) and with the heading the initial trajectory arrives in.
void placeFindings(const Scenario& s, const DistanceField& leader_field, const DistanceField& follower_field,
                   const Pose& at, const FormationGeometry* g, bool start, std::vector<ScenarioFinding>& out) {
  const std::string where = start ? "start" : "goal";
  const std::string key = where + ".position";
  if (auto f = placeFinding(s, leader_field, at.position, "the leader at the " + where, key, "move " + key))
    out.push_back(*f);
  if (!g) return;
  for (size_t i = 0; i < g->offsets.size(); ++i) {
    const std::string fi = "f" + std::to_string(i + 1), own = "formation.followers[" + std::to_string(i) + "]";
    const std::string fix = start ? "move start.position, turn start.yaw or change " + own + " to put " + fi
                                  : "move goal.position, approach it from another side or change " + own +
                                        " to put " + fi;
    if (auto f = placeFinding(s, follower_field, desiredPositionStraight(at, g->offsets[i]),
                              "follower " + fi + "'s place at the " + where, key, fix))
      out.push_back(*f);
  }
}

InputError errorOf(const ScenarioFinding& f) {
  return InputError(f.where, f.hint.empty() ? f.problem : f.problem + "; hint: " + f.hint);
}

// --- the initial trajectory ------------------------------------------------------------------

std::string hintFor(const InputError& e) {
  const std::string& k = e.where().key_path;
  if (k == "initial")
    return "give waypoints around the blockage, move start or goal into open space, or (initial: auto) "
           "lower initial.margin or raise initial.time_limit";
  return "move " + k + " into open space";
}

// The key of the waypoint whose leg passes nearest to `where` (the leg that ends at it).
std::string legKey(const Scenario& s, const Eigen::Vector3d& where) {
  if (s.initial.kind != InitialKind::Waypoints || s.initial.waypoints.empty()) return "initial";
  double best = 1e300;
  size_t k = 0;
  Eigen::Vector3d a = s.start.position;
  for (size_t i = 0; i < s.initial.waypoints.size(); ++i) {
    const Eigen::Vector3d b = s.initial.waypoints[i];
    const Eigen::Vector3d ab = b - a;
    const double t = ab.squaredNorm() > 0 ? std::clamp((where - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
    const double d = (a + t * ab - where).norm();
    if (d < best) best = d, k = i;
    a = b;
  }
  return "initial.waypoints[" + std::to_string(k) + "]";
}

std::optional<ScenarioFinding> initialClearanceFinding(const Scenario& s, const FormationGeometry& formation,
                                                       const DistanceField& field,
                                                       const std::vector<ControlElement>& elements) {
  const Pose start{s.start.position, s.start.yaw};
  const ClearanceReport r = checkClearance(start, elements, formation.migration, field, s.robot_radius, 0.05);
  if (r.obstacle < 0 || r.min_clearance >= s.safety_distance) return std::nullopt;
  char when[48];
  std::snprintf(when, sizeof when, "%.1f s", r.time);
  const std::string& name = field.obstacles()[r.obstacle].name;
  return finding(s, legKey(s, r.where),
                 "the initial trajectory is infeasible: at t = " + std::string(when) + " the leader passes " +
                     point(r.where) + " " + metres(r.min_clearance) + " from obstacle '" + name +
                     "'; it needs safety_distance " + metres(s.safety_distance),
                 "move this waypoint or add one so that the leg keeps " +
                     metres(s.safety_distance - r.min_clearance) + " more from '" + name +
                     "', or use initial: auto",
                 r.min_clearance, s.safety_distance);
}

// The initial trajectory the planner starts from (thesis 4.4: feasible): it must end in the
// leader problem's goal box (goalBoxHalfWidth: each axis within goal.tolerance/√3) and every
// element keep the problem's bounds (LeaderProblem::bounds). A warning when it does not: the
// optimiser still plans from it, as from any infeasible guess. The worst element bound is named.
void guessFindings(const Scenario& s, const FormationGeometry& formation, const std::vector<ControlElement>& e,
                   int fixed, std::vector<ScenarioFinding>& out) {
  const Pose end = endPose(Pose{s.start.position, s.start.yaw}, e, formation.migration);
  const double box = goalBoxHalfWidth(s.goal_tolerance), off = (end.position - s.goal).cwiseAbs().maxCoeff();
  const std::string key = s.initial.kind == InitialKind::Controls ? "initial.controls" : "initial";
  if (off > box) {
    ScenarioFinding f = finding(s, key,
                                "the initial trajectory ends at " + point(end.position) + ", " +
                                    metres((end.position - s.goal).norm()) + " from the goal, outside the goal box " +
                                    "the planner needs (each axis within goal.tolerance/√3 = " + metres(box) + ")",
                                s.initial.kind == InitialKind::Controls
                                    ? "change initial.controls so that they end at goal.position"
                                    : "check limits.vn_max (a climb needs it) and the initial waypoints",
                                off, box);
    f.warning = true;
    out.push_back(f);
  }
  const MotionLimits& L = s.limits;
  const LeaderSettings& P = s.planner;
  const double slack = 1e-6;  // a division's rounding (Δt = L/v), far below any bound that matters
  double worst = slack;
  std::string what, hint;
  auto judge = [&](double excess, const std::string& w, const std::string& h) {
    if (excess > worst) worst = excess, what = w, hint = h;
  };
  char b[160];
  for (size_t j = 0; j < e.size(); ++j) {
    const std::string el = "element " + std::to_string(j) + " ";
    std::snprintf(b, sizeof b, "v_t %.3f m/s, outside limits.vt_min .. vt_max (%.3f .. %.3f)", e[j].vt, L.vt_min, L.vt_max);
    judge(std::max(L.vt_min - e[j].vt, e[j].vt - L.vt_max), el + b, "raise limits.vt_max or lower limits.vt_min");
    std::snprintf(b, sizeof b, "|v_n| %.3f m/s, above limits.vn_max %.3f", std::abs(e[j].vn), L.vn_max);
    judge(std::abs(e[j].vn) - L.vn_max, el + b, "raise limits.vn_max or flatten the initial trajectory's climbs");
    std::snprintf(b, sizeof b, "|omega| %.3f rad/s, above limits.omega_max %.3f", std::abs(e[j].omega), L.omega_max);
    judge(std::abs(e[j].omega) - L.omega_max, el + b, "raise limits.omega_max or turn the initial trajectory less sharply");
    const bool is_fixed = static_cast<int>(j) < fixed;
    const double lo = is_fixed ? P.dt : P.dt_min, hi = is_fixed ? P.dt : P.dt_max;
    std::snprintf(b, sizeof b, "dt %.3f s, outside %.3f .. %.3f s (planner.%s)", e[j].dt, lo, hi,
                  is_fixed ? "dt" : "dt_min .. dt_max");
    judge(std::max(lo - e[j].dt, e[j].dt - hi), el + b, "check planner.dt, dt_min and dt_max");
  }
  if (what.empty()) return;
  ScenarioFinding f = finding(s, key, "the initial trajectory breaks the leader's element bounds: " + what, hint);
  f.warning = true;
  out.push_back(f);
}

}  // namespace

std::string ScenarioFinding::message() const {
  return formatInputError(where, (warning ? "warning: " : "") + problem) + (hint.empty() ? "" : "\n  hint: " + hint);
}


std::vector<ScenarioFinding> formationFindings(const Scenario& s) {
  std::vector<ScenarioFinding> out;
  separationFindings(s, out);
  leaderInFrontFindings(s, out);
  return out;
}

std::vector<ScenarioFinding> checkScenario(const Scenario& s, PlanningStart* result) {
  std::vector<ScenarioFinding> out = formationFindings(s);
  std::optional<FormationGeometry> g;
  if (out.empty()) g = prepareFormation(s.formation);
  const DistanceField all(s.obstacles);
  // The initial trajectory avoids what is known at the start and reaches into the flight volume.
  const std::vector<Obstacle> known_list = obstaclesInFlightVolume(s, obstaclesKnownAtStart(s));
  std::optional<DistanceField> known_own;
  if (known_list.size() != s.obstacles.size()) known_own.emplace(known_list);
  const DistanceField& known = known_own ? *known_own : all;

  const Pose start{s.start.position, s.start.yaw};
  placeFindings(s, all, all, start, g ? &*g : nullptr, true, out);
  // Facing from start to goal until the initial trajectory says how it arrives.
  Pose arrival{s.goal, std::atan2(s.goal.y() - s.start.position.y(), s.goal.x() - s.start.position.x())};
  bool goal_reported = false;
  // From a start that breaks the rules the initial trajectory breaks them too: said once.
  if (g && out.empty()) {
    try {
      int M = 0;
      AutoPathReport path;
      auto initial = scenarioInitialTrajectory(s, *g, known, &M, &path);
      if (auto f = initialClearanceFinding(s, *g, known, initial)) out.push_back(*f);
      guessFindings(s, *g, initial, s.planner.horizon_fixed, out);
      const auto samples =
          timedSamples(start, initial, g->migration, 0.5, 0.0, s.limits.accel_max, s.planner.migration_time);
      if (!samples.empty()) arrival.yaw = samples.back().pose.yaw;
      if (result) *result = PlanningStart{*g, std::move(initial), M, path};
    } catch (const InputError& e) {
      goal_reported = e.where().key_path == "goal.position";  // `initial: auto` refused the goal
      out.push_back(ScenarioFinding{e.where(), e.problem(), hintFor(e)});
    }
  }
  if (!goal_reported) placeFindings(s, all, known, arrival, g ? &*g : nullptr, false, out);
  return out;
}

PlanningStart requirePlannable(const Scenario& s) {
  PlanningStart p;
  std::vector<ScenarioFinding> findings = checkScenario(s, &p);
  findings.erase(std::remove_if(findings.begin(), findings.end(), [](const auto& f) { return f.warning; }),
                 findings.end());
  if (findings.empty()) return p;
  std::string problem = errorOf(findings.front()).problem();
  for (size_t i = 1; i < findings.size(); ++i) problem += "\n" + findings[i].message();
  throw InputError(findings.front().where, problem);
}

// The throwing checks of scenario_setup.hpp, on the same rules (`stats` and the benchmarks).
void checkStartAndGoal(const Scenario& s, const DistanceField& field) {
  std::vector<ScenarioFinding> out;
  placeFindings(s, field, field, Pose{s.start.position, s.start.yaw}, nullptr, true, out);
  placeFindings(s, field, field, Pose{s.goal, 0.0}, nullptr, false, out);
  if (!out.empty()) throw errorOf(out.front());
}

void checkInitialTrajectory(const Scenario& s, const FormationGeometry& formation, const DistanceField& field,
                            const std::vector<ControlElement>& elements) {
  if (auto f = initialClearanceFinding(s, formation, field, elements)) throw errorOf(*f);
}

FormationGeometry scenarioFormation(const Scenario& s) {
  const auto out = formationFindings(s);
  if (!out.empty()) throw errorOf(out.front());
  return prepareFormation(s.formation);
}

}  // namespace vleader
