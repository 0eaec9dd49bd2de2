// `vleader run SCENARIO -o DIR`: the closed-loop MPC flight of the whole formation.

#include <cmath>
#include <filesystem>
#include <iostream>

#include "command.hpp"
#include "figures_hook.hpp"
#include "result_files.hpp"
#include "vleader/common/atomic_file.hpp"
#include "vleader/planner/formation_flight.hpp"
#include "vleader/planner/leader_planner.hpp"
#include "vleader/scenarios/scenario_loader.hpp"
#include "vleader/scenarios/scenario_setup.hpp"

namespace vleader::cli {
namespace {

std::string robotName(int i) { return i == 0 ? "leader" : "f" + std::to_string(i); }
nlohmann::json vec(const Eigen::Vector3d& p) { return {p.x(), p.y(), p.z()}; }

int runFlight(const std::string& scenario_path, const std::string& out_dir, bool figures,
              const GlobalOptions& g) {
  const Scenario s = loadScenario(scenario_path);
  const DistanceField all(s.obstacles);
  checkStartAndGoal(s, all);
  const FormationGeometry formation = scenarioFormation(s);
  // The initial trajectory must avoid the obstacles known at the start.
  std::vector<Obstacle> known;
  for (const auto& o : s.obstacles)
    if (o.knownFromStart()) known.push_back(o);
  const DistanceField known_field(known);
  int M = 0;
  const auto initial = scenarioInitialTrajectory(s, formation, known_field, &M);
  checkInitialTrajectory(s, formation, known_field, initial);

  FlightSetup fs;
  fs.start = Pose{s.start.position, s.start.yaw};
  fs.goal = s.goal;
  fs.goal_tolerance = s.goal_tolerance;
  fs.obstacles = s.obstacles;
  fs.formation = formation;
  fs.initial = initial;
  fs.variable_elements = M;
  fs.leader = s.planner;
  fs.follower = s.follower;
  fs.limits = s.limits;
  fs.robot_radius = s.robot_radius;
  fs.safety_distance = s.safety_distance;
  fs.min_separation = s.min_separation;
  fs.max_time = s.simulation.max_time;
  fs.settle_speed = s.simulation.goal_settle_speed;
  const FlightResult r = flyFormation(fs);

  namespace fs_ = std::filesystem;
  fs_::create_directories(out_dir);
  std::vector<TrajectoryRow> rows;
  rows.reserve(r.rows.size());
  for (const auto& row : r.rows)
    rows.push_back({row.t, robotName(row.robot), row.pose, row.vt, row.vn, row.omega});
  writeTrajectoryCsv(out_dir + "/trajectory.csv", rows);
  writeSceneJson(out_dir + "/scene.json", s, r.discovered_at);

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
    if (e.robot > 0) j["robot"] = robotName(e.robot);
    if (!e.message.empty()) j["message"] = e.message;
    ev.push_back(j);
  }
  writeJson(out_dir + "/events.json", nlohmann::json{{"events", ev}});

  writeFileAtomically(out_dir + "/objectives.csv", [&](std::ostream& o) {
    o << "t,robot,total,obstacle,formation,curvature,control,deviation\n";
    char buf[256];
    for (const auto& x : r.objectives) {
      std::snprintf(buf, sizeof buf, "%.4f,%s,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f\n", x.t,
                    robotName(x.robot).c_str(), x.total, x.obstacle, x.formation, x.curvature, x.control,
                    x.deviation);
      o << buf;
    }
  });

  const bool reached = r.status == FlightStatus::ReachedGoal;
  const bool clear = r.min_obstacle_distance >= s.safety_distance - 1e-3 &&
                     r.min_leader_obstacle_distance >= s.safety_distance - 1e-3;
  const bool separated = r.min_inter_robot_distance >= s.min_separation - 1e-3;
  const bool success = reached && clear && separated;
  nlohmann::json m;
  m["reached_goal"] = reached;
  m["time_of_flight"] = r.time_of_flight;
  m["min_obstacle_distance"] = r.min_obstacle_distance;
  m["min_leader_obstacle_distance"] = r.min_leader_obstacle_distance;
  m["min_inter_robot_distance"] = r.min_inter_robot_distance;
  m["rotation_maneuvers"] = r.rotation_maneuvers;
  m["curvature"] = r.curvature;
  m["max_formation_deviation"] = r.max_deviation;
  m["leader_solve_ms"] = timeStats(r.leader_solve_ms);
  m["follower_solve_ms"] = timeStats(r.follower_solve_ms);
  m["leader_solves"] = r.leader_solve_ms.size();
  m["steps"] = r.steps;
  m["leader_fallbacks"] = r.leader_fallbacks;
  m["follower_fallbacks"] = r.follower_fallbacks;
  m["status"] = success
                    ? "success"
                    : (reached ? (clear ? "separation_violated" : "clearance_violated") : toString(r.status));
  m["safety_distance"] = s.safety_distance;
  m["min_separation"] = s.min_separation;
  writeJson(out_dir + "/metrics.json", m);
  for (int i = 0; i <= static_cast<int>(formation.offsets.size()); ++i)
    writeMrsTrajectory(out_dir + "/mrs/" + robotName(i) + ".txt", rows, robotName(i));
  if (figures) renderFiguresFor(out_dir, s.render, g);

  char buf[400];
  std::snprintf(
      buf, sizeof buf,
      "run: %s after %.1f s simulated (%d steps), %d maneuvers, min clearance %.3f m, min separation "
      "%.3f m; results in %s",
      m["status"].get<std::string>().c_str(), r.time_of_flight, r.steps, r.rotation_maneuvers,
      r.min_obstacle_distance, r.min_inter_robot_distance, out_dir.c_str());
  info(g, buf);
  return success ? kSuccess : kFlightFailed;
}

VLEADER_COMMAND("run", "Closed-loop MPC flight of the whole formation: logs, metrics, figures", 10,
                [](CLI::App& sub, const GlobalOptions& g) -> std::function<int()> {
                  auto scenario = std::make_shared<std::string>();
                  auto out = std::make_shared<std::string>();
                  auto no_fig = std::make_shared<bool>(false);
                  sub.add_option("scenario", *scenario, "Scenario file")->required();
                  sub.add_option("-o,--output", *out, "Output directory")->required();
                  sub.add_flag("--no-figures", *no_fig, "Do not render figures");
                  return [=, &g]() { return runFlight(*scenario, *out, !*no_fig, g); };
                });

}  // namespace
}  // namespace vleader::cli
