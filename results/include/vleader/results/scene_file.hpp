#pragma once
// scene.json (docs/outputs.md): the obstacles as flown, with the time each became known, and the
// sizes and places the figures draw. A box is written as the convex hull of its corners, so a
// reader needs only the convex, sphere and cylinder cases.

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "vleader/results/provenance.hpp"
#include "vleader/scene/obstacle.hpp"

namespace vleader {

/// The scenario's `render` settings, so `vleader render` redraws a result as `run` drew it.
struct SceneRender {
  int width = 0, height = 0;
  std::vector<std::string> views;  ///< "perspective", "top"
  double azimuth_deg = 0.0, elevation_deg = 0.0;
};

/// The scenario's `flight_volume`: the box the robots' bodies stay in; an unbounded side is
/// infinite (null in the file).
struct SceneVolume {
  Eigen::Vector3d min, max;
};

struct SceneFile {
  std::string scenario;  ///< the scenario's name
  /// Obstacle::discovered_at is when it became known in the flight (none: known from the start,
  /// or never discovered); discovered_within is not written.
  std::vector<Obstacle> obstacles;
  double robot_radius = 0.0;
  double safety_distance = 0.0;
  double min_separation = 0.0;
  std::optional<Eigen::Vector3d> start, goal;  ///< always written; optional in files read
  std::optional<double> goal_tolerance;
  std::optional<SceneRender> render;  ///< absent in files written before it was recorded
  std::optional<SceneVolume> flight_volume;  ///< absent without one
};

/// The obstacles as scene.json records them: each with discovered_at set to `discovered_at[i]` (its
/// discovery time in the flight; 0 when the list is shorter, as for a plan) unless it was known from
/// the start or never discovered (not finite).
std::vector<Obstacle> obstaclesAsFlown(const std::vector<Obstacle>& obstacles,
                                       const std::vector<double>& discovered_at);

void writeSceneJson(const std::string& path, const SceneFile& scene, const Provenance& p);

/// Throws InputError naming the file and the key path of a bad value (line: of a JSON syntax error).
SceneFile readSceneJson(const std::string& path);

}  // namespace vleader
