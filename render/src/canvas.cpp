#include "canvas.hpp"

#include <algorithm>
#include <cmath>
#include "vleader/common/constants.hpp"

namespace vleader::render::detail {
namespace {


Vertex vtx(const P& p, const Color& c) { return {float(p.x), float(p.y), float(p.z), c.r, c.g, c.b, c.a}; }

// Circle fans need more segments when they are large on screen.
int circleSegments(double radius) { return std::clamp(int(std::ceil(radius * 1.5)), 8, 96); }

}  // namespace

Dash dashFor(LineStyle style, double width) {
  switch (style) {
    case LineStyle::Dashed:
      return {std::max(6.0, 4.0 * width), std::max(4.0, 2.5 * width)};
    case LineStyle::Dotted:
      return {std::max(1.5, 1.0 * width), std::max(3.0, 2.0 * width)};
    case LineStyle::Solid:
      break;
  }
  return {};
}

Canvas::Canvas(int width, int height)
    : width_(width), height_(height), scale_(std::sqrt(double(width) * height / (800.0 * 500.0))) {}

void Canvas::setDepth(DepthMode mode) { depth_ = mode; }

void Canvas::setClip(const std::optional<Rect>& clip) {
  if (!clip) {
    clip_.reset();
    return;
  }
  const int x0 = int(std::floor(clip->x)), y0 = int(std::floor(clip->y));
  const int x1 = int(std::ceil(clip->right())), y1 = int(std::ceil(clip->bottom()));
  clip_ = std::array<int, 4>{x0, y0, x1 - x0, y1 - y0};
}

void Canvas::beginRaster(const Rect& area) {
  regions_.push_back({area});
  region_ = int(regions_.size()) - 1;
}

void Canvas::endRaster() { region_ = -1; }

void Canvas::record(const Nest& n, Shape s) {
  if (!n.outer()) return;
  // A raster region is drawn as one image where its first shape is: one shape marks the place.
  if (region_ >= 0 && !shapes_.empty() && shapes_.back().region == region_) return;
  s.clip = clip_;
  s.region = region_;
  shapes_.push_back(std::move(s));
}

Batch& Canvas::current() {
  if (batches_.empty() || batches_.back().depth != depth_ || batches_.back().scissor != clip_ ||
      batches_.back().region != region_) {
    batches_.push_back(Batch{depth_, clip_, region_, {}});
  }
  return batches_.back();
}

void Canvas::triangle(const P& a, const P& b, const P& c, const Color& color) {
  triangle(a, b, c, color, color, color);
}

void Canvas::triangle(const P& a, const P& b, const P& c, const Color& ca, const Color& cb, const Color& cc) {
  const Nest n(nest_);
  Shape s;
  s.points = {a, b, c};
  s.color = ca;  // vector output has no per-vertex colour: only 3D content (rasterised) uses it
  record(n, std::move(s));
  auto& v = current().vertices;
  v.push_back(vtx(a, ca));
  v.push_back(vtx(b, cb));
  v.push_back(vtx(c, cc));
}

void Canvas::polygon(const std::vector<P>& points, const Color& color) {
  const Nest n(nest_);
  Shape s;
  s.points = points;
  s.color = color;
  record(n, std::move(s));
  for (std::size_t i = 1; i + 1 < points.size(); ++i) triangle(points[0], points[i], points[i + 1], color);
}

void Canvas::rect(const Rect& r, const Color& color) {
  const P a{r.x, r.y}, b{r.right(), r.y}, c{r.right(), r.bottom()}, d{r.x, r.bottom()};
  const Nest n(nest_);
  Shape s;
  s.points = {a, b, c, d};
  s.color = color;
  record(n, std::move(s));
  triangle(a, b, c, color);
  triangle(a, c, d, color);
}

void Canvas::rectOutline(const Rect& r, double width, const Color& color) {
  polyline({{r.x, r.y}, {r.right(), r.y}, {r.right(), r.bottom()}, {r.x, r.bottom()}}, width, color, {},
           true);
}

void Canvas::segmentQuad(const P& a, const P& b, double half, const Color& color) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double len = std::hypot(dx, dy);
  if (len < 1e-9) return;
  const double nx = -dy / len * half, ny = dx / len * half;
  const P a0{a.x + nx, a.y + ny, a.z}, a1{a.x - nx, a.y - ny, a.z};
  const P b0{b.x + nx, b.y + ny, b.z}, b1{b.x - nx, b.y - ny, b.z};
  triangle(a0, b0, b1, color);
  triangle(a0, b1, a1, color);
}

void Canvas::polyline(const std::vector<P>& points, double width, const Color& color, Dash dash,
                      bool closed) {
  if (points.size() < 2) return;
  const Nest n(nest_);
  Shape shape;
  shape.kind = Shape::Stroke;
  shape.points = points;
  shape.color = color;
  shape.width = width;
  shape.dash = dash;
  shape.closed = closed;
  record(n, std::move(shape));
  std::vector<P> pts = points;
  if (closed) pts.push_back(points.front());
  const double half = width / 2;
  // Round joins: a disc at every vertex; only worth it when the line is thick enough to show gaps.
  const bool joins = width > kRoundJoinWidth;
  if (dash.on <= 0) {
    for (std::size_t i = 0; i + 1 < pts.size(); ++i) segmentQuad(pts[i], pts[i + 1], half, color);
    if (joins) {
      for (const auto& p : pts) disc(p, half, color);
    }
    return;
  }
  // Dashes: walk along the polyline, alternating on/off lengths.
  double phase = 0;  // distance into the current on/off period
  const double period = dash.on + dash.off;
  for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
    const P a = pts[i], b = pts[i + 1];
    const double len = std::hypot(b.x - a.x, b.y - a.y);
    if (len < 1e-9) continue;
    double s = 0;
    while (s < len) {
      const bool on = phase < dash.on;
      const double left = on ? dash.on - phase : period - phase;
      const double step = std::min(left, len - s);
      if (on) {
        const double u0 = s / len, u1 = (s + step) / len;
        const P p0{a.x + (b.x - a.x) * u0, a.y + (b.y - a.y) * u0, a.z + (b.z - a.z) * u0};
        const P p1{a.x + (b.x - a.x) * u1, a.y + (b.y - a.y) * u1, a.z + (b.z - a.z) * u1};
        segmentQuad(p0, p1, half, color);
        if (joins) disc(p1, half, color);
      }
      s += step;
      phase += step;
      if (phase >= period - 1e-12) phase = 0;
    }
  }
}

void Canvas::line(const P& a, const P& b, double width, const Color& color, Dash dash) {
  polyline({a, b}, width, color, dash);
}

void Canvas::disc(const P& center, double radius, const Color& color) {
  const Nest nest(nest_);
  Shape s;
  s.kind = Shape::Disc;
  s.points = {center};
  s.radius = radius;
  s.color = color;
  record(nest, std::move(s));
  const int n = circleSegments(radius);
  P prev{center.x + radius, center.y, center.z};
  for (int i = 1; i <= n; ++i) {
    const double a = 2 * kPi * i / n;
    const P next{center.x + radius * std::cos(a), center.y + radius * std::sin(a), center.z};
    triangle(center, prev, next, color);
    prev = next;
  }
}

void Canvas::ring(const P& center, double radius, double width, const Color& color) {
  const Nest nest(nest_);
  Shape s;
  s.kind = Shape::Ring;
  s.points = {center};
  s.radius = radius;
  s.width = width;
  s.color = color;
  record(nest, std::move(s));
  const int n = circleSegments(radius);
  const double r0 = radius - width / 2, r1 = radius + width / 2;
  for (int i = 0; i < n; ++i) {
    const double a0 = 2 * kPi * i / n, a1 = 2 * kPi * (i + 1) / n;
    const P i0{center.x + r0 * std::cos(a0), center.y + r0 * std::sin(a0), center.z};
    const P o0{center.x + r1 * std::cos(a0), center.y + r1 * std::sin(a0), center.z};
    const P i1{center.x + r0 * std::cos(a1), center.y + r0 * std::sin(a1), center.z};
    const P o1{center.x + r1 * std::cos(a1), center.y + r1 * std::sin(a1), center.z};
    triangle(i0, o0, o1, color);
    triangle(i0, o1, i1, color);
  }
}

void Canvas::marker(MarkerShape shape, const P& c, double size, const Color& color) {
  const double r = size / 2;
  const double w = std::max(1.2, size / 6);
  switch (shape) {
    case MarkerShape::None:
      return;
    case MarkerShape::Circle:
      disc(c, r, Color{1, 1, 1, 1});
      ring(c, r - w / 2, w, color);
      return;
    case MarkerShape::FilledCircle:
      disc(c, r, color);
      return;
    case MarkerShape::Square:
      rect({c.x - r * 0.85, c.y - r * 0.85, 1.7 * r, 1.7 * r}, color);
      return;
    case MarkerShape::Cross:
      line({c.x - r, c.y - r, c.z}, {c.x + r, c.y + r, c.z}, w, color);
      line({c.x - r, c.y + r, c.z}, {c.x + r, c.y - r, c.z}, w, color);
      return;
    case MarkerShape::Plus:
      line({c.x - r, c.y, c.z}, {c.x + r, c.y, c.z}, w, color);
      line({c.x, c.y - r, c.z}, {c.x, c.y + r, c.z}, w, color);
      return;
    case MarkerShape::Triangle:
      triangle({c.x, c.y - r, c.z}, {c.x + 0.9 * r, c.y + 0.65 * r, c.z},
               {c.x - 0.9 * r, c.y + 0.65 * r, c.z}, color);
      return;
    case MarkerShape::Star: {
      std::vector<P> pts;
      for (int i = 0; i < 10; ++i) {
        const double a = -kPi / 2 + kPi * i / 5;
        const double rr = (i % 2 == 0) ? r * 1.15 : r * 0.48;
        pts.push_back({c.x + rr * std::cos(a), c.y + rr * std::sin(a), c.z});
      }
      // One star outline for vector output; the triangles of its fan are not recorded.
      const Nest n(nest_);
      Shape s;
      s.points = pts;
      s.color = color;
      record(n, std::move(s));
      for (int i = 0; i < 10; ++i) triangle(c, pts[i], pts[(i + 1) % 10], color);
      return;
    }
  }
}

void Canvas::text(TextItem item) { texts_.push_back(std::move(item)); }

}  // namespace vleader::render::detail
