// PDF output of a Canvas, drawn with cairo (docs/outputs.md): strokes with their widths, joins and
// dashes, fills, circles, clip rectangles, text as DejaVu Sans glyphs (embedded, subset, with
// their Unicode text) and raster regions (3D views) as images at one pixel per figure pixel.
// The page is the figure at 96 pixels per inch (a pixel is 0.75 pt), the size CSS gives an SVG.
// Equal figures give equal files (no date in them).

#include <cairo-ft.h>
#include <cairo-pdf.h>
#include <cairo.h>
#include <ft2build.h>
#include FT_FREETYPE_H

#include <cmath>
#include <mutex>
#include <ostream>
#include <stdexcept>
#include <vector>

#include "cairo_image.hpp"
#include "text.hpp"
#include "vector_writer.hpp"
#include "vleader/common/atomic_file.hpp"
#include "vleader/common/constants.hpp"

namespace vleader::render::detail {
namespace {

constexpr double kPointsPerPixel = 0.75;

// cairo's font face over its own FreeType face of the figures' font file; created once, never
// destroyed (cairo may keep scaled fonts of it in its caches until exit).
cairo_font_face_t* fontFace() {
  static cairo_font_face_t* face = [] {
    FT_Library lib = nullptr;
    FT_Face ft = nullptr;
    if (FT_Init_FreeType(&lib) || FT_New_Face(lib, fontPath().c_str(), 0, &ft))
      throw std::runtime_error("render: cannot load font " + fontPath() + " (install fonts-dejavu-core)");
    return cairo_ft_font_face_create_for_ft_face(ft, 0);
  }();
  return face;
}

void setColor(cairo_t* cr, const Color& c) { cairo_set_source_rgba(cr, c.r, c.g, c.b, c.a); }

void pathOf(cairo_t* cr, const std::vector<P>& pts, bool closed) {
  cairo_new_path(cr);
  for (std::size_t i = 0; i < pts.size(); ++i)
    (i == 0 ? cairo_move_to : cairo_line_to)(cr, pts[i].x, pts[i].y);
  if (closed) cairo_close_path(cr);
}

void drawShape(cairo_t* cr, const Shape& s) {
  setColor(cr, s.color);
  switch (s.kind) {
    case Shape::Stroke: {
      const StrokeStyle st = strokeStyle(s);
      pathOf(cr, s.points, s.closed);
      cairo_set_line_width(cr, s.width);
      cairo_set_line_cap(cr, st.round ? CAIRO_LINE_CAP_ROUND : CAIRO_LINE_CAP_BUTT);
      cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
      cairo_set_dash(cr, st.dashes.data(), int(st.dashes.size()), st.dash_offset);
      cairo_stroke(cr);
      return;
    }
    case Shape::Fill:
      pathOf(cr, s.points, true);
      cairo_fill(cr);
      return;
    case Shape::Disc:
    case Shape::Ring:
      cairo_new_path(cr);
      cairo_arc(cr, s.points[0].x, s.points[0].y, s.radius, 0, 2 * kPi);
      if (s.kind == Shape::Disc) {
        cairo_fill(cr);
      } else {
        cairo_set_line_width(cr, s.width);
        cairo_set_dash(cr, nullptr, 0, 0);
        cairo_stroke(cr);
      }
      return;
  }
}

void drawImage(cairo_t* cr, const RegionImage& r) {
  const Image& img = r.image;
  cairo_surface_t* surf = cairoImage(img);
  cairo_save(cr);
  cairo_set_source_surface(cr, surf, r.x, r.y);
  cairo_rectangle(cr, r.x, r.y, img.width, img.height);
  cairo_fill(cr);
  cairo_restore(cr);
  cairo_surface_destroy(surf);
}

// The glyphs where the PNG has them (text.hpp layoutText), with their characters attached (one
// cluster per character), so the text is found, copied and searched in a PDF viewer.
void showText(cairo_t* cr, TextItem t) {
  t.text = validUtf8(t.text);
  if (t.text.empty()) return;
  const TextOrigin o = textOrigin(t);
  const auto placed = layoutText(t.text, t.size_px);
  std::vector<cairo_glyph_t> glyphs;
  std::vector<cairo_text_cluster_t> clusters;
  for (std::size_t i = 0; i < placed.size(); ++i) {
    glyphs.push_back({placed[i].index, o.u + placed[i].x, o.v});
    const std::size_t end = i + 1 < placed.size() ? placed[i + 1].byte : t.text.size();
    clusters.push_back({int(end - placed[i].byte), 1});
  }
  cairo_save(cr);
  cairo_set_font_face(cr, fontFace());
  cairo_set_font_size(cr, o.size_px);
  setColor(cr, t.color);
  cairo_translate(cr, t.x, t.y);
  if (t.vertical) cairo_rotate(cr, -kPi / 2);  // counter-clockwise on the page: y points down
  cairo_show_text_glyphs(cr, t.text.data(), int(t.text.size()), glyphs.data(), int(glyphs.size()),
                         clusters.data(), int(clusters.size()), cairo_text_cluster_flags_t(0));
  cairo_restore(cr);
}

// Shapes in order (each with its clip), a raster region's image where its first shape was, then
// the text on top, as the PNG composites it last.
void drawCanvas(cairo_t* cr, const Canvas& c) {
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  int last_region = -1;
  for (const auto& s : c.shapes()) {
    if (s.region >= 0) {
      if (s.region != last_region) drawImage(cr, regionImage(c, s.region));
      last_region = s.region;
      continue;
    }
    cairo_save(cr);
    if (s.clip) {
      const auto& r = *s.clip;
      cairo_rectangle(cr, r[0], r[1], r[2], r[3]);
      cairo_clip(cr);
    }
    drawShape(cr, s);
    cairo_restore(cr);
  }
  for (const auto& t : c.texts()) showText(cr, t);
}

cairo_status_t appendBytes(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

}  // namespace

void writePdf(const Canvas& c, const std::string& path) {
  std::string bytes;
  {
    // cairo's FreeType face is shared: one PDF at a time.
    static std::mutex mutex;
    std::lock_guard<std::mutex> lock(mutex);
    cairo_surface_t* surf = cairo_pdf_surface_create_for_stream(
        appendBytes, &bytes, c.width() * kPointsPerPixel, c.height() * kPointsPerPixel);
    cairo_pdf_surface_set_metadata(surf, CAIRO_PDF_METADATA_CREATOR, "vleader");
    // No creation date (cairo writes the clock's by default): the bytes depend on the figure only.
    cairo_pdf_surface_set_metadata(surf, CAIRO_PDF_METADATA_CREATE_DATE, "");
    cairo_t* cr = cairo_create(surf);
    cairo_scale(cr, kPointsPerPixel, kPointsPerPixel);
    drawCanvas(cr, c);
    const cairo_status_t drawn = cairo_status(cr);
    cairo_destroy(cr);
    cairo_surface_finish(surf);
    const cairo_status_t finished = cairo_surface_status(surf);
    cairo_surface_destroy(surf);
    if (drawn != CAIRO_STATUS_SUCCESS || finished != CAIRO_STATUS_SUCCESS)
      throw std::runtime_error(std::string("render: cairo PDF output failed: ") +
                               cairo_status_to_string(drawn != CAIRO_STATUS_SUCCESS ? drawn : finished));
  }
  writeFileAtomically(path,
                      [&](std::ostream& out) { out.write(bytes.data(), std::streamsize(bytes.size())); });
}

}  // namespace vleader::render::detail
