// assimp -> triangle soup in metres, Z up. The only file that sees assimp types.

#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <assimp/Importer.hpp>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <regex>

#include "triangle_soup.hpp"
#include "vleader/common/sha256.hpp"
#include "vleader/common/atomic_file.hpp"
#include "vleader/common/input_error.hpp"
#include "vleader/importers/mesh_import.hpp"

namespace vleader::importers_detail {

namespace fs = std::filesystem;

namespace {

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

void collect(const aiScene* scene, const aiNode* node, const Eigen::Matrix4d& parent, LoadedMesh& out) {
  const Eigen::Matrix4d world = parent * toEigen(node->mTransformation);
  for (unsigned k = 0; k < node->mNumMeshes; ++k) {
    const aiMesh* mesh = scene->mMeshes[node->mMeshes[k]];
    const int base = int(out.soup.vertices.size());
    for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
      const aiVector3D& p = mesh->mVertices[v];
      out.soup.vertices.push_back((world * Eigen::Vector4d(p.x, p.y, p.z, 1.0)).head<3>());
    }
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices != 3) {
        ++out.non_triangle_primitives;
        continue;
      }
      out.soup.triangles.push_back(
          {base + int(face.mIndices[0]), base + int(face.mIndices[1]), base + int(face.mIndices[2])});
    }
  }
  for (unsigned c = 0; c < node->mNumChildren; ++c) collect(scene, node->mChildren[c], world, out);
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
  // Points and lines cannot be obstacles: let assimp drop them rather than mix them in.
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  const aiScene* scene = importer.ReadFileFromMemory(
      bytes.data(), bytes.size(), aiProcess_Triangulate | aiProcess_SortByPType, out.format.c_str());
  if (!scene) {
    std::string why = importer.GetErrorString();
    if (why.empty()) why = "unknown error";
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

  collect(scene, scene->mRootNode, user * to_z_up * root, out);
  if (out.soup.triangles.empty()) fail(path, "file contains no triangles");
  for (const auto& v : out.soup.vertices)
    if (!v.allFinite()) fail(path, "mesh has non-finite (NaN or infinite) vertex coordinates");
  return out;
}

}  // namespace vleader::importers_detail
