#pragma once
// Vector output of a Canvas: its recorded Shapes and text items, not its triangles. SVG is written
// as text here (real <text> elements); PDF is drawn with cairo (text as embedded DejaVu Sans).
// Raster regions (3D views) are rasterised with OpenGL and embedded as images at the canvas'
// resolution, one image pixel per figure pixel.

#include <string>
#include <vector>

#include "canvas.hpp"
#include "vleader/render/figure_format.hpp"

namespace vleader::render::detail {

void writeSvg(const Canvas& canvas, const std::string& path);
void writePdf(const Canvas& canvas, const std::string& path);

/// PNG, SVG or PDF by `format`, written atomically.
void writeCanvas(const Canvas& canvas, const std::string& path, FigureFormat format);

/// Where a text item's first glyph starts on its baseline, in the text's own frame relative to
/// its anchor (u along the text, v down), as drawText places it.
struct TextOrigin {
  double u = 0, v = 0;
  int size_px = 12;  ///< the font size drawText uses (whole pixels)
};
TextOrigin textOrigin(const TextItem& item);

/// `s` with every byte that does not start a well-formed UTF-8 sequence (and every control
/// character but tab and newline) replaced by '?': what SVG and cairo accept.
std::string validUtf8(const std::string& s);

/// How a stroke is drawn as a vector line so it covers what its triangles cover: lines wider
/// than kRoundJoinWidth have round joins and caps; a dash of the triangles has a flat start and
/// a round end, so a round-capped vector dash is w/2 shorter and starts w/2 later.
struct StrokeStyle {
  bool round = false;
  std::vector<double> dashes;  ///< on, off; empty: solid
  double dash_offset = 0;
};
StrokeStyle strokeStyle(const Shape& stroke);

/// A raster region drawn with OpenGL and cut out: its pixels and their top-left corner.
struct RegionImage {
  int x = 0, y = 0;
  Image image;
};
RegionImage regionImage(const Canvas& canvas, int region);

}  // namespace vleader::render::detail
