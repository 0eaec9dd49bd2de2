// One follower MPC step (thesis 4.5): N = 6 elements, two boxes within the
// detection distance, three other robots nearby, solved by a reused, warm-started NlpSolver.
// Target: <= 2 ms median. The benchmarked step is the second of an MPC run: its initial point is
// the first step's solution shifted by one element, as the closed loop does.

#include <benchmark/benchmark.h>

#include <vector>

#include "vleader/planner/follower_problem.hpp"
#include "vleader/planner/kinematics.hpp"
#include "vleader/scene/distance_field.hpp"

namespace {

using namespace vleader;

constexpr double kSpeed = 0.6;  // leader's speed along +X [m/s]

// The step starting at time t0 = step·Δt from `start`; desired and other robots from the straight
// leader plan.
FollowerProblemSetup stepSetup(const DistanceField& field, const Pose& start, const ControlElement& current,
                               int step) {
  FollowerProblemSetup s;
  s.horizon = 6;
  s.dt = 0.25;
  s.start = start;
  s.current = current;
  s.field = &field;
  s.others.resize(3);
  const double y_others[3] = {0.6, -0.6, 0.0};
  const double x_others[3] = {0.0, 0.0, -0.6};
  for (int k = 1; k <= s.horizon; ++k) {
    const double x = kSpeed * s.dt * (step + k);
    s.desired.emplace_back(x, 0.0, 1.0);
    s.reference.push_back({0.0, kSpeed, 0.0, 0.0, s.dt});
    for (int i = 0; i < 3; ++i) s.others[i].emplace_back(x + x_others[i], y_others[i], 1.0);
  }
  return s;
}

// state.range(0): 0 = Ipopt, 1 = SLSQP (the closed loop's default for followers).
void BM_FollowerMpcStep(benchmark::State& state) {
  // Two boxes beside the corridor, within the 1 m detection distance of the follower's samples.
  const DistanceField field{{makeBox("left", {0.8, 0.9, 1.0}, {0.6, 0.4, 2.0}, 0.3),
                             makeBox("right", {1.4, -0.75, 1.0}, {0.5, 0.3, 2.0}, -0.2)}};
  NlpSolverOptions opt;
  opt.warm_start = true;
  opt.tolerance = 1e-5;  // as formation_flight.cpp
  opt.algorithm = state.range(0) == 0 ? NlpAlgorithm::InteriorPoint : NlpAlgorithm::Slsqp;
  NlpSolver solver(opt);

  // First step from a 0.25 m lateral error, initial point = reference controls.
  const Pose start0{{0.0, 0.25, 1.0}, 0.0};
  const ControlElement current0{0.0, kSpeed, 0.0, 0.0, 0.25};
  const FollowerProblem first(stepSetup(field, start0, current0, 0));
  const SolveSummary r0 = solver.solve(first, first.pack(first.setup().reference));
  // The closed loop flies any feasible result (a `stalled` SLSQP stop too), as here.
  if (!usable(r0.status) && r0.max_violation >= 1e-4) {
    state.SkipWithError(r0.message.c_str());
    return;
  }

  // Second step: fly element 0, shift the solution by one element (repeat the last).
  const auto el = first.elements(r0.x);
  const Pose start1 = endPose(start0, {el[0]}, MigrationModel{}, false);
  const FollowerProblem problem(stepSetup(field, start1, el[0], 1));
  std::vector<ControlElement> shifted(el.begin() + 1, el.end());
  shifted.push_back(el.back());
  const Eigen::VectorXd x0 = problem.pack(shifted);

  int iterations = 0, failures = 0;
  double cost = 0.0;
  for (auto _ : state) {
    const SolveSummary r = solver.solve(problem, x0);
    iterations = r.iterations;
    cost = r.cost;
    if (!usable(r.status) && r.max_violation >= 1e-4) ++failures;
    benchmark::DoNotOptimize(r.x.data());
  }
  state.counters["iterations"] = iterations;
  state.counters["failures"] = failures;
  state.counters["cost"] = cost;
}
BENCHMARK(BM_FollowerMpcStep)
    ->ArgName("sqp")
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);

// The problem's share of a step: one evaluation with derivatives (what Ipopt calls per iteration).
void BM_FollowerEvaluate(benchmark::State& state) {
  const DistanceField field{{makeBox("left", {0.8, 0.9, 1.0}, {0.6, 0.4, 2.0}, 0.3),
                             makeBox("right", {1.4, -0.75, 1.0}, {0.5, 0.3, 2.0}, -0.2)}};
  const FollowerProblem problem(
      stepSetup(field, Pose{{0.0, 0.25, 1.0}, 0.0}, ControlElement{0.0, kSpeed, 0.0, 0.0, 0.25}, 0));
  const Eigen::VectorXd x = problem.pack(problem.setup().reference);
  NlpEvaluation e;
  for (auto _ : state) {
    problem.evaluate(x, true, e);
    benchmark::DoNotOptimize(e.f);
  }
}
BENCHMARK(BM_FollowerEvaluate)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
