// planner.max_cpu_time bounds a leader plan as a whole (docs/scenario-format.md): every solve of
// one plan — the candidate rounds, the Ipopt retry and resumed solve, the snap's re-solve, the
// maneuver candidates — shares it, and a plan it ended says so instead of claiming success.

#include <gtest/gtest.h>

#include <chrono>

#include "vleader/planner/leader_planner.hpp"
#include "vleader/scenarios/scenario_checks.hpp"
#include "vleader/scenarios/scenario_loader.hpp"
#include "vleader/scenarios/scenario_setup.hpp"
#include "vleader/scene/distance_field.hpp"

namespace vleader {
namespace {

// small_house_auto as `vleader plan` sets it up (the path and the field from the obstacles in the
// flight volume) with Ipopt: 295 variables, 642 rows in the first candidate round (200 iterations
// in 11 s) and 1323 in the second (161 s), a global plan of many minutes — far more than the cap.
TEST(LeaderTimeCap, AGlobalPlanEndsWithinPlannerMaxCpuTime) {
  {
    Scenario s = loadScenario(std::string(VLEADER_SCENARIOS_DIR) + "/small_house_auto.yaml");
    s.planner.algorithm = NlpAlgorithm::InteriorPoint;
    s.planner.max_cpu_time = 2.0;  // [s]
    const PlanningStart start = requirePlannable(s);
    const DistanceField field(obstaclesInFlightVolume(s, s.obstacles));
    const LeaderProblemSetup setup = scenarioLeaderSetup(s, start.formation, field, start.variable_elements);
    LeaderPlanner planner;
    const auto t0 = std::chrono::steady_clock::now();
    const LeaderPlan plan = planner.solve(setup, start.initial, false);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    SCOPED_TRACE(plan.summary.message);
    EXPECT_EQ(plan.summary.status, SolveStatus::MaxTime);
    EXPECT_FALSE(usable(plan.summary.status));
    // 8 s beyond the cap: the backends look at the clock once per iteration (an Ipopt iteration
    // of the second round's 1323 rows took 0.8 s on the development machine, with the other core
    // busy; a CI machine running two tests at once may take twice that) and the plan is judged
    // after its last solve; it ended in 2.7 s. Without the shared budget each of the plan's solves
    // had the full cap (8 candidate rounds, retries and 4 maneuver candidates): 16.5 s.
    EXPECT_LT(seconds, s.planner.max_cpu_time + 8.0);
  }
}

}  // namespace
}  // namespace vleader
