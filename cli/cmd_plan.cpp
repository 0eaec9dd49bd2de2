// `vleader plan SCENARIO -o DIR`: one global leader optimisation from the initial trajectory.

#include <cctype>
#include <filesystem>
#include <iostream>

#include "command.hpp"
#include "figures_hook.hpp"
#include "scene_of.hpp"
#include "solver_option.hpp"
#include "vleader/common/atomic_file.hpp"
#include "vleader/planner/initial_trajectory.hpp"
#include "vleader/planner/leader_planner.hpp"
#include "vleader/scenarios/scenario_loader.hpp"
#include "vleader/scenarios/scenario_provenance.hpp"
#include "vleader/results/metrics_file.hpp"
#include "vleader/results/mrs_trajectory_file.hpp"
#include "vleader/results/result_directory.hpp"
#include "vleader/results/scene_file.hpp"
#include "vleader/results/trajectory_file.hpp"
#include "vleader/scenarios/scenario_checks.hpp"
#include "vleader/scenarios/scenario_setup.hpp"

namespace vleader::cli {
namespace {

std::vector<TrajectoryRow> rowsOf(const std::string& robot, const std::vector<TimedSample>& samples) {
  std::vector<TrajectoryRow> rows;
  for (const auto& s : samples) rows.push_back({s.t, robot, s.pose.position, s.pose.yaw, s.vt, s.vn, s.omega});
  return rows;
}

PlanOutcome planOutcome(const Scenario& s, const LeaderPlan& p) {
  PlanOutcome o;
  o.reached_goal = p.reached_goal;
  o.time_of_flight = timeOfFlight(p.elements, 0.0, s.limits.accel_max, s.planner.migration_time);
  if (p.clearance.obstacle >= 0) o.min_obstacle_distance = p.clearance.min_clearance;
  o.rotation_maneuvers = countManeuvers(p.elements);
  o.curvature = trajectoryCurvature(p.elements);
  o.feasible = p.feasible;
  o.elements = static_cast<int>(p.elements.size());
  o.objective = {p.terms.total, p.terms.obstacle, p.terms.curvature, p.terms.length,
                 p.terms.time,  p.terms.goal,     p.terms.rotation};
  return o;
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
  // Every rule `vleader validate` checks (scenario_checks.hpp), as `run` refuses them.
  const PlanningStart checked = requirePlannable(s);
  const DistanceField field(obstaclesInFlightVolume(s, s.obstacles));  // as `run` (scenario_flight.hpp)
  const FormationGeometry& formation = checked.formation;
  const int M = checked.variable_elements;
  const auto& initial = checked.initial;
  const AutoPathReport& path = checked.path;
  const bool automatic = s.initial.kind == InitialKind::Auto;
  if (automatic) info(g, autoPathLine(path));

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
  writeSceneJson(out.file("scene.json"), sceneFile(s, {}), scenarioProvenance(s));
  PlanMetrics m;
  m.plan = planOutcome(s, plan);
  m.initial = planOutcome(s, before);
  // A feasible plan the solver did not bring to a KKT point (iteration or time cap, a plateau,
  // a numerical failure) is written, but is no success.
  const bool converged = usable(plan.summary.status);
  m.status = !plan.feasible ? "failed" : converged ? "success" : "not_converged";
  m.solver_status = toString(plan.summary.status);
  m.iterations = plan.summary.iterations;
  m.message = plan.summary.message;
  m.leader_solve_ms = SolveTimes::of({plan.summary.solve_ms});
  if (automatic) m.initial_path_clearance = path.clearance;
  writeMetricsJson(out.file("metrics.json"), m, scenarioProvenance(s));
  const std::string& status = m.status;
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
