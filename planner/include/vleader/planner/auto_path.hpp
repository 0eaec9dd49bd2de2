#pragma once
// `initial: auto` (docs/scenario-format.md): a collision-free polyline for the formation's bounding sphere,
// found with OMPL (RRT-Connect) and shortened by shortcutting. OMPL stays in auto_path.cpp.

#include <Eigen/Core>
#include <optional>
#include <vector>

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

/// True when the sphere of `clearance_radius` moved along the segment a-b never touches an
/// obstacle (sphere tracing with the field's distances; exact up to 1e-4 m).
bool segmentIsFree(const DistanceField& field, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                   double clearance_radius);

}  // namespace vleader
