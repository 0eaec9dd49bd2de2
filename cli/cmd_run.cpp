// `vleader run SCENARIO -o DIR`: the closed-loop MPC flight of the whole formation.

#include <cmath>
#include <filesystem>
#include <iostream>

#include "command.hpp"
#include "figures_hook.hpp"
#include "result_files.hpp"
#include "solver_option.hpp"
#include "vleader/common/atomic_file.hpp"
#include "vleader/planner/formation_flight.hpp"
#include "vleader/planner/leader_planner.hpp"
#include "vleader/scenarios/scenario_loader.hpp"
#include "vleader/scenarios/scenario_setup.hpp"

namespace vleader::cli {
namespace {

std::string robotName(int i) { return i == 0 ? "leader" : "f" + std::to_string(i); }
nlohmann::json vec(const Eigen::Vector3d& p) { return {p.x(), p.y(), p.z()}; }

// The closed loop's inputs from a checked scenario.
FlightSetup flightSetup(const Scenario& s) {
  const DistanceField all(s.obstacles);
  checkStartAndGoal(s, all);
  FlightSetup fs;
  fs.formation = scenarioFormation(s);
  // The initial trajectory must avoid the obstacles known at the start.
  const DistanceField known_field(obstaclesKnownAtStart(s));
  fs.initial = scenarioInitialTrajectory(s, fs.formation, known_field, &fs.variable_elements);
  checkInitialTrajectory(s, fs.formation, known_field, fs.initial);
  fs.start = Pose{s.start.position, s.start.yaw};
  fs.goal = s.goal;
  fs.goal_tolerance = s.goal_tolerance;
  fs.obstacles = s.obstacles;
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

nlohmann::json eventsJson(const FlightResult& r) {
  nlohmann::json ev = nlohmann::json::array();
  for (const auto& e : r.events) {
    nlohmann::json j{{"type", e.type}, {"t", e.t}};
    if (e.type == "rotation_maneuver") {
      j["alpha"] = e.alpha;
      j["center"] = vec(e.center);
      j["radius"] = e.radius;
      j["leader_before"] = vec(e.leader_before);
      j["leader_after"] = vec(e.leader_after);
      j["hover_time"] = e.hover_time;
    }
    if (e.type == "discovery") j["obstacle"] = e.obstacle;
    if (e.type == "deviation" || e.type == "formation_broken") {
      j["distance"] = e.distance;
      j["bound"] = e.bound;
      j["duration"] = e.duration;
    }
    if (e.robot > 0) j["robot"] = robotName(e.robot);
    if (!e.message.empty()) j["message"] = e.message;
    ev.push_back(j);
  }
  return nlohmann::json{{"events", ev}};
}

void writeObjectives(const std::string& path, const FlightResult& r) {
  writeFileAtomically(path, [&](std::ostream& o) {
    o << "t,robot,total,obstacle,formation,curvature,control,deviation\n";
    char buf[256];
    for (const auto& x : r.objectives) {
      std::snprintf(buf, sizeof buf, "%.4f,%s,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f\n", x.t,
                    robotName(x.robot).c_str(), x.total, x.obstacle, x.formation, x.curvature, x.control,
                    x.deviation);
      o << buf;
    }
  });
}

// metrics.json (docs/outputs.md); `status` is "success" only when the formation reached the goal
// in place with clearance and separation kept.
nlohmann::json metricsJson(const Scenario& s, const FlightResult& r) {
  const bool reached = r.status == FlightStatus::ReachedGoal;
  const bool clear = r.min_obstacle_distance >= s.safety_distance - 1e-3 &&
                     r.min_leader_obstacle_distance >= s.safety_distance - 1e-3;
  const bool separated = r.min_inter_robot_distance >= s.min_separation - 1e-3;
  nlohmann::json m;
  m["reached_goal"] = reached;
  m["time_of_flight"] = r.time_of_flight;
  m["min_obstacle_distance"] = r.min_obstacle_distance;
  m["min_leader_obstacle_distance"] = r.min_leader_obstacle_distance;
  m["min_inter_robot_distance"] = r.min_inter_robot_distance;
  m["rotation_maneuvers"] = r.rotation_maneuvers;
  m["curvature"] = r.curvature;
  m["max_formation_deviation"] = r.max_deviation;
  nlohmann::json per_follower = nlohmann::json::object();
  for (size_t i = 0; i < r.follower_max_deviation.size(); ++i)
    per_follower[robotName(static_cast<int>(i) + 1)] = r.follower_max_deviation[i];
  m["max_deviation"] = per_follower;
  m["deviation_bound"] = s.follower.max_deviation;
  m["formation_break_distance"] = s.simulation.formation_break_distance;
  m["formation_break_time"] = s.simulation.formation_break_time;
  m["final_leader_goal_distance"] = r.final_leader_goal_distance;
  m["final_formation_goal_distance"] = r.final_formation_goal_distance;
  m["leader_solve_ms"] = timeStats(r.leader_solve_ms);
  m["follower_solve_ms"] = timeStats(r.follower_solve_ms);
  m["leader_solves"] = r.leader_solve_ms.size();
  m["steps"] = r.steps;
  m["leader_fallbacks"] = r.leader_fallbacks;
  m["follower_fallbacks"] = r.follower_fallbacks;
  m["follower_solver_failures"] = r.follower_solver_failures;
  m["status"] = reached && clear && separated
                    ? "success"
                    : (reached ? (clear ? "separation_violated" : "clearance_violated") : toString(r.status));
  if (!r.status_message.empty()) m["status_message"] = r.status_message;
  m["safety_distance"] = s.safety_distance;
  m["min_separation"] = s.min_separation;
  return m;
}

int runFlight(const std::string& scenario_path, const std::string& out_dir, bool figures,
              const GlobalOptions& g, const std::string& solver) {
  checkOutputDirectory(out_dir);
  Scenario s = loadScenario(scenario_path);
  applySolverOption(solver, s);
  const FlightResult r = flyFormation(flightSetup(s));

  std::filesystem::create_directories(out_dir);
  std::vector<TrajectoryRow> rows;
  rows.reserve(r.rows.size());
  for (const auto& row : r.rows)
    rows.push_back({row.t, robotName(row.robot), row.pose, row.vt, row.vn, row.omega});
  ResultDirectory out(out_dir);
  writeTrajectoryCsv(out.file("trajectory.csv"), rows);
  writeSceneJson(out.file("scene.json"), s, r.discovered_at);
  writeJson(out.file("events.json"), eventsJson(r));
  writeObjectives(out.file("objectives.csv"), r);
  const nlohmann::json m = metricsJson(s, r);
  writeJson(out.file("metrics.json"), m);
  for (int i = 0; i <= static_cast<int>(r.follower_max_deviation.size()); ++i)
    writeMrsTrajectory(out.file("mrs/" + robotName(i) + ".txt"), rows, robotName(i));
  out.removeStale();
  if (figures) renderFiguresFor(out_dir, s.render, g);

  const std::string status = m["status"].get<std::string>();
  char sep[32] = "none (one follower)";
  if (r.follower_max_deviation.size() > 1)
    std::snprintf(sep, sizeof sep, "%.3f m", r.min_inter_robot_distance);
  const std::string separation = sep;
  // Without obstacles the clearance is the "infinitely far" sentinel: no number to print.
  char clear[32] = "none (no obstacles)";
  if (!s.obstacles.empty() && r.min_obstacle_distance < 1e12)
    std::snprintf(clear, sizeof clear, "%.3f m", r.min_obstacle_distance);
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "run: %s after %.1f s simulated (%d steps), %d maneuvers, min clearance %s, min separation %s",
                status.c_str(), r.time_of_flight, r.steps, r.rotation_maneuvers, clear, separation.c_str());
  info(g, std::string(buf) + "; results in " + out_dir);
  if (!r.status_message.empty()) info(g, "run: " + r.status_message);
  return status == "success" ? kSuccess : kFlightFailed;
}

VLEADER_COMMAND("run", "Closed-loop MPC flight of the whole formation: logs, metrics, figures", 10,
                [](CLI::App& sub, const GlobalOptions& g) -> std::function<int()> {
                  auto scenario = std::make_shared<std::string>();
                  auto out = std::make_shared<std::string>();
                  auto no_fig = std::make_shared<bool>(false);
                  sub.add_option("scenario", *scenario, "Scenario file")->required();
                  sub.add_option("-o,--output", *out, "Output directory")->required();
                  sub.add_flag("--no-figures", *no_fig, "Do not render figures");
                  auto solver = addSolverOption(sub);
                  return [=, &g]() { return runFlight(*scenario, *out, !*no_fig, g, *solver); };
                });

}  // namespace
}  // namespace vleader::cli
