#pragma once
// FreeType text: DejaVu Sans rendered on the CPU and composited onto the read-back image.

#include <cstddef>
#include <string>
#include <vector>

#include "canvas.hpp"

namespace vleader::render::detail {

struct TextExtent {
  double width = 0;    ///< advance width [px]
  double ascent = 0;   ///< above the baseline [px]
  double descent = 0;  ///< below the baseline [px], positive
  double height() const { return ascent + descent; }
};

/// Size of `text` at `size_px`. Throws std::runtime_error when the font cannot be loaded.
TextExtent measureText(const std::string& text, double size_px);

/// The whole-pixel font size text of `size_px` is drawn at (never below 6).
int fontPixelSize(double size_px);

/// A glyph of a laid-out text: its index in the font file, its origin on the baseline [px from
/// the text's start] and where its character starts in the UTF-8 string.
struct PlacedGlyph {
  unsigned index = 0;
  double x = 0;
  std::size_t byte = 0;
};

/// The glyphs of `text` at `size_px` where drawText puts them (hinted advances, whole pixels):
/// the vector writers place their text the same way, so it lines up with the PNG's.
std::vector<PlacedGlyph> layoutText(const std::string& text, double size_px);

/// Alpha-blends the text onto the image.
void drawText(Image& image, const TextItem& item);

/// The font file used: /usr/share/fonts/truetype/dejavu/DejaVuSans.ttf (fonts-dejavu-core): one
/// font, so figures are the same on every machine.
std::string fontPath();

}  // namespace vleader::render::detail
