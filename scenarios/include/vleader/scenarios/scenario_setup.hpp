#pragma once
// From a loaded scenario to the planner's inputs: formation geometry, initial trajectory, the
// leader problem. Errors that depend on the geometry (start inside an obstacle, an initial
// trajectory that collides) are InputErrors naming the scenario file and key.

#include <string>
#include <vector>

#include "vleader/planner/formation_geometry.hpp"
#include "vleader/planner/leader_problem.hpp"
#include "vleader/scenarios/scenario.hpp"
#include "vleader/scene/distance_field.hpp"

namespace vleader {

/// The obstacles known at the start (a flight discovers the others): what the initial trajectory
/// is built and checked against, by `run` and `plan` alike.
std::vector<Obstacle> obstaclesKnownAtStart(const Scenario& s);

/// The obstacles the planners see: with a flight volume, those whose bounds reach into it. One
/// wholly below its ground or above its ceiling (a floor slab, a roof) is kept away by the
/// volume's rows instead of pushing the flight off its height through the obstacle term.
std::vector<Obstacle> obstaclesInFlightVolume(const Scenario& s, std::vector<Obstacle> obstacles);

/// The formation with the leader on its migration circle; InputError at the formation's first
/// finding otherwise (scenario_checks.hpp: followers distinct and apart, leader in front).
FormationGeometry scenarioFormation(const Scenario& s);

/// What `initial: auto` planned for (docs/scenario-format.md `initial`): the clearance radius
/// the path keeps, the two it chose between, and the path's narrowest point.
struct AutoPathReport {
  double clearance = 0.0;  ///< [m] the one the whole path keeps: `preferred` or `required`
  double required = 0.0;   ///< the formation squeezed to its narrowest shape (thesis 6.2)
  double preferred = 0.0;  ///< the sphere around the nominal formation
  double narrowest = 0.0;  ///< the path centre line's smallest obstacle distance [m]
  Eigen::Vector3d narrowest_at = Eigen::Vector3d::Zero();
};

/// One line for the user: "initial path: auto, clearance ... (squeezed ... nominal ...), narrowest ...".
std::string autoPathLine(const AutoPathReport& report);

/// The initial trajectory's elements laid out as the extended vector (N fixed + M variable).
/// `field` holds the obstacles the initial trajectory must avoid (used by `initial: auto`).
/// `variable_elements` receives M (it may exceed planner.horizon_variable for long paths).
std::vector<ControlElement> scenarioInitialTrajectory(const Scenario& s, const FormationGeometry& formation,
                                                      const DistanceField& field, int* variable_elements,
                                                      AutoPathReport* report = nullptr);

/// The leader problem from the scenario's start (or a given state) against `field`.
LeaderProblemSetup scenarioLeaderSetup(const Scenario& s, const FormationGeometry& formation,
                                       const DistanceField& field, int variable_elements);

/// `start.yaw: auto` (docs/scenario-format.md): the heading of the initial trajectory's first leg —
/// for waypoints the first point (waypoint or goal) horizontally away from the start, for
/// `initial: auto` the first leg of the path found — so that the formation needs no rotation
/// maneuver to set off. The initial trajectory is built with a guess and the guess turned by its
/// first maneuver until that is below the corner threshold (a few builds at most). When no
/// trajectory can be built yet, the heading towards the goal (the checks then say why).
double startYawFacingFirstLeg(const Scenario& s);

/// Checks start and goal against the obstacles (InputError naming `start`/`goal` and the obstacle).
void checkStartAndGoal(const Scenario& s, const DistanceField& all_obstacles);

/// Checks the initial trajectory (InputError at `initial` saying where and when it collides).
void checkInitialTrajectory(const Scenario& s, const FormationGeometry& formation, const DistanceField& field,
                            const std::vector<ControlElement>& elements);

}  // namespace vleader
