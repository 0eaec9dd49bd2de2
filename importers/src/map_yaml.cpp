#include "map_yaml.hpp"

#include <cctype>
#include <iomanip>

namespace vleader::detail {
namespace {

void vec3(std::ostream& y, const Eigen::Vector3d& p) { y << "[" << p.x() << ", " << p.y() << ", " << p.z() << "]"; }

// Plain names (letters, digits, _) as they are; any other quoted.
std::string yamlName(const std::string& s) {
  for (char c : s)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_') return yamlQuoted(s);
  return s.empty() ? yamlQuoted(s) : s;
}

}  // namespace

std::string yamlQuoted(const std::string& s) {
  std::string q = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') q += '\\';
    q += c;
  }
  return q + "\"";
}

void writeObstacleYaml(std::ostream& y, const Obstacle& o) {
  y << std::fixed << std::setprecision(6);
  y << "  - name: " << yamlName(o.name) << "\n    type: " << toString(o.shape) << "\n";
  switch (o.shape) {
    case ObstacleShape::Convex:
      y << "    vertices: [";
      for (std::size_t i = 0; i < o.points.size(); ++i) {
        y << (i ? ", " : "");
        vec3(y, o.points[i]);
      }
      y << "]\n";
      return;
    case ObstacleShape::Box:
      y << "    center: ";
      vec3(y, o.center);
      y << "\n    size: ";
      vec3(y, o.size);
      y << "\n    yaw: " << o.yaw << "\n";
      return;
    case ObstacleShape::Sphere:
      y << "    center: ";
      vec3(y, o.center);
      y << "\n    radius: " << o.radius << "\n";
      return;
    case ObstacleShape::Cylinder:
      y << "    center: ";
      vec3(y, o.center);
      y << "\n    radius: " << o.radius << "\n    length: " << o.length << "\n";
      return;
  }
}

}  // namespace vleader::detail
