// Scenario and map loader (docs/scenario-format.md; bad input names the file, the key and the
// line). yaml-cpp stays in this file: it does not keep key
// paths and reports no position for a missing key (docs/dependencies.md), so every value is read
// through `Value`/`Mapping`, which carry the full key path and the nearest known position into
// each error.

#include "vleader/scenarios/scenario_loader.hpp"

#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/yaml.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <sstream>

#include "vleader/common/atomic_file.hpp"
#include "vleader/common/input_error.hpp"
#include "vleader/common/constants.hpp"
#include "vleader/common/sha256.hpp"
#include "vleader/scene/obstacle_geometry.hpp"
#include "vleader/scenarios/scenario_checks.hpp"
#include "vleader/scenarios/scenario_setup.hpp"
#include "vleader/scenarios/statistics.hpp"

namespace vleader {
namespace {

namespace fs = std::filesystem;
// Plausible ranges of docs/scenario-format.md: a map of continental size, an obstacle of a
// city's size. They keep the geometry far inside what the distance service computes exactly.
constexpr double kMaxCoordinate = 1e6;  // [m]
constexpr double kMaxSize = 1e5;        // [m] edge lengths, radii, distances
// The rest bound the work and memory of a run: every duration, speed, rate and weight, and every
// list whose length multiplies a problem's size.
constexpr double kMaxAngle = 2 * kPi;   // [rad] yaw
constexpr double kMaxTime = 1e5;        // [s] durations, time limits
// [s] OMPL search of initial.type auto: minutes at most (a search that finds nothing in that time
// will not find a path the formation can fly), so a scenario cannot ask for a day-long search.
constexpr double kMaxAutoPathTime = 300.0;
constexpr double kMaxSpeed = 1e3;       // [m/s], also [m/s^2] for accelerations
constexpr double kMaxRate = 100.0;      // [rad/s], [rad/s^2]
constexpr double kMaxWeight = 1e9;      // objective weights and penalty factors
constexpr long long kMaxSimulationSteps = 20000;  // simulation.max_time / planner.dt
constexpr size_t kMaxFollowers = 100;
constexpr int kFormatVersion = kScenarioFormatVersion;
constexpr size_t kMaxObstacles = 100000;  // per obstacle list
// yaml-cpp's parser refuses lists or mappings nested deeper than this (its depth guard of 2000
// counts four steps a flow level), rather than overflow the stack.
constexpr int kMaxNesting = 500;
constexpr size_t kMaxPoints = 10000;      // vertices of a convex obstacle, waypoints, controls

/// The file being read: its name for messages and the directory includes resolve against.
struct Source {
  std::string file;
  fs::path base_dir;
  const std::string* text = nullptr;  ///< the file's contents, for excerpts in messages
  /// Where each key path read is (the scenario file's own keys: Scenario::key_positions).
  std::map<std::string, std::pair<int, int>>* positions = nullptr;
};

int line1(const YAML::Mark& m) { return m.is_null() ? 0 : m.line + 1; }
int column1(const YAML::Mark& m) { return m.is_null() ? 0 : m.column + 1; }

[[noreturn]] void fail(const Source& src, const std::string& path, const YAML::Mark& mark,
                       const std::string& what) {
  throw InputError(InputLocation{src.file, path, line1(mark), column1(mark)}, what);
}

// The offset of the first byte that does not belong to a well-formed UTF-8 sequence (overlong
// forms, surrogates and code points beyond U+10FFFF included), npos when there is none.
std::size_t invalidUtf8At(const std::string& s) {
  std::size_t i = 0;
  while (i < s.size()) {
    const auto c = static_cast<unsigned char>(s[i]);
    int n = 0;
    unsigned lo = 0x80, hi = 0xBF;  // the allowed range of the second byte
    if (c < 0x80) {
      ++i;
      continue;
    } else if (c >= 0xC2 && c <= 0xDF) {
      n = 1;
    } else if (c >= 0xE0 && c <= 0xEF) {
      n = 2;
      if (c == 0xE0) lo = 0xA0;
      if (c == 0xED) hi = 0x9F;
    } else if (c >= 0xF0 && c <= 0xF4) {
      n = 3;
      if (c == 0xF0) lo = 0x90;
      if (c == 0xF4) hi = 0x8F;
    } else {
      return i;
    }
    for (int k = 1; k <= n; ++k) {
      if (i + k >= s.size()) return i;
      const auto d = static_cast<unsigned char>(s[i + k]);
      if (d < (k == 1 ? lo : 0x80) || d > (k == 1 ? hi : 0xBF)) return i;
    }
    i += n + 1;
  }
  return std::string::npos;
}

std::string joinKey(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (size_t j = 1; j <= b.size(); ++j)
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

/// "(did you mean 'x'?)" for a near miss, else the list of allowed words.
std::string suggestion(const std::string& word, const std::vector<std::string>& allowed) {
  std::string best;
  size_t best_d = std::numeric_limits<size_t>::max();
  for (const auto& a : allowed) {
    const size_t d = editDistance(lower(word), a);
    if (d < best_d) best_d = d, best = a;
  }
  if (!best.empty() && best_d <= std::max<size_t>(2, best.size() / 3))
    return "(did you mean '" + best + "'?)";
  std::string list;
  for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
  return "(expected one of: " + list + ")";
}

/// A scalar as a message shows it: never past the end of the line it starts on in the file (a
/// plain scalar folds following lines into itself) and at most 60 characters, so that no message
/// echoes more of a file than its offending line.
std::string excerpt(const Source& src, const YAML::Mark& mark, const std::string& s, bool quoted) {
  size_t keep = std::min(s.find('\n'), s.size());
  if (src.text && !mark.is_null() && mark.pos >= 0 && static_cast<size_t>(mark.pos) < src.text->size()) {
    const size_t eol = std::min(src.text->find('\n', static_cast<size_t>(mark.pos)), src.text->size());
    const size_t rest = eol - static_cast<size_t>(mark.pos) - (quoted ? 1 : 0);
    keep = std::min(keep, rest);
  }
  keep = std::min<size_t>(keep, 60);
  return keep < s.size() ? s.substr(0, keep) + "..." : s;
}

bool isBoolWord(const std::string& s) {
  static const std::set<std::string> words = {"true", "false", "yes", "no", "on", "off", "y", "n"};
  return words.count(lower(s)) > 0;
}

/// One YAML node with its key path and the position to blame.
class Value {
 public:
  Value(const Source& src, YAML::Node node, std::string path, YAML::Mark fallback)
      : src_(&src), node_(std::move(node)), path_(std::move(path)) {
    const YAML::Mark m = node_.Mark();
    mark_ = m.is_null() ? fallback : m;
    // Inline obstacles (up to 10^5 of them, with their points) are not what the checks after
    // loading blame: only the map key itself is kept.
    if (src.positions && line1(mark_) > 0 && path_.rfind("map.", 0) != 0)
      src.positions->emplace(path_, std::make_pair(line1(mark_), column1(mark_)));
  }

  const std::string& path() const { return path_; }
  const YAML::Mark& mark() const { return mark_; }
  const Source& source() const { return *src_; }
  const YAML::Node& node() const { return node_; }
  bool isMap() const { return node_.IsMap(); }
  bool isList() const { return node_.IsSequence(); }

  [[noreturn]] void fail(const std::string& what) const { vleader::fail(*src_, path_, mark_, what); }

  std::string describe() const {
    if (!node_.IsDefined() || node_.IsNull()) return "nothing (null)";
    if (node_.IsSequence()) return "a list";
    if (node_.IsMap()) return "a mapping";
    return "'" + shown() + "'";
  }

  /// The scalar as messages echo it (excerpt).
  std::string shown() const { return excerpt(*src_, mark_, node_.Scalar(), node_.Tag() == "!"); }

  const std::string& scalar(const char* expected) const {
    if (!node_.IsScalar()) fail(std::string("expected ") + expected + ", got " + describe());
    return node_.Scalar();
  }

  double number() const {
    const std::string& s = scalar("a number");
    if (node_.Tag() == "!") fail("expected a number, got the quoted string \"" + shown() + "\"");
    if (isBoolWord(s)) fail("expected a number, got the boolean '" + s + "'");
    const std::string l = lower(s);
    if (l == ".nan" || l == ".inf" || l == "+.inf" || l == "-.inf" || l == "nan" || l == "inf" ||
        l == "-inf" || l == "+inf")
      fail("must be a finite number, got '" + s + "'");
    const char* b = s.data();
    const char* e = s.data() + s.size();
    if (b != e && *b == '+') ++b;
    double v = 0.0;
    const auto r = std::from_chars(b, e, v);
    if (r.ec == std::errc::result_out_of_range) fail("number '" + shown() + "' is out of range");
    if (r.ec != std::errc() || r.ptr != e || b == e) fail("expected a number, got '" + shown() + "'");
    if (!std::isfinite(v)) fail("must be a finite number, got '" + shown() + "'");
    return v;
  }

  long long integer() const {
    const double v = number();  // same diagnostics for strings, booleans, NaN
    const std::string& s = node_.Scalar();
    const char* b = s.data();
    const char* e = s.data() + s.size();
    if (b != e && *b == '+') ++b;
    long long i = 0;
    const auto r = std::from_chars(b, e, i);
    if (r.ec != std::errc() || r.ptr != e) {
      std::ostringstream os;
      os << "expected an integer, got " << v;
      fail(os.str());
    }
    return i;
  }

  bool boolean() const {
    const std::string& s = scalar("true or false");
    const std::string l = lower(s);
    if (node_.Tag() != "!") {
      if (l == "true" || l == "yes" || l == "on") return true;
      if (l == "false" || l == "no" || l == "off") return false;
    }
    fail("expected true or false, got '" + shown() + "'");
  }

  /// Names flow into JSON outputs, which must be UTF-8: an invalid byte is refused here, with
  /// its offset, rather than after files have been written.
  std::string string() const {
    const std::string& s = scalar("a string");
    if (const std::size_t bad = invalidUtf8At(s); bad != std::string::npos) {
      char hex[8];
      std::snprintf(hex, sizeof hex, "0x%02X", static_cast<unsigned char>(s[bad]));
      fail("not valid UTF-8: byte " + std::string(hex) + " at offset " + std::to_string(bad) + " of the string");
    }
    return s;
  }

  /// A scalar that must be one of `allowed` (an enum).
  std::string word(const std::vector<std::string>& allowed) const {
    const std::string s = scalar("a word");
    if (std::find(allowed.begin(), allowed.end(), s) == allowed.end())
      fail("unknown value '" + shown() + "' " + suggestion(s, allowed));
    return s;
  }

  std::vector<Value> list(size_t max_items = std::numeric_limits<size_t>::max()) const {
    if (!node_.IsSequence()) fail("expected a list, got " + describe());
    if (node_.size() > max_items)
      fail("at most " + std::to_string(max_items) + " items, got " + std::to_string(node_.size()));
    std::vector<Value> out;
    for (size_t i = 0; i < node_.size(); ++i)
      out.emplace_back(*src_, node_[i], path_ + "[" + std::to_string(i) + "]", mark_);
    return out;
  }

  Eigen::Vector3d vec3() const {
    if (!node_.IsSequence()) fail("expected a list of 3 numbers [x, y, z], got " + describe());
    if (node_.size() != 3)
      fail("expected a list of 3 numbers [x, y, z], got " + std::to_string(node_.size()) + " element(s)");
    const auto items = list();
    Eigen::Vector3d p;
    for (int i = 0; i < 3; ++i) {
      p[i] = items[i].number();
      if (!(std::abs(p[i]) <= kMaxCoordinate))
        items[i].fail("must be within +-1e6 m (every coordinate and size of a scenario or map), got " +
                      items[i].shown());
    }
    return p;
  }

 private:
  const Source* src_;
  YAML::Node node_;
  std::string path_;
  YAML::Mark mark_;
};

/// A mapping whose keys are checked against the known set up front (unknown keys are errors at
/// every level, docs/scenario-format.md) and whose values are read by key.
class Mapping {
 public:
  Mapping(const Value& v, std::vector<std::string> known) : value_(v), known_(std::move(known)) {
    if (!v.isMap()) v.fail("expected a mapping (key: value), got " + v.describe());
    for (auto it = v.node().begin(); it != v.node().end(); ++it) {
      const Value key(v.source(), it->first, v.path(), v.mark());
      if (!it->first.IsScalar()) key.fail("a key must be a plain word, got " + key.describe());
      const std::string k = it->first.Scalar();
      const std::string kp = joinKey(v.path(), k);
      if (std::find(known_.begin(), known_.end(), k) == known_.end())
        vleader::fail(v.source(), joinKey(v.path(), key.shown()), key.mark(),
                      "unknown key '" + key.shown() + "' " + suggestion(k, known_));
      if (entries_.count(k)) vleader::fail(v.source(), kp, key.mark(), "key '" + k + "' appears twice");
      entries_.emplace(k, Value(v.source(), it->second, kp, key.mark()));
    }
  }

  const std::string& path() const { return value_.path(); }
  const Value& self() const { return value_; }
  bool has(const std::string& key) const { return entries_.count(key) > 0; }

  std::optional<Value> get(const std::string& key) const {
    const auto it = entries_.find(key);
    if (it == entries_.end()) return std::nullopt;
    return it->second;
  }

  Value require(const std::string& key) const {
    const auto it = entries_.find(key);
    if (it == entries_.end())
      vleader::fail(value_.source(), joinKey(path(), key), value_.mark(),
                    "missing required key '" + key + "'");
    return it->second;
  }

  /// Reads an optional number into `out` (left at its default when absent).
  const Mapping& number(const std::string& key, double& out) const {
    if (auto v = get(key)) out = v->number();
    return *this;
  }
  void boolean(const std::string& key, bool& out) const {
    if (auto v = get(key)) out = v->boolean();
  }
  void string(const std::string& key, std::string& out) const {
    if (auto v = get(key)) out = v->string();
  }
  void vec3(const std::string& key, Eigen::Vector3d& out) const {
    if (auto v = get(key)) out = v->vec3();
  }
  template <typename Int>
  void integer(const std::string& key, Int& out, long long min, long long max) const {
    if (auto v = get(key)) {
      const long long i = v->integer();
      if (i < min || i > max)
        v->fail("must be an integer in [" + std::to_string(min) + ", " + std::to_string(max) + "], got " +
                std::to_string(i));
      out = static_cast<Int>(i);
    }
  }

  /// Range checks on an already-read key: the message blames that key (or the mapping if absent).
  [[noreturn]] void failAt(const std::string& key, const std::string& what) const {
    if (auto v = get(key)) v->fail(what);
    vleader::fail(value_.source(), joinKey(path(), key), value_.mark(), what);
  }
  void positive(const std::string& key, double v) const {
    if (!(v > 0.0)) failAt(key, "must be > 0, got " + fmt(v));
  }
  void positiveAtMost(const std::string& key, double v, double hi) const {
    if (!(v > 0.0 && v <= hi)) failAt(key, "must be > 0 and at most " + fmt(hi) + ", got " + fmt(v));
  }
  void nonNegative(const std::string& key, double v) const {
    if (!(v >= 0.0)) failAt(key, "must be >= 0, got " + fmt(v));
  }
  void range(const std::string& key, double v, double lo, double hi) const {
    if (!(v >= lo && v <= hi)) failAt(key, "must be in [" + fmt(lo) + ", " + fmt(hi) + "], got " + fmt(v));
  }
  /// (lo, hi]: above lo, at most hi.
  void aboveAtMost(const std::string& key, double v, double lo, double hi) const {
    if (!(v > lo && v <= hi)) failAt(key, "must be in (" + fmt(lo) + ", " + fmt(hi) + "], got " + fmt(v));
  }

  static std::string fmt(double v) {
    std::ostringstream os;
    os << v;
    return os.str();
  }

 private:
  Value value_;
  std::vector<std::string> known_;
  std::map<std::string, Value> entries_;
};

using Fmt = Mapping;

// ---------------------------------------------------------------------------------------------
// Files

YAML::Node parseText(const std::string& text, const Source& src) {
  try {
    return YAML::Load(text);
  } catch (const YAML::DeepRecursion& e) {
    // yaml-cpp's own message for it is "bad file", which sends a user looking at the wrong thing.
    fail(src, "", e.mark, "malformed YAML: lists or mappings nested more than about " +
                              std::to_string(kMaxNesting) + " levels deep");
  } catch (const YAML::Exception& e) {
    fail(src, "", e.mark, "malformed YAML: " + e.msg);
  }
}

std::string readFile(const std::string& path, const std::string& path_for_errors, const std::string& key_path,
                     const YAML::Mark& mark, const Source* includer) {
  try {
    return vleader::readFile(path, kMaxTextInputBytes);
  } catch (const InputError& e) {
    const std::string what = e.problem() + ": " + path;
    if (includer) fail(*includer, key_path, mark, what);
    throw InputError(InputLocation{path_for_errors, "", 0, 0}, what);
  }
}

Value topLevel(const YAML::Node& root, const Source& src) {
  YAML::Mark start;  // line 1, column 1
  if (!root.IsDefined() || root.IsNull()) fail(src, "", start, "the file is empty");
  return Value(src, root, "", start);
}

// ---------------------------------------------------------------------------------------------
// Obstacles

/// An obstacle as read, with where it came from (for duplicate names across files).
struct ReadObstacle {
  Obstacle obstacle;
  bool named = false;
  std::string file;
  std::string key_path;
  YAML::Mark mark;
};

/// The points span a volume: farthest point from p0, then from the line, then from the plane
/// (a rank check with a tolerance relative to the extent; no hull needed).
bool spansVolume(const std::vector<Eigen::Vector3d>& pts) {
  const Eigen::Vector3d p0 = pts[0];
  size_t ia = 0;
  double extent = 0.0;
  for (size_t i = 1; i < pts.size(); ++i)
    if ((pts[i] - p0).norm() > extent) extent = (pts[i] - p0).norm(), ia = i;
  if (extent <= 1e-9) return false;
  const Eigen::Vector3d u = (pts[ia] - p0).normalized();
  size_t ib = 0;
  double dline = 0.0;
  for (size_t i = 1; i < pts.size(); ++i) {
    const Eigen::Vector3d d = pts[i] - p0;
    const double dist = (d - d.dot(u) * u).norm();
    if (dist > dline) dline = dist, ib = i;
  }
  if (dline <= 1e-6 * extent) return false;
  const Eigen::Vector3d n = u.cross(pts[ib] - p0).normalized();
  double dplane = 0.0;
  for (const auto& p : pts) dplane = std::max(dplane, std::abs((p - p0).dot(n)));
  return dplane > 1e-6 * extent;
}

// The obstacle types and the keys of each (docs/scenario-format.md, "Obstacles"): a new shape is
// one row here and one branch of readShape.
struct ShapeKeys {
  const char* type;
  ObstacleShape shape;
  std::vector<std::string> keys;
};
const std::vector<ShapeKeys>& shapeKeys() {
  static const std::vector<ShapeKeys> table = {
      {"box", ObstacleShape::Box, {"center", "size", "yaw"}},
      {"sphere", ObstacleShape::Sphere, {"center", "radius"}},
      {"convex", ObstacleShape::Convex, {"vertices"}},
      {"cylinder", ObstacleShape::Cylinder, {"center", "radius", "length"}}};
  return table;
}

// The keys of the obstacle's shape (the mapping's other keys are checked by the caller).
void readShape(const Mapping& m, const Value& v, Obstacle& o) {
  switch (o.shape) {
    case ObstacleShape::Box: {
      o.center = m.require("center").vec3();
      const Value size = m.require("size");
      o.size = size.vec3();
      for (int i = 0; i < 3; ++i)
        if (!(o.size[i] > 0.0 && o.size[i] <= kMaxSize))
          fail(v.source(), size.path() + "[" + std::to_string(i) + "]", size.mark(),
               "box edge lengths must be > 0 and at most 1e5 m, got " + Fmt::fmt(o.size[i]));
      m.number("yaw", o.yaw);
      m.range("yaw", o.yaw, -kMaxAngle, kMaxAngle);
      return;
    }
    case ObstacleShape::Sphere:
    case ObstacleShape::Cylinder:
      o.center = m.require("center").vec3();
      o.radius = m.require("radius").number();
      m.positiveAtMost("radius", o.radius, kMaxSize);
      if (o.shape == ObstacleShape::Cylinder) {
        o.length = m.require("length").number();
        m.positiveAtMost("length", o.length, kMaxSize);
      }
      return;
    case ObstacleShape::Convex: {
      const Value verts = m.require("vertices");
      for (const auto& p : verts.list(kMaxPoints)) o.points.push_back(p.vec3());
      if (o.points.size() < 4)
        verts.fail("a convex obstacle needs at least 4 points, got " + std::to_string(o.points.size()));
      if (!spansVolume(o.points))
        verts.fail("the points of a convex obstacle are degenerate (all on one plane)");
      return;
    }
  }
}

ReadObstacle readObstacle(const Value& v) {
  const Mapping head(v, {"name", "type", "center", "size", "yaw", "radius", "length", "vertices",
                         "discovered_at", "discovered_within"});
  std::vector<std::string> types;
  for (const auto& row : shapeKeys()) types.push_back(row.type);
  const std::string type = head.require("type").word(types);
  const auto row = std::find_if(shapeKeys().begin(), shapeKeys().end(),
                                [&](const ShapeKeys& r) { return r.type == type; });
  std::vector<std::string> keys = {"name", "type", "discovered_at", "discovered_within"};
  keys.insert(keys.end(), row->keys.begin(), row->keys.end());
  for (const auto& k : {"center", "size", "yaw", "radius", "length", "vertices"})
    if (head.has(k) && std::find(keys.begin(), keys.end(), k) == keys.end())
      head.failAt(k, std::string("key '") + k + "' does not apply to a " + type + " obstacle");
  const Mapping m(v, keys);

  ReadObstacle r;
  r.file = v.source().file;
  r.key_path = v.path();
  r.mark = v.mark();
  Obstacle& o = r.obstacle;
  if (auto n = m.get("name")) {
    o.name = n->string();
    if (o.name.empty()) n->fail("an obstacle name must not be empty");
    if (o.name.find('\n') != std::string::npos) n->fail("an obstacle name must be one line");
    r.named = true;
  }
  o.shape = row->shape;
  readShape(m, v, o);
  if (m.has("discovered_at") && m.has("discovered_within"))
    m.failAt("discovered_within", "give either discovered_at or discovered_within, not both");
  if (auto t = m.get("discovered_at")) {
    o.discovered_at = t->number();
    m.nonNegative("discovered_at", *o.discovered_at);
    m.range("discovered_at", *o.discovered_at, 0.0, kMaxTime);
  }
  if (auto d = m.get("discovered_within")) {
    o.discovered_within = d->number();
    m.positiveAtMost("discovered_within", *o.discovered_within, kMaxSize);
  }
  return r;
}

std::vector<ReadObstacle> readObstacleList(const Value& v) {
  std::vector<ReadObstacle> out;
  for (const auto& item : v.list(kMaxObstacles)) out.push_back(readObstacle(item));
  return out;
}

/// Gives unnamed obstacles `obstacle_<index>` (index in the combined list) and rejects duplicate names.
std::vector<Obstacle> finishObstacles(std::vector<ReadObstacle> all) {
  std::map<std::string, const ReadObstacle*> seen;
  for (const auto& r : all) {
    if (!r.named) continue;
    const auto [it, fresh] = seen.emplace(r.obstacle.name, &r);
    if (!fresh) {
      const ReadObstacle& first = *it->second;
      std::string where = first.file;
      if (line1(first.mark) > 0) where += ":" + std::to_string(line1(first.mark));
      throw InputError(InputLocation{r.file, r.key_path + ".name", line1(r.mark), column1(r.mark)},
                       "duplicate obstacle name '" + r.obstacle.name + "' (first used at " + where + ")");
    }
  }
  std::vector<Obstacle> out;
  out.reserve(all.size());
  for (size_t i = 0; i < all.size(); ++i) {
    Obstacle o = std::move(all[i].obstacle);
    if (!all[i].named) {
      o.name = "obstacle_" + std::to_string(i);
      // An explicit name may already hold the generated one; stay unique without surprising anyone.
      while (seen.count(o.name)) o.name += "_";
      seen.emplace(o.name, nullptr);
    }
    out.push_back(std::move(o));
  }
  return out;
}

/// `format_version: N` (optional): the file's format major version; a newer one than this
/// vleader reads is refused at that line (its keys may mean something this loader does not know).
void checkFormatVersion(const Mapping& top, const char* what) {
  int version = kFormatVersion;
  top.integer("format_version", version, 1, 1000000);
  if (version > kFormatVersion)
    top.failAt("format_version", std::string("this ") + what + " file has format version " + std::to_string(version) +
                                     "; this vleader reads version " + std::to_string(kFormatVersion) +
                                     " and older: use a newer vleader");
}

/// A map file (written by hand or by `vleader import`).
std::vector<ReadObstacle> readMapFile(const std::string& path, const Source* includer,
                                      const std::string& include_key, const YAML::Mark& include_mark) {
  const std::string text = readFile(path, path, include_key, include_mark, includer);
  Source src{path, fs::path(path).parent_path(), &text};
  const YAML::Node root = parseText(text, src);
  const Mapping m(topLevel(root, src), mapKeys());
  checkFormatVersion(m, "map");
  std::string ignored;
  m.string("name", ignored);
  m.string("description", ignored);
  // source/options record how the importer made the map; any content is fine there.
  for (const auto& k : {"source", "options"})
    if (auto v = m.get(k); v && v->node().IsScalar())
      v->fail(std::string("expected a mapping, got ") + v->describe());
  return readObstacleList(m.require("obstacles"));
}

// ---------------------------------------------------------------------------------------------
// Scenario sections

void readStart(const Value& v, Scenario& s) {
  const Mapping m(v, {"position", "yaw"});
  s.start.position = m.require("position").vec3();
  // `yaw: auto` faces the first leg of the initial trajectory (set once that is read).
  if (auto y = m.get("yaw"); y && y->node().IsScalar() && y->node().Tag() != "!" && y->node().Scalar() == "auto") {
    s.start.yaw_auto = true;
    return;
  }
  m.number("yaw", s.start.yaw);
  m.range("yaw", s.start.yaw, -kMaxAngle, kMaxAngle);
}

void readGoal(const Value& v, Scenario& s) {
  const Mapping m(v, {"position", "tolerance"});
  s.goal = m.require("position").vec3();
  m.number("tolerance", s.goal_tolerance);
  m.positiveAtMost("tolerance", s.goal_tolerance, kMaxSize);
}

void readFormation(const Value& v, Scenario& s) {
  const Mapping m(v, {"safety_radius", "followers"});
  if (auto r = m.get("safety_radius")) {
    s.formation.safety_radius = r->number();
    m.range("safety_radius", s.formation.safety_radius, 0.0, kMaxSize);
  }
  const Value list = m.require("followers");
  const auto items = list.list(kMaxFollowers);
  if (items.empty()) list.fail("the formation needs at least one follower");
  s.formation.followers.clear();
  for (const auto& item : items) {
    const Mapping f(item, {"p", "q", "r"});
    CurvilinearOffset o;
    o.p = f.require("p").number();
    o.q = f.require("q").number();
    f.number("r", o.r);
    f.range("p", o.p, -kMaxSize, kMaxSize);
    f.range("q", o.q, -kMaxSize, kMaxSize);
    f.range("r", o.r, -kMaxSize, kMaxSize);
    s.formation.followers.push_back(o);
  }
  // The formation's geometry (followers distinct and min_separation apart, the leader in front) is
  // checked with the other rules of planning, all reported at once (scenario_checks.hpp).
}

void readLimits(const Value& v, MotionLimits& l) {
  const Mapping m(v, {"vt_min", "vt_max", "vn_max", "omega_max", "accel_max", "omega_accel_max"});
  m.number("vt_min", l.vt_min).number("vt_max", l.vt_max).number("vn_max", l.vn_max);
  m.number("omega_max", l.omega_max)
      .number("accel_max", l.accel_max)
      .number("omega_accel_max", l.omega_accel_max);
  m.range("vt_min", l.vt_min, 0.0, kMaxSpeed);
  m.positiveAtMost("vt_max", l.vt_max, kMaxSpeed);
  m.range("vn_max", l.vn_max, 0.0, kMaxSpeed);
  m.positiveAtMost("omega_max", l.omega_max, kMaxRate);
  m.positiveAtMost("accel_max", l.accel_max, kMaxSpeed);
  m.positiveAtMost("omega_accel_max", l.omega_accel_max, kMaxRate);
  if (l.vt_min > l.vt_max)
    m.failAt("vt_min", "vt_min " + Fmt::fmt(l.vt_min) + " is greater than vt_max " + Fmt::fmt(l.vt_max));
}

void readSolver(const Mapping& m, NlpAlgorithm& out) {
  if (auto s = m.get("solver")) {
    const std::string w = s->word({"sqp", "slsqp", "ipopt"});
    out = w == "sqp" ? NlpAlgorithm::Sqp : (w == "slsqp" ? NlpAlgorithm::Slsqp : NlpAlgorithm::InteriorPoint);
  }
}

void readLeader(const Value& v, LeaderSettings& p, double safety_distance) {
  const Mapping m(v, {"horizon_fixed", "horizon_variable", "max_variable_elements", "dt", "dt_min", "dt_max", "samples_per_element",
                      "detection_distance", "weights", "rotation_penalty", "migration_time",
                      "include_followers", "try_arc_for_maneuver", "optimize_maneuvers", "solver",
                      "max_iterations", "tolerance", "max_cpu_time", "insert_maneuvers",
                      "feasible_iterates", "max_alpha_step", "formation_rows", "formation_deformation"});
  m.integer("horizon_fixed", p.horizon_fixed, 1, 1000);
  m.integer("horizon_variable", p.horizon_variable, 1, 1000);
  m.integer("max_variable_elements", p.max_variable_elements, 1, 1000);
  m.number("dt", p.dt).number("dt_min", p.dt_min).number("dt_max", p.dt_max);
  // An MPC step outside [0.01, 2] s is a typo (ms for s) rather than a choice.
  m.range("dt", p.dt, 0.01, 2.0);
  m.range("dt_min", p.dt_min, 0.01, 60.0);
  m.range("dt_max", p.dt_max, 0.01, 60.0);
  if (p.dt_min > p.dt_max)
    m.failAt("dt_min", "dt_min " + Fmt::fmt(p.dt_min) + " is greater than dt_max " + Fmt::fmt(p.dt_max));
  m.integer("samples_per_element", p.samples_per_element, 1, 1000);
  m.number("detection_distance", p.detection_distance);
  m.range("detection_distance", p.detection_distance, 0.0, kMaxSize);
  if (!(p.detection_distance > safety_distance))
    m.failAt("detection_distance", "must be greater than safety_distance " + Fmt::fmt(safety_distance) +
                                       ", got " + Fmt::fmt(p.detection_distance));
  if (auto w = m.get("weights")) {
    const Mapping wm(*w, {"obstacle", "curvature", "length", "time", "goal", "rotation", "smoothness"});
    LeaderWeights& lw = p.weights;
    wm.number("smoothness", lw.smoothness);
    wm.number("obstacle", lw.obstacle).number("curvature", lw.curvature).number("length", lw.length);
    wm.number("time", lw.time).number("goal", lw.goal).number("rotation", lw.rotation);
    for (const auto& [k, x] : std::vector<std::pair<const char*, double>>{{"obstacle", lw.obstacle},
                                                                          {"curvature", lw.curvature},
                                                                          {"length", lw.length},
                                                                          {"time", lw.time},
                                                                          {"goal", lw.goal},
                                                                          {"rotation", lw.rotation},
                                                                          {"smoothness", lw.smoothness}})
      wm.range(k, x, 0.0, kMaxWeight);
  }
  if (auto r = m.get("rotation_penalty")) {
    const Mapping rm(*r, {"b", "c", "alpha_min"});
    RotationPenaltyParams& rp = p.rotation_penalty;
    rm.number("b", rp.b).number("c", rp.c).number("alpha_min", rp.alpha_min);
    rm.positiveAtMost("b", rp.b, kMaxWeight);
    rm.positiveAtMost("c", rp.c, kMaxWeight);
    if (!(rp.alpha_min > 0.0 && rp.alpha_min <= kPi))
      rm.failAt("alpha_min", "must be in (0, pi], got " + Fmt::fmt(rp.alpha_min));
  }
  m.number("migration_time", p.migration_time);
  m.range("migration_time", p.migration_time, 0.0, kMaxTime);
  m.boolean("include_followers", p.include_followers);
  m.boolean("try_arc_for_maneuver", p.try_arc_for_maneuver);
  m.boolean("optimize_maneuvers", p.optimize_maneuvers);
  m.boolean("insert_maneuvers", p.insert_maneuvers);
  m.boolean("feasible_iterates", p.feasible_iterates);
  m.number("max_alpha_step", p.max_alpha_step);
  m.range("max_alpha_step", p.max_alpha_step, 1e-3, kPi);
  m.boolean("formation_rows", p.formation_rows);
  m.number("formation_deformation", p.formation_deformation);
  m.range("formation_deformation", p.formation_deformation, 0.0, kMaxSize);
  readSolver(m, p.algorithm);
  m.integer("max_iterations", p.max_iterations, 1, 1000000);
  m.number("tolerance", p.tolerance).number("max_cpu_time", p.max_cpu_time);
  m.positiveAtMost("tolerance", p.tolerance, 1.0);
  m.positiveAtMost("max_cpu_time", p.max_cpu_time, kMaxTime);
}

void readFollower(const Value& v, FollowerSettings& f, double safety_distance) {
  const Mapping m(v,
                  {"horizon", "max_deviation", "detection_distance", "weights", "solver", "max_iterations"});
  readSolver(m, f.algorithm);
  m.integer("horizon", f.horizon, 1, 1000);
  m.number("max_deviation", f.max_deviation).number("detection_distance", f.detection_distance);
  m.positiveAtMost("max_deviation", f.max_deviation, kMaxSize);
  m.range("detection_distance", f.detection_distance, 0.0, kMaxSize);
  if (!(f.detection_distance > safety_distance))
    m.failAt("detection_distance", "must be greater than safety_distance " + Fmt::fmt(safety_distance) +
                                       ", got " + Fmt::fmt(f.detection_distance));
  if (auto w = m.get("weights")) {
    const Mapping wm(*w, {"obstacle", "formation", "curvature", "control"});
    FollowerWeights& fw = f.weights;
    wm.number("obstacle", fw.obstacle).number("formation", fw.formation).number("curvature", fw.curvature);
    wm.number("control", fw.control);
    for (const auto& [k, x] : std::vector<std::pair<const char*, double>>{
             {"obstacle", fw.obstacle}, {"formation", fw.formation}, {"curvature", fw.curvature}, {"control", fw.control}})
      wm.range(k, x, 0.0, kMaxWeight);
  }
  m.integer("max_iterations", f.max_iterations, 1, 1000000);
}

void readInitial(const Value& v, Scenario& s) {
  InitialTrajectorySpec& in = s.initial;
  if (v.node().IsScalar()) {  // `initial: auto` shorthand (docs/scenario-format.md)
    const std::string w = v.word({"waypoints", "controls", "auto"});
    if (w != "auto")
      v.fail("only 'auto' may be given without settings; '" + w + "' needs a mapping with " + w);
    in.kind = InitialKind::Auto;
    return;
  }
  const Mapping m(
      v, {"type", "waypoints", "controls", "corners", "speed", "arc_radius", "time_limit", "margin"});
  const std::string type =
      m.has("type") ? m.require("type").word({"waypoints", "controls", "auto"}) : "waypoints";
  in.kind = type == "controls" ? InitialKind::Controls
            : type == "auto"   ? InitialKind::Auto
                               : InitialKind::Waypoints;
  if (in.kind != InitialKind::Waypoints && m.has("waypoints"))
    m.failAt("waypoints", "waypoints are only used with type: waypoints (type is " + type + ")");
  if (in.kind != InitialKind::Controls && m.has("controls"))
    m.failAt("controls", "controls are only used with type: controls (type is " + type + ")");

  if (in.kind == InitialKind::Waypoints) {
    const Value wl = m.require("waypoints");
    const auto items = wl.list(kMaxPoints);
    if (items.empty()) wl.fail("type waypoints needs at least one waypoint");
    in.waypoints.clear();
    Eigen::Vector3d prev = s.start.position;
    for (const auto& item : items) {
      const Eigen::Vector3d p = item.vec3();
      if ((p - prev).norm() < 1e-6) item.fail("waypoint equals the previous point (the start or a waypoint)");
      in.waypoints.push_back(p);
      prev = p;
    }
  } else if (in.kind == InitialKind::Controls) {
    const Value cl = m.require("controls");
    const auto items = cl.list(kMaxPoints);
    if (items.empty()) cl.fail("type controls needs at least one control element");
    in.controls.clear();
    for (const auto& item : items) {
      const Mapping c(item, {"alpha", "vt", "vn", "omega", "dt"});
      ControlSpec e;
      c.number("alpha", e.alpha)
          .number("vt", e.vt)
          .number("vn", e.vn)
          .number("omega", e.omega)
          .number("dt", e.dt);
      c.range("alpha", e.alpha, -kPi, kPi);
      c.range("vt", e.vt, s.limits.vt_min, s.limits.vt_max);
      c.range("vn", e.vn, -s.limits.vn_max, s.limits.vn_max);
      c.range("omega", e.omega, -s.limits.omega_max, s.limits.omega_max);
      c.positiveAtMost("dt", e.dt, kMaxTime);
      in.controls.push_back(e);
    }
  }
  if (auto c = m.get("corners"))
    in.corners = c->word({"maneuver", "arc"}) == "arc" ? CornerMode::Arc : CornerMode::Maneuver;
  m.number("speed", in.speed).number("arc_radius", in.arc_radius);
  m.number("time_limit", in.auto_time_limit).number("margin", in.auto_margin);
  // The open interval docs/scenario-format.md gives: above vt_min (0 would never arrive).
  m.aboveAtMost("speed", in.speed, std::max(s.limits.vt_min, 0.0), s.limits.vt_max);
  m.positiveAtMost("arc_radius", in.arc_radius, kMaxSize);
  m.positiveAtMost("time_limit", in.auto_time_limit, kMaxAutoPathTime);
  m.range("margin", in.auto_margin, 0.0, kMaxSize);
}

void readSimulation(const Value& v, SimulationSpec& sim, double max_deviation) {
  const Mapping m(v, {"max_time", "seed", "goal_settle_speed", "goal_settle_time", "formation_break_distance",
                      "formation_break_time"});
  m.number("max_time", sim.max_time);
  m.positiveAtMost("max_time", sim.max_time, kMaxTime);
  m.integer("seed", sim.seed, 0, std::numeric_limits<unsigned>::max());
  m.number("goal_settle_speed", sim.goal_settle_speed);
  m.positiveAtMost("goal_settle_speed", sim.goal_settle_speed, kMaxSpeed);
  m.number("goal_settle_time", sim.goal_settle_time).number("formation_break_time", sim.formation_break_time);
  m.positiveAtMost("goal_settle_time", sim.goal_settle_time, kMaxTime);
  m.positiveAtMost("formation_break_time", sim.formation_break_time, kMaxTime);
  m.number("formation_break_distance", sim.formation_break_distance);
  m.range("formation_break_distance", sim.formation_break_distance, 0.0, kMaxSize);
  if (m.has("formation_break_distance") && !(sim.formation_break_distance > max_deviation))
    m.failAt("formation_break_distance", "must be greater than follower.max_deviation " +
                                             Fmt::fmt(max_deviation) + ", got " +
                                             Fmt::fmt(sim.formation_break_distance));
}

void readRender(const Value& v, RenderSpec& r) {
  const Mapping m(v, {"width", "height", "views", "azimuth", "elevation", "format"});
  // The renderer's largest framebuffer (render/): a larger figure would be refused after the
  // flight, with the result files already written.
  m.integer("width", r.width, 16, 8192);
  m.integer("height", r.height, 16, 8192);
  if (auto views = m.get("views")) {
    const auto items = views->list();
    if (items.empty()) views->fail("give at least one view");
    r.views.clear();
    for (const auto& item : items) {
      const std::string w = item.word({"perspective", "top"});
      if (std::find(r.views.begin(), r.views.end(), w) != r.views.end())
        item.fail("view '" + w + "' is listed twice");
      r.views.push_back(w);
    }
  }
  m.number("azimuth", r.azimuth_deg).number("elevation", r.elevation_deg);
  m.range("azimuth", r.azimuth_deg, -360.0, 360.0);
  m.range("elevation", r.elevation_deg, -90.0, 90.0);
  if (auto format = m.get("format")) r.format = format->word({"png", "svg", "pdf"});
}

void readMinMax(const Value& v, Eigen::Vector3d& lo, Eigen::Vector3d& hi, bool positive) {
  const Mapping m(v, {"min", "max"});
  lo = m.require("min").vec3();
  hi = m.require("max").vec3();
  for (int i = 0; i < 3; ++i) {
    if (positive && !(lo[i] > 0.0))
      fail(v.source(), joinKey(v.path(), "min") + "[" + std::to_string(i) + "]", m.require("min").mark(),
           "must be > 0, got " + Fmt::fmt(lo[i]));
    if (lo[i] > hi[i])
      fail(v.source(), joinKey(v.path(), "max") + "[" + std::to_string(i) + "]", m.require("max").mark(),
           "must be >= min " + Fmt::fmt(lo[i]) + ", got " + Fmt::fmt(hi[i]));
  }
}

void readStatistics(const Value& v, StatisticsSpec& st) {
  const Mapping m(v, {"obstacles_per_run", "region", "size", "near", "near_distance", "min_clearance", "weights",
                      "runs"});
  m.integer("obstacles_per_run", st.obstacles_per_run, 1, 1000);
  readMinMax(m.require("region"), st.region_min, st.region_max, false);
  if (auto sz = m.get("size")) readMinMax(*sz, st.size_min, st.size_max, true);
  if (auto near = m.get("near")) {
    for (const auto& item : near->list()) {
      const std::string w = item.word({"initial_path", "straight_line", "maneuvers"});
      st.near.push_back(w == "initial_path"    ? StatsNear::InitialPath
                        : w == "straight_line" ? StatsNear::StraightLine
                                               : StatsNear::Maneuvers);
    }
  }
  if (auto d = m.get("near_distance")) {
    const Mapping dm(*d, {"min", "max"});
    dm.number("min", st.near_min);
    dm.number("max", st.near_max);
    dm.range("min", st.near_min, 0.0, kMaxSize);
    dm.range("max", st.near_max, 0.0, kMaxSize);
    if (!(st.near_max >= st.near_min)) dm.failAt("max", "must be >= min " + Fmt::fmt(st.near_min));
  }
  m.number("min_clearance", st.min_clearance);
  m.range("min_clearance", st.min_clearance, 0.0, kMaxSize);
  if (auto w = m.get("weights")) {
    const auto items = w->list(kMaxPoints);
    if (items.empty()) w->fail("give at least one weight");
    st.weights.clear();
    for (const auto& item : items) {
      const double x = item.number();
      if (!(x >= 0.0 && x <= kMaxWeight)) item.fail("a weight must be in [0, 1e9], got " + Fmt::fmt(x));
      // Runs are keyed by their weight (resume, merge, the table's columns): a repeat would be one.
      if (std::find(st.weights.begin(), st.weights.end(), x) != st.weights.end())
        item.fail("weight " + Fmt::fmt(x) + " is listed twice; the weights must be distinct");
      st.weights.push_back(x);
    }
  }
  m.integer("runs", st.runs, 1, 10000000);
  const long long total = static_cast<long long>(st.runs) * static_cast<long long>(st.weights.size());
  if (total > kMaxBatchRuns)
    m.failAt("runs", std::to_string(st.runs) + " runs of " + std::to_string(st.weights.size()) + " weights are " +
                         std::to_string(total) + ", more than the " + std::to_string(kMaxBatchRuns) +
                         " runs a batch may have");
}

// `map:` — included map files (relative to the scenario) and inline obstacles.
std::vector<Obstacle> readMap(const Value& v, const Source& src) {
  std::vector<ReadObstacle> obstacles;
  const Mapping map(v, {"include", "obstacles"});
  if (auto inc = map.get("include")) {
    std::vector<Value> files = inc->node().IsScalar() ? std::vector<Value>{*inc} : inc->list();
    for (const auto& f : files) {
      const std::string rel = f.string();
      if (rel.empty()) f.fail("an include path must not be empty");
      const fs::path p = fs::path(rel).is_absolute() ? fs::path(rel) : src.base_dir / rel;
      auto more = readMapFile(p.lexically_normal().string(), &src, f.path(), f.mark());
      obstacles.insert(obstacles.end(), std::make_move_iterator(more.begin()), std::make_move_iterator(more.end()));
    }
  }
  if (auto ol = map.get("obstacles")) {
    auto more = readObstacleList(*ol);
    obstacles.insert(obstacles.end(), std::make_move_iterator(more.begin()), std::make_move_iterator(more.end()));
  }
  return finishObstacles(std::move(obstacles));
}

// `start:` and `goal:`, the goal beyond its tolerance of the start.
void readStartAndGoal(const Mapping& top, const Source& src, Scenario& s) {
  const Value start = top.require("start");
  readStart(start, s);
  const Value goal = top.require("goal");
  readGoal(goal, s);
  if ((s.goal - s.start.position).norm() <= s.goal_tolerance)
    fail(src, "goal.position", Mapping(goal, {"position", "tolerance"}).require("position").mark(),
         "the goal is within tolerance " + Fmt::fmt(s.goal_tolerance) + " m of the start");
  // Their clearance from the obstacles, for every robot of the formation, is a rule of planning
  // (scenario_checks.hpp), checked with the others.
}

// `flight_volume:` the box the robots' bodies stay in (docs/scenario-format.md), after start and
// goal: both must lie inside it with the robot's radius.
void readFlightVolume(const Value& v, const Mapping& top, Scenario& s) {
  const Mapping m(v, {"z_min", "z_max", "min", "max"});
  FlightVolume fv;
  fv.min.z() = m.require("z_min").number();
  fv.max.z() = m.require("z_max").number();
  m.range("z_min", fv.min.z(), -kMaxSize, kMaxSize);
  m.range("z_max", fv.max.z(), -kMaxSize, kMaxSize);
  if (!(fv.max.z() - fv.min.z() > 2.0 * s.robot_radius))
    m.failAt("z_max", "must be more than 2 × robot_radius (" + Fmt::fmt(2.0 * s.robot_radius) +
                          " m) above z_min " + Fmt::fmt(fv.min.z()) + "; got " + Fmt::fmt(fv.max.z()));
  for (const char* key : {"min", "max"}) {
    const auto x = m.get(key);
    if (!x) continue;
    const auto items = x->list(3);
    if (items.size() != 2) x->fail("expected a list of 2 numbers [x, y], got " + x->describe());
    Eigen::Vector3d& b = std::string(key) == "min" ? fv.min : fv.max;
    for (int i = 0; i < 2; ++i) {
      b[i] = items[i].number();
      if (std::abs(b[i]) > kMaxSize) items[i].fail("must be within ±" + Fmt::fmt(kMaxSize));
    }
  }
  for (int i = 0; i < 2; ++i)
    if (!(fv.max[i] - fv.min[i] > 2.0 * s.robot_radius))
      m.failAt("max", std::string("max[") + "xy"[i] + "] must be more than 2 × robot_radius above min[" + "xy"[i] +
                          "] (" + Fmt::fmt(fv.min[i]) + " and " + Fmt::fmt(fv.max[i]) + ")");
  const auto inside = [&](const char* section, const Eigen::Vector3d& p) {
    if (fv.contains(p, s.robot_radius)) return;
    const Value sec = top.require(section);
    const Value pos = Mapping(sec, {"position", "yaw", "tolerance"}).require("position");
    std::ostringstream o;
    o << "the " << section << " (" << Fmt::fmt(p.x()) << ", " << Fmt::fmt(p.y()) << ", " << Fmt::fmt(p.z())
      << ") with robot_radius " << Fmt::fmt(s.robot_radius) << " m is not inside flight_volume (z "
      << Fmt::fmt(fv.min.z()) << " .. " << Fmt::fmt(fv.max.z()) << ")";
    pos.fail(o.str());
  };
  inside("start", s.start.position);
  inside("goal", s.goal);
  s.flight_volume = fv;
}

Scenario readScenario(const YAML::Node& root, const Source& file, const std::string& default_name) {
  Scenario s;
  Source src = file;
  src.positions = &s.key_positions;
  const Mapping top(topLevel(root, src), scenarioKeys());
  checkFormatVersion(top, "scenario");
  s.name = default_name;
  s.source_file = src.file;
  top.string("name", s.name);
  if (s.name.empty()) top.failAt("name", "must not be empty");
  top.string("description", s.description);
  if (s.description.find('\n') != std::string::npos) top.failAt("description", "must be one line");

  top.number("robot_radius", s.robot_radius).number("safety_distance", s.safety_distance);
  top.number("min_separation", s.min_separation);
  top.positiveAtMost("robot_radius", s.robot_radius, kMaxSize);
  top.range("safety_distance", s.safety_distance, 0.0, kMaxSize);
  top.positiveAtMost("min_separation", s.min_separation, kMaxSize);
  if (s.min_separation < 2 * s.robot_radius)
    top.failAt("min_separation", "must be at least twice robot_radius (" + Fmt::fmt(2 * s.robot_radius) +
                                     "), or robots would overlap; got " + Fmt::fmt(s.min_separation));

  if (auto mv = top.get("map")) s.obstacles = readMap(*mv, src);

  readStartAndGoal(top, src, s);
  if (auto v = top.get("flight_volume")) readFlightVolume(*v, top, s);
  readFormation(top.require("formation"), s);
  if (auto v = top.get("limits")) readLimits(*v, s.limits);
  if (auto v = top.get("planner"))
    readLeader(*v, s.planner, s.safety_distance);
  else if (!(s.planner.detection_distance > s.safety_distance))
    top.failAt("safety_distance",
               "must be less than planner.detection_distance " + Fmt::fmt(s.planner.detection_distance));
  if (auto v = top.get("follower"))
    readFollower(*v, s.follower, s.safety_distance);
  else if (!(s.follower.detection_distance > s.safety_distance))
    top.failAt("safety_distance",
               "must be less than follower.detection_distance " + Fmt::fmt(s.follower.detection_distance));
  if (auto v = top.get("initial")) {
    readInitial(*v, s);
  } else {
    // No initial trajectory given: a straight line from the start to the goal.
    s.initial.waypoints = {s.goal};
    if (s.initial.speed > s.limits.vt_max) s.initial.speed = s.limits.vt_max;
  }
  // A follower may deform to max_deviation on purpose (thesis 6.2); twice that is no formation.
  s.simulation.formation_break_distance = 2.0 * s.follower.max_deviation;
  if (auto v = top.get("simulation")) readSimulation(*v, s.simulation, s.follower.max_deviation);
  if (s.simulation.max_time / s.planner.dt > kMaxSimulationSteps)
    top.failAt("simulation", "simulation.max_time " + Fmt::fmt(s.simulation.max_time) + " s at planner.dt " +
                                 Fmt::fmt(s.planner.dt) + " s is more than " + std::to_string(kMaxSimulationSteps) +
                                 " MPC steps");
  if (s.start.yaw_auto) {
    const Value start = top.require("start");
    const Value yaw = *Mapping(start, {"position", "yaw"}).get("yaw");
    if (s.initial.kind == InitialKind::Controls)
      yaw.fail("yaw: auto faces the first leg of waypoints or of initial: auto; controls are flown relative "
               "to a given yaw: give it as a number");
    s.start.yaw = startYawFacingFirstLeg(s);
  }
  if (auto v = top.get("render")) readRender(*v, s.render);
  if (auto v = top.get("statistics")) {
    s.statistics.emplace();
    readStatistics(*v, *s.statistics);
  }
  return s;
}

std::string stemOf(const std::string& path) {
  const std::string stem = fs::path(path).stem().string();
  return stem.empty() ? "scenario" : stem;
}

}  // namespace

const std::vector<std::string>& scenarioKeys() {
  static const std::vector<std::string> keys = {
      "format_version", "name",   "description", "map",     "start",   "goal",       "formation", "robot_radius",
      "safety_distance", "min_separation", "limits", "planner", "follower", "initial", "simulation", "render",
      "statistics", "flight_volume"};
  return keys;
}

const std::vector<std::string>& mapKeys() {
  static const std::vector<std::string> keys = {"format_version", "name", "description", "obstacles", "source",
                                                "options"};
  return keys;
}

Scenario loadScenarioFromString(const std::string& yaml, const std::string& name_for_errors,
                                const std::string& base_dir) {
  const Source src{name_for_errors, fs::path(base_dir.empty() ? "." : base_dir), &yaml};
  Scenario s = readScenario(parseText(yaml, src), src, stemOf(name_for_errors));
  s.sha256 = sha256Hex(yaml);
  return s;
}

Scenario loadScenario(const std::string& path) {
  const std::string text = readFile(path, path, "", YAML::Mark::null_mark(), nullptr);
  const Source src{path, fs::path(path).parent_path(), &text};
  Scenario s = readScenario(parseText(text, src), src, stemOf(path));
  s.sha256 = sha256Hex(text);
  return s;
}

std::vector<Obstacle> loadMap(const std::string& path) {
  return finishObstacles(readMapFile(path, nullptr, "", YAML::Mark::null_mark()));
}

VleaderFileKind detectFileKind(const std::string& path) {
  const std::string text = readFile(path, path, "", YAML::Mark::null_mark(), nullptr);
  const Source src{path, fs::path(path).parent_path(), &text};
  const YAML::Node root = parseText(text, src);
  const Value top = topLevel(root, src);
  if (!top.isMap()) top.fail("expected a mapping (key: value), got " + top.describe());
  if (root["start"]) return VleaderFileKind::Scenario;
  if (root["obstacles"]) return VleaderFileKind::Map;
  // Neither marker: a scenario missing its start is far likelier than a map without obstacles,
  // so let the scenario loader name the missing key when any scenario key is present.
  for (const auto& k : {"goal", "formation", "map", "planner", "initial", "limits"})
    if (root[k]) return VleaderFileKind::Scenario;
  fail(src, "", YAML::Mark(), "neither a scenario (no key 'start') nor a map (no key 'obstacles')");
}

std::vector<std::string> validateFile(const std::string& path, std::vector<std::string>* warnings) {
  try {
    if (detectFileKind(path) == VleaderFileKind::Scenario) {
      // What `run` and `plan` would refuse before planning, every finding (scenario_checks.hpp).
      std::vector<std::string> problems;
      for (const auto& f : checkScenario(loadScenario(path))) {
        if (!f.warning)
          problems.push_back(f.message());
        else if (warnings)
          warnings->push_back(f.message());
      }
      return problems;
    } else {
      loadMap(path);
    }
  } catch (const InputError& e) {
    return {e.what()};
  }
  // Any other exception is a bug of the loader, not a problem of the file: it propagates.
  return {};
}

}  // namespace vleader
