// assimp -> triangle soup in metres, Z up. The only file that sees assimp types.

#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <assimp/Importer.hpp>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <new>
#include <regex>

#include "triangle_soup.hpp"
#include "vleader/common/sha256.hpp"
#include "vleader/common/atomic_file.hpp"
#include "vleader/common/input_error.hpp"
#include "vleader/importers/mesh_import.hpp"

namespace vleader::importers_detail {

namespace fs = std::filesystem;

namespace {

// Triangulating an n-gon (ear clipping) costs ~n^2: 1.2 s for a 16384-vertex star polygon. One
// polygon beyond kMaxPolygonVertices, or polygons whose n^2 add up beyond kMaxTriangulationWork
// (about 20 s), are refused before assimp triangulates them.
constexpr unsigned kMaxPolygonVertices = 16384;
constexpr double kMaxTriangulationWork = 4.0 * 1024 * 1024 * 1024;

[[noreturn]] void fail(const std::string& path, const std::string& what) {
  throw InputError({path, "", 0, 0}, what);
}

std::string lowerExtension(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  if (!ext.empty() && ext[0] == '.') ext.erase(0, 1);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return ext;
}

// COLLADA's <up_axis> from the file itself: assimp's own up-axis conversion is switched off
// (it rotates to its Y-up convention, the opposite of ours), so we read the axis here.
char colladaUpAxis(const std::string& bytes) {
  static const std::regex re("<up_axis>\\s*([XYZ])_UP\\s*</up_axis>");
  std::smatch m;
  const std::string head = bytes.substr(0, std::min<std::size_t>(bytes.size(), 1 << 16));
  if (std::regex_search(head, m, re)) return char(std::tolower(m[1].str()[0]));
  return 'y';  // the COLLADA default
}

bool metadataDouble(const aiScene* scene, const char* key, double& value) {
  if (!scene->mMetaData) return false;
  for (unsigned i = 0; i < scene->mMetaData->mNumProperties; ++i) {
    if (std::string(scene->mMetaData->mKeys[i].C_Str()) != key) continue;
    const aiMetadataEntry& e = scene->mMetaData->mValues[i];
    switch (e.mType) {
      case AI_FLOAT:
        value = *static_cast<const float*>(e.mData);
        return true;
      case AI_DOUBLE:
        value = *static_cast<const double*>(e.mData);
        return true;
      case AI_INT32:
        value = *static_cast<const int32_t*>(e.mData);
        return true;
      default:
        return false;
    }
  }
  return false;
}

Eigen::Matrix4d toEigen(const aiMatrix4x4& m) {
  Eigen::Matrix4d r;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) r(i, j) = m[i][j];
  return r;
}

// Node transforms are applied on the way down. The scene is checked as it is walked (assimp's own
// validation ran before, but a loader's bug must not become ours): every mesh index, vertex
// array and face index in range, the node tree no deeper than kMaxNodeDepth (a cycle or a
// hostile nesting would otherwise recurse until the stack overflows).
constexpr int kMaxNodeDepth = 1000;

void collect(const aiScene* scene, const aiNode* node, const Eigen::Matrix4d& parent, LoadedMesh& out,
             const std::string& path, int depth = 0) {
  if (!node) fail(path, "the file's scene has an empty node (a broken file, or a bug of its reader)");
  if (depth > kMaxNodeDepth)
    fail(path, "the file's node tree is deeper than " + std::to_string(kMaxNodeDepth) + " levels");
  const Eigen::Matrix4d world = parent * toEigen(node->mTransformation);
  for (unsigned k = 0; k < node->mNumMeshes; ++k) {
    const unsigned index = node->mMeshes ? node->mMeshes[k] : scene->mNumMeshes;
    const aiMesh* mesh = index < scene->mNumMeshes ? scene->mMeshes[index] : nullptr;
    if (!mesh || (mesh->mNumVertices > 0 && !mesh->mVertices) || (mesh->mNumFaces > 0 && !mesh->mFaces))
      fail(path, "the file's scene refers to a missing mesh (a broken file, or a bug of its reader)");
    const int base = int(out.soup.vertices.size());
    for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
      const aiVector3D& p = mesh->mVertices[v];
      out.soup.vertices.push_back((world * Eigen::Vector4d(p.x, p.y, p.z, 1.0)).head<3>());
    }
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices != 3 || !face.mIndices) {
        ++out.non_triangle_primitives;
        continue;
      }
      for (int c = 0; c < 3; ++c)
        if (face.mIndices[c] >= mesh->mNumVertices)
          fail(path, "a face refers to vertex " + std::to_string(face.mIndices[c]) + " of a mesh with " +
                         std::to_string(mesh->mNumVertices) + " vertices");
      out.soup.triangles.push_back(
          {base + int(face.mIndices[0]), base + int(face.mIndices[1]), base + int(face.mIndices[2])});
    }
  }
  if (node->mNumChildren > 0 && !node->mChildren) fail(path, "the file's scene has an empty node list");
  for (unsigned c = 0; c < node->mNumChildren; ++c)
    collect(scene, node->mChildren[c], world, out, path, depth + 1);
}

// The work the rest of the import does grows with the mesh: the loaded scene's faces (polygons
// count as the triangles they become) and vertices are counted before assimp triangulates and
// before the pipeline starts, and a scene beyond `max_triangles` is refused. A subdivision
// surface that a reader evaluated (AC3D `subdiv`) is counted as what it became.
void checkSceneSize(const aiScene* scene, const ImportOptions& options, const std::string& path) {
  std::size_t triangles = 0, vertices = 0;
  double work = 0.0;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* mesh = scene->mMeshes ? scene->mMeshes[m] : nullptr;
    if (!mesh) continue;  // validation reports it
    vertices += mesh->mNumVertices;
    if (!mesh->mFaces) continue;
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const unsigned n = mesh->mFaces[f].mNumIndices;
      // Ear clipping of one polygon costs ~n^2: a polygon beyond the limit is refused alone.
      if (n > kMaxPolygonVertices)
        fail(path, "a polygon has " + std::to_string(n) + " vertices (limit " +
                       std::to_string(kMaxPolygonVertices) + "): too large to triangulate");
      triangles += n >= 3 ? n - 2 : 0;
      if (n > 4) work += double(n) * double(n);
    }
  }
  if (work > kMaxTriangulationWork)
    fail(path, "the mesh's polygons are too large to triangulate (the sum of their squared vertex counts is " +
                   std::to_string(work) + ", limit " + std::to_string(kMaxTriangulationWork) + ")");
  const std::size_t limit = options.max_triangles;
  if (triangles > limit || vertices > 3 * limit)
    fail(path, "the mesh has " + std::to_string(triangles) + " triangles and " + std::to_string(vertices) +
                   " vertices, more than the import limit of " + std::to_string(limit) + " triangles (" +
                   std::to_string(3 * limit) + " vertices; --max-triangles): simplify or split it");
}

// The file's units (LoadedMesh::unit_scale) and the transform that applies the ones assimp does
// not.
Eigen::Matrix4d unitTransform(const aiScene* scene, const std::string& bytes, LoadedMesh& out) {
  // Units. assimp 5.2.5's COLLADA loader already multiplies the root node by <unit meter>
  // (checked on the shipped inch and centimetre files); it records no UnitScaleFactor for
  // COLLADA, so reading it here cannot apply the unit twice. We still report the unit found.
  Eigen::Matrix4d root = Eigen::Matrix4d::Identity();
  if (out.format == "dae") {
    static const std::regex re("<unit[^>]*meter\\s*=\\s*\"([^\"]+)\"");
    std::smatch m;
    const std::string head = bytes.substr(0, std::min<std::size_t>(bytes.size(), 1 << 16));
    if (std::regex_search(head, m, re)) {
      try {
        out.unit_scale = std::stod(m[1].str());
      } catch (...) {
        out.unit_scale = 1.0;
      }
    }
  } else {
    double cm_per_unit = 0.0;
    if (metadataDouble(scene, "UnitScaleFactor", cm_per_unit) && cm_per_unit > 0.0) {
      // FBX stores centimetres per file unit; assimp leaves the geometry in file units.
      out.unit_scale = cm_per_unit / 100.0;
      root.topLeftCorner<3, 3>() *= out.unit_scale;
    }
  }
  return root;
}

}  // namespace

LoadedMesh loadMeshFile(const std::string& path, const ImportOptions& options) {
  std::error_code ec;
  if (!fs::exists(path, ec)) fail(path, "mesh file does not exist");
  if (!fs::is_regular_file(path, ec)) fail(path, "not a regular file");
  if (fs::file_size(path, ec) == 0) fail(path, "mesh file is empty (0 bytes)");

  LoadedMesh out;
  out.format = lowerExtension(path);
  const std::string bytes = readFile(path, kMaxLargeInputBytes);
  out.sha256 = sha256Hex(bytes);

  Assimp::Importer importer;
  importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
  // FBX: keep assimp's default (file units) and apply the UnitScaleFactor metadata below, once.
  importer.SetPropertyBool(AI_CONFIG_FBX_CONVERT_TO_M, false);
  // Animations are not obstacles; and the SMD reader, looking for its animation-list file beside a
  // file read from memory, loops forever (the corpus' SMD/WusonSMD.smd).
  importer.SetPropertyBool(AI_CONFIG_IMPORT_SMD_LOAD_ANIMATION_LIST, false);
  // Points and lines cannot be obstacles: let assimp drop them rather than mix them in.
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  // Two steps: read (no post-processing), check the scene's size, then validate and triangulate.
  // A scene too large for the budget is refused before any step whose cost grows with it.
  const aiScene* scene = importer.ReadFileFromMemory(bytes.data(), bytes.size(), 0, out.format.c_str());
  if (scene && scene->mNumMeshes == 0)  // before validation, which has no kinder words for it
    fail(path, "file contains no triangle meshes (is it really a ." + out.format + " mesh?)");
  if (scene) {
    checkSceneSize(scene, options, path);
    scene = importer.ApplyPostProcessing(aiProcess_ValidateDataStructure | aiProcess_Triangulate |
                                         aiProcess_SortByPType);
  }
  if (!scene) {
    std::string why = importer.GetErrorString();
    if (why.find("bad_alloc") != std::string::npos) throw std::bad_alloc();  // a budget, not the file's fault
    if (why.empty()) why = "unknown error";
    if (why.find("Validation failed") != std::string::npos)
      fail(path, "cannot read mesh (" + out.format + "): its reader built an invalid scene (" + why +
                     ") — the file is broken or uses what assimp's reader cannot handle");
    if (why.find("No suitable reader") != std::string::npos)
      fail(path, "no mesh reader for the extension '" + out.format + "' (docs/import.md lists the formats)");
    fail(path, "cannot read mesh (" + (out.format.empty() ? std::string("no extension") : out.format) +
                   "): " + why + " — the file is truncated, corrupt or not in the format its extension says");
  }
  if ((scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE) || !scene->mRootNode || scene->mNumMeshes == 0)
    fail(path, "file contains no triangle meshes (is it really a ." + out.format + " mesh?)");

  const Eigen::Matrix4d root = unitTransform(scene, bytes, out);

  char up = options.up_axis;
  if (up == 'a') {
    double fbx_up = -1.0;
    if (out.format == "dae")
      up = colladaUpAxis(bytes);
    else if (metadataDouble(scene, "UpAxis", fbx_up) && fbx_up >= 0.0)
      up = fbx_up < 0.5 ? 'x' : (fbx_up < 1.5 ? 'y' : 'z');
    else if (out.format == "gltf" || out.format == "glb" || out.format == "obj")
      up = 'y';
    else
      up = 'z';
  }
  out.up_axis = up;
  Eigen::Matrix4d to_z_up = Eigen::Matrix4d::Identity();
  if (up == 'y') {
    // Y up -> Z up: rotate +90 degrees about X, (x, y, z) -> (x, -z, y).
    to_z_up.topLeftCorner<3, 3>() << 1, 0, 0, 0, 0, -1, 0, 1, 0;
  } else if (up == 'x') {
    // X up -> Z up: rotate -90 degrees about Y, (x, y, z) -> (-z, y, x).
    to_z_up.topLeftCorner<3, 3>() << 0, 0, -1, 0, 1, 0, 1, 0, 0;
  }
  Eigen::Matrix4d user = Eigen::Matrix4d::Identity();
  user.topLeftCorner<3, 3>() *= options.scale;

  collect(scene, scene->mRootNode, user * to_z_up * root, out, path);
  if (out.soup.triangles.empty()) fail(path, "file contains no triangles");
  for (const auto& v : out.soup.vertices)
    if (!v.allFinite()) fail(path, "mesh has non-finite (NaN or infinite) vertex coordinates");
  return out;
}

}  // namespace vleader::importers_detail
