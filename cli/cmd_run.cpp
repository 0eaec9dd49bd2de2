// `vleader run SCENARIO -o DIR`: the closed-loop MPC flight of the whole formation.

#include <cmath>
#include <filesystem>
#include <iostream>

#include "command.hpp"
#include "figures_hook.hpp"
#include "progress_line.hpp"
#include "scene_of.hpp"
#include "solver_option.hpp"
#include "vleader/common/atomic_file.hpp"
#include "vleader/planner/formation_flight.hpp"
#include "vleader/planner/leader_planner.hpp"
#include "vleader/results/events_file.hpp"
#include "vleader/results/metrics_file.hpp"
#include "vleader/results/mrs_trajectory_file.hpp"
#include "vleader/results/objectives_file.hpp"
#include "vleader/results/result_directory.hpp"
#include "vleader/results/robot_name.hpp"
#include "vleader/results/scene_file.hpp"
#include "vleader/results/trajectory_file.hpp"
#include "vleader/scenarios/scenario_flight.hpp"
#include "vleader/scenarios/scenario_loader.hpp"
#include "vleader/scenarios/scenario_provenance.hpp"

namespace vleader::cli {
namespace {

// -v: a line per step; else on a terminal the progress line.
void report(const FlightProgress& p, const GlobalOptions& g, ProgressLine& progress) {
  char buf[200];
  const bool measured = p.min_clearance < 1e12;  // no obstacles: the "infinitely far" sentinel
  if (g.verbosity > 1) {
    char c[24] = "none";
    if (measured) std::snprintf(c, sizeof c, "%.3f m", p.min_clearance);
    std::snprintf(buf, sizeof buf,
                  "step %d: t %.2f s, leader %.1f ms, followers %.1f ms, min clearance %s, goal %.2f m",
                  p.step, p.t, p.leader_solve_ms, p.followers_solve_ms, c, p.goal_distance);
    progress.clear();
    std::cerr << buf << "\n";
    return;
  }
  std::snprintf(buf, sizeof buf,
                "run: t %.1f of at most %.0f s simulated, %d steps, leader %.1f m from the goal", p.t,
                p.max_time, p.step, p.goal_distance);
  progress.show(buf);
}

int runFlight(const std::string& scenario_path, const std::string& out_dir, bool figures,
              const GlobalOptions& g, const std::string& solver, int threads) {
  checkOutputDirectory(out_dir);
  Scenario s = loadScenario(scenario_path);
  applySolverOption(solver, s);
  AutoPathReport path;
  FlightSetup setup = scenarioFlightSetup(s, &path);
  const bool automatic = s.initial.kind == InitialKind::Auto;
  if (automatic) info(g, autoPathLine(path));
  setup.threads = threads;
  ProgressLine progress(g);
  if (g.verbosity > 1 || progress.enabled())
    setup.on_step = [&g, &progress](const FlightProgress& p) { report(p, g, progress); };
  const FlightResult r = flyFormation(setup);
  progress.clear();

  std::filesystem::create_directories(out_dir);
  ResultDirectory out(out_dir);
  writeTrajectoryCsv(out.file("trajectory.csv"), r.rows);
  const Provenance provenance = scenarioProvenance(s);
  writeSceneJson(out.file("scene.json"), sceneFile(s, r.discovered_at), provenance);
  writeEventsJson(out.file("events.json"), r.events, provenance);
  writeObjectivesCsv(out.file("objectives.csv"), r.objectives);
  const FlightMetrics m = scenarioFlightMetrics(s, r, automatic ? &path : nullptr);
  writeMetricsJson(out.file("metrics.json"), m, provenance);
  for (int i = 0; i <= static_cast<int>(r.follower_max_deviation.size()); ++i)
    writeMrsTrajectory(out.file("mrs/" + robotName(i) + ".txt"), r.rows, robotName(i));
  out.removeStale();
  if (figures) renderFiguresFor(out_dir, s.render, g);

  const std::string& status = m.status;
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
                  auto threads = std::make_shared<int>(0);
                  sub.add_option("scenario", *scenario, "Scenario file")->required();
                  sub.add_option("-o,--output", *out, "Output directory")->required();
                  sub.add_flag("--no-figures", *no_fig, "Do not render figures");
                  sub.add_option("--threads", *threads,
                                 "Threads of the follower solves (default 0: all cores; results do not depend on it)")
                      ->check(CLI::Range(0, 1024));
                  auto solver = addSolverOption(sub);
                  return [=, &g]() { return runFlight(*scenario, *out, !*no_fig, g, *solver, *threads); };
                });

}  // namespace
}  // namespace vleader::cli
