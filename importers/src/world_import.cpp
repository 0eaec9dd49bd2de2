// Gazebo worlds through libsdformat (world_import.hpp). Poses are composed here from each
// element's raw pose (model chain, link, collision): libsdformat builds its frame graph only when
// the whole world loads without error, and real worlds carry errors that do not concern geometry
// (a link's invalid inertia), which would otherwise leave every pose unresolved.

#include "vleader/common/sha256.hpp"
#include "vleader/importers/world_import.hpp"

#include <sdf/Box.hh>
#include <sdf/Collision.hh>
#include <sdf/Console.hh>
#include <sdf/Cylinder.hh>
#include <sdf/Geometry.hh>
#include <sdf/Link.hh>
#include <sdf/Mesh.hh>
#include <sdf/Model.hh>
#include <sdf/ParserConfig.hh>
#include <sdf/Root.hh>
#include <sdf/Sphere.hh>
#include <sdf/World.hh>

#include <Eigen/Geometry>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <map>
#include <sstream>

#include "vleader/common/constants.hpp"
#include "vleader/common/input_error.hpp"
#include "map_yaml.hpp"

namespace vleader {
namespace {

namespace fs = std::filesystem;
using Transform = Eigen::Isometry3d;

// Sides of the prism that stands in for a tilted cylinder: circumscribed, so it contains the
// cylinder, and at most r (1/cos(π/n) − 1) = 0.5 % of r wider.
constexpr int kPrismSides = 32;

InputError worldError(const std::string& file, const std::string& what) {
  InputLocation at;
  at.file = file;
  return InputError(at, what);
}

Transform transformOf(const ignition::math::Pose3d& p) {
  Transform t = Transform::Identity();
  t.translation() = Eigen::Vector3d(p.Pos().X(), p.Pos().Y(), p.Pos().Z());
  t.linear() = Eigen::Quaterniond(p.Rot().W(), p.Rot().X(), p.Rot().Y(), p.Rot().Z()).normalized().toRotationMatrix();
  return t;
}

// Yaw of a rotation that keeps +Z up (within 1e-9), else nothing.
bool uprightYaw(const Eigen::Matrix3d& r, double* yaw) {
  if (std::abs(r(2, 2) - 1.0) > 1e-9) return false;
  *yaw = std::atan2(r(1, 0), r(0, 0));
  return true;
}

// What a walk over the world collects.
struct Walk {
  const WorldImportOptions& options;
  WorldImportResult& result;
  std::vector<std::string> missing;
  std::map<std::string, std::vector<Obstacle>> mesh_cache;  // file -> its obstacles, file frame

  void add(Obstacle o, const std::string& model) {
    result.map_bounds.extend(bounds(o));
    result.obstacles.push_back(std::move(o));
    result.obstacle_models.push_back(model);
  }
};

std::vector<Eigen::Vector3d> boxCorners(const Eigen::Vector3d& size, const Transform& t) {
  std::vector<Eigen::Vector3d> c;
  for (int i = 0; i < 8; ++i)
    c.push_back(t * Eigen::Vector3d((i & 1 ? 0.5 : -0.5) * size.x(), (i & 2 ? 0.5 : -0.5) * size.y(),
                                    (i & 4 ? 0.5 : -0.5) * size.z()));
  return c;
}

std::vector<Eigen::Vector3d> prismCorners(double radius, double length, const Transform& t) {
  std::vector<Eigen::Vector3d> c;
  const double r = radius / std::cos(kPi / kPrismSides);
  for (int k = 0; k < kPrismSides; ++k) {
    const double a = 2 * kPi * k / kPrismSides;
    for (double z : {-0.5 * length, 0.5 * length}) c.push_back(t * Eigen::Vector3d(r * std::cos(a), r * std::sin(a), z));
  }
  return c;
}

// model://NAME/rest, file://path, an absolute path, or a path relative to the file that names it.
std::string resolveUri(const std::string& uri, const std::string& named_in, const WorldImportOptions& o) {
  const std::string model = "model://", file = "file://";
  if (uri.rfind(model, 0) == 0) {
    for (const auto& dir : o.model_paths) {
      const fs::path p = fs::path(dir) / uri.substr(model.size());
      if (fs::is_regular_file(p)) return p.string();
    }
    return "";
  }
  fs::path p = uri.rfind(file, 0) == 0 ? fs::path(uri.substr(file.size())) : fs::path(uri);
  if (p.is_relative()) p = fs::path(named_in).parent_path() / p;
  return fs::is_regular_file(p) ? p.string() : "";
}

// A mesh's obstacles in its file's frame (importMesh: units, up axis, convex parts), cached.
const std::vector<Obstacle>& meshObstacles(Walk& w, const std::string& file) {
  auto it = w.mesh_cache.find(file);
  if (it != w.mesh_cache.end()) return it->second;
  ImportOptions mo = w.options.mesh;
  mo.on_progress = nullptr;      // the world reports its collisions, not each mesh's pieces
  mo.fail_on_uncovered = false;  // reported as a warning: one poor mesh should not stop a world
  const ImportResult r = importMesh(file, mo);
  if (!r.coverage_ok)
    w.result.warnings.push_back(file + ": its convex parts leave " + std::to_string(r.worst_uncovered_distance) +
                                " m of the mesh uncovered");
  for (const auto& warning : r.warnings) w.result.warnings.push_back(file + ": " + warning);
  ++w.result.meshes;
  return w.mesh_cache.emplace(file, r.obstacles).first->second;
}

void addMesh(Walk& w, const sdf::Mesh& mesh, const Transform& t, const std::string& name, const std::string& model) {
  const std::string file = resolveUri(mesh.Uri(), mesh.FilePath(), w.options);
  if (file.empty()) {
    w.missing.push_back("mesh " + mesh.Uri() + " (collision " + name + ")");
    return;
  }
  if (!mesh.Submesh().empty())
    w.result.warnings.push_back(name + ": submesh '" + mesh.Submesh() + "' ignored, the whole mesh imported");
  const Eigen::Vector3d scale(mesh.Scale().X(), mesh.Scale().Y(), mesh.Scale().Z());
  int k = 0;
  for (const Obstacle& part : meshObstacles(w, file)) {
    std::vector<Eigen::Vector3d> pts;
    for (const auto& p : part.vertices()) pts.push_back(t * p.cwiseProduct(scale));
    w.add(makeConvex(name + "_" + std::to_string(k++), std::move(pts)), model);
  }
}

// One collision element: an exact obstacle of its own type where the pose allows, else a hull.
void addCollision(Walk& w, const sdf::Collision& c, const Transform& t, const std::string& name,
                  const std::string& model) {
  ++w.result.collisions;
  if (w.options.mesh.on_progress)
    w.options.mesh.on_progress({"collisions", w.result.collisions, 0, w.result.obstacles.size()});
  const sdf::Geometry& g = *c.Geom();
  double yaw = 0.0;
  const bool upright = uprightYaw(t.linear(), &yaw);
  const Eigen::Vector3d centre = t.translation();
  switch (g.Type()) {
    case sdf::GeometryType::BOX: {
      const auto s = g.BoxShape()->Size();
      const Eigen::Vector3d size(s.X(), s.Y(), s.Z());
      w.add(upright ? makeBox(name, centre, size, yaw) : makeConvex(name, boxCorners(size, t)), model);
      return;
    }
    case sdf::GeometryType::CYLINDER: {
      const double r = g.CylinderShape()->Radius(), l = g.CylinderShape()->Length();
      const bool vertical = std::abs(std::abs(t.linear()(2, 2)) - 1.0) <= 1e-9;
      w.add(vertical ? makeCylinder(name, centre, r, l) : makeConvex(name, prismCorners(r, l, t)), model);
      return;
    }
    case sdf::GeometryType::SPHERE:
      w.add(makeSphere(name, centre, g.SphereShape()->Radius()), model);
      return;
    case sdf::GeometryType::MESH:
      addMesh(w, *g.MeshShape(), t, name, model);
      return;
    case sdf::GeometryType::PLANE:
      w.result.skipped.push_back(name + ": plane (a ground plane bounds no flight: the flight volume does)");
      return;
    default:
      w.result.skipped.push_back(name + ": geometry type not supported (box, cylinder, sphere, mesh are)");
      return;
  }
}

void walkModel(Walk& w, const sdf::Model& m, const Transform& parent, const std::string& path,
               const std::string& top) {
  ++w.result.models;
  if (!m.PoseRelativeTo().empty())
    w.result.warnings.push_back(path + ": pose relative to '" + m.PoseRelativeTo() +
                                "' taken relative to its parent model");
  const Transform tm = parent * transformOf(m.RawPose());
  for (uint64_t l = 0; l < m.LinkCount(); ++l) {
    const sdf::Link& link = *m.LinkByIndex(l);
    const Transform tl = tm * transformOf(link.RawPose());
    for (uint64_t c = 0; c < link.CollisionCount(); ++c) {
      const sdf::Collision& col = *link.CollisionByIndex(c);
      addCollision(w, col, tl * transformOf(col.RawPose()), path + "/" + link.Name() + "/" + col.Name(), top);
    }
  }
  for (uint64_t k = 0; k < m.ModelCount(); ++k) {
    const sdf::Model& child = *m.ModelByIndex(k);
    walkModel(w, child, tm, path + "/" + child.Name(), top);
  }
}

std::string readBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw worldError(path, "cannot read the world file");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Loads the file; a model that cannot be found goes to `missing`, what does not concern the
// geometry to warnings, anything else is bad input.
void loadRoot(sdf::Root& root, const std::string& path, const WorldImportOptions& o, Walk& w) {
  sdf::Console::Instance()->SetQuiet(true);  // the library never prints: errors come back as values
  sdf::ParserConfig config;
  for (const auto& dir : o.model_paths) config.AddURIPath("model://", dir);
  // A URI not under a model path is not found (libsdformat would ask an unset callback and print).
  config.SetFindCallback([](const std::string&) { return std::string(); });
  for (const sdf::Error& e : root.Load(path, config)) {
    const std::string where = e.FilePath() ? *e.FilePath() + (e.LineNumber() ? ":" + std::to_string(*e.LineNumber()) : "") : path;
    switch (e.Code()) {
      case sdf::ErrorCode::URI_LOOKUP:
      case sdf::ErrorCode::URI_INVALID:
        w.missing.push_back("model: " + e.Message() + " (" + where + ")");
        break;
      case sdf::ErrorCode::FILE_READ:
      case sdf::ErrorCode::STRING_READ:
        throw worldError(path, "not a readable SDFormat world: " + e.Message());
      default:
        w.result.warnings.push_back(where + ": " + e.Message());
    }
  }
}

}  // namespace

WorldImportResult importWorld(const std::string& path, const WorldImportOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  if (!fs::is_regular_file(path)) throw worldError(path, "no such world file");
  const std::string err = options.mesh.validate();
  if (!err.empty()) throw worldError(path, "import options: " + err);
  WorldImportResult r;
  r.source_file = path;
  r.source_sha256 = sha256Hex(readBytes(path));
  Walk w{options, r, {}, {}};
  sdf::Root root;
  loadRoot(root, path, options, w);
  if (root.WorldCount() > 0) {
    const sdf::World& world = *root.WorldByIndex(0);
    r.world_name = world.Name();
    for (uint64_t i = 0; i < world.ModelCount(); ++i) {
      const sdf::Model& m = *world.ModelByIndex(i);
      walkModel(w, m, Transform::Identity(), m.Name(), m.Name());
    }
  } else if (root.Model() != nullptr) {
    walkModel(w, *root.Model(), Transform::Identity(), root.Model()->Name(), root.Model()->Name());
  } else {
    throw worldError(path, "holds neither a <world> nor a <model>");
  }
  if (!w.missing.empty() && !options.skip_missing) {
    std::string list;
    for (const auto& m : w.missing) list += "\n  " + m;
    throw worldError(path, std::to_string(w.missing.size()) + " models or meshes not found (add --model-path, or " +
                               "--skip-missing to import without them):" + list);
  }
  for (const auto& m : w.missing) r.skipped.push_back("not found: " + m);
  if (r.obstacles.empty()) throw worldError(path, "the world has no collision geometry to import");
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

std::string worldMapYaml(const WorldImportResult& r, const std::string& map_name) {
  using detail::yamlQuoted;
  std::ostringstream y;
  const std::string file = fs::path(r.source_file).filename().string();
  y << "# Written by `vleader import` from a Gazebo world; re-run the import rather than editing by hand.\n";
  y << "# " << r.models << " models, " << r.collisions << " collisions, " << r.meshes << " meshes -> "
    << r.obstacles.size() << " obstacles; each obstacle is named MODEL/.../LINK/COLLISION\n";
  y << "name: " << yamlQuoted(map_name) << "\n";
  y << "description: "
    << yamlQuoted("Imported from the Gazebo world " + file + " ('" + r.world_name + "'): " +
                  std::to_string(r.obstacles.size()) + " obstacles")
    << "\n";
  y << "source:\n  file: " << yamlQuoted(file) << "\n  sha256: " << r.source_sha256 << "\n  format: \"sdf\"\n";
  y << "  world: " << yamlQuoted(r.world_name) << "\n  models: " << r.models << "\n";
  y << "  skipped: [";
  for (std::size_t i = 0; i < r.skipped.size(); ++i) y << (i ? ", " : "") << yamlQuoted(r.skipped[i]);
  y << "]\n";
  y << "obstacles:\n";
  for (const auto& o : r.obstacles) detail::writeObstacleYaml(y, o);
  return y.str();
}

}  // namespace vleader
