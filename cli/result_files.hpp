#pragma once
// Writers of the stable output files of docs/outputs.md (trajectory.csv, scene.json, metrics.json,
// events.json, objectives.csv, mrs/<robot>.txt). Every file is written atomically.

#include <nlohmann/json.hpp>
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
