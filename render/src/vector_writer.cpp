#include "vector_writer.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>

#include "text.hpp"

namespace vleader::render {

const char* extension(FigureFormat format) {
  switch (format) {
    case FigureFormat::Svg:
      return "svg";
    case FigureFormat::Pdf:
      return "pdf";
    case FigureFormat::Png:
      break;
  }
  return "png";
}

std::optional<FigureFormat> parseFigureFormat(const std::string& name) {
  for (const FigureFormat f : {FigureFormat::Png, FigureFormat::Svg, FigureFormat::Pdf})
    if (name == extension(f)) return f;
  return std::nullopt;
}

FigureFormat formatOfPath(const std::string& path) {
  const auto dot = path.find_last_of('.');
  if (dot == std::string::npos) return FigureFormat::Png;
  std::string ext = path.substr(dot + 1);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return parseFigureFormat(ext).value_or(FigureFormat::Png);
}

namespace detail {

TextOrigin textOrigin(const TextItem& item) {
  // The same anchor arithmetic as drawText: measured advance width, ascent capped at 0.8 em.
  const TextExtent e = measureText(item.text, item.size_px);
  TextOrigin o;
  o.size_px = fontPixelSize(item.size_px);
  switch (item.h) {
    case HAlign::Left:
      break;
    case HAlign::Center:
      o.u = -e.width / 2;
      break;
    case HAlign::Right:
      o.u = -e.width;
      break;
  }
  switch (item.v) {
    case VAlign::Top:
      o.v = e.ascent;
      break;
    case VAlign::Middle:
      o.v = e.ascent / 2;
      break;
    case VAlign::Baseline:
      break;
    case VAlign::Bottom:
      o.v = -e.descent;
      break;
  }
  return o;
}

std::string validUtf8(const std::string& s) {
  std::string out;
  for (std::size_t i = 0; i < s.size();) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    const int extra = c < 0x80 ? 0 : (c >> 5) == 0x6 ? 1 : (c >> 4) == 0xe ? 2 : (c >> 3) == 0x1e ? 3 : -1;
    bool ok = extra >= 0;
    for (int k = 1; ok && k <= extra; ++k)
      ok = i + k < s.size() && (static_cast<unsigned char>(s[i + k]) >> 6) == 0x2;
    // XML 1.0 has no place for control characters other than tab and newline.
    if (ok && extra == 0 && c < 0x20 && c != '\t' && c != '\n') ok = false;
    if (!ok) {
      out += '?';
      ++i;
      continue;
    }
    out.append(s, i, std::size_t(extra) + 1);
    i += std::size_t(extra) + 1;
  }
  return out;
}

StrokeStyle strokeStyle(const Shape& s) {
  StrokeStyle st;
  st.round = s.width > kRoundJoinWidth;
  if (s.dash.on <= 0) return st;
  const double shift = st.round ? s.width / 2 : 0;
  st.dashes = {std::max(s.dash.on - shift, 1e-3), s.dash.off + shift};
  st.dash_offset = st.round ? st.dashes[0] + st.dashes[1] - shift : 0;
  return st;
}

RegionImage regionImage(const Canvas& canvas, int region) {
  const Rect& a = canvas.rasterRegions().at(std::size_t(region)).area;
  RegionImage r;
  r.x = std::clamp(int(std::floor(a.x)), 0, canvas.width());
  r.y = std::clamp(int(std::floor(a.y)), 0, canvas.height());
  const int x1 = std::clamp(int(std::ceil(a.right())), r.x, canvas.width());
  const int y1 = std::clamp(int(std::ceil(a.bottom())), r.y, canvas.height());
  const Image all = rasterizeRegion(canvas, region);
  r.image = Image(x1 - r.x, y1 - r.y);
  for (int y = r.y; y < y1; ++y)
    std::copy_n(all.pixel(r.x, y), std::size_t(x1 - r.x) * 4, r.image.pixel(0, y - r.y));
  return r;
}

void writeCanvas(const Canvas& canvas, const std::string& path, FigureFormat format) {
  switch (format) {
    case FigureFormat::Svg:
      writeSvg(canvas, path);
      return;
    case FigureFormat::Pdf:
      writePdf(canvas, path);
      return;
    case FigureFormat::Png:
      break;
  }
  writePng(rasterize(canvas), path);
}

}  // namespace detail
}  // namespace vleader::render
