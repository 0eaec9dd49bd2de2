#pragma once
// Panel drawing shared by renderFigure and the flight figures.

#include <string>
#include <vector>

#include "canvas.hpp"
#include "layout.hpp"
#include "views.hpp"
#include "vleader/render/plot.hpp"

namespace vleader::render::detail {

void drawLinePlot(Canvas& c, const Style& st, const LinePlot& p, const Rect& area);
void drawBoxPlot(Canvas& c, const Style& st, const BoxPlot& p, const Rect& area);
void drawPanel(Canvas& c, const Style& st, const Panel& panel, const Rect& area);
SceneContent mapViewContent(const MapView& m);

/// Cells of a `columns`-wide grid below the figure title (drawn when `draw_title` is given).
std::vector<Rect> gridCells(const Canvas& c, const Style& st, const std::string& figure_title, int count,
                            int columns, Canvas* draw_title);

}  // namespace vleader::render::detail
