#pragma once
// Shared 2D layout pieces: font sizes scaled with the figure, legends, axes frames with ticks.

#include <string>
#include <vector>

#include "canvas.hpp"
#include "text.hpp"

namespace vleader::render::detail {

/// Sizes in pixels for a canvas (reference 800x500, never below readable minimums).
struct Style {
  explicit Style(double scale);
  double s;
  double tick_font, label_font, title_font, legend_font, note_font;
  double line;  ///< 1 "point" of line width
  double pad;   ///< small gap
};

struct LegendItem {
  enum Kind { Line, Patch, Marker } kind = Line;
  std::string label;
  Color color = colors::kBlack;
  LineStyle style = LineStyle::Solid;
  MarkerShape marker = MarkerShape::None;
  double width = 2;             ///< line width at reference scale
  Color edge = colors::kBlack;  ///< patch outline
};

/// Lays the legend out in rows across `width`; returns its height. Draws it when `draw` is set,
/// with its top-left corner at (x, y).
double legendStrip(Canvas& c, const Style& st, const std::vector<LegendItem>& items, double x, double y,
                   double width, bool draw);

/// Title centred at the top of `area`; returns the height used.
double title(Canvas& c, const Style& st, const std::string& text, const Rect& area);

/// A 2D data frame: maps data (x right, y up) to pixels inside `plot`.
struct Frame {
  Rect plot;
  double x0 = 0, x1 = 1, y0 = 0, y1 = 1;
  double px(double x) const { return plot.x + (x - x0) / (x1 - x0) * plot.w; }
  double py(double y) const { return plot.bottom() - (y - y0) / (y1 - y0) * plot.h; }
};

struct AxisSpec {
  std::vector<double> ticks;
  double step = 1;
  std::string label;
  std::vector<std::string> tick_labels;  ///< overrides the numbers when not empty (categories)
};

/// Pixels needed left of and below the plot for tick labels and axis labels.
double leftMargin(const Style& st, const AxisSpec& y);
double bottomMargin(const Style& st, const AxisSpec& x);

/// Grid lines, frame, ticks, tick labels and axis labels.
void drawFrame(Canvas& c, const Style& st, const Frame& f, const AxisSpec& x, const AxisSpec& y,
               bool grid = true);

}  // namespace vleader::render::detail
