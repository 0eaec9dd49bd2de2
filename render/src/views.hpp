#pragma once
// Map views of a scene: an orthographic top view (2D, equal scale) and a perspective 3D view in
// the style of the thesis' figures (translucent shaded obstacles with dark edges, back panes with
// a metric grid, ticks in metres).

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "hull.hpp"
#include "vleader/common/figure_defaults.hpp"
#include "layout.hpp"

namespace vleader::render::detail {

struct SceneObstacle {
  Obstacle source;  ///< spheres and cylinders are drawn as circles in the top view
  DrawHull hull;
  Color fill = colors::kObstacle;
  Color edge = colors::kObstacleEdge;
  LineStyle edge_style = LineStyle::Solid;
  std::string label;  ///< shown next to its top, e.g. "t = 12.0 s"
  /// Top view with a band: this obstacle's own band instead (the heights flown near it).
  std::optional<std::pair<double, double>> band;
};

struct ScenePath {
  std::vector<Eigen::Vector3d> points;
  Color color;
  double width = 2;  ///< reference-scale px
  LineStyle style = LineStyle::Solid;
};

/// A quadrotor seen from above: four arms, rotor rings and a heading tick, in the robot's plane.
struct SceneGlyph {
  Eigen::Vector3d position;
  double yaw = 0;
  double size = 0.2;  ///< arm length [m]
  Color color;
};

struct SceneMarker {
  Eigen::Vector3d position;
  MarkerShape shape = MarkerShape::FilledCircle;
  Color color;
  double size = 9;  ///< reference-scale px
};

struct SceneCircle {
  Eigen::Vector3d center;
  double radius = 1;
  Color color;
  double width = 1.5;
  LineStyle style = LineStyle::Dashed;
};

struct SceneSegment {
  Eigen::Vector3d a, b;
  Color color;
  double width = 1;
  LineStyle style = LineStyle::Solid;
};

struct SceneLabel {
  Eigen::Vector3d position;
  std::string text;
  Color color = colors::kBlack;
  std::optional<Eigen::Vector3d> top_view_position;  ///< where the top view puts it, if elsewhere
  bool below = false;                                ///< text under the point instead of above
};

struct SceneContent {
  std::vector<SceneObstacle> obstacles;
  std::vector<ScenePath> paths;
  std::vector<SceneGlyph> glyphs;
  std::vector<SceneMarker> markers;
  std::vector<SceneCircle> circles;
  std::vector<SceneSegment> segments;
  std::vector<SceneLabel> labels;
  std::vector<LegendItem> legend;
};

struct ViewOptions {
  std::string title;
  bool legend = true;
  double azimuth_deg = kFigureAzimuthDeg;
  double elevation_deg = kFigureElevationDeg;
  /// Top view: each obstacle drawn as its part with band.first <= z <= band.second (a section at
  /// flight height: a lintel above a door or a floor below leaves the door open); one with no part
  /// there is drawn faint and does not widen the axis range. Unset: whole obstacles.
  std::optional<std::pair<double, double>> band;
  /// 3D view: obstacles cut at this height (what is above a flight cut away). Unset: whole.
  std::optional<double> cut_above;
  /// The horizontal range shown (corners x0,y0 and x1,y1), obstacles cut to it in the 3D view.
  /// Unset: everything drawn.
  std::optional<std::pair<Eigen::Vector2d, Eigen::Vector2d>> frame;
  double grid_step = 0;  ///< top view: a light grid every this many metres under the ticks (0: none)
};

void drawTopView(Canvas& c, const Style& st, const SceneContent& scene, const Rect& area,
                 const ViewOptions& opt);
void drawPerspectiveView(Canvas& c, const Style& st, const SceneContent& scene, const Rect& area,
                         const ViewOptions& opt);

SceneObstacle sceneObstacle(const Obstacle& o);

/// The share of the paths' points (every path, evenly weighted per point) that the 3D view with
/// `opt` would show behind two or more obstacles: two translucent layers and their edges make a
/// path hard to follow.
double hiddenPathShare(const SceneContent& scene, const ViewOptions& opt);

}  // namespace vleader::render::detail
