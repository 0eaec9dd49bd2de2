// The leader's global plan of every shipped scenario with each solver backend (vleader's SQP,
// Ipopt, SLSQP): time per plan, and as counters the cost, iterations and feasibility, so
// docs/performance.md can show what each backend costs and reaches on the same problems.

#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "vleader/planner/leader_planner.hpp"
#include "vleader/planner/leader_problem.hpp"
#include "vleader/scenarios/scenario_checks.hpp"
#include "vleader/scenarios/scenario_loader.hpp"
#include "vleader/scenarios/scenario_setup.hpp"

namespace {

using namespace vleader;

// Every shipped flight scenario (scenarios/*.yaml but the statistics batch).
const std::vector<std::string> kScenarios = {"rotation_maneuver", "obstacle_avoidance", "corridor",
                                             "slalom",            "large_formation",    "office",
                                             "office_door",       "small_house",        "small_house_auto"};

void BM_GlobalPlan(benchmark::State& state, const std::string& name, NlpAlgorithm algorithm) {
  const Scenario s = loadScenario(std::string(VLEADER_SCENARIOS_DIR) + "/" + name + ".yaml");
  // The problem `vleader plan` solves (cmd_plan.cpp): the initial trajectory as checked against the
  // obstacles known at the start, the map cut to the flight volume. (From the whole map the
  // automatic path of small_house_auto had 23 elements instead of the CLI's 59.)
  const PlanningStart checked = requirePlannable(s);
  const DistanceField field(obstaclesInFlightVolume(s, s.obstacles));
  const std::vector<ControlElement>& initial = checked.initial;
  LeaderProblemSetup setup = scenarioLeaderSetup(s, checked.formation, field, checked.variable_elements);
  setup.settings.algorithm = algorithm;
  LeaderPlanner planner;
  for (auto _ : state) {
    const LeaderPlan p = planner.solve(setup, initial, false);
    benchmark::DoNotOptimize(p.terms.total);
    state.counters["cost"] = p.terms.total;
    state.counters["iterations"] = p.summary.iterations;
    state.counters["feasible"] = p.feasible;
    int maneuvers = 0;
    for (const auto& e : p.elements) maneuvers += std::abs(e.alpha) > 0.05;
    state.counters["maneuvers"] = maneuvers;
  }
}

const int kRegistered = [] {
  const std::vector<std::pair<std::string, NlpAlgorithm>> backends = {
      {"sqp", NlpAlgorithm::Sqp}, {"ipopt", NlpAlgorithm::InteriorPoint}, {"slsqp", NlpAlgorithm::Slsqp}};
  for (const auto& name : kScenarios)
    for (const auto& [label, algorithm] : backends)
      benchmark::RegisterBenchmark(("BM_GlobalPlan/" + name + "/" + label).c_str(), BM_GlobalPlan, name, algorithm)
          ->Unit(benchmark::kMillisecond)
          ->Iterations(1);
  return 0;
}();

}  // namespace

BENCHMARK_MAIN();
