// Leader global optimisation on the corridor scenario (DESIGN §9 target: ≤ 100 ms median).

#include <benchmark/benchmark.h>

#include "vleader/planner/leader_planner.hpp"
#include "vleader/scenarios/scenario_loader.hpp"
#include "vleader/scenarios/scenario_setup.hpp"

namespace {

void BM_LeaderGlobalCorridor(benchmark::State& state) {
  using namespace vleader;
  const Scenario s = loadScenario(std::string(VLEADER_SCENARIOS_DIR) + "/corridor.yaml");
  const DistanceField field(s.obstacles);
  const FormationGeometry formation = scenarioFormation(s);
  int M = 0;
  const auto initial = scenarioInitialTrajectory(s, formation, field, &M);
  const LeaderProblemSetup setup = scenarioLeaderSetup(s, formation, field, M);
  LeaderPlanner planner;
  for (auto _ : state) {
    const LeaderPlan p = planner.solve(setup, initial, false);
    benchmark::DoNotOptimize(p.terms.total);
    state.counters["iterations"] = p.summary.iterations;
    state.counters["feasible"] = p.feasible;
  }
}
BENCHMARK(BM_LeaderGlobalCorridor)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
