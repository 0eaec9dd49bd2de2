#pragma once
// 2D plot primitives in the thesis' style (figures 12, 15, 16, 19, 21, 24-27), shared by the
// flight figures and the statistics figures: line plots, box plots, top-view map panels,
// nice-number ticks, labelled axes with units, legends and titles, laid out in a grid.

#include <Eigen/Core>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "vleader/common/figure_defaults.hpp"
#include "vleader/render/image.hpp"
#include "vleader/scene/obstacle.hpp"

namespace vleader::render {

/// The thesis palette (docs/outputs.md).
namespace colors {
inline constexpr Color kObstacle{0.85f, 0.12f, 0.10f, 0.30f};  ///< translucent red
inline constexpr Color kObstacleEdge{0.35f, 0.03f, 0.03f, 1.f};
inline constexpr Color kLeader{0.12f, 0.34f, 0.80f, 1.f};     ///< blue
inline constexpr Color kFollower{0.96f, 0.52f, 0.05f, 1.f};   ///< orange
inline constexpr Color kInitial{0.12f, 0.34f, 0.80f, 1.f};    ///< blue
inline constexpr Color kOptimised{0.10f, 0.62f, 0.22f, 1.f};  ///< green
inline constexpr Color kMedian{0.85f, 0.10f, 0.10f, 1.f};     ///< box plot median, outliers
inline constexpr Color kBox{0.12f, 0.34f, 0.80f, 1.f};        ///< box plot box
inline constexpr Color kBlack{0.f, 0.f, 0.f, 1.f};
inline constexpr Color kGrey{0.45f, 0.45f, 0.45f, 1.f};
/// i-th of ten distinct line colours (tab10-like), for several series in one plot.
Color series(int i);
}  // namespace colors

enum class LineStyle { Solid, Dashed, Dotted };
enum class MarkerShape { None, Circle, FilledCircle, Square, Cross, Plus, Triangle, Star };

/// Nice-number ticks (Heckbert): about `target` ticks covering [lo, hi], each a multiple of a
/// step 1, 2 or 5 times a power of ten; the first tick <= lo and the last >= hi.
std::vector<double> niceTicks(double lo, double hi, int target = 6);
/// Step of niceTicks for the same arguments.
double niceStep(double lo, double hi, int target = 6);
/// The tick's label with just enough decimals for `step` ("0.5", "10", "-2.25"); never "-0".
std::string formatTick(double value, double step);

struct Series {
  std::string label;  ///< empty: not in the legend
  std::vector<double> x, y;
  Color color = colors::kLeader;
  double width_px = 2.0;  ///< at the reference size 800x500; scaled with the figure
  LineStyle style = LineStyle::Solid;
  MarkerShape marker = MarkerShape::None;  ///< drawn at every point when not None
};

/// A vertical line across a plot (e.g. a rotation maneuver), with an optional label at its top.
struct VerticalLine {
  double x = 0.0;
  std::string label;
  Color color = colors::kGrey;
  LineStyle style = LineStyle::Dashed;
};

struct LinePlot {
  std::string title;
  std::string x_label;  ///< with unit, e.g. "t [s]"
  std::string y_label;
  std::vector<Series> series;
  std::vector<VerticalLine> vertical_lines;
  std::optional<std::pair<double, double>> x_range;  ///< default: the data's range
  std::optional<std::pair<double, double>> y_range;  ///< default: nice range around the data
  bool legend = true;
};

/// One box of a box plot: median line red, box blue from the 25th to the 75th percentile,
/// whiskers to the most extreme values within `whisker` IQR, outliers as red crosses (thesis 6.6).
struct BoxGroup {
  std::string label;  ///< category under the box, e.g. the weight "75"
  std::vector<double> values;
};

struct BoxPlot {
  std::string title;
  std::string x_label;
  std::string y_label;
  std::vector<BoxGroup> groups;
  double whisker = 1.5;
  std::optional<std::pair<double, double>> y_range;
};

/// Box statistics as drawn (linear interpolation between order statistics).
struct BoxStats {
  double q1 = 0, median = 0, q3 = 0, whisker_low = 0, whisker_high = 0;
  std::vector<double> outliers;
};
BoxStats boxStats(std::vector<double> values, double whisker = 1.5);

struct MapPath {
  std::string label;
  std::vector<Eigen::Vector3d> points;
  Color color = colors::kLeader;
  double width_px = 2.0;
  LineStyle style = LineStyle::Solid;
};

struct MapPoint {
  std::string label;  ///< shown in the legend when not empty
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  MarkerShape shape = MarkerShape::FilledCircle;
  Color color = colors::kBlack;
};

/// A top view (x right, y up, equal scale, axes in metres) of obstacles and paths; e.g. one
/// panel of the statistics' examples figure (thesis figure 24).
struct MapView {
  std::string title;
  std::vector<Obstacle> obstacles;
  std::vector<MapPath> paths;
  std::vector<MapPoint> points;
  bool legend = true;
  Color obstacle_fill = colors::kObstacle;
  Color obstacle_edge = colors::kObstacleEdge;
  bool perspective = false;  ///< false: top view; true: 3D perspective
  double azimuth_deg = kFigureAzimuthDeg;
  double elevation_deg = kFigureElevationDeg;
};

using Panel = std::variant<LinePlot, BoxPlot, MapView>;

/// A figure: a title and panels laid out row by row in `columns` columns.
struct FigureSpec {
  int width = kFigureWidth;
  int height = kFigureHeight;
  std::string title;
  int columns = 1;
  std::vector<Panel> panels;
};

/// Renders offscreen (OSMesa). Throws std::runtime_error when rendering is impossible
/// (no context, missing font).
Image renderFigure(const FigureSpec& figure);
/// Draws the figure into `path` (atomically): PNG (renderFigure + writePng), or SVG or PDF when
/// the path ends in .svg or .pdf (vector output of the same drawing, docs/outputs.md).
void writeFigure(const FigureSpec& figure, const std::string& path);

}  // namespace vleader::render
