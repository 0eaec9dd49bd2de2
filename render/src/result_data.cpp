#include "vleader/render/result_data.hpp"

#include <algorithm>
#include <filesystem>

#include "vleader/common/input_error.hpp"
#include "vleader/results/robot_name.hpp"

namespace vleader::render {
namespace {

namespace fs = std::filesystem;

// One track per robot, rows in file order, tracks in robotOrderLess order.
template <class Track, class Row>
std::vector<Track> byRobot(std::vector<Row> rows) {
  std::vector<Track> tracks;
  for (auto& r : rows) {
    auto it = std::find_if(tracks.begin(), tracks.end(), [&](const Track& t) { return t.robot == r.robot; });
    if (it == tracks.end()) {
      tracks.push_back({r.robot, {}});
      it = tracks.end() - 1;
    }
    it->samples.push_back(std::move(r));
  }
  std::stable_sort(tracks.begin(), tracks.end(),
                   [](const Track& a, const Track& b) { return robotOrderLess(a.robot, b.robot); });
  return tracks;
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
    if (isFollowerName(t.robot)) out.push_back(&t);
  return out;
}

ResultData readResultDirectory(const std::string& directory) {
  const fs::path dir(directory);
  if (!fs::is_directory(dir)) throw InputError({directory, "", 0, 0}, "result directory not found");
  ResultData d;
  d.directory = directory;
  d.tracks = byRobot<RobotTrack>(readTrajectoryCsv((dir / "trajectory.csv").string()));
  d.scene = readSceneJson((dir / "scene.json").string());
  if (fs::exists(dir / "events.json")) d.events = readEventsJson((dir / "events.json").string());
  if (fs::exists(dir / "objectives.csv"))
    d.objectives = byRobot<ObjectiveTrack>(readObjectivesCsv((dir / "objectives.csv").string()));
  if (fs::exists(dir / "metrics.json")) d.metrics = readMetricsJson((dir / "metrics.json").string());
  return d;
}

}  // namespace vleader::render
