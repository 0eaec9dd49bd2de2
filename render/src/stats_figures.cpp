#include "vleader/render/stats_figures.hpp"

#include <unistd.h>

#include <cmath>
#include <filesystem>

#include "vleader/render/plot.hpp"

namespace vleader::render {
namespace {

void writeFigureAtomically(const FigureSpec& f, const std::string& path) {
  // The temporary name keeps the extension: it chooses the format.
  const std::string tmp =
      path + ".tmp." + std::to_string(::getpid()) + "." + extension(formatOfPath(path));
  writeFigure(f, tmp);
  std::filesystem::rename(tmp, path);
}

std::string boxPlot(const std::string& path, const std::string& title, const std::string& y_label,
                    const std::vector<StatsRunResult>& results, const std::vector<double>& weights,
                    double (*value)(const StatsRunResult&)) {
  BoxPlot p;
  p.title = title;
  p.x_label = "rotation maneuver penalty weight";
  p.y_label = y_label;
  p.whisker = 1.5;
  for (double w : weights) {
    BoxGroup g;
    g.label = formatWeight(w);
    // Weights compare as written (runs.csv), so a merged or resumed batch groups the same way.
    for (const auto& r : results)
      if (formatWeight(r.weight) == g.label && r.feasible && std::isfinite(value(r))) g.values.push_back(value(r));
    p.groups.push_back(std::move(g));
  }
  FigureSpec f;
  f.width = 1280;  // one panel: the box plots of thesis figures 25-27 are smaller than a flight's
  f.height = 800;
  f.panels.push_back(p);
  writeFigureAtomically(f, path);
  return path;
}

}  // namespace

std::vector<std::string> writeStatsBoxPlots(const std::string& dir, const std::vector<StatsRunResult>& results,
                                            const std::vector<double>& weights, FigureFormat format) {
  const std::string ext = std::string(".") + extension(format);
  return {boxPlot(dir + "/box_min_obstacle_distance" + ext, "Minimal distance to obstacles", "distance [m]",
                  results, weights, [](const StatsRunResult& r) { return r.min_obstacle_distance; }),
          boxPlot(dir + "/box_time_of_flight" + ext, "Time of flight", "time of flight [s]", results, weights,
                  [](const StatsRunResult& r) { return r.time_of_flight; }),
          boxPlot(dir + "/box_curvature" + ext, "Trajectory curvature", "curvature [rad]", results, weights,
                  [](const StatsRunResult& r) { return r.curvature; })};
}

void writeStatsExamples(const std::string& path, double weight, const std::vector<StatsExample>& examples) {
  FigureSpec f;
  f.width = 1600;
  f.height = 1200;  // two rows of two top views
  f.columns = 2;
  f.title = "Generated scenarios (rotation weight " + formatWeight(weight) + ")";
  for (const StatsExample& e : examples) {
    MapView v;
    v.title = "run " + std::to_string(e.run) + ": " + std::to_string(e.rotation_maneuvers) +
              (e.rotation_maneuvers == 1 ? " maneuver" : " maneuvers");
    v.obstacles = e.obstacles;
    v.paths.push_back({"initial", e.initial_path, colors::kInitial, 2.0, LineStyle::Solid});
    if (!e.optimised_path.empty())
      v.paths.push_back({"optimised", e.optimised_path, colors::kOptimised, 2.0, LineStyle::Solid});
    v.points.push_back({"start", e.start, MarkerShape::FilledCircle, colors::kBlack});
    v.points.push_back({"goal", e.goal, MarkerShape::Star, colors::kBlack});
    f.panels.push_back(v);
  }
  writeFigureAtomically(f, path);
}

}  // namespace vleader::render
