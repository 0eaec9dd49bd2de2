#pragma once
// A whole Gazebo world (.world / .sdf) -> a map of obstacles (docs/import.md, "Gazebo worlds").
// libsdformat reads the world with its <include>s of model:// URIs and nested models; every
// collision of every link becomes obstacles in the world frame: box, sphere and cylinder as exact
// obstacles of their own type where the pose allows it (a box yawed about +Z, an upright
// cylinder), as tight convex hulls otherwise; meshes through importMesh (mesh_import.hpp) with
// the collision's <scale> and pose. Visual geometry is ignored. libsdformat appears only in the
// .cpp file.

#include <cstddef>
#include <string>
#include <vector>

#include "vleader/importers/mesh_import.hpp"
#include "vleader/scene/obstacle.hpp"

namespace vleader {

struct WorldImportOptions {
  /// Directories searched, in order, for model://NAME (each holds NAME/model.sdf), like Gazebo's
  /// GAZEBO_MODEL_PATH (the CLI adds that variable's entries after --model-path).
  std::vector<std::string> model_paths;
  /// A missing model or mesh: false, an InputError listing all of them; true, skipped with a
  /// warning and listed in WorldImportResult::skipped (and in the map's source block).
  bool skip_missing = false;
  /// For the collision meshes (up axis, tolerances); its scale multiplies each mesh's <scale>.
  ImportOptions mesh;
};

struct WorldImportResult {
  std::vector<Obstacle> obstacles;  ///< named MODEL/LINK/COLLISION (a mesh's pieces: ..._k)
  std::vector<std::string> obstacle_models;  ///< per obstacle: its top-level model in the world
  std::vector<std::string> skipped;          ///< what was left out and why (one line each)
  std::vector<std::string> warnings;
  std::string source_file;
  std::string source_sha256;
  std::string world_name;
  std::size_t models = 0;      ///< models in the world, nested ones included
  std::size_t collisions = 0;  ///< collision elements read
  std::size_t meshes = 0;      ///< distinct mesh files imported
  Aabb map_bounds;
  double seconds = 0.0;  ///< wall time
};

/// Reads a world. Throws InputError naming the file for a missing or malformed world, a world
/// without obstacles, and (without skip_missing) every model and mesh that cannot be found.
WorldImportResult importWorld(const std::string& path, const WorldImportOptions& options = {});

/// The map file (YAML) of a world import: name, description, source {file, sha256, format: sdf,
/// world, models, skipped}, obstacles of every type with their model names.
std::string worldMapYaml(const WorldImportResult& result, const std::string& map_name);

}  // namespace vleader
