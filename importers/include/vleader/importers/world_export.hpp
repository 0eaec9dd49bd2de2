#pragma once
// Obstacles -> a Gazebo world (SDFormat 1.7 text), the opposite direction of world_import.hpp
// (docs/import.md, "Export to Gazebo"). The world frame is vleader's map frame: x east, y north,
// z up (ENU), which is what <spherical_coordinates> declares. Each obstacle becomes one static
// model with one link holding one <collision> and a matching <visual>: box, sphere and cylinder as
// their own SDF shapes, a convex obstacle as a mesh of its hull written beside the world (ASCII
// STL, Z up, in the model's frame) and referenced by a relative <uri>. The SDF is written as text:
// no libsdformat here.

#include <cstddef>
#include <string>
#include <vector>

#include "vleader/scene/obstacle.hpp"

namespace vleader {

struct WorldExportOptions {
  std::string world_name = "vleader";
  /// The geographic point of the world origin (WGS84); 0 unless the caller knows better.
  double latitude_deg = 0.0;
  double longitude_deg = 0.0;
  double elevation = 0.0;  ///< [m]
  /// Directory of the hull meshes, relative to the world file (the <uri>s are relative to it).
  std::string mesh_dir = "meshes";
};

/// A file written beside the world: its path relative to the world file's directory.
struct ExportedFile {
  std::string relative_path;
  std::string contents;
};

struct WorldExport {
  std::string sdf;                   ///< the world file's text
  std::vector<ExportedFile> meshes;  ///< one hull mesh per convex obstacle
  std::vector<std::string> model_names;  ///< per obstacle, its model's name (unique, see below)
};

/// The world of `obstacles`. Model names are the obstacle names; a name that is empty, repeats an
/// earlier one or the ground plane's gets a suffix _2, _3, ... so every model name is unique (SDF
/// requires it). Throws std::invalid_argument naming obstacles[i] and its name for a convex
/// obstacle whose points have no volume (the map and scenario loaders refuse those already).
WorldExport exportWorld(const std::vector<Obstacle>& obstacles, const WorldExportOptions& options = {});

/// Writes the world to `world_path` and its meshes beside it, each file atomically (meshes first,
/// so a world file never names a mesh that is not there). Throws InputError for a refused path.
void writeWorldExport(const std::string& world_path, const WorldExport& world);

}  // namespace vleader
