// The leader's optimisation on the corridor scenario (docs/performance.md targets: global ≤ 100 ms median,
// warm-started MPC step ≤ 10 ms median), and one evaluation of its problem (the inner cost).

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "vleader/planner/kinematics.hpp"
#include "vleader/planner/leader_planner.hpp"
#include "vleader/planner/leader_problem.hpp"
#include "vleader/scenarios/scenario_loader.hpp"
#include "vleader/scenarios/scenario_setup.hpp"

namespace {

using namespace vleader;

// The corridor as `vleader plan` sets it up: initial trajectory from the scenario's waypoints.
struct Corridor {
  Scenario s = loadScenario(std::string(VLEADER_SCENARIOS_DIR) + "/corridor.yaml");
  DistanceField field{s.obstacles};
  FormationGeometry formation = scenarioFormation(s);
  int M = 0;
  std::vector<ControlElement> initial = scenarioInitialTrajectory(s, formation, field, &M);
  LeaderProblemSetup setup = scenarioLeaderSetup(s, formation, field, M);
};

void BM_LeaderGlobalCorridor(benchmark::State& state) {
  const Corridor c;
  LeaderPlanner planner;
  for (auto _ : state) {
    const LeaderPlan p = planner.solve(c.setup, c.initial, false);
    benchmark::DoNotOptimize(p.terms.total);
    state.counters["iterations"] = p.summary.iterations;
    state.counters["feasible"] = p.feasible;
  }
}
BENCHMARK(BM_LeaderGlobalCorridor)->Unit(benchmark::kMillisecond)->Iterations(5);

// The leader's receding horizon through the corridor, re-planning warm at every step (the closed
// loop re-plans every 4th) until only fixed elements are left; the counters give the median and
// 95th percentile of one MPC solve. VLEADER_BENCH_TRACE=1 prints every step.
void BM_LeaderMpcStepCorridor(benchmark::State& state) {
  const Corridor c;
  LeaderPlanner planner;
  const LeaderPlan global = planner.solve(c.setup, c.initial, false);
  std::vector<double> ms;
  int steps = 0, feasible = 0;
  for (auto _ : state) {
    ms.clear();
    LeaderProblemSetup st = c.setup;
    st.settings.max_iterations = 40;  // the closed loop's leader_mpc_iterations
    std::vector<ControlElement> plan = global.elements;
    int M = global.variable_elements;
    steps = feasible = 0;
    // Until the variable part is used up: from there the plan is flown out to the goal.
    while (steps < 200 && M > 0) {
      st.current = plan[0];
      st.current.alpha = 0.0;
      st.start = endPose(st.start, {plan[0]}, c.formation.migration);
      plan = shiftExtendedVector(plan, st.fixed_elements, M, st.settings);
      st.variable_elements = M;
      const LeaderPlan p = planner.solve(st, plan, true);
      ms.push_back(p.summary.solve_ms);
      if (p.feasible) {
        plan = p.elements;
        ++feasible;
      }
      ++steps;
      if (std::getenv("VLEADER_BENCH_TRACE"))
        std::fprintf(stderr, "%d M=%d E=%zu d=%.3f ms=%.2f %s\n", steps, M, plan.size(),
                     (st.start.position - st.goal).norm(), p.summary.solve_ms, p.summary.message.c_str());
    }
  }
  std::sort(ms.begin(), ms.end());
  state.counters["steps"] = steps;
  state.counters["feasible_steps"] = feasible;
  state.counters["median_ms"] = ms.empty() ? 0.0 : ms[ms.size() / 2];
  state.counters["p95_ms"] = ms.empty() ? 0.0 : ms[std::min(ms.size() - 1, ms.size() * 95 / 100)];
}
BENCHMARK(BM_LeaderMpcStepCorridor)->Unit(benchmark::kMillisecond)->Iterations(1);

// The corridor's setup with α free / fixed from the guess, as LeaderPlanner::solve sets them
// (0.05 rad threshold): the problem the evaluation and Hessian benchmarks measure.
LeaderProblemSetup alphaFromGuess(const Corridor& c) {
  LeaderProblemSetup setup = c.setup;
  setup.alpha_free.resize(c.initial.size());
  setup.alpha_fixed.assign(c.initial.size(), 0.0);
  for (size_t j = 0; j < c.initial.size(); ++j) setup.alpha_free[j] = std::abs(c.initial[j].alpha) > 0.05;
  return setup;
}

// One evaluation of the corridor problem at the initial trajectory. Arg: 1 with derivatives.
void BM_LeaderEvaluateCorridor(benchmark::State& state) {
  const Corridor c;
  const LeaderProblem problem(alphaFromGuess(c), c.initial);
  const Eigen::VectorXd x = packElements(c.initial);
  const bool derivatives = state.range(0) != 0;
  NlpEvaluation eval;
  for (auto _ : state) {
    problem.evaluate(x, derivatives, eval);
    benchmark::DoNotOptimize(eval.f);
    benchmark::ClobberMemory();
  }
  state.counters["variables"] = problem.numVariables();
  state.counters["samples"] = problem.numSamples();
}
BENCHMARK(BM_LeaderEvaluateCorridor)->Arg(1)->Arg(0)->Unit(benchmark::kMicrosecond);

// The exact Hessian of the Lagrangian at the same point (σ = 1, multipliers 0.5 on every row, so
// every row's second derivatives are computed): one evaluation with derivatives inside, then the
// second-order sweep; compare with BM_LeaderEvaluateCorridor/1.
void BM_LeaderHessianCorridor(benchmark::State& state) {
  const Corridor c;
  const LeaderProblem problem(alphaFromGuess(c), c.initial);
  const Eigen::VectorXd x = packElements(c.initial);
  const Eigen::VectorXd lambda = Eigen::VectorXd::Constant(problem.numConstraints(), 0.5);
  Eigen::MatrixXd H;
  for (auto _ : state) {
    problem.lagrangianHessian(x, 1.0, lambda, H);
    benchmark::DoNotOptimize(H.data());
    benchmark::ClobberMemory();
  }
  state.counters["variables"] = problem.numVariables();
  state.counters["rows"] = problem.numConstraints();
}
BENCHMARK(BM_LeaderHessianCorridor)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
