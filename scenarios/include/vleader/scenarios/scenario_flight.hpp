#pragma once
// A scenario's closed-loop flight: its inputs from the scenario, and its outcome judged against
// the scenario's rules (`vleader run`, the benchmarks).

#include "vleader/planner/formation_flight.hpp"
#include "vleader/results/metrics_file.hpp"
#include "vleader/scenarios/scenario.hpp"
#include "vleader/scenarios/scenario_setup.hpp"

namespace vleader {

/// The closed loop's inputs: the scenario checked as `vleader validate` checks it
/// (requirePlannable: InputError naming the scenario's key and line otherwise), the formation and
/// the initial trajectory built on the way, the settings copied. With a flight volume, the
/// planners see only the obstacles that reach into it (obstaclesInFlightVolume). `report`
/// receives what `initial: auto` planned for.
FlightSetup scenarioFlightSetup(const Scenario& s, AutoPathReport* report = nullptr);

/// metrics.json of a flight (docs/outputs.md). `status` is "success" only when the formation
/// reached the goal in place with clearance (leader and followers, 1 mm of round-off) and
/// separation kept; a flight that reached the goal but broke one says which
/// (`clearance_violated`, `separation_violated`, `left_flight_volume`: a follower's body outside
/// the flight volume by more than 1 cm); one that did not, why it ended.
FlightMetrics scenarioFlightMetrics(const Scenario& s, const FlightResult& r, const AutoPathReport* report = nullptr);

}  // namespace vleader
