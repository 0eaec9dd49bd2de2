// SVG 1.1 output of a Canvas (docs/outputs.md): strokes as <polyline>/<polygon> with their width
// and dashes, circles as <circle>, text as <text> in DejaVu Sans at the PNG's pixel sizes, clip
// rectangles as <clipPath>, raster regions (3D views) as embedded PNG <image>s. One user unit is
// one pixel of the PNG figure of the same size.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>
#include <ostream>
#include <sstream>
#include <stdexcept>

#include "cairo_image.hpp"
#include "text.hpp"
#include "vector_writer.hpp"
#include "vleader/common/atomic_file.hpp"

namespace vleader::render::detail {
namespace {

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  std::string s = buf;
  while (!s.empty() && s.back() == '0') s.pop_back();
  if (!s.empty() && s.back() == '.') s.pop_back();
  return s == "-0" ? "0" : s;
}

std::string hex(const Color& c) {
  char buf[8];
  const auto b = [](float v) { return int(std::lround(std::clamp(v, 0.f, 1.f) * 255)); };
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", b(c.r), b(c.g), b(c.b));
  return buf;
}

std::string escapeXml(const std::string& s) {
  std::string out;
  for (const char ch : s) {
    switch (ch) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += ch;
    }
  }
  return out;
}

std::string pointList(const std::vector<P>& pts) {
  std::string s;
  for (const auto& p : pts) s += (s.empty() ? "" : " ") + num(p.x) + "," + num(p.y);
  return s;
}

std::string paint(const char* what, const Color& c) {
  std::string s = std::string(what) + "=\"" + hex(c) + "\"";
  if (c.a < 1.f) s += std::string(" ") + what + "-opacity=\"" + num(c.a) + "\"";
  return s;
}

std::string strokeAttributes(const Shape& s) {
  const StrokeStyle st = strokeStyle(s);
  std::string a = "fill=\"none\" " + paint("stroke", s.color) + " stroke-width=\"" + num(s.width) + "\"";
  a += st.round ? " stroke-linecap=\"round\" stroke-linejoin=\"round\"" : " stroke-linejoin=\"round\"";
  if (!st.dashes.empty())
    a += " stroke-dasharray=\"" + num(st.dashes[0]) + "," + num(st.dashes[1]) + "\" stroke-dashoffset=\"" +
         num(st.dash_offset) + "\"";
  return a;
}

void writeShape(std::ostream& out, const Shape& s) {
  switch (s.kind) {
    case Shape::Stroke:
      out << "<" << (s.closed ? "polygon" : "polyline") << " points=\"" << pointList(s.points) << "\" "
          << strokeAttributes(s) << "/>\n";
      return;
    case Shape::Fill:
      out << "<polygon points=\"" << pointList(s.points) << "\" " << paint("fill", s.color) << "/>\n";
      return;
    case Shape::Disc:
      out << "<circle cx=\"" << num(s.points[0].x) << "\" cy=\"" << num(s.points[0].y) << "\" r=\""
          << num(s.radius) << "\" " << paint("fill", s.color) << "/>\n";
      return;
    case Shape::Ring:
      out << "<circle cx=\"" << num(s.points[0].x) << "\" cy=\"" << num(s.points[0].y) << "\" r=\""
          << num(s.radius) << "\" fill=\"none\" " << paint("stroke", s.color) << " stroke-width=\""
          << num(s.width) << "\"/>\n";
      return;
  }
}

cairo_status_t appendBytes(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

std::string base64(const std::string& in) {
  static const char* k = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  std::size_t i = 0;
  for (; i + 2 < in.size(); i += 3) {
    const unsigned v = (unsigned char)in[i] << 16 | (unsigned char)in[i + 1] << 8 | (unsigned char)in[i + 2];
    out += {k[v >> 18], k[(v >> 12) & 63], k[(v >> 6) & 63], k[v & 63]};
  }
  if (i + 1 == in.size()) {
    const unsigned v = (unsigned char)in[i] << 16;
    out += {k[v >> 18], k[(v >> 12) & 63], '=', '='};
  } else if (i + 2 == in.size()) {
    const unsigned v = (unsigned char)in[i] << 16 | (unsigned char)in[i + 1] << 8;
    out += {k[v >> 18], k[(v >> 12) & 63], k[(v >> 6) & 63], '='};
  }
  return out;
}

// The region's pixels as a PNG (cairo's encoder), base64 for a data: URI.
std::string pngDataUri(const Image& img) {
  cairo_surface_t* surf = cairoImage(img);
  std::string png;
  const cairo_status_t st = cairo_surface_write_to_png_stream(surf, appendBytes, &png);
  cairo_surface_destroy(surf);
  if (st != CAIRO_STATUS_SUCCESS) throw std::runtime_error("render: PNG encoding of a 3D view failed");
  return "data:image/png;base64," + base64(png);
}

// Each character at the x the PNG puts its glyph (text.hpp layoutText), so the text lines up with
// the PNG's and keeps its layout where another font is substituted; each word a <tspan> starting
// at its own x, for renderers that honour only the first x of a run (librsvg).
void writeText(std::ostream& out, TextItem t) {
  t.text = validUtf8(t.text);
  if (t.text.empty()) return;
  const TextOrigin o = textOrigin(t);
  const double x0 = t.vertical ? o.u : t.x + o.u, y0 = t.vertical ? o.v : t.y + o.v;
  out << "<text xml:space=\"preserve\" font-size=\"" << o.size_px << "\" " << paint("fill", t.color);
  if (t.vertical) out << " transform=\"translate(" << num(t.x) << "," << num(t.y) << ") rotate(-90)\"";
  out << " y=\"" << num(y0) << "\">";
  const auto glyphs = layoutText(t.text, t.size_px);
  std::size_t i = 0;
  while (i < glyphs.size()) {
    std::size_t j = i + 1;  // the word: up to and including the next space
    while (j < glyphs.size() && t.text[glyphs[j - 1].byte] != ' ') ++j;
    std::string xs;
    for (std::size_t k = i; k < j; ++k) xs += (xs.empty() ? "" : " ") + num(x0 + glyphs[k].x);
    const std::size_t end = j < glyphs.size() ? glyphs[j].byte : t.text.size();
    out << "<tspan x=\"" << xs << "\">" << escapeXml(t.text.substr(glyphs[i].byte, end - glyphs[i].byte))
        << "</tspan>";
    i = j;
  }
  out << "</text>\n";
}

// Shapes in order, a run with the same clip in one group; a raster region's shapes are replaced
// by its image where its first shape was.
void writeBody(std::ostream& out, const Canvas& c) {
  std::map<std::array<int, 4>, int> clip_ids;
  for (const auto& s : c.shapes())
    if (s.clip && !clip_ids.count(*s.clip)) clip_ids.emplace(*s.clip, int(clip_ids.size()));
  out << "<defs>\n";
  for (const auto& [r, id] : clip_ids)
    out << "<clipPath id=\"clip" << id << "\"><rect x=\"" << r[0] << "\" y=\"" << r[1] << "\" width=\""
        << r[2] << "\" height=\"" << r[3] << "\"/></clipPath>\n";
  out << "</defs>\n";
  std::optional<std::array<int, 4>> open;
  bool in_group = false;
  int last_region = -1;
  for (const auto& s : c.shapes()) {
    if (s.region >= 0) {
      if (s.region == last_region) continue;
      last_region = s.region;
      if (in_group) out << "</g>\n";
      in_group = false;
      const RegionImage r = regionImage(c, s.region);
      out << "<image x=\"" << r.x << "\" y=\"" << r.y << "\" width=\"" << r.image.width << "\" height=\""
          << r.image.height << "\" xlink:href=\"" << pngDataUri(r.image) << "\"/>\n";
      continue;
    }
    if (!in_group || s.clip != open) {
      if (in_group) out << "</g>\n";
      out << "<g";
      if (s.clip) out << " clip-path=\"url(#clip" << clip_ids.at(*s.clip) << ")\"";
      out << ">\n";
      in_group = true;
      open = s.clip;
    }
    writeShape(out, s);
  }
  if (in_group) out << "</g>\n";
}

}  // namespace

void writeSvg(const Canvas& c, const std::string& path) {
  std::ostringstream body;
  writeBody(body, c);
  for (std::size_t i = 0; i < c.texts().size(); ++i) {
    if (i == 0) body << "<g font-family=\"DejaVu Sans\" font-style=\"normal\" font-weight=\"normal\">\n";
    writeText(body, c.texts()[i]);
    if (i + 1 == c.texts().size()) body << "</g>\n";
  }
  writeFileAtomically(path, [&](std::ostream& out) {
    out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
        << "<svg xmlns=\"http://www.w3.org/2000/svg\" xmlns:xlink=\"http://www.w3.org/1999/xlink\" "
           "version=\"1.1\" width=\""
        << c.width() << "\" height=\"" << c.height() << "\" viewBox=\"0 0 " << c.width() << " " << c.height()
        << "\">\n"
        << "<rect width=\"" << c.width() << "\" height=\"" << c.height() << "\" fill=\"#ffffff\"/>\n"
        << body.str() << "</svg>\n";
  });
}

}  // namespace vleader::render::detail
