#include "text.hpp"

#include <ft2build.h>
#include FT_FREETYPE_H

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <mutex>
#include <stdexcept>

namespace vleader::render::detail {
namespace {

struct Glyph {
  unsigned index = 0;  // in the font file
  int width = 0, rows = 0, left = 0, top = 0;
  long advance = 0;  // 26.6 fixed point
  std::vector<unsigned char> bitmap;
};

// Code points; `starts` (when given) receives the byte offset each one starts at.
std::vector<char32_t> decodeUtf8(const std::string& s, std::vector<std::size_t>* starts = nullptr) {
  std::vector<char32_t> out;
  for (std::size_t i = 0; i < s.size();) {
    if (starts) starts->push_back(i);
    const unsigned char c = static_cast<unsigned char>(s[i]);
    char32_t cp = 0;
    int extra = 0;
    if (c < 0x80) {
      cp = c;
    } else if ((c >> 5) == 0x6) {
      cp = c & 0x1f;
      extra = 1;
    } else if ((c >> 4) == 0xe) {
      cp = c & 0x0f;
      extra = 2;
    } else if ((c >> 3) == 0x1e) {
      cp = c & 0x07;
      extra = 3;
    } else {
      cp = U'?';
    }
    ++i;
    for (int k = 0; k < extra && i < s.size(); ++k, ++i)
      cp = (cp << 6) | (static_cast<unsigned char>(s[i]) & 0x3f);
    out.push_back(cp);
  }
  return out;
}

// The face and a glyph cache per (pixel size, code point). FreeType is not thread-safe per face:
// everything goes through the mutex.
class Font {
 public:
  static Font& instance() {
    static Font font;
    return font;
  }
  std::mutex mutex;

  void load() {
    if (face_) return;
    const std::string path = fontPath();
    if (!std::filesystem::exists(path))
      throw std::runtime_error("render: font not found: " + path +
                               " (install fonts-dejavu-core)");
    if (FT_Init_FreeType(&lib_)) throw std::runtime_error("render: FreeType initialisation failed");
    if (FT_New_Face(lib_, path.c_str(), 0, &face_)) {
      face_ = nullptr;
      throw std::runtime_error("render: cannot load font " + path);
    }
  }

  void setSize(int px) {
    if (px == size_) return;
    FT_Set_Pixel_Sizes(face_, 0, FT_UInt(px));
    size_ = px;
  }

  const Glyph& glyph(int px, char32_t cp) {
    const auto key = (std::uint64_t(px) << 32) | cp;
    auto it = cache_.find(key);
    if (it != cache_.end()) return it->second;
    setSize(px);
    Glyph g;
    g.index = FT_Get_Char_Index(face_, cp);
    if (FT_Load_Char(face_, cp, FT_LOAD_RENDER | FT_LOAD_TARGET_NORMAL) == 0) {
      const FT_GlyphSlot s = face_->glyph;
      g.width = int(s->bitmap.width);
      g.rows = int(s->bitmap.rows);
      g.left = s->bitmap_left;
      g.top = s->bitmap_top;
      g.advance = s->advance.x;
      g.bitmap.resize(std::size_t(g.width) * g.rows);
      for (int y = 0; y < g.rows; ++y)
        std::copy_n(s->bitmap.buffer + y * s->bitmap.pitch, g.width, &g.bitmap[std::size_t(y) * g.width]);
    }
    return cache_.emplace(key, std::move(g)).first->second;
  }

  void metrics(int px, double& ascent, double& descent) {
    setSize(px);
    ascent = face_->size->metrics.ascender / 64.0;
    descent = -face_->size->metrics.descender / 64.0;
  }

 private:
  FT_Library lib_ = nullptr;
  FT_Face face_ = nullptr;
  int size_ = 0;
  std::map<std::uint64_t, Glyph> cache_;
};

int pixelSize(double size_px) { return fontPixelSize(size_px); }

}  // namespace

int fontPixelSize(double size_px) { return std::max(6, int(std::lround(size_px))); }

std::string fontPath() { return "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf"; }

TextExtent measureText(const std::string& text, double size_px) {
  auto& font = Font::instance();
  std::lock_guard<std::mutex> lock(font.mutex);
  font.load();
  const int px = pixelSize(size_px);
  TextExtent e;
  long adv = 0;
  for (char32_t cp : decodeUtf8(text)) adv += font.glyph(px, cp).advance;
  e.width = std::round(adv / 64.0);
  font.metrics(px, e.ascent, e.descent);
  // DejaVu's line ascender leaves room for accents; capitals and digits reach ~0.76 em.
  e.ascent = std::min(e.ascent, 0.8 * px);
  e.descent = std::min(e.descent, 0.25 * px);
  return e;
}

std::vector<PlacedGlyph> layoutText(const std::string& text, double size_px) {
  auto& font = Font::instance();
  std::lock_guard<std::mutex> lock(font.mutex);
  font.load();
  const int px = pixelSize(size_px);
  std::vector<PlacedGlyph> out;
  long pen = 0;
  std::vector<std::size_t> starts;
  const auto cps = decodeUtf8(text, &starts);
  for (std::size_t i = 0; i < cps.size(); ++i) {
    const Glyph& g = font.glyph(px, cps[i]);
    PlacedGlyph pg;
    pg.index = g.index;
    pg.x = double(std::lround(pen / 64.0));  // as drawText places the glyph's origin
    pg.byte = starts[i];
    out.push_back(pg);
    pen += g.advance;
  }
  return out;
}

void drawText(Image& image, const TextItem& item) {
  if (item.text.empty()) return;
  const TextExtent ext = measureText(item.text, item.size_px);
  auto& font = Font::instance();
  std::lock_guard<std::mutex> lock(font.mutex);
  const int px = pixelSize(item.size_px);
  // Lay the text out horizontally in a coverage buffer, then place it (rotated when vertical).
  const int pad = 2;
  const int bw = int(ext.width) + 2 * pad + px;  // italic overhangs and the last glyph's bitmap
  const int ascent = int(std::ceil(px * 1.0)), descent = int(std::ceil(px * 0.35));
  const int bh = ascent + descent + 2 * pad;
  std::vector<float> cov(std::size_t(bw) * bh, 0.f);
  long pen = 0;
  const int baseline = pad + ascent;
  for (char32_t cp : decodeUtf8(item.text)) {
    const Glyph& g = font.glyph(px, cp);
    const int gx = pad + int(std::lround(pen / 64.0)) + g.left;
    const int gy = baseline - g.top;
    for (int y = 0; y < g.rows; ++y) {
      for (int x = 0; x < g.width; ++x) {
        const int X = gx + x, Y = gy + y;
        if (X < 0 || Y < 0 || X >= bw || Y >= bh) continue;
        float& c = cov[std::size_t(Y) * bw + X];
        c = std::min(1.f, c + g.bitmap[std::size_t(y) * g.width + x] / 255.f);
      }
    }
    pen += g.advance;
  }
  // Anchor offset in the text's own frame (u along the text, v down from the baseline).
  double u0 = 0, v0 = 0;  // anchor position inside the buffer
  switch (item.h) {
    case HAlign::Left:
      u0 = pad;
      break;
    case HAlign::Center:
      u0 = pad + ext.width / 2;
      break;
    case HAlign::Right:
      u0 = pad + ext.width;
      break;
  }
  switch (item.v) {
    case VAlign::Top:
      v0 = baseline - ext.ascent;
      break;
    case VAlign::Middle:
      v0 = baseline - ext.ascent / 2;
      break;
    case VAlign::Baseline:
      v0 = baseline;
      break;
    case VAlign::Bottom:
      v0 = baseline + ext.descent;
      break;
  }
  const int ax = int(std::lround(item.x)), ay = int(std::lround(item.y));
  const int iu0 = int(std::lround(u0)), iv0 = int(std::lround(v0));
  const float cr = item.color.r * 255.f, cg = item.color.g * 255.f, cb = item.color.b * 255.f;
  for (int v = 0; v < bh; ++v) {
    for (int u = 0; u < bw; ++u) {
      const float a = cov[std::size_t(v) * bw + u] * item.color.a;
      if (a <= 0.f) continue;
      int X, Y;
      if (item.vertical) {  // 90 degrees counter-clockwise: text runs upwards
        X = ax + (v - iv0);
        Y = ay - (u - iu0);
      } else {
        X = ax + (u - iu0);
        Y = ay + (v - iv0);
      }
      if (X < 0 || Y < 0 || X >= image.width || Y >= image.height) continue;
      std::uint8_t* p = image.pixel(X, Y);
      p[0] = std::uint8_t(std::lround(p[0] + (cr - p[0]) * a));
      p[1] = std::uint8_t(std::lround(p[1] + (cg - p[1]) * a));
      p[2] = std::uint8_t(std::lround(p[2] + (cb - p[2]) * a));
    }
  }
}

}  // namespace vleader::render::detail
