#pragma once
// What scene.json records of a scenario: `run` and `plan` write the same scene.

#include <vector>

#include "vleader/results/scene_file.hpp"
#include "vleader/scenarios/scenario.hpp"

namespace vleader::cli {

/// `discovered_at`: per obstacle, when the flight discovered it (+inf: never); empty for a plan,
/// which knows every obstacle from the start (discovered_at 0 for those a flight would discover).
inline SceneFile sceneFile(const Scenario& s, const std::vector<double>& discovered_at) {
  SceneFile f;
  f.scenario = s.name;
  f.obstacles = obstaclesAsFlown(s.obstacles, discovered_at);
  f.robot_radius = s.robot_radius;
  f.safety_distance = s.safety_distance;
  f.min_separation = s.min_separation;
  f.start = s.start.position;
  f.goal = s.goal;
  f.goal_tolerance = s.goal_tolerance;
  f.render = SceneRender{s.render.width, s.render.height, s.render.views, s.render.azimuth_deg,
                         s.render.elevation_deg};
  if (s.flight_volume) f.flight_volume = SceneVolume{s.flight_volume->min, s.flight_volume->max};
  return f;
}

}  // namespace vleader::cli
