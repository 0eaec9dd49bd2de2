#pragma once
// The figures of a flight or plan result (docs/outputs.md, thesis figures 12-23) and the import
// preview. `vleader render`, `run` and `plan` call renderResultFigures.

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "vleader/common/figure_defaults.hpp"
#include "vleader/render/result_data.hpp"
#include "vleader/render/figure_format.hpp"
#include "vleader/scene/obstacle.hpp"

namespace vleader::render {

struct FigureOptions {
  int width = kFigureWidth;
  int height = kFigureHeight;
  double azimuth_deg = kFigureAzimuthDeg;      ///< camera direction about +Z, from +X (matplotlib's azim)
  double elevation_deg = kFigureElevationDeg;  ///< above the horizon
  int snapshots = 5;            ///< robot glyphs at this many evenly spaced times (plus maneuvers)
  FigureFormat format = FigureFormat::Png;  ///< every figure's file format (and extension)
  // Which figures to draw (each still needs its data).
  bool flight_3d = true;
  bool flight_top = true;
  bool plan = true;
  bool objectives = true;
  bool leader_state = true;
};

/// Writes into `out_dir` (created when missing) every figure the data allows:
/// flight_3d, flight_top (always), plan (when an "initial" track exists), objectives
/// (objectives.csv present), leader_state (a leader track exists), each with the extension of
/// options.format (.png, .svg, .pdf).
/// Returns the written paths in that order. Throws std::runtime_error on rendering or I/O
/// failure.
std::vector<std::string> renderResultFigures(const ResultData& data, const FigureOptions& options,
                                             const std::string& out_dir);

struct PreviewOptions {  // two panels side by side: twice as wide as high
  int width = kFigureWidth;
  int height = kFigureWidth / 2;
  std::string title = "Imported map";
  double azimuth_deg = kFigureAzimuthDeg;
  double elevation_deg = kFigureElevationDeg;
};

/// The import preview: top view and perspective of the hulls side by side, written to `png_path`
/// (SVG or PDF when its extension says so).
void renderMapPreview(const std::vector<Obstacle>& obstacles, const std::string& png_path,
                      const PreviewOptions& options = {});

struct SliceOptions {
  int width = kFigureWidth;
  int height = kFigureHeight;
  std::string title = "Map";
  /// Shown range [x0, y0, x1, y1] in metres; unset: the obstacles cut by the plane.
  std::optional<std::array<double, 4>> range;
  double grid_step = 1.0;  ///< [m] the light grid (none where its lines would be under 3 px apart)
};

/// A top-down section of the map at height `z` (`vleader map --slice`): each obstacle cut by the
/// plane z = `z` drawn as its cut polygon (so a door under a lintel is a gap in its wall), the
/// obstacles entirely above or below as faint outlines; axes in metres, a grid. Written to
/// `png_path`. Returns how many obstacles the plane cuts.
int renderMapSlice(const std::vector<Obstacle>& obstacles, double z, const std::string& png_path,
                   const SliceOptions& options = {});

}  // namespace vleader::render
