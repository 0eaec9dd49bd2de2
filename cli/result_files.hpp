#pragma once
// Writers of the stable output files of docs/outputs.md (trajectory.csv, scene.json, metrics.json,
// events.json, objectives.csv, mrs/<robot>.txt). Every file is written atomically.

#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "vleader/planner/initial_trajectory.hpp"
#include "vleader/scenarios/scenario.hpp"

namespace vleader::cli {

struct TrajectoryRow {
  double t;
  std::string robot;
  Pose pose;
  double vt, vn, omega;
};

/// The files one run or plan writes into its output directory. A directory never mixes two
/// results: once the logs are written, removeStale() deletes the files of an earlier result that
/// this one did not overwrite — only the names vleader writes (trajectory.csv, scene.json,
/// metrics.json, events.json, objectives.csv, mrs/*.txt, figures/*.png), never other files. The
/// figures are drawn after it from the logs alone, so no earlier log or figure can leak into them.
class ResultDirectory {
 public:
  explicit ResultDirectory(std::string dir) : dir_(std::move(dir)) {}
  /// DIR/relative, recorded as written.
  std::string file(const std::string& relative);
  void removeStale() const;

 private:
  std::string dir_;
  std::set<std::string> written_;  ///< relative to dir_
};

void writeTrajectoryCsv(const std::string& path, const std::vector<TrajectoryRow>& rows);

/// scene.json: obstacles as flown (with discovery times), robot radius, distances, start, goal.
void writeSceneJson(const std::string& path, const Scenario& s, const std::vector<double>& discovered_at);

void writeJson(const std::string& path, const nlohmann::json& j);

/// {median, p95, max} of a list of times (zeros when empty).
nlohmann::json timeStats(std::vector<double> ms);

/// mrs/<robot>.txt: "x,y,z,heading" every 0.2 s (the MRS UAV system's trajectory loader format),
/// resampled linearly from the rows of one robot.
void writeMrsTrajectory(const std::string& path, const std::vector<TrajectoryRow>& rows,
                        const std::string& robot, double step = 0.2);

}  // namespace vleader::cli
