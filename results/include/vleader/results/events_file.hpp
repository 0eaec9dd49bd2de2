#pragma once
// events.json (docs/outputs.md): `{"events": [...]}` in time order, what happened in a flight
// besides the steps: maneuvers, discoveries, re-plans, fallbacks, deviations.

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "vleader/results/provenance.hpp"

namespace vleader {

/// The kinds of events; the file spells them as toString() gives.
enum class EventType {
  RotationManeuver,  ///< "rotation_maneuver": the virtual leader migrated (thesis 5.2.2)
  Discovery,         ///< "discovery": an obstacle became known
  Replan,            ///< "replan": the leader re-planned after a discovery, a migration or a failure
  Fallback,          ///< "fallback": the leader hovered, or a follower flew its shifted plan
  SolverFailure,     ///< "solver_failure": a follower flew its safest plan
  Deviation,         ///< "deviation": one excursion of a follower beyond the deviation bound
  FormationBroken,   ///< "formation_broken": a follower too far for too long; the flight ended
};

const char* toString(EventType type);
/// The type spelled `name` in a file, none when no type is.
std::optional<EventType> eventTypeFromName(const std::string& name);

/// One event; the payload fields that do not belong to its type stay default and are not written.
struct Event {
  EventType type = EventType::Replan;
  double t = 0.0;        ///< [s]
  std::string robot;     ///< "f1".."fN" when it concerns a follower, else empty
  std::string message;   ///< empty: nothing to say (not written)
  // RotationManeuver
  double alpha = 0.0;  ///< [rad]
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  double radius = 0.0;
  Eigen::Vector3d leader_before = Eigen::Vector3d::Zero(), leader_after = Eigen::Vector3d::Zero();
  double hover_time = 0.0;  ///< [s]
  // Discovery
  std::string obstacle;
  // Deviation (t: its start, distance: its largest deviation, duration: until back within the
  // bound) and FormationBroken (bound: the break distance)
  double distance = 0.0, bound = 0.0, duration = 0.0;
};

bool operator==(const Event& a, const Event& b);

void writeEventsJson(const std::string& path, const std::vector<Event>& events, const Provenance& p);

/// Accepts the object form and a bare array. Throws InputError naming the file and the key path
/// ("events[2].center") of a missing or bad field, or an unknown type.
std::vector<Event> readEventsJson(const std::string& path);

}  // namespace vleader
