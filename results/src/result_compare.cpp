// Comparing two result directories' logs (result_compare.hpp). Every file is read through its
// own reader first, so a malformed file is bad input with that reader's message (file, line, key)
// rather than a difference; metrics.json and events.json are then walked as JSON so that every key
// they hold is compared, also keys added after this was written.

#include "vleader/results/result_compare.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <optional>
#include <sstream>

#include "json_reader.hpp"
#include "vleader/common/input_error.hpp"
#include "vleader/results/events_file.hpp"
#include "vleader/results/metrics_file.hpp"
#include "vleader/results/scene_file.hpp"
#include "vleader/results/trajectory_file.hpp"

namespace vleader {

using namespace results_detail;

namespace {

namespace fs = std::filesystem;
using Difference = std::optional<std::string>;

std::string text(double v) {
  std::ostringstream s;
  s << std::setprecision(9) << v;
  return s.str();
}

std::string text(const Eigen::Vector3d& p) { return "(" + text(p.x()) + ", " + text(p.y()) + ", " + text(p.z()) + ")"; }

std::string at(const std::string& key) { return key.empty() ? "" : key + ": "; }

// Wall-clock solve times differ from run to run and machine to machine; they are not results.
bool isWallClock(const std::string& key) {
  const std::string name = key.substr(key.find_last_of('.') + 1);
  return name.size() > 3 && name.compare(name.size() - 3, 3, "_ms") == 0;
}

// Which vleader wrote a file is no result either (a newer vleader must reproduce an older one's
// results); the rest of the provenance is compared (another scenario, seed or solver is another
// experiment), but only when both files have it (files written before it existed have none).
bool isWriter(const std::string& key) { return key == "provenance.vleader_version"; }
bool isProvenance(const std::string& key) { return key == "provenance" || key == "format_version"; }

// The first difference of two JSON values: numbers within the metric tolerance, the rest exact.
Difference jsonDifference(const json& e, const json& a, const std::string& key, const CompareTolerances& tol) {
  if (isWallClock(key) || isWriter(key)) return std::nullopt;
  if (e.is_number() && a.is_number()) {
    if (tol.metricsEqual(e.get<double>(), a.get<double>())) return std::nullopt;
    return at(key) + text(e.get<double>()) + " expected, " + text(a.get<double>()) + " actual";
  }
  if (e.type() != a.type() || (!e.is_object() && !e.is_array() && e != a))
    return at(key) + e.dump() + " expected, " + a.dump() + " actual";
  if (e.is_array()) {
    if (e.size() != a.size())
      return at(key) + std::to_string(e.size()) + " entries expected, " + std::to_string(a.size()) + " actual";
    for (std::size_t i = 0; i < e.size(); ++i)
      if (auto d = jsonDifference(e[i], a[i], key + "[" + std::to_string(i) + "]", tol)) return d;
  }
  if (e.is_object()) {
    for (const auto& item : e.items()) {
      const std::string k = childKey(key, item.key());
      if (!a.contains(item.key())) {
        if (isWallClock(k) || isWriter(k) || isProvenance(k)) continue;
        return k + ": missing in the actual file";
      }
      if (auto d = jsonDifference(item.value(), a[item.key()], k, tol)) return d;
    }
    for (const auto& item : a.items())
      if (!e.contains(item.key()) && !isWallClock(childKey(key, item.key())) && !isWriter(childKey(key, item.key())) &&
          !isProvenance(childKey(key, item.key())))
        return childKey(key, item.key()) + ": only in the actual file";
  }
  return std::nullopt;
}

Difference metricsDifference(const std::string& e, const std::string& a, const CompareTolerances& tol) {
  readMetricsJson(e);  // validates: a malformed file is bad input, not a difference
  readMetricsJson(a);
  return jsonDifference(parseJsonObjectFile(e), parseJsonObjectFile(a), "", tol);
}

Difference eventsDifference(const std::string& e, const std::string& a, const CompareTolerances& tol) {
  const auto ee = readEventsJson(e), ae = readEventsJson(a);
  if (ee.size() != ae.size())
    return std::to_string(ee.size()) + " events expected, " + std::to_string(ae.size()) + " actual";
  return jsonDifference(parseJsonFile(e), parseJsonFile(a), "", tol);
}

// Row by row: the same robot at the same time, the positions within the distance. The worst
// point is named, so the line says how far apart the flights are.
Difference trajectoryDifference(const std::string& e, const std::string& a, const CompareTolerances& tol) {
  const auto er = readTrajectoryCsv(e), ar = readTrajectoryCsv(a);
  if (er.size() != ar.size())
    return std::to_string(er.size()) + " rows expected, " + std::to_string(ar.size()) + " actual";
  double worst = 0.0;
  std::size_t worst_row = 0;
  for (std::size_t i = 0; i < er.size(); ++i) {
    // t is written with 4 decimals: equal times read back equal, different ones differ by 1e-4.
    if (er[i].robot != ar[i].robot || std::abs(er[i].t - ar[i].t) > 5e-5)
      return "row " + std::to_string(i + 2) + ": " + er[i].robot + " at t=" + text(er[i].t) + " expected, " +
             ar[i].robot + " at t=" + text(ar[i].t) + " actual";
    const double d = (er[i].position - ar[i].position).norm();
    if (d > worst) worst = d, worst_row = i;
  }
  if (worst <= tol.distance) return std::nullopt;
  const TrajectoryRow& r = er[worst_row];
  return "row " + std::to_string(worst_row + 2) + ": " + r.robot + " at t=" + text(r.t) + " is " + text(worst) +
         " m from its expected point " + text(r.position) + " (distance tolerance " + text(tol.distance) + " m)";
}

// One obstacle of scene.json: name and shape exact, its numbers within the distance.
Difference obstacleDifference(const Obstacle& e, const Obstacle& a, const CompareTolerances& tol) {
  if (e.name != a.name) return "name '" + e.name + "' expected, '" + a.name + "' actual";
  if (e.shape != a.shape) return std::string("type ") + toString(e.shape) + " expected, " + toString(a.shape) + " actual";
  if (e.points.size() != a.points.size())
    return std::to_string(e.points.size()) + " vertices expected, " + std::to_string(a.points.size()) + " actual";
  for (std::size_t k = 0; k < e.points.size(); ++k)
    if ((e.points[k] - a.points[k]).norm() > tol.distance)
      return "vertex " + std::to_string(k) + " " + text(a.points[k]) + ", expected " + text(e.points[k]);
  if ((e.center - a.center).norm() > tol.distance) return "center " + text(a.center) + ", expected " + text(e.center);
  if (std::abs(e.radius - a.radius) > tol.distance) return "radius " + text(a.radius) + ", expected " + text(e.radius);
  if (std::abs(e.length - a.length) > tol.distance) return "length " + text(a.length) + ", expected " + text(e.length);
  if (e.discovered_at.has_value() != a.discovered_at.has_value() ||
      (e.discovered_at && !tol.metricsEqual(*e.discovered_at, *a.discovered_at)))
    return "discovered_at differs";
  return std::nullopt;
}

Difference optionalPointDifference(const char* key, const std::optional<Eigen::Vector3d>& e,
                                   const std::optional<Eigen::Vector3d>& a, double distance) {
  if (e.has_value() != a.has_value()) return std::string(key) + ": on one side only";
  if (e && (*e - *a).norm() > distance) return std::string(key) + ": " + text(*a) + ", expected " + text(*e);
  return std::nullopt;
}

Difference sceneDifference(const std::string& e, const std::string& a, const CompareTolerances& tol) {
  const SceneFile es = readSceneJson(e), as = readSceneJson(a);
  if (es.scenario != as.scenario) return "scenario '" + es.scenario + "' expected, '" + as.scenario + "' actual";
  if (es.obstacles.size() != as.obstacles.size())
    return std::to_string(es.obstacles.size()) + " obstacles expected, " + std::to_string(as.obstacles.size()) + " actual";
  for (std::size_t i = 0; i < es.obstacles.size(); ++i)
    if (auto d = obstacleDifference(es.obstacles[i], as.obstacles[i], tol))
      return "obstacles[" + std::to_string(i) + "] (" + es.obstacles[i].name + "): " + *d;
  const std::pair<const char*, double> sizes[] = {{"robot_radius", es.robot_radius - as.robot_radius},
                                                  {"safety_distance", es.safety_distance - as.safety_distance},
                                                  {"min_separation", es.min_separation - as.min_separation},
                                                  {"goal_tolerance", es.goal_tolerance.value_or(0) - as.goal_tolerance.value_or(0)}};
  for (const auto& [key, diff] : sizes)
    if (std::abs(diff) > tol.distance) return std::string(key) + " differs by " + text(std::abs(diff)) + " m";
  if (auto d = optionalPointDifference("start", es.start, as.start, tol.distance)) return d;
  return optionalPointDifference("goal", es.goal, as.goal, tol.distance);
}

InputError missing(const fs::path& path, const std::string& what) {
  InputLocation where;
  where.file = path.string();
  return InputError(where, what);
}

}  // namespace

bool CompareTolerances::metricsEqual(double expected, double actual) const {
  if (expected == actual) return true;  // also equal infinities
  return std::abs(expected - actual) <= metric_absolute + metric_relative * std::max(std::abs(expected), std::abs(actual));
}

std::vector<FileDifference> compareResultLogs(const std::string& expected_dir, const std::string& actual_dir,
                                              const CompareTolerances& tol) {
  for (const auto& dir : {expected_dir, actual_dir})
    if (!fs::is_directory(dir)) throw missing(dir, "no such result directory");
  using Compare = Difference (*)(const std::string&, const std::string&, const CompareTolerances&);
  const struct {
    const char* name;
    bool required;
    Compare compare;
  } files[] = {{"metrics.json", true, metricsDifference},
               {"scene.json", true, sceneDifference},
               {"trajectory.csv", true, trajectoryDifference},
               {"events.json", false, eventsDifference}};
  std::vector<FileDifference> out;
  for (const auto& f : files) {
    const fs::path e = fs::path(expected_dir) / f.name, a = fs::path(actual_dir) / f.name;
    const bool he = fs::exists(e), ha = fs::exists(a);
    if (!he && !ha && !f.required) continue;
    if (!he || !ha)
      throw missing(he ? a : e, he || ha ? "missing (the other result directory has it)"
                                         : "missing: not a result directory of `vleader run` or `plan`");
    if (auto d = f.compare(e.string(), a.string(), tol)) out.push_back({f.name, *d});
  }
  return out;
}

}  // namespace vleader
