#include "vleader/results/scene_file.hpp"

#include <cmath>
#include <limits>

#include "json_reader.hpp"
#include "provenance_json.hpp"

namespace vleader {

using namespace results_detail;

namespace {

json obstacleJson(const Obstacle& o) {
  json j;
  j["name"] = o.name;
  if (o.shape == ObstacleShape::Sphere) {
    j["type"] = "sphere";
    j["center"] = toJson(o.center);
    j["radius"] = o.radius;
  } else if (o.shape == ObstacleShape::Cylinder) {
    j["type"] = "cylinder";
    j["center"] = toJson(o.center);
    j["radius"] = o.radius;
    j["length"] = o.length;
  } else {
    j["type"] = "convex";
    json v = json::array();
    for (const auto& p : o.vertices()) v.push_back(toJson(p));
    j["vertices"] = v;
  }
  j["discovered_at"] = o.discovered_at ? json(*o.discovered_at) : json(nullptr);
  return j;
}

Obstacle readObstacle(const JsonReader& in, const json& o, std::size_t i) {
  const std::string key = "obstacles[" + std::to_string(i) + "]";
  if (!o.is_object()) in.fail("expected an object", key);
  Obstacle ob;
  if (auto it = o.find("name"); it != o.end() && it->is_string()) ob.name = it->get<std::string>();
  if (ob.name.empty()) ob.name = "obstacle" + std::to_string(i);
  const std::string t = in.string(o, "type", key);
  if (t == "convex") {
    const json& v = in.member(o, "vertices", key);
    if (!v.is_array() || v.size() < 4) in.fail("expected at least 4 vertices", key + ".vertices");
    ob.shape = ObstacleShape::Convex;
    for (std::size_t k = 0; k < v.size(); ++k)
      ob.points.push_back(in.vec3(v[k], key + ".vertices[" + std::to_string(k) + "]"));
  } else if (t == "sphere") {
    ob.shape = ObstacleShape::Sphere;
    ob.center = in.vec3(o, "center", key);
    ob.radius = in.number(o, "radius", key);
    if (ob.radius <= 0) in.fail("radius must be positive", key + ".radius");
  } else if (t == "cylinder") {
    ob.shape = ObstacleShape::Cylinder;
    ob.center = in.vec3(o, "center", key);
    ob.radius = in.number(o, "radius", key);
    ob.length = in.number(o, "length", key);
    if (ob.radius <= 0) in.fail("radius must be positive", key + ".radius");
    if (ob.length <= 0) in.fail("length must be positive", key + ".length");
  } else {
    in.fail("unknown obstacle type '" + t + "' (convex, sphere or cylinder)", key + ".type");
  }
  if (const json* d = in.optional(o, "discovered_at")) ob.discovered_at = in.number(*d, key + ".discovered_at");
  return ob;
}

}  // namespace

std::vector<Obstacle> obstaclesAsFlown(const std::vector<Obstacle>& obstacles,
                                       const std::vector<double>& discovered_at) {
  std::vector<Obstacle> out;
  for (std::size_t i = 0; i < obstacles.size(); ++i) {
    Obstacle o = obstacles[i];
    const double t = i < discovered_at.size() ? discovered_at[i] : 0.0;
    o.discovered_at.reset();
    if (!obstacles[i].knownFromStart() && std::isfinite(t)) o.discovered_at = t;
    o.discovered_within.reset();
    out.push_back(std::move(o));
  }
  return out;
}

void writeSceneJson(const std::string& path, const SceneFile& s, const Provenance& p) {
  json obs = json::array();
  for (const auto& o : s.obstacles) obs.push_back(obstacleJson(o));
  json j;
  j["obstacles"] = obs;
  j["robot_radius"] = s.robot_radius;
  j["safety_distance"] = s.safety_distance;
  j["min_separation"] = s.min_separation;
  j["start"] = s.start ? toJson(*s.start) : json(nullptr);
  j["goal"] = s.goal ? toJson(*s.goal) : json(nullptr);
  j["goal_tolerance"] = s.goal_tolerance ? json(*s.goal_tolerance) : json(nullptr);
  j["scenario"] = s.scenario;
  if (s.render)
    j["render"] = {{"width", s.render->width},
                   {"height", s.render->height},
                   {"views", s.render->views},
                   {"azimuth_deg", s.render->azimuth_deg},
                   {"elevation_deg", s.render->elevation_deg}};
  if (s.flight_volume) {
    const auto side = [](const Eigen::Vector3d& v) {
      json a = json::array();
      for (int i = 0; i < 3; ++i) a.push_back(std::isfinite(v[i]) ? json(v[i]) : json(nullptr));
      return a;
    };
    j["flight_volume"] = {{"min", side(s.flight_volume->min)}, {"max", side(s.flight_volume->max)}};
  }
  addProvenance(j, p);
  writeJsonFile(path, j);
}

namespace {
// One side of the flight volume: 3 numbers, null where unbounded (-inf for min, +inf for max).
Eigen::Vector3d volumeSide(const JsonReader& in, const json& v, const std::string& key, double unbounded) {
  if (!v.is_array() || v.size() != 3) in.fail("expected an array of 3 numbers or nulls", key);
  Eigen::Vector3d out;
  for (int i = 0; i < 3; ++i)
    out[i] = v[i].is_null() ? unbounded : in.number(v[i], key + "[" + std::to_string(i) + "]");
  return out;
}
}  // namespace

SceneFile readSceneJson(const std::string& path) {
  const json j = parseJsonObjectFile(path);
  checkFormatVersion(j, path);
  const JsonReader in{path};
  SceneFile s;
  const json& obs = in.member(j, "obstacles", "");
  if (!obs.is_array()) in.fail("expected an array", "obstacles");
  for (std::size_t i = 0; i < obs.size(); ++i) s.obstacles.push_back(readObstacle(in, obs[i], i));
  if (const json* n = in.optional(j, "scenario")) s.scenario = in.string(*n, "scenario");
  for (auto [name, out] : {std::pair<const char*, double*>{"robot_radius", &s.robot_radius},
                           {"safety_distance", &s.safety_distance},
                           {"min_separation", &s.min_separation}})
    if (const json* v = in.optional(j, name)) *out = in.number(*v, name);
  if (const json* v = in.optional(j, "start")) s.start = in.vec3(*v, "start");
  if (const json* v = in.optional(j, "goal")) s.goal = in.vec3(*v, "goal");
  if (const json* v = in.optional(j, "goal_tolerance")) s.goal_tolerance = in.number(*v, "goal_tolerance");
  if (const json* r = in.optional(j, "render")) {
    SceneRender sr;
    sr.width = int(in.integer(*r, "width", "render"));
    sr.height = int(in.integer(*r, "height", "render"));
    if (sr.width < 16 || sr.width > 8192 || sr.height < 16 || sr.height > 8192)  // the scenario's range
      in.fail("figure sizes must be 16..8192 pixels", "render");
    const json& views = in.member(*r, "views", "render");
    if (!views.is_array()) in.fail("expected an array", "render.views");
    for (std::size_t i = 0; i < views.size(); ++i)
      sr.views.push_back(in.string(views[i], "render.views[" + std::to_string(i) + "]"));
    sr.azimuth_deg = in.number(*r, "azimuth_deg", "render");
    sr.elevation_deg = in.number(*r, "elevation_deg", "render");
    s.render = sr;
  }
  if (const json* v = in.optional(j, "flight_volume")) {
    const double inf = std::numeric_limits<double>::infinity();
    s.flight_volume = SceneVolume{volumeSide(in, in.member(*v, "min", "flight_volume"), "flight_volume.min", -inf),
                                  volumeSide(in, in.member(*v, "max", "flight_volume"), "flight_volume.max", inf)};
  }
  return s;
}

}  // namespace vleader
