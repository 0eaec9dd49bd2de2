#pragma once
// A figure under construction: triangle batches in pixel coordinates (origin top left, y down,
// z = NDC depth for 3D content) drawn by OpenGL in order, plus text items composited on the CPU
// after read-back. Thick lines, markers and circles become triangles here, so one trivial shader
// draws everything and MSAA antialiases it.
// Alongside the triangles the canvas records each drawing call once as a Shape (a stroke with its
// width and dashes, a fill, a circle), in order, with its clip: the vector writers (SVG, PDF)
// draw those instead of the triangles, so lines stay lines. 3D content is marked as a raster
// region: vector output embeds its triangles as an image (depth testing has no vector form).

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
  int region = -1;                            ///< raster region (Canvas::beginRaster), -1: none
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

/// Lines at most this wide get no round joins or caps (the triangles leave them out).
inline constexpr double kRoundJoinWidth = 1.6;

/// One drawing call as the vector writers see it (pixel coordinates, y down).
struct Shape {
  enum Kind {
    Stroke,  ///< polyline `points`, `width`, `dash`, `closed`
    Fill,    ///< polygon `points` (any simple polygon)
    Disc,    ///< filled circle at points[0] of `radius`
    Ring,    ///< circle at points[0] of `radius` stroked `width` wide
  } kind = Fill;
  std::vector<P> points;
  Color color;
  double width = 0, radius = 0;
  Dash dash;
  bool closed = false;
  std::optional<std::array<int, 4>> clip;  ///< as Batch::scissor
  int region = -1;                          ///< as Batch::region
};

/// A rectangle whose content is 3D (depth-tested): vector output shows it as an image.
struct RasterRegion {
  Rect area;
};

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

  /// Everything drawn until endRaster() is 3D content inside `area`: a raster region.
  void beginRaster(const Rect& area);
  void endRaster();

  const std::vector<Batch>& batches() const { return batches_; }
  const std::vector<TextItem>& texts() const { return texts_; }
  const std::vector<Shape>& shapes() const { return shapes_; }
  const std::vector<RasterRegion>& rasterRegions() const { return regions_; }

 private:
  // Primitives draw through other primitives (a line is a polyline, a polyline has discs at its
  // joins): only the outermost call is recorded as a Shape.
  class Nest {
   public:
    explicit Nest(int& depth) : depth_(depth), outer_(depth == 0) { ++depth_; }
    ~Nest() { --depth_; }
    Nest(const Nest&) = delete;
    Nest& operator=(const Nest&) = delete;
    bool outer() const { return outer_; }

   private:
    int& depth_;
    bool outer_;
  };
  void record(const Nest& n, Shape s);
  Batch& current();
  void segmentQuad(const P& a, const P& b, double half, const Color& color);
  int width_, height_;
  double scale_;
  DepthMode depth_ = DepthMode::None;
  std::optional<std::array<int, 4>> clip_;
  int region_ = -1;
  int nest_ = 0;
  std::vector<Batch> batches_;
  std::vector<TextItem> texts_;
  std::vector<Shape> shapes_;
  std::vector<RasterRegion> regions_;
};

/// Marks the 3D content drawn in its lifetime as a raster region of `area`.
class RasterScope {
 public:
  RasterScope(Canvas& c, const Rect& area) : c_(c) { c_.beginRaster(area); }
  ~RasterScope() { c_.endRaster(); }
  RasterScope(const RasterScope&) = delete;
  RasterScope& operator=(const RasterScope&) = delete;

 private:
  Canvas& c_;
};

/// Draws the batches with OSMesa (4x MSAA) on a white background, reads the pixels back and
/// composites the text. Thread-safe (one shared context behind a mutex).
Image rasterize(const Canvas& canvas);
/// Only the batches of raster region `region`, no text, on white: what vector output embeds.
Image rasterizeRegion(const Canvas& canvas, int region);

}  // namespace vleader::render::detail
