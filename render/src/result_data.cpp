#include "vleader/render/result_data.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "vleader/common/atomic_file.hpp"
#include "vleader/common/input_error.hpp"

namespace vleader::render {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

[[noreturn]] void fail(const std::string& file, int line, const std::string& what,
                       const std::string& key = "") {
  throw InputError({file, key, line, 0}, what);
}

std::string slurp(const std::string& path) { return readFile(path, kMaxLargeInputBytes); }

std::vector<std::string> splitCsv(const std::string& line) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : line) {
    if (c == ',') {
      out.push_back(cur);
      cur.clear();
    } else if (c != '\r') {
      cur += c;
    }
  }
  out.push_back(cur);
  for (auto& s : out) {
    const auto b = s.find_first_not_of(" \t"), e = s.find_last_not_of(" \t");
    s = b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
  }
  return out;
}

double parseNumber(const std::string& s, const std::string& file, int line, const std::string& column) {
  double v = 0;
  const char* begin = s.data();
  const char* end = s.data() + s.size();
  if (!s.empty() && *begin == '+') ++begin;
  const auto res = std::from_chars(begin, end, v);
  if (s.empty() || res.ec != std::errc() || res.ptr != end)
    fail(file, line, "column '" + column + "': '" + s + "' is not a number");
  if (!std::isfinite(v)) fail(file, line, "column '" + column + "': value is not finite");
  return v;
}

// A CSV table with a header; rows are parsed by the callers with column lookup by name.
struct Csv {
  std::string file;
  std::vector<std::string> header;
  std::vector<std::pair<int, std::vector<std::string>>> rows;  // (1-based line, fields)

  int column(const std::string& name, bool required) const {
    const auto it = std::find(header.begin(), header.end(), name);
    if (it == header.end()) {
      if (required) fail(file, 1, "missing column '" + name + "' in the header");
      return -1;
    }
    return int(it - header.begin());
  }
};

Csv readCsv(const std::string& path) {
  Csv csv;
  csv.file = path;
  std::istringstream in(slurp(path));
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    auto fields = splitCsv(line);
    if (csv.header.empty()) {
      csv.header = fields;
      continue;
    }
    if (fields.size() != csv.header.size())
      fail(path, n,
           "expected " + std::to_string(csv.header.size()) + " fields, found " +
               std::to_string(fields.size()));
    csv.rows.emplace_back(n, std::move(fields));
  }
  if (csv.header.empty()) fail(path, 0, "empty file (no header)");
  return csv;
}

// leader, f1..fN numerically, then the rest by name.
bool robotLess(const std::string& a, const std::string& b) {
  auto rank = [](const std::string& s) -> std::pair<int, long> {
    if (s == "leader") return {0, 0};
    if (s.size() > 1 && s[0] == 'f' && std::all_of(s.begin() + 1, s.end(), ::isdigit))
      return {1, std::stol(s.substr(1))};
    return {2, 0};
  };
  const auto ra = rank(a), rb = rank(b);
  if (ra != rb) return ra < rb;
  return a < b;
}

json parseJson(const std::string& path) {
  const std::string text = slurp(path);
  try {
    return json::parse(text);
  } catch (const json::parse_error& e) {
    // nlohmann reports a byte offset; turn it into a line number.
    const std::size_t off = std::min<std::size_t>(e.byte, text.size());
    const int line = 1 + int(std::count(text.begin(), text.begin() + long(off), '\n'));
    std::string what = e.what();
    const auto pos = what.find("parse error");
    fail(path, line, "invalid JSON: " + (pos == std::string::npos ? what : what.substr(pos)));
  }
}

double number(const json& j, const std::string& file, const std::string& key) {
  if (!j.is_number()) fail(file, 0, "expected a number", key);
  const double v = j.get<double>();
  if (!std::isfinite(v)) fail(file, 0, "value is not finite", key);
  return v;
}

Eigen::Vector3d vec3(const json& j, const std::string& file, const std::string& key) {
  if (!j.is_array() || j.size() != 3) fail(file, 0, "expected [x, y, z]", key);
  return {number(j[0], file, key + "[0]"), number(j[1], file, key + "[1]"), number(j[2], file, key + "[2]")};
}

const json& member(const json& obj, const char* name, const std::string& file, const std::string& key) {
  const auto it = obj.find(name);
  if (it == obj.end()) fail(file, 0, std::string("missing key '") + name + "'", key);
  return *it;
}

void flatten(const json& j, const std::string& prefix, ResultData& out) {
  if (j.is_object()) {
    for (auto it = j.begin(); it != j.end(); ++it)
      flatten(it.value(), prefix.empty() ? it.key() : prefix + "." + it.key(), out);
  } else if (j.is_number()) {
    out.metrics[prefix] = j.get<double>();
  } else if (j.is_boolean()) {
    out.metrics[prefix] = j.get<bool>() ? 1.0 : 0.0;
  } else if (j.is_string()) {
    out.metric_strings[prefix] = j.get<std::string>();
  }
}

}  // namespace

const RobotTrack* ResultData::track(const std::string& robot) const {
  for (const auto& t : tracks)
    if (t.robot == robot) return &t;
  return nullptr;
}

std::vector<const RobotTrack*> ResultData::followers() const {
  std::vector<const RobotTrack*> out;
  for (const auto& t : tracks)
    if (t.robot.size() > 1 && t.robot[0] == 'f' && std::all_of(t.robot.begin() + 1, t.robot.end(), ::isdigit))
      out.push_back(&t);
  return out;
}

std::vector<RobotTrack> readTrajectoryCsv(const std::string& path) {
  const Csv csv = readCsv(path);
  const int ct = csv.column("t", true), cr = csv.column("robot", true), cx = csv.column("x", true),
            cy = csv.column("y", true), cz = csv.column("z", true), cyaw = csv.column("yaw", true),
            cvt = csv.column("vt", true), cvn = csv.column("vn", true), com = csv.column("omega", true);
  std::vector<RobotTrack> tracks;
  for (const auto& [line, f] : csv.rows) {
    const std::string& robot = f[std::size_t(cr)];
    if (robot.empty()) fail(path, line, "empty robot name");
    TrajectorySample s;
    s.t = parseNumber(f[std::size_t(ct)], path, line, "t");
    s.position = {parseNumber(f[std::size_t(cx)], path, line, "x"),
                  parseNumber(f[std::size_t(cy)], path, line, "y"),
                  parseNumber(f[std::size_t(cz)], path, line, "z")};
    s.yaw = parseNumber(f[std::size_t(cyaw)], path, line, "yaw");
    s.vt = parseNumber(f[std::size_t(cvt)], path, line, "vt");
    s.vn = parseNumber(f[std::size_t(cvn)], path, line, "vn");
    s.omega = parseNumber(f[std::size_t(com)], path, line, "omega");
    auto it =
        std::find_if(tracks.begin(), tracks.end(), [&](const RobotTrack& t) { return t.robot == robot; });
    if (it == tracks.end()) {
      tracks.push_back({robot, {}});
      it = tracks.end() - 1;
    }
    it->samples.push_back(s);
  }
  if (tracks.empty()) fail(path, 0, "no trajectory rows");
  std::stable_sort(tracks.begin(), tracks.end(),
                   [](const RobotTrack& a, const RobotTrack& b) { return robotLess(a.robot, b.robot); });
  return tracks;
}

SceneInfo readSceneJson(const std::string& path) {
  const json j = parseJson(path);
  if (!j.is_object()) fail(path, 0, "expected a JSON object");
  SceneInfo s;
  const json& obs = member(j, "obstacles", path, "");
  if (!obs.is_array()) fail(path, 0, "expected an array", "obstacles");
  for (std::size_t i = 0; i < obs.size(); ++i) {
    const std::string key = "obstacles[" + std::to_string(i) + "]";
    const json& o = obs[i];
    if (!o.is_object()) fail(path, 0, "expected an object", key);
    Obstacle ob;
    if (auto it = o.find("name"); it != o.end() && it->is_string()) ob.name = it->get<std::string>();
    if (ob.name.empty()) ob.name = "obstacle" + std::to_string(i);
    const json& type = member(o, "type", path, key);
    if (!type.is_string()) fail(path, 0, "expected a string", key + ".type");
    const std::string t = type.get<std::string>();
    if (t == "convex") {
      const json& v = member(o, "vertices", path, key);
      if (!v.is_array() || v.size() < 4) fail(path, 0, "expected at least 4 vertices", key + ".vertices");
      ob.shape = ObstacleShape::Convex;
      for (std::size_t k = 0; k < v.size(); ++k)
        ob.points.push_back(vec3(v[k], path, key + ".vertices[" + std::to_string(k) + "]"));
    } else if (t == "sphere") {
      ob.shape = ObstacleShape::Sphere;
      ob.center = vec3(member(o, "center", path, key), path, key + ".center");
      ob.radius = number(member(o, "radius", path, key), path, key + ".radius");
      if (ob.radius <= 0) fail(path, 0, "radius must be positive", key + ".radius");
    } else {
      fail(path, 0, "unknown obstacle type '" + t + "' (convex or sphere)", key + ".type");
    }
    if (auto it = o.find("discovered_at"); it != o.end() && !it->is_null())
      ob.discovered_at = number(*it, path, key + ".discovered_at");
    s.obstacles.push_back(std::move(ob));
  }
  auto opt = [&](const char* name, double& out) {
    if (auto it = j.find(name); it != j.end() && !it->is_null()) out = number(*it, path, name);
  };
  opt("robot_radius", s.robot_radius);
  opt("safety_distance", s.safety_distance);
  opt("min_separation", s.min_separation);
  if (auto it = j.find("start"); it != j.end() && !it->is_null()) s.start = vec3(*it, path, "start");
  if (auto it = j.find("goal"); it != j.end() && !it->is_null()) s.goal = vec3(*it, path, "goal");
  if (auto it = j.find("goal_tolerance"); it != j.end() && !it->is_null())
    s.goal_tolerance = number(*it, path, "goal_tolerance");
  return s;
}

std::vector<Event> readEventsJson(const std::string& path) {
  const json j = parseJson(path);
  const json* arr = &j;
  if (j.is_object()) arr = &member(j, "events", path, "");
  if (!arr->is_array()) fail(path, 0, "expected an array", "events");
  std::vector<Event> out;
  for (std::size_t i = 0; i < arr->size(); ++i) {
    const std::string key = "events[" + std::to_string(i) + "]";
    const json& e = (*arr)[i];
    if (!e.is_object()) fail(path, 0, "expected an object", key);
    Event ev;
    const json& type = member(e, "type", path, key);
    if (!type.is_string()) fail(path, 0, "expected a string", key + ".type");
    ev.type_name = type.get<std::string>();
    ev.t = number(member(e, "t", path, key), path, key + ".t");
    auto str = [&](const char* name) {
      auto it = e.find(name);
      return it != e.end() && it->is_string() ? it->get<std::string>() : std::string();
    };
    if (ev.type_name == "rotation_maneuver") {
      ev.type = EventType::RotationManeuver;
      ev.alpha = number(member(e, "alpha", path, key), path, key + ".alpha");
      ev.center = vec3(member(e, "center", path, key), path, key + ".center");
      ev.radius = number(member(e, "radius", path, key), path, key + ".radius");
      ev.leader_before = vec3(member(e, "leader_before", path, key), path, key + ".leader_before");
      ev.leader_after = vec3(member(e, "leader_after", path, key), path, key + ".leader_after");
    } else if (ev.type_name == "discovery") {
      ev.type = EventType::Discovery;
      ev.obstacle = str("obstacle");
    } else if (ev.type_name == "solver_failure" || ev.type_name == "fallback") {
      ev.type = ev.type_name == "fallback" ? EventType::Fallback : EventType::SolverFailure;
      ev.robot = str("robot");
      ev.message = str("message");
    }
    out.push_back(std::move(ev));
  }
  return out;
}

std::vector<ObjectiveTrack> readObjectivesCsv(const std::string& path) {
  const Csv csv = readCsv(path);
  const int ct = csv.column("t", true), cr = csv.column("robot", true), ctot = csv.column("total", true);
  const char* named[] = {"obstacle", "formation", "curvature", "control"};
  int cols[4];
  for (int k = 0; k < 4; ++k) cols[k] = csv.column(named[k], true);
  std::vector<ObjectiveTrack> out;
  for (const auto& [line, f] : csv.rows) {
    ObjectiveSample s;
    s.t = parseNumber(f[std::size_t(ct)], path, line, "t");
    s.total = parseNumber(f[std::size_t(ctot)], path, line, "total");
    double* dst[] = {&s.obstacle, &s.formation, &s.curvature, &s.control};
    for (int k = 0; k < 4; ++k) *dst[k] = parseNumber(f[std::size_t(cols[k])], path, line, named[k]);
    for (std::size_t c = 0; c < csv.header.size(); ++c) {
      if (int(c) == ct || int(c) == cr || int(c) == ctot || std::find(cols, cols + 4, int(c)) != cols + 4)
        continue;
      if (f[c].empty()) continue;  // further columns may be left empty for some robots
      s.extra[csv.header[c]] = parseNumber(f[c], path, line, csv.header[c]);
    }
    const std::string& robot = f[std::size_t(cr)];
    auto it = std::find_if(out.begin(), out.end(), [&](const ObjectiveTrack& t) { return t.robot == robot; });
    if (it == out.end()) {
      out.push_back({robot, {}});
      it = out.end() - 1;
    }
    it->samples.push_back(std::move(s));
  }
  std::stable_sort(out.begin(), out.end(), [](const ObjectiveTrack& a, const ObjectiveTrack& b) {
    return robotLess(a.robot, b.robot);
  });
  return out;
}

ResultData readResultDirectory(const std::string& directory) {
  const fs::path dir(directory);
  if (!fs::is_directory(dir)) fail(directory, 0, "result directory not found");
  ResultData d;
  d.directory = directory;
  d.tracks = readTrajectoryCsv((dir / "trajectory.csv").string());
  d.scene = readSceneJson((dir / "scene.json").string());
  if (fs::exists(dir / "events.json")) d.events = readEventsJson((dir / "events.json").string());
  if (fs::exists(dir / "objectives.csv")) d.objectives = readObjectivesCsv((dir / "objectives.csv").string());
  if (fs::exists(dir / "metrics.json")) {
    const std::string p = (dir / "metrics.json").string();
    const json m = parseJson(p);
    if (!m.is_object()) fail(p, 0, "expected a JSON object");
    flatten(m, "", d);
  }
  return d;
}

}  // namespace vleader::render
