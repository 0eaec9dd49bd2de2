// `vleader plan SCENARIO -o DIR`: one global leader optimisation from the initial trajectory.

#include <cctype>
#include <filesystem>
#include <iostream>

#include "command.hpp"
#include "figures_hook.hpp"
#include "result_files.hpp"
#include "solver_option.hpp"
#include "vleader/common/atomic_file.hpp"
#include "vleader/planner/leader_planner.hpp"
#include "vleader/scenarios/scenario_loader.hpp"
#include "vleader/scenarios/scenario_setup.hpp"

namespace vleader::cli {
namespace {

std::vector<TrajectoryRow> rowsOf(const std::string& robot, const std::vector<TimedSample>& samples) {
  std::vector<TrajectoryRow> rows;
  for (const auto& s : samples) rows.push_back({s.t, robot, s.pose, s.vt, s.vn, s.omega});
  return rows;
}

nlohmann::json planMetrics(const Scenario& s, const LeaderPlan& p) {
  nlohmann::json m;
  m["reached_goal"] = p.reached_goal;
  m["time_of_flight"] = timeOfFlight(p.elements, 0.0, s.limits.accel_max, s.planner.migration_time);
  m["min_obstacle_distance"] =
      p.clearance.obstacle >= 0 ? nlohmann::json(p.clearance.min_clearance) : nlohmann::json(nullptr);
  m["rotation_maneuvers"] = countManeuvers(p.elements);
  m["curvature"] = trajectoryCurvature(p.elements);
  m["feasible"] = p.feasible;
  m["elements"] = p.elements.size();
  m["objective"] = {{"total", p.terms.total},         {"obstacle", p.terms.obstacle},
                    {"curvature", p.terms.curvature}, {"length", p.terms.length},
                    {"time", p.terms.time},           {"goal", p.terms.goal},
                    {"rotation", p.terms.rotation}};
  return m;
}

std::string upper(std::string text) {
  for (char& c : text) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return text;
}

int runPlan(const std::string& scenario_path, const std::string& out_dir, bool figures,
            const GlobalOptions& g, const std::string& solver) {
  checkOutputDirectory(out_dir);
  Scenario s = loadScenario(scenario_path);
  applySolverOption(solver, s);
  // A global plan knows the whole map, including obstacles that a flight discovers later; the
  // initial trajectory (thesis 4.4: feasible) is built and checked as `run` builds it, against the
  // obstacles known at the start — one found later is the optimiser's to avoid (thesis 6.2).
  const DistanceField field(s.obstacles);
  checkStartAndGoal(s, field);
  const FormationGeometry formation = scenarioFormation(s);
  const DistanceField known_field(obstaclesKnownAtStart(s));
  int M = 0;
  const auto initial = scenarioInitialTrajectory(s, formation, known_field, &M);
  checkInitialTrajectory(s, formation, known_field, initial);

  const LeaderProblemSetup setup = scenarioLeaderSetup(s, formation, field, M);
  LeaderPlanner planner;
  const LeaderPlan before = LeaderPlanner::judge(setup, initial);
  const LeaderPlan plan = planner.solve(setup, initial, false);

  const Pose start{s.start.position, s.start.yaw};
  auto rows = rowsOf("initial", timedSamples(start, initial, formation.migration, 0.1, 0.0,
                                             s.limits.accel_max, s.planner.migration_time));
  const auto lead = rowsOf("leader", timedSamples(start, plan.elements, formation.migration, 0.1, 0.0,
                                                  s.limits.accel_max, s.planner.migration_time));
  rows.insert(rows.end(), lead.begin(), lead.end());

  namespace fs = std::filesystem;
  fs::create_directories(out_dir);
  ResultDirectory out(out_dir);
  writeTrajectoryCsv(out.file("trajectory.csv"), rows);
  writeSceneJson(out.file("scene.json"), s, {});
  nlohmann::json m = planMetrics(s, plan);
  // A feasible plan the solver did not bring to a KKT point (iteration or time cap, a plateau,
  // a numerical failure) is written, but is no success.
  const bool converged = usable(plan.summary.status);
  const std::string status = !plan.feasible ? "failed" : converged ? "success" : "not_converged";
  m["status"] = status;
  m["solver_status"] = toString(plan.summary.status);
  m["iterations"] = plan.summary.iterations;
  m["leader_solve_ms"] = timeStats({plan.summary.solve_ms});
  m["follower_solve_ms"] = nullptr;
  m["min_inter_robot_distance"] = nullptr;
  m["steps"] = 1;
  m["initial"] = planMetrics(s, before);
  m["message"] = plan.summary.message;
  writeJson(out.file("metrics.json"), m);
  writeMrsTrajectory(out.file("mrs/leader.txt"), rows, "leader");
  out.removeStale();
  if (figures) renderFiguresFor(out_dir, s.render, g);

  info(g, "plan: " + (status == "success" ? status : upper(status)) + " (" + plan.summary.message + "), " +
              std::to_string(countManeuvers(plan.elements)) + " maneuvers, results in " + out_dir);
  return status == "success" ? kSuccess : kFlightFailed;
}

VLEADER_COMMAND("plan", "One global leader optimisation from the initial trajectory (initial vs optimised)",
                20, [](CLI::App& sub, const GlobalOptions& g) -> std::function<int()> {
                  auto scenario = std::make_shared<std::string>();
                  auto out = std::make_shared<std::string>();
                  sub.add_option("scenario", *scenario, "Scenario file")->required();
                  sub.add_option("-o,--output", *out, "Output directory")->required();
                  auto no_fig = std::make_shared<bool>(false);
                  sub.add_flag("--no-figures", *no_fig, "Do not render figures");
                  auto solver = addSolverOption(sub);
                  return [=, &g]() { return runPlan(*scenario, *out, !*no_fig, g, *solver); };
                });

}  // namespace
}  // namespace vleader::cli
