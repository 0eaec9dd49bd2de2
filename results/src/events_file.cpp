#include "vleader/results/events_file.hpp"

#include "json_reader.hpp"
#include "provenance_json.hpp"

namespace vleader {

using namespace results_detail;

namespace {

constexpr EventType kAllTypes[] = {EventType::RotationManeuver, EventType::Discovery, EventType::Replan,
                                   EventType::Fallback,         EventType::SolverFailure, EventType::Deviation,
                                   EventType::FormationBroken};

bool hasExcursion(EventType t) { return t == EventType::Deviation || t == EventType::FormationBroken; }

json eventJson(const Event& e) {
  json j{{"type", toString(e.type)}, {"t", e.t}};
  if (e.type == EventType::RotationManeuver) {
    j["alpha"] = e.alpha;
    j["center"] = toJson(e.center);
    j["radius"] = e.radius;
    j["leader_before"] = toJson(e.leader_before);
    j["leader_after"] = toJson(e.leader_after);
    j["hover_time"] = e.hover_time;
  }
  if (e.type == EventType::Discovery) j["obstacle"] = e.obstacle;
  if (hasExcursion(e.type)) {
    j["distance"] = e.distance;
    j["bound"] = e.bound;
    j["duration"] = e.duration;
  }
  if (!e.robot.empty()) j["robot"] = e.robot;
  if (!e.message.empty()) j["message"] = e.message;
  return j;
}

Event readEvent(const JsonReader& in, const json& e, const std::string& key) {
  if (!e.is_object()) in.fail("expected an object", key);
  Event ev;
  const std::string name = in.string(e, "type", key);
  const auto type = eventTypeFromName(name);
  if (!type) in.fail("unknown event type '" + name + "'", key + ".type");
  ev.type = *type;
  ev.t = in.number(e, "t", key);
  if (const json* r = in.optional(e, "robot")) ev.robot = in.string(*r, key + ".robot");
  if (const json* m = in.optional(e, "message")) ev.message = in.string(*m, key + ".message");
  if (ev.type == EventType::RotationManeuver) {
    ev.alpha = in.number(e, "alpha", key);
    ev.center = in.vec3(e, "center", key);
    ev.radius = in.number(e, "radius", key);
    ev.leader_before = in.vec3(e, "leader_before", key);
    ev.leader_after = in.vec3(e, "leader_after", key);
    // Files written before the hover was logged have none.
    if (const json* h = in.optional(e, "hover_time")) ev.hover_time = in.number(*h, key + ".hover_time");
  }
  if (ev.type == EventType::Discovery)
    if (const json* o = in.optional(e, "obstacle")) ev.obstacle = in.string(*o, key + ".obstacle");
  if (hasExcursion(ev.type)) {
    ev.distance = in.number(e, "distance", key);
    ev.bound = in.number(e, "bound", key);
    ev.duration = in.number(e, "duration", key);
  }
  return ev;
}

}  // namespace

const char* toString(EventType type) {
  switch (type) {
    case EventType::RotationManeuver: return "rotation_maneuver";
    case EventType::Discovery: return "discovery";
    case EventType::Replan: return "replan";
    case EventType::Fallback: return "fallback";
    case EventType::SolverFailure: return "solver_failure";
    case EventType::Deviation: return "deviation";
    case EventType::FormationBroken: return "formation_broken";
  }
  return "?";
}

std::optional<EventType> eventTypeFromName(const std::string& name) {
  for (EventType t : kAllTypes)
    if (name == toString(t)) return t;
  return std::nullopt;
}

bool operator==(const Event& a, const Event& b) {
  return a.type == b.type && a.t == b.t && a.robot == b.robot && a.message == b.message && a.alpha == b.alpha &&
         a.center == b.center && a.radius == b.radius && a.leader_before == b.leader_before &&
         a.leader_after == b.leader_after && a.hover_time == b.hover_time && a.obstacle == b.obstacle &&
         a.distance == b.distance && a.bound == b.bound && a.duration == b.duration;
}

void writeEventsJson(const std::string& path, const std::vector<Event>& events, const Provenance& p) {
  json ev = json::array();
  for (const auto& e : events) ev.push_back(eventJson(e));
  json j{{"events", ev}};
  addProvenance(j, p);
  writeJsonFile(path, j);
}

std::vector<Event> readEventsJson(const std::string& path) {
  const json j = parseJsonFile(path);
  const JsonReader in{path};
  const json* arr = &j;
  if (j.is_object()) {
    checkFormatVersion(j, path);
    arr = &in.member(j, "events", "");
  }
  if (!arr->is_array()) in.fail("expected an array", "events");
  std::vector<Event> out;
  for (std::size_t i = 0; i < arr->size(); ++i)
    out.push_back(readEvent(in, (*arr)[i], "events[" + std::to_string(i) + "]"));
  return out;
}

}  // namespace vleader
