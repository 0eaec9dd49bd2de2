#include "vleader/results/metrics_file.hpp"

#include <algorithm>
#include <cmath>

#include "json_reader.hpp"
#include "provenance_json.hpp"
#include "vleader/results/robot_name.hpp"

namespace vleader {

using namespace results_detail;

namespace {

// The scalar keys of each struct, once: the writer, the reader and operator== walk these lists,
// so a key added to one cannot be forgotten by the others.
template <class T>
struct Fields {
  std::vector<std::pair<const char*, double T::*>> numbers;
  std::vector<std::pair<const char*, int T::*>> integers;
  std::vector<std::pair<const char*, bool T::*>> flags;
  std::vector<std::pair<const char*, std::string T::*>> strings;
};

const Fields<FlightMetrics>& flightFields() {
  using M = FlightMetrics;
  static const Fields<M> f{
      {{"time_of_flight", &M::time_of_flight},
       {"min_obstacle_distance", &M::min_obstacle_distance},
       {"min_leader_obstacle_distance", &M::min_leader_obstacle_distance},
       {"min_inter_robot_distance", &M::min_inter_robot_distance},
       {"curvature", &M::curvature},
       {"max_formation_deviation", &M::max_formation_deviation},
       {"deviation_bound", &M::deviation_bound},
       {"formation_break_distance", &M::formation_break_distance},
       {"formation_break_time", &M::formation_break_time},
       {"final_leader_goal_distance", &M::final_leader_goal_distance},
       {"final_formation_goal_distance", &M::final_formation_goal_distance},
       {"safety_distance", &M::safety_distance},
       {"min_separation", &M::min_separation}},
      {{"rotation_maneuvers", &M::rotation_maneuvers},
       {"leader_solves", &M::leader_solves},
       {"steps", &M::steps},
       {"leader_fallbacks", &M::leader_fallbacks},
       {"follower_fallbacks", &M::follower_fallbacks},
       {"follower_solver_failures", &M::follower_solver_failures}},
      {{"reached_goal", &M::reached_goal}},
      {{"status", &M::status}}};
  return f;
}

const Fields<PlanOutcome>& outcomeFields() {
  using O = PlanOutcome;
  static const Fields<O> f{{{"time_of_flight", &O::time_of_flight}, {"curvature", &O::curvature}},
                           {{"rotation_maneuvers", &O::rotation_maneuvers}, {"elements", &O::elements}},
                           {{"reached_goal", &O::reached_goal}, {"feasible", &O::feasible}},
                           {}};
  return f;
}

const Fields<PlanObjective>& objectiveFields() {
  using O = PlanObjective;
  static const Fields<O> f{{{"total", &O::total},
                            {"obstacle", &O::obstacle},
                            {"curvature", &O::curvature},
                            {"length", &O::length},
                            {"time", &O::time},
                            {"goal", &O::goal},
                            {"rotation", &O::rotation}},
                           {},
                           {},
                           {}};
  return f;
}

const Fields<PlanMetrics>& planFields() {
  using P = PlanMetrics;
  static const Fields<P> f{{},
                           {{"iterations", &P::iterations}},
                           {},
                           {{"status", &P::status}, {"solver_status", &P::solver_status}, {"message", &P::message}}};
  return f;
}

template <class T>
void putFields(json& j, const T& v, const Fields<T>& f) {
  for (const auto& [name, m] : f.numbers) j[name] = v.*m;
  for (const auto& [name, m] : f.integers) j[name] = v.*m;
  for (const auto& [name, m] : f.flags) j[name] = v.*m;
  for (const auto& [name, m] : f.strings) j[name] = v.*m;
}

template <class T>
void getFields(const JsonReader& in, const json& j, const std::string& key, T& v, const Fields<T>& f) {
  for (const auto& [name, m] : f.numbers) v.*m = in.number(j, name, key);
  for (const auto& [name, m] : f.integers) v.*m = static_cast<int>(in.integer(j, name, key));
  for (const auto& [name, m] : f.flags) v.*m = in.boolean(j, name, key);
  for (const auto& [name, m] : f.strings) v.*m = in.string(j, name, key);
}

template <class T>
bool sameFields(const T& a, const T& b, const Fields<T>& f) {
  for (const auto& [name, m] : f.numbers)
    if (a.*m != b.*m) return false;
  for (const auto& [name, m] : f.integers)
    if (a.*m != b.*m) return false;
  for (const auto& [name, m] : f.flags)
    if (a.*m != b.*m) return false;
  for (const auto& [name, m] : f.strings)
    if (a.*m != b.*m) return false;
  return true;
}

json timesJson(const SolveTimes& t) { return {{"median", t.median}, {"p95", t.p95}, {"max", t.max}}; }

SolveTimes readTimes(const JsonReader& in, const json& j, const std::string& key) {
  const json& o = in.member(j, key, "");
  return {in.number(o, "median", key), in.number(o, "p95", key), in.number(o, "max", key)};
}

json outcomeJson(const PlanOutcome& o) {
  json j;
  putFields(j, o, outcomeFields());
  j["min_obstacle_distance"] = o.min_obstacle_distance ? json(*o.min_obstacle_distance) : json(nullptr);
  json terms;
  putFields(terms, o.objective, objectiveFields());
  j["objective"] = terms;
  return j;
}

PlanOutcome readOutcome(const JsonReader& in, const json& j, const std::string& key) {
  PlanOutcome o;
  getFields(in, j, key, o, outcomeFields());
  if (const json* d = in.optional(j, "min_obstacle_distance"))
    o.min_obstacle_distance = in.number(*d, childKey(key, "min_obstacle_distance"));
  getFields(in, in.member(j, "objective", key), childKey(key, "objective"), o.objective, objectiveFields());
  return o;
}

FlightMetrics readFlight(const JsonReader& in, const json& j) {
  FlightMetrics m;
  getFields(in, j, "", m, flightFields());
  if (const json* s = in.optional(j, "status_message")) m.status_message = in.string(*s, "status_message");
  if (const json* c = in.optional(j, "initial_path_clearance"))
    m.initial_path_clearance = in.number(*c, "initial_path_clearance");
  // Written since the flight volume; a result directory from before has none (read as 0).
  for (auto [key, field] : {std::pair{"min_altitude", &FlightMetrics::min_altitude},
                            std::pair{"max_altitude", &FlightMetrics::max_altitude}})
    if (const json* a = in.optional(j, key)) m.*field = in.number(*a, key);
  const json& dev = in.member(j, "max_deviation", "");
  if (!dev.is_object()) in.fail("expected an object", "max_deviation");
  for (int i = 1; i <= static_cast<int>(dev.size()); ++i)
    m.max_deviation.push_back(in.number(dev, robotName(i), "max_deviation"));
  m.leader_solve_ms = readTimes(in, j, "leader_solve_ms");
  m.follower_solve_ms = readTimes(in, j, "follower_solve_ms");
  return m;
}

PlanMetrics readPlan(const JsonReader& in, const json& j) {
  PlanMetrics m;
  m.plan = readOutcome(in, j, "");
  m.initial = readOutcome(in, in.member(j, "initial", ""), "initial");
  getFields(in, j, "", m, planFields());
  if (const json* c = in.optional(j, "initial_path_clearance"))
    m.initial_path_clearance = in.number(*c, "initial_path_clearance");
  m.leader_solve_ms = readTimes(in, j, "leader_solve_ms");
  return m;
}

}  // namespace

SolveTimes SolveTimes::of(std::vector<double> ms) {
  if (ms.empty()) return {};
  std::sort(ms.begin(), ms.end());
  auto q = [&](double f) {
    return ms[std::min(ms.size() - 1, static_cast<size_t>(std::floor(f * (ms.size() - 1) + 0.5)))];
  };
  return {q(0.5), q(0.95), ms.back()};
}

double MetricsFile::timeOfFlight() const { return flight ? flight->time_of_flight : plan->plan.time_of_flight; }

std::optional<double> MetricsFile::minObstacleDistance() const {
  return flight ? std::optional<double>(flight->min_obstacle_distance) : plan->plan.min_obstacle_distance;
}

bool operator==(const SolveTimes& a, const SolveTimes& b) {
  return a.median == b.median && a.p95 == b.p95 && a.max == b.max;
}

bool operator==(const FlightMetrics& a, const FlightMetrics& b) {
  return sameFields(a, b, flightFields()) && a.status_message == b.status_message &&
         a.max_deviation == b.max_deviation && a.leader_solve_ms == b.leader_solve_ms &&
         a.follower_solve_ms == b.follower_solve_ms && a.initial_path_clearance == b.initial_path_clearance &&
         a.min_altitude == b.min_altitude && a.max_altitude == b.max_altitude;
}

bool operator==(const PlanOutcome& a, const PlanOutcome& b) {
  return sameFields(a, b, outcomeFields()) && a.min_obstacle_distance == b.min_obstacle_distance &&
         sameFields(a.objective, b.objective, objectiveFields());
}

bool operator==(const PlanMetrics& a, const PlanMetrics& b) {
  return a.plan == b.plan && a.initial == b.initial && sameFields(a, b, planFields()) &&
         a.leader_solve_ms == b.leader_solve_ms && a.initial_path_clearance == b.initial_path_clearance;
}

void writeMetricsJson(const std::string& path, const FlightMetrics& m, const Provenance& p) {
  json j;
  putFields(j, m, flightFields());
  json per_follower = json::object();
  for (size_t i = 0; i < m.max_deviation.size(); ++i)
    per_follower[robotName(static_cast<int>(i) + 1)] = m.max_deviation[i];
  j["max_deviation"] = per_follower;
  j["leader_solve_ms"] = timesJson(m.leader_solve_ms);
  j["follower_solve_ms"] = timesJson(m.follower_solve_ms);
  if (!m.status_message.empty()) j["status_message"] = m.status_message;
  if (m.initial_path_clearance) j["initial_path_clearance"] = *m.initial_path_clearance;
  j["min_altitude"] = m.min_altitude;
  j["max_altitude"] = m.max_altitude;
  addProvenance(j, p);
  writeJsonFile(path, j);
}

void writeMetricsJson(const std::string& path, const PlanMetrics& m, const Provenance& p) {
  json j = outcomeJson(m.plan);
  putFields(j, m, planFields());
  j["leader_solve_ms"] = timesJson(m.leader_solve_ms);
  // A plan has no followers and one step; the keys stay so both layouts share them.
  j["follower_solve_ms"] = nullptr;
  j["min_inter_robot_distance"] = nullptr;
  j["steps"] = 1;
  j["initial"] = outcomeJson(m.initial);
  if (m.initial_path_clearance) j["initial_path_clearance"] = *m.initial_path_clearance;
  addProvenance(j, p);
  writeJsonFile(path, j);
}

MetricsFile readMetricsJson(const std::string& path) {
  const json j = parseJsonObjectFile(path);
  checkFormatVersion(j, path);
  const JsonReader in{path};
  MetricsFile f;
  if (j.contains("solver_status"))
    f.plan = readPlan(in, j);
  else
    f.flight = readFlight(in, j);
  return f;
}

}  // namespace vleader
