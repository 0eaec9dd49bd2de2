#pragma once
// A result directory written by `vleader run` / `vleader plan` (docs/outputs.md), as the figures
// need it: trajectory.csv and scene.json are required; events.json, objectives.csv and
// metrics.json are optional (the figures that need them are skipped). The files are read by
// vleader/results; every error is its InputError naming the file (and the line, key).

#include <optional>
#include <string>
#include <vector>

#include "vleader/results/events_file.hpp"
#include "vleader/results/metrics_file.hpp"
#include "vleader/results/objectives_file.hpp"
#include "vleader/results/scene_file.hpp"
#include "vleader/results/trajectory_file.hpp"

namespace vleader::render {

/// All rows of one robot ("leader", "f1".."fN" or "initial"), in file order.
struct RobotTrack {
  std::string robot;
  std::vector<TrajectoryRow> samples;
};

/// All objectives.csv rows of one robot, in file order.
struct ObjectiveTrack {
  std::string robot;
  std::vector<ObjectiveRow> samples;
};

struct ResultData {
  std::string directory;
  /// leader first, then followers in numeric order (f1, f2, ..., f10), then the others
  /// (e.g. "initial") by name.
  std::vector<RobotTrack> tracks;
  SceneFile scene;
  std::optional<std::vector<Event>> events;               ///< absent file: empty optional
  std::optional<std::vector<ObjectiveTrack>> objectives;  ///< same order as tracks
  std::optional<MetricsFile> metrics;                     ///< absent file: empty optional

  const RobotTrack* track(const std::string& robot) const;
  /// Tracks whose name is f<number>, in numeric order.
  std::vector<const RobotTrack*> followers() const;
};

/// Reads DIR/trajectory.csv, DIR/scene.json and the optional files. Throws InputError.
ResultData readResultDirectory(const std::string& directory);

}  // namespace vleader::render
