#pragma once
// `initial: auto` (docs/scenario-format.md): a collision-free polyline for the formation's bounding sphere,
// found with OMPL (RRT-Connect) and shortened by shortcutting. OMPL stays in auto_path.cpp.

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "vleader/planner/formation.hpp"
#include "vleader/scene/distance_field.hpp"
#include "vleader/scene/obstacle.hpp"

namespace vleader {

/// A path from `start` to `goal` (both included) whose every point keeps a sphere of
/// `clearance_radius` free of the field's obstacles and stays inside `bounds`. Deterministic for a
/// fixed `seed` (as long as the planner finishes inside the time limit). nullopt when start or
/// goal is in collision or out of bounds, or when no path is found within `time_limit_s`.
std::optional<std::vector<Eigen::Vector3d>> findFormationPath(const DistanceField& field,
                                                              const Eigen::Vector3d& start,
                                                              const Eigen::Vector3d& goal,
                                                              double clearance_radius, const Aabb& bounds,
                                                              double time_limit_s, unsigned seed = 1);

/// The clearance radius a path of the formation needs where the formation squeezes through a gap
/// narrower than itself (thesis 6.2: the followers keep curvilinear offsets and deform within
/// `max_deviation` of their places). Followers less than `min_separation` apart in p form a row; at
/// its narrowest a row of n is (n − 1)·min_separation wide (neighbours at min_separation) and no
/// narrower than its widest |q| less max_deviation; height likewise from |r|. The widest such
/// half-extent, plus robot_radius and safety_distance (every follower's body and its clearance).
double squeezedFormationClearance(const std::vector<CurvilinearOffset>& offsets, double robot_radius,
                                  double safety_distance, double min_separation, double max_deviation);

/// The clearances of a formation path: `required` is a hard bound (squeezedFormationClearance),
/// `preferred` the sphere around the nominal formation; between the two the path keeps as wide as
/// the passages allow.
struct PathClearance {
  double required = 0.0;
  double preferred = 0.0;
  /// Free distance each interior corner needs (0: none). A rotation maneuver at a corner swings
  /// the virtual leader on its migration circle around the formation's centre (thesis 5.2.2), so
  /// with maneuver corners a corner next to a door is moved back along its legs until the circle
  /// (plus the robot's radius and safety distance) fits.
  double corner = 0.0;
};

/// The outcome of planFormationPath: a path, or where the search was blocked.
struct FormationPathPlan {
  std::vector<Eigen::Vector3d> path;  ///< start..goal, empty when none was found
  double clearance = 0.0;             ///< the clearance radius the whole path keeps [m]
  double narrowest = 0.0;             ///< smallest obstacle distance of the path's centre line [m]
  Eigen::Vector3d narrowest_at = Eigen::Vector3d::Zero();
  /// No path: the point of the search's start tree nearest to the goal, its distance to the goal
  /// and the free distance around it; and the widest clearance a path exists for (0: none even
  /// for `single_robot`), with that path's narrowest gap.
  Eigen::Vector3d nearest_approach = Eigen::Vector3d::Zero();
  double nearest_goal_distance = 0.0;
  double nearest_free = 0.0;
  double widest_available = 0.0;
  Eigen::Vector3d widest_narrowest_at = Eigen::Vector3d::Zero();
  bool found() const { return !path.empty(); }
};

/// A path for the formation (docs/scenario-format.md `initial`): the nominal formation's sphere
/// (`preferred`) when it passes; otherwise the squeezed formation's (`required`), pushed away from
/// obstacles towards `preferred` wherever there is room and shortened without narrowing it (the
/// remaining width is a preference, not a bound). Failing both, the search for `single_robot`
/// (robot radius + safety distance) says where the formation is blocked and how wide the passage is.
FormationPathPlan planFormationPath(const DistanceField& field, const Eigen::Vector3d& start,
                                    const Eigen::Vector3d& goal, const PathClearance& clearance,
                                    double single_robot, const Aabb& bounds, double time_limit_s,
                                    unsigned seed = 1);

/// True when the sphere of `clearance_radius` moved along the segment a-b never touches an
/// obstacle (sphere tracing with the field's distances; exact up to 1e-4 m).
bool segmentIsFree(const DistanceField& field, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                   double clearance_radius);

}  // namespace vleader
