#pragma once
// FreeType text: DejaVu Sans rendered on the CPU and composited onto the read-back image.

#include <string>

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

/// Alpha-blends the text onto the image.
void drawText(Image& image, const TextItem& item);

/// The font file used: /usr/share/fonts/truetype/dejavu/DejaVuSans.ttf (fonts-dejavu-core): one
/// font, so figures are the same on every machine.
std::string fontPath();

}  // namespace vleader::render::detail
