#pragma once
// Internal: the plain triangle soup the import pipeline works on (metres, Z up).

#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

namespace vleader::importers_detail {

struct TriangleSoup {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::array<int, 3>> triangles;
};

/// Result of a Nef-polyhedron convex decomposition of one closed piece.
struct NefDecomposition {
  bool ok = false;
  std::string error;                                ///< why it failed (not closed, self-intersecting, ...)
  std::vector<std::vector<Eigen::Vector3d>> parts;  ///< vertices of each convex part
};

/// Exact convex decomposition (CGAL Nef_polyhedron_3 + convex_decomposition_3) of a closed
/// piece. Never throws: CGAL failures are reported in `error`. All Nef code lives in
/// nef_decomposition.cpp, the one translation unit that pays its compile cost (docs/dependencies.md).
NefDecomposition decomposeClosedPiece(const TriangleSoup& piece);

}  // namespace vleader::importers_detail

namespace vleader {
struct ImportOptions;
}

namespace vleader::importers_detail {

/// A mesh file read by assimp, in metres and Z up.
struct LoadedMesh {
  TriangleSoup soup;
  std::string format;                       ///< lower-case extension
  std::string sha256;                       ///< of the file's bytes
  double unit_scale = 1.0;                  ///< metres per file unit from the file's metadata
  char up_axis = 'z';                       ///< the up axis the file was read with
  std::size_t non_triangle_primitives = 0;  ///< points/lines assimp found (ignored)
};

/// Reads any assimp format, applies node transforms, unit metadata, the up axis and the scale.
/// Throws InputError naming the file for every way a file can be unusable.
LoadedMesh loadMeshFile(const std::string& path, const ImportOptions& options);

}  // namespace vleader::importers_detail
