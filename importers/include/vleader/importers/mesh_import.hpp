#pragma once
// CAD mesh -> convex obstacles (docs/import.md). assimp loads the file, CGAL makes the convex
// parts; neither appears here. The library never prints: everything the user should
// see is in ImportResult (counts, warnings, coverage).

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "vleader/scene/obstacle.hpp"

namespace vleader {

/// How far an import is (ImportOptions::on_progress), e.g. for a progress line on a terminal.
struct ImportProgress {
  const char* stage = "";     ///< "pieces" (a mesh's connected pieces) or "collisions" (a world's)
  std::size_t done = 0;       ///< pieces or collision elements processed
  std::size_t total = 0;      ///< of how many (0: not known in advance)
  std::size_t obstacles = 0;  ///< obstacles made so far
};

struct ImportOptions {
  /// 'y', 'z', or 'a' (auto: the file's own up axis — COLLADA <up_axis>, FBX UpAxis — else the
  /// format's convention: glTF and OBJ are Y-up, STL/PLY/OFF/3MF and the rest Z-up).
  char up_axis = 'a';
  /// Extra factor after the file's unit metadata (COLLADA <unit meter>) has been applied.
  double scale = 1.0;
  /// [m] a piece whose hull lies within this distance of the piece's surface is "nearly convex"
  /// and becomes its hull; also the coverage tolerance and the planar-patch tolerance.
  double convex_tolerance = 0.05;
  /// [m] full thickness of the slab made around each planar patch of an open surface.
  double slab_thickness = 0.05;
  /// [m] pieces whose bounding-box diagonal is smaller than this are skipped.
  double min_piece_size = 0.0;
  /// Drop large horizontal patches/pieces spanning most of the map (floors and ceilings).
  bool drop_floor_ceiling = false;
  /// Closed non-convex pieces with more triangles than this are not given to the Nef
  /// decomposition (its cost grows fast) but fall back to slabs.
  std::size_t nef_max_faces = 2000;
  /// [s] total CPU-time budget for Nef decompositions in one import; once spent, the remaining
  /// closed non-convex pieces fall back to slabs. A safety net for pathological meshes:
  /// nef_max_faces is the guard that does not depend on the machine.
  double nef_time_limit = 20.0;
  /// Budgets of the whole import (docs/import.md "Budgets"): a file beyond them is refused
  /// (InputError naming the file and the budget), never a hang. Neither changes a map that is
  /// written, so neither is recorded in it.
  /// Triangles after loading (polygons count as the triangles they become; vertices up to three
  /// times as many), checked before assimp triangulates and before the pipeline starts.
  std::size_t max_triangles = 1000000;
  /// [s] CPU time of the whole pipeline after loading (this thread's), checked inside every loop
  /// whose cost grows with the mesh; once spent, the import stops.
  double time_limit = 120.0;
  /// Coverage: fail (InputError) instead of only reporting when the worst uncovered distance
  /// exceeds convex_tolerance.
  bool fail_on_uncovered = true;
  /// Called as the import goes (unset: nothing); it only observes, the map does not depend on it.
  std::function<void(const ImportProgress&)> on_progress;

  /// Empty when valid, else what is wrong ("scale must be > 0").
  std::string validate() const;
};

/// How one connected piece of the mesh was turned into obstacles.
enum class PieceKind { Hull, Decomposition, Slabs, Skipped };
const char* toString(PieceKind kind);

struct PieceReport {
  int index = 0;  ///< piece number (the obstacles are named piece_<index>[_<k>])
  PieceKind kind = PieceKind::Skipped;
  std::size_t triangles = 0;  ///< input triangles of the piece
  std::size_t obstacles = 0;  ///< obstacles it produced
  bool closed = false;
  std::string note;  ///< why skipped / why a fallback was taken; empty otherwise
};

struct ImportResult {
  std::vector<Obstacle> obstacles;  ///< all Convex, named piece_<i> or piece_<i>_<k>
  std::vector<PieceReport> pieces;

  // Summary counts (pieces, not obstacles).
  std::size_t hulls = 0;
  std::size_t decompositions = 0;
  std::size_t slab_pieces = 0;
  std::size_t skipped = 0;
  std::size_t slabs = 0;                ///< obstacles made as slabs (incl. fallbacks)
  std::size_t decomposition_parts = 0;  ///< obstacles made by Nef decompositions
  std::size_t dropped_floor_patches = 0;
  std::size_t degenerate_triangles = 0;  ///< dropped while loading (zero area)
  std::size_t input_triangles = 0;       ///< non-degenerate triangles after loading
  std::size_t skipped_triangles = 0;     ///< triangles of skipped pieces and dropped patches
  std::vector<std::string> warnings;

  Aabb mesh_bounds;  ///< of the input triangles, metres, Z up
  Aabb map_bounds;   ///< of the obstacles

  /// Coverage (docs/import.md): the largest distance from a sample point of a kept input triangle
  /// (vertices, edge midpoints, centroid) to the union of obstacles; 0 when all are inside.
  double worst_uncovered_distance = 0.0;
  Eigen::Vector3d worst_uncovered_point = Eigen::Vector3d::Zero();
  std::size_t coverage_samples = 0;
  bool coverage_ok = true;

  std::string source_file;
  std::string source_format;  ///< file extension, lower case ("dae")
  std::string source_sha256;  ///< hex digest of the file's bytes
  double unit_scale = 1.0;    ///< metres per file unit found in the file's metadata
  char up_axis_used = 'z';
  double seconds = 0.0;      ///< wall time of the import
  double nef_seconds = 0.0;  ///< CPU time spent in Nef decompositions
};

/// Imports a mesh file. Throws InputError (naming the file) for a missing, empty, truncated or
/// unreadable file, no triangles, only degenerate triangles, an absurd size (> 10 km), invalid
/// options, or (with fail_on_uncovered) a failed coverage check.
ImportResult importMesh(const std::string& path, const ImportOptions& options = {});

/// Same for a triangle soup already in metres, Z up (tests, programmatic maps). `name` stands in
/// for the file in messages.
ImportResult importTriangles(const std::vector<Eigen::Vector3d>& vertices,
                             const std::vector<std::array<int, 3>>& triangles, const ImportOptions& options,
                             const std::string& name = "<triangles>");

/// The map file (YAML) for an import: name, description, source {file, sha256, format},
/// options, obstacles [{name, type: convex, vertices}]. Coordinates in metres, 6 decimals.
std::string mapYaml(const ImportResult& result, const ImportOptions& options, const std::string& map_name);

/// Worst distance from `points` to the union of `obstacles` (0 when all are inside); the
/// check import runs, exposed for tests. `worst_point` receives the worst point when not null.
double worstUncoveredDistance(const std::vector<Eigen::Vector3d>& points,
                              const std::vector<Obstacle>& obstacles, Eigen::Vector3d* worst_point = nullptr);

}  // namespace vleader
