#pragma once
// Where a plan may want a rotation maneuver (private to planner/): its sharp turns, and the
// plan with a turn replaced by a maneuver (thesis 5.3: a maneuver pays where a curve is much
// longer or not feasible; the optimiser then decides by the objective).

#include <vector>

#include "vleader/planner/control_element.hpp"

namespace vleader {

/// A run of elements turning one way: first..last (inclusive), heading change Σ ω_j Δt_j.
struct Turn {
  int first = 0, last = 0;
  double heading_change = 0.0;  ///< [rad]
};

/// Runs of consecutive elements without a maneuver whose |ω| exceeds `min_rate` with one sign,
/// turning by at least `min_change` in all; the largest turns first.
std::vector<Turn> findTurns(const std::vector<ControlElement>& elements, double min_rate, double min_change);

/// The plan with `turn` flown as a rotation maneuver at its middle element: straight before (the
/// old heading) and after (the new), α = the turn's heading change (thesis 5.2: the formation
/// turns by α in place). Speeds and durations stay; the solver re-balances them.
std::vector<ControlElement> turnAsManeuver(const std::vector<ControlElement>& elements, const Turn& turn);

}  // namespace vleader
