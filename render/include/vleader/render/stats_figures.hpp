#pragma once
// The figures of a statistics batch (thesis 6.6): the box plots of figures 25-27 against the
// rotation maneuver penalty weight, and the examples figure (thesis figure 24). Each is written
// atomically (a temporary file beside it, then renamed).

#include <Eigen/Core>
#include <string>
#include <vector>

#include "vleader/render/figure_format.hpp"
#include "vleader/results/stats_runs_file.hpp"
#include "vleader/scene/obstacle.hpp"

namespace vleader::render {

/// box_min_obstacle_distance, box_time_of_flight and box_curvature in `dir`, with the extension of
/// `format`: one box per weight over the feasible runs (whiskers at 1.5 IQR, outliers drawn).
/// Returns the paths.
std::vector<std::string> writeStatsBoxPlots(const std::string& dir, const std::vector<StatsRunResult>& results,
                                            const std::vector<double>& weights,
                                            FigureFormat format = FigureFormat::Png);

/// One generated scenario of the batch: its obstacles, the leader's initial and optimised paths.
struct StatsExample {
  int run = 0;
  int rotation_maneuvers = 0;
  std::vector<Obstacle> obstacles;
  std::vector<Eigen::Vector3d> initial_path;
  std::vector<Eigen::Vector3d> optimised_path;  ///< empty: the run found no feasible plan
  Eigen::Vector3d start = Eigen::Vector3d::Zero();
  Eigen::Vector3d goal = Eigen::Vector3d::Zero();
};

/// The examples figure: a top view per example, two columns, solved at `weight`; PNG, or SVG or
/// PDF when `path` ends in .svg or .pdf.
void writeStatsExamples(const std::string& path, double weight, const std::vector<StatsExample>& examples);

}  // namespace vleader::render
