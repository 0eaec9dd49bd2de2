#pragma once
// An 8-bit RGBA image in memory and its PNG file form. Figures are rendered into an Image and
// written with writePng; golden tests read PNGs back with readPng.

#include <cstdint>
#include <string>
#include <vector>

namespace vleader::render {

/// A colour with components in [0, 1].
struct Color {
  float r = 0.f, g = 0.f, b = 0.f, a = 1.f;
  Color withAlpha(float alpha) const { return {r, g, b, alpha}; }
};

/// Row-major RGBA, 4 bytes per pixel, top row first.
struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba;

  Image() = default;
  Image(int w, int h, std::uint8_t fill = 255) : width(w), height(h), rgba(std::size_t(w) * h * 4, fill) {}
  std::uint8_t* pixel(int x, int y) { return &rgba[(std::size_t(y) * width + x) * 4]; }
  const std::uint8_t* pixel(int x, int y) const { return &rgba[(std::size_t(y) * width + x) * 4]; }
};

/// Writes an opaque RGB PNG (alpha dropped) atomically; the bytes depend only on the pixels
/// (no time stamp, fixed compression settings), so equal images give equal files.
/// Throws std::runtime_error on I/O failure.
void writePng(const Image& image, const std::string& path);

/// Reads an 8-bit PNG (grey, RGB or RGBA) into RGBA. Throws InputError naming the file.
Image readPng(const std::string& path);

}  // namespace vleader::render
