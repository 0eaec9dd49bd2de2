#pragma once
// A figure under construction: triangle batches in pixel coordinates (origin top left, y down,
// z = NDC depth for 3D content) drawn by OpenGL in order, plus text items composited on the CPU
// after read-back. Thick lines, markers and circles become triangles here, so one trivial shader
// draws everything and MSAA antialiases it.

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "vleader/render/image.hpp"
#include "vleader/render/plot.hpp"

namespace vleader::render::detail {

struct Vertex {
  float x, y, z;
  float r, g, b, a;
};

struct Rect {
  double x = 0, y = 0, w = 0, h = 0;
  double right() const { return x + w; }
  double bottom() const { return y + h; }
};

/// How a batch uses the depth buffer: 2D content is painted in order; opaque 3D content tests
/// and writes depth; translucent 3D content (sorted back to front by the caller) only tests.
enum class DepthMode { None, Opaque, Translucent };

struct Batch {
  DepthMode depth = DepthMode::None;
  std::optional<std::array<int, 4>> scissor;  ///< x, y (top), w, h in pixels
  std::vector<Vertex> vertices;               ///< triangles
};

enum class HAlign { Left, Center, Right };
enum class VAlign { Top, Middle, Baseline, Bottom };

struct TextItem {
  std::string text;  ///< UTF-8
  double x = 0, y = 0;
  double size_px = 12;
  Color color = colors::kBlack;
  HAlign h = HAlign::Left;
  VAlign v = VAlign::Baseline;
  bool vertical = false;  ///< rotated 90 degrees counter-clockwise (y-axis labels)
};

/// A point in pixel space with depth.
struct P {
  double x = 0, y = 0, z = 0;
};

struct Dash {
  double on = 0, off = 0;  ///< both 0: solid
};
Dash dashFor(LineStyle style, double width);

class Canvas {
 public:
  Canvas(int width, int height);
  int width() const { return width_; }
  int height() const { return height_; }
  /// The scale of line widths and font sizes relative to the reference figure 800x500.
  double scale() const { return scale_; }

  void setDepth(DepthMode mode);
  void setClip(const std::optional<Rect>& clip);

  void triangle(const P& a, const P& b, const P& c, const Color& color);
  void triangle(const P& a, const P& b, const P& c, const Color& ca, const Color& cb, const Color& cc);
  /// Convex polygon, filled as a fan.
  void polygon(const std::vector<P>& points, const Color& color);
  void rect(const Rect& r, const Color& color);
  void rectOutline(const Rect& r, double width, const Color& color);
  /// Thick polyline with round joins and caps; dashes measured along the screen-space length.
  void polyline(const std::vector<P>& points, double width, const Color& color, Dash dash = {},
                bool closed = false);
  void line(const P& a, const P& b, double width, const Color& color, Dash dash = {});
  void disc(const P& center, double radius, const Color& color);
  void ring(const P& center, double radius, double width, const Color& color);
  /// A marker of `size` pixels (its diameter) centred at `center`.
  void marker(MarkerShape shape, const P& center, double size, const Color& color);

  void text(TextItem item);

  const std::vector<Batch>& batches() const { return batches_; }
  const std::vector<TextItem>& texts() const { return texts_; }

 private:
  Batch& current();
  void segmentQuad(const P& a, const P& b, double half, const Color& color);
  int width_, height_;
  double scale_;
  DepthMode depth_ = DepthMode::None;
  std::optional<std::array<int, 4>> clip_;
  std::vector<Batch> batches_;
  std::vector<TextItem> texts_;
};

/// Draws the batches with OSMesa (4x MSAA) on a white background, reads the pixels back and
/// composites the text. Thread-safe (one shared context behind a mutex).
Image rasterize(const Canvas& canvas);

}  // namespace vleader::render::detail
