#pragma once
// metrics.json (docs/outputs.md#metricsjson): the outcome of a `run` (FlightMetrics) or of a
// `plan` (PlanMetrics). Which one a file holds is told by `solver_status`, written by plan only.

#include <optional>
#include <string>
#include <vector>

#include "vleader/results/provenance.hpp"

namespace vleader {

/// {median, p95, max} of a command's solve times [ms].
struct SolveTimes {
  double median = 0.0, p95 = 0.0, max = 0.0;
  /// Nearest-rank quantiles; zeros when there are no times.
  static SolveTimes of(std::vector<double> ms);
};

/// `vleader run`.
struct FlightMetrics {
  std::string status;          ///< success, clearance_violated, ..., max_time
  std::string status_message;  ///< empty: not written
  bool reached_goal = false;
  double time_of_flight = 0.0;
  int steps = 0;
  double min_obstacle_distance = 0.0, min_leader_obstacle_distance = 0.0, min_inter_robot_distance = 0.0;
  std::vector<double> max_deviation;  ///< per follower, f1 first
  double max_formation_deviation = 0.0;
  double deviation_bound = 0.0, formation_break_distance = 0.0, formation_break_time = 0.0;
  double final_leader_goal_distance = 0.0, final_formation_goal_distance = 0.0;
  int rotation_maneuvers = 0;
  double curvature = 0.0;
  SolveTimes leader_solve_ms, follower_solve_ms;
  int leader_solves = 0;
  int leader_fallbacks = 0, follower_fallbacks = 0, follower_solver_failures = 0;
  double safety_distance = 0.0, min_separation = 0.0;
  /// Lowest and highest centre of any follower [m] (against the scenario's flight_volume).
  double min_altitude = 0.0, max_altitude = 0.0;
  /// `initial: auto`: the clearance radius the path was planned for [m]; none otherwise.
  std::optional<double> initial_path_clearance;
};

/// The objective terms of a leader plan (thesis 4.4, 5.3).
struct PlanObjective {
  double total = 0.0, obstacle = 0.0, curvature = 0.0, length = 0.0, time = 0.0, goal = 0.0, rotation = 0.0;
};

/// What `plan` says of one leader trajectory, the optimised one and the initial one alike.
struct PlanOutcome {
  bool reached_goal = false;
  double time_of_flight = 0.0;                 ///< hover times included [s]
  std::optional<double> min_obstacle_distance;  ///< none without obstacles (null)
  int rotation_maneuvers = 0;
  double curvature = 0.0;
  bool feasible = false;
  int elements = 0;
  PlanObjective objective;
};

/// `vleader plan`: the optimised plan's outcome at the top level, the initial one under `initial`.
struct PlanMetrics {
  PlanOutcome plan, initial;
  std::string status;         ///< success, not_converged, failed
  std::string solver_status;  ///< NlpStatus
  int iterations = 0;
  std::string message;  ///< the solver's summary
  SolveTimes leader_solve_ms;
  /// `initial: auto`: the clearance radius the path was planned for [m]; none otherwise.
  std::optional<double> initial_path_clearance;
};

/// One metrics.json: exactly one of the two is set.
struct MetricsFile {
  std::optional<FlightMetrics> flight;
  std::optional<PlanMetrics> plan;
  double timeOfFlight() const;
  std::optional<double> minObstacleDistance() const;
};

bool operator==(const SolveTimes& a, const SolveTimes& b);
bool operator==(const FlightMetrics& a, const FlightMetrics& b);
bool operator==(const PlanOutcome& a, const PlanOutcome& b);
bool operator==(const PlanMetrics& a, const PlanMetrics& b);

/// Both write `format_version` and `provenance` (provenance.hpp) beside the metrics.
void writeMetricsJson(const std::string& path, const FlightMetrics& m, const Provenance& p);
void writeMetricsJson(const std::string& path, const PlanMetrics& m, const Provenance& p);

/// Throws InputError naming the file and the key path of a missing or bad value.
MetricsFile readMetricsJson(const std::string& path);

}  // namespace vleader
