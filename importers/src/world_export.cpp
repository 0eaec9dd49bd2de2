// Obstacles -> SDFormat world text (world_export.hpp).
//
// Numbers: every double of the SDF file is written with 17 significant digits, so libsdformat
// reads back the very same double (box, sphere and cylinder round-trip exactly but for the yaw,
// which libsdformat turns into a quaternion: ~1e-16 rad). Hull meshes are read by assimp in single
// precision, so a hull's vertices are written relative to its centroid (in the model pose, as
// doubles): the error is then float rounding of the local coordinates, below 2^-24 of the hull's
// size, not of its distance from the origin.

#include "vleader/importers/world_export.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <set>
#include <stdexcept>
#include <sstream>

#include "vleader/common/atomic_file.hpp"
#include "vleader/scene/convex_hull.hpp"

namespace vleader {
namespace {

namespace fs = std::filesystem;

constexpr const char* kGroundName = "ground_plane";

std::string xmlEscaped(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out += c;
    }
  }
  return out;
}

// 17 significant digits: the shortest format that reads back as the same double for every value.
std::string num(double v) {
  std::ostringstream s;
  s << std::setprecision(17) << v;
  return s.str();
}

std::string vec(const Eigen::Vector3d& p) { return num(p.x()) + " " + num(p.y()) + " " + num(p.z()); }

// Unique model names: the obstacle's own unless empty, taken by an earlier one or the ground's.
std::vector<std::string> modelNames(const std::vector<Obstacle>& obstacles) {
  std::set<std::string> used{kGroundName};
  std::vector<std::string> names;
  for (const auto& o : obstacles) {
    const std::string base = o.name.empty() ? "obstacle" : o.name;
    std::string name = base;
    for (int k = 2; used.count(name) > 0; ++k) name = base + "_" + std::to_string(k);
    used.insert(name);
    names.push_back(name);
  }
  return names;
}

// The hull as an ASCII STL around `centre` (STL is Z up for vleader's importer and for Gazebo).
std::string hullStl(const ConvexHull& hull, const Eigen::Vector3d& centre) {
  std::ostringstream s;
  s << "solid hull\n";
  for (const auto& t : hull.triangles) {
    const Eigen::Vector3d a = hull.vertices[t[0]] - centre, b = hull.vertices[t[1]] - centre,
                          c = hull.vertices[t[2]] - centre;
    s << "facet normal " << vec((b - a).cross(c - a).normalized()) << "\n outer loop\n";
    for (const auto* p : {&a, &b, &c}) s << "  vertex " << vec(*p) << "\n";
    s << " endloop\nendfacet\n";
  }
  s << "endsolid hull\n";
  return s.str();
}

// The <geometry> of one obstacle and its model pose; a hull's mesh goes to `meshes`.
std::string geometryOf(const Obstacle& o, std::size_t index, const WorldExportOptions& opt,
                       std::vector<ExportedFile>& meshes, std::string* pose) {
  switch (o.shape) {
    case ObstacleShape::Box:
      *pose = vec(o.center) + " 0 0 " + num(o.yaw);
      return "<box><size>" + vec(o.size) + "</size></box>";
    case ObstacleShape::Sphere:
      *pose = vec(o.center) + " 0 0 0";
      return "<sphere><radius>" + num(o.radius) + "</radius></sphere>";
    case ObstacleShape::Cylinder:
      *pose = vec(o.center) + " 0 0 0";
      return "<cylinder><radius>" + num(o.radius) + "</radius><length>" + num(o.length) + "</length></cylinder>";
    case ObstacleShape::Convex:
      break;
  }
  ConvexHull hull;
  try {
    hull = computeConvexHull(o.points);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument("obstacles[" + std::to_string(index) + "] (" + o.name + "): " + e.what());
  }
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for (const auto& v : hull.vertices) centre += v;
  centre /= double(hull.vertices.size());
  const std::string file = (fs::path(opt.mesh_dir) / ("obstacle_" + std::to_string(index) + ".stl")).generic_string();
  meshes.push_back({file, hullStl(hull, centre)});
  *pose = vec(centre) + " 0 0 0";
  return "<mesh><uri>" + xmlEscaped(file) + "</uri></mesh>";
}

void writeModel(std::ostream& s, const std::string& name, const std::string& pose, const std::string& geometry,
                const std::string& colour) {
  s << "    <model name=\"" << xmlEscaped(name) << "\">\n      <static>true</static>\n";
  s << "      <pose>" << pose << "</pose>\n      <link name=\"link\">\n";
  s << "        <collision name=\"collision\"><geometry>" << geometry << "</geometry></collision>\n";
  s << "        <visual name=\"visual\"><geometry>" << geometry << "</geometry>\n";
  s << "          <material><ambient>" << colour << "</ambient><diffuse>" << colour << "</diffuse></material>\n";
  s << "        </visual>\n      </link>\n    </model>\n";
}

void writeHeader(std::ostream& s, const WorldExportOptions& opt) {
  s << "<?xml version=\"1.0\"?>\n";
  s << "<!-- Written by `vleader export sdf`. The world frame is vleader's map frame: x east, y north, z up (ENU). -->\n";
  s << "<sdf version=\"1.7\">\n  <world name=\"" << xmlEscaped(opt.world_name) << "\">\n";
  s << "    <spherical_coordinates>\n      <surface_model>EARTH_WGS84</surface_model>\n";
  s << "      <world_frame_orientation>ENU</world_frame_orientation>\n";
  s << "      <latitude_deg>" << num(opt.latitude_deg) << "</latitude_deg>\n";
  s << "      <longitude_deg>" << num(opt.longitude_deg) << "</longitude_deg>\n";
  s << "      <elevation>" << num(opt.elevation) << "</elevation>\n      <heading_deg>0</heading_deg>\n";
  s << "    </spherical_coordinates>\n";
  s << "    <light name=\"sun\" type=\"directional\"><cast_shadows>true</cast_shadows>"
    << "<pose>0 0 10 0 0 0</pose><diffuse>0.8 0.8 0.8 1</diffuse><direction>-0.5 0.1 -0.9</direction></light>\n";
}

// The ground plane's visual covers the obstacles' footprint with a margin (its collision plane is
// infinite either way).
std::string groundGeometry(const std::vector<Obstacle>& obstacles) {
  double half = 50.0;
  for (const auto& o : obstacles) {
    const Aabb b = bounds(o);
    half = std::max({half, std::abs(b.min.x()), std::abs(b.max.x()), std::abs(b.min.y()), std::abs(b.max.y())});
  }
  return "<plane><normal>0 0 1</normal><size>" + num(2 * half + 20) + " " + num(2 * half + 20) + "</size></plane>";
}

}  // namespace

WorldExport exportWorld(const std::vector<Obstacle>& obstacles, const WorldExportOptions& options) {
  WorldExport out;
  out.model_names = modelNames(obstacles);
  std::ostringstream s;
  writeHeader(s, options);
  writeModel(s, kGroundName, "0 0 0 0 0 0", groundGeometry(obstacles), "0.7 0.7 0.7 1");
  for (std::size_t i = 0; i < obstacles.size(); ++i) {
    std::string pose;
    const std::string geometry = geometryOf(obstacles[i], i, options, out.meshes, &pose);
    writeModel(s, out.model_names[i], pose, geometry, "0.55 0.55 0.6 1");
  }
  s << "  </world>\n</sdf>\n";
  out.sdf = s.str();
  return out;
}

void writeWorldExport(const std::string& world_path, const WorldExport& world) {
  const fs::path dir = fs::path(resolveOutputFile(world_path)).parent_path();
  for (const auto& m : world.meshes) writeFileAtomically((dir / m.relative_path).string(), m.contents);
  writeFileAtomically(world_path, world.sdf);
}

}  // namespace vleader
