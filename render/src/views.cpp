#include "views.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <functional>
#include <numeric>

#include "section.hpp"
#include "vleader/common/constants.hpp"
#include "vleader/scene/polygon.hpp"

namespace vleader::render::detail {
namespace {

constexpr Color kPane{0.955f, 0.955f, 0.955f, 1.f};
constexpr Color kPaneGrid{0.84f, 0.84f, 0.84f, 1.f};
constexpr Color kPaneEdge{0.6f, 0.6f, 0.6f, 1.f};

using Project = std::function<P(const Eigen::Vector3d&)>;

struct Bounds3 {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = Eigen::Vector3d::Constant(-1e300);
  void add(const Eigen::Vector3d& p) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  bool empty() const { return lo.x() > hi.x(); }
};

// Everything but the obstacles.
Bounds3 flightBounds(const SceneContent& s) {
  Bounds3 b;
  for (const auto& p : s.paths)
    for (const auto& v : p.points) b.add(v);
  for (const auto& g : s.glyphs) {
    b.add(g.position + Eigen::Vector3d(g.size, g.size, 0));
    b.add(g.position - Eigen::Vector3d(g.size, g.size, 0));
  }
  for (const auto& m : s.markers) b.add(m.position);
  for (const auto& c : s.circles) {
    b.add(c.center + Eigen::Vector3d(c.radius, c.radius, 0));
    b.add(c.center - Eigen::Vector3d(c.radius, c.radius, 0));
  }
  for (const auto& g : s.segments) {
    b.add(g.a);
    b.add(g.b);
  }
  return b;
}

Bounds3 contentBounds(const SceneContent& s) {
  Bounds3 b = flightBounds(s);
  for (const auto& o : s.obstacles)
    for (const auto& v : o.hull.vertices) b.add(v);
  if (b.empty()) {
    b.add(Eigen::Vector3d(-1, -1, 0));
    b.add(Eigen::Vector3d(1, 1, 1));
  }
  return b;
}

std::vector<Eigen::Vector3d> circlePoints(const Eigen::Vector3d& c, double r, int n) {
  std::vector<Eigen::Vector3d> out;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * kPi * i / n;
    out.push_back(c + r * Eigen::Vector3d(std::cos(a), std::sin(a), 0));
  }
  return out;
}

std::vector<P> projectAll(const std::vector<Eigen::Vector3d>& pts, const Project& proj) {
  std::vector<P> out;
  out.reserve(pts.size());
  for (const auto& p : pts) out.push_back(proj(p));
  return out;
}

void drawGlyph(Canvas& c, const Style& st, const SceneGlyph& g, const Project& proj) {
  const double lw = 1.3 * st.line;
  const Eigen::Vector3d& p = g.position;
  for (int k = 0; k < 4; ++k) {
    const double a = g.yaw + kPi / 4 + k * kPi / 2;
    const Eigen::Vector3d tip = p + g.size * Eigen::Vector3d(std::cos(a), std::sin(a), 0);
    c.line(proj(p), proj(tip), lw, g.color);
    c.polyline(projectAll(circlePoints(tip, 0.42 * g.size, 16), proj), lw, g.color, {}, true);
  }
  c.polygon(projectAll(circlePoints(p, 0.28 * g.size, 16), proj), g.color);
  const Eigen::Vector3d head = p + 0.95 * g.size * Eigen::Vector3d(std::cos(g.yaw), std::sin(g.yaw), 0);
  const Color dark{g.color.r * 0.45f, g.color.g * 0.45f, g.color.b * 0.45f, 1.f};
  c.line(proj(p), proj(head), 1.2 * lw, dark);
}

void drawContentLines(Canvas& c, const Style& st, const SceneContent& s, const Project& proj) {
  for (const auto& ci : s.circles) {
    const double w = ci.width * st.line;
    c.polyline(projectAll(circlePoints(ci.center, ci.radius, 96), proj), w, ci.color, dashFor(ci.style, w),
               true);
  }
  for (const auto& g : s.segments) {
    const double w = g.width * st.line;
    c.line(proj(g.a), proj(g.b), w, g.color, dashFor(g.style, w));
  }
  for (const auto& p : s.paths) {
    const double w = p.width * st.line;
    c.polyline(projectAll(p.points, proj), w, p.color, dashFor(p.style, w));
  }
  for (const auto& g : s.glyphs) drawGlyph(c, st, g, proj);
  for (const auto& m : s.markers) c.marker(m.shape, proj(m.position), m.size * st.line, m.color);
}

void drawLabels(Canvas& c, const Style& st, const SceneContent& s, const Project& proj, bool top_view) {
  for (const auto& l : s.labels) {
    const P p = proj(top_view && l.top_view_position ? *l.top_view_position : l.position);
    TextItem t;
    t.text = l.text;
    t.x = p.x;
    t.y = l.below ? p.y + st.pad * 0.6 : p.y - st.pad * 0.6;
    t.size_px = st.note_font;
    t.color = l.color;
    t.h = HAlign::Center;
    t.v = l.below ? VAlign::Top : VAlign::Bottom;
    c.text(t);
  }
}

double headerHeight(Canvas& c, const Style& st, const SceneContent& s, const Rect& area,
                    const ViewOptions& opt) {
  double y = area.y;
  y += title(c, st, opt.title, area);
  if (opt.legend) y += legendStrip(c, st, s.legend, area.x + st.pad, y, area.w - 2 * st.pad, true);
  return y - area.y;
}

}  // namespace

SceneObstacle sceneObstacle(const Obstacle& o) {
  SceneObstacle so;
  so.source = o;
  so.hull = obstacleHull(o);
  return so;
}

namespace {

// An obstacle as the top view draws it: its outline seen from above (within the view's band, when
// it has one), or its whole outline drawn faint when no part of it is in the band.
struct TopOutline {
  const SceneObstacle* obstacle = nullptr;
  std::vector<Eigen::Vector2d> points;
  bool faint = false;
  double top = 0;  // drawing order: lower obstacles first
};

std::vector<Eigen::Vector2d> wholeOutline(const SceneObstacle& o) {
  const Aabb b = bounds(o.source);
  return bandOutline(o.source, o.hull, b.min.z(), b.max.z());
}

std::vector<TopOutline> topOutlines(const SceneContent& s, const ViewOptions& opt) {
  std::vector<TopOutline> out;
  for (const auto& o : s.obstacles) {
    TopOutline t;
    t.obstacle = &o;
    t.top = bounds(o.source).max.z();
    if (opt.band) {
      const auto band = o.band ? *o.band : *opt.band;
      t.points = bandOutline(o.source, o.hull, band.first, band.second);
    }
    if (t.points.size() < 3) {
      t.faint = bool(opt.band);
      t.points = wholeOutline(o);
    }
    if (t.points.size() >= 3) out.push_back(std::move(t));
  }
  std::stable_sort(out.begin(), out.end(), [](const TopOutline& a, const TopOutline& b) {
    return a.faint != b.faint ? a.faint : a.top < b.top;
  });
  return out;
}

// The top view's data range: the frame when set, else the content with the obstacles drawn in full.
Bounds3 topBounds(const SceneContent& s, const std::vector<TopOutline>& outlines, const ViewOptions& opt) {
  Bounds3 b;
  if (opt.frame) {
    b.add(Eigen::Vector3d(opt.frame->first.x(), opt.frame->first.y(), 0));
    b.add(Eigen::Vector3d(opt.frame->second.x(), opt.frame->second.y(), 0));
    return b;
  }
  b = flightBounds(s);
  for (const auto& o : outlines)
    if (!o.faint)
      for (const auto& p : o.points) b.add(Eigen::Vector3d(p.x(), p.y(), 0));
  if (b.empty())  // nothing in the band: the faint outlines say where the map is
    for (const auto& o : outlines)
      for (const auto& p : o.points) b.add(Eigen::Vector3d(p.x(), p.y(), 0));
  if (b.empty()) {
    b.add(Eigen::Vector3d(-1, -1, 0));
    b.add(Eigen::Vector3d(1, 1, 1));
  }
  const double ext = std::max({b.hi.x() - b.lo.x(), b.hi.y() - b.lo.y(), 1.0});
  const Eigen::Vector3d margin(0.04 * ext, 0.04 * ext, 0);
  b.lo -= margin;
  b.hi += margin;
  return b;
}

// A light grid every `step` metres between the ticks' grid lines (every `major`); none when its
// lines would be closer than 3 px.
void drawMinorGrid(Canvas& c, const Style& st, const Frame& f, double step, double major) {
  if (step <= 0 || (f.x1 - f.x0) / step > f.plot.w / 3 || (f.y1 - f.y0) / step > f.plot.h / 3) return;
  const Color col{0.92f, 0.92f, 0.92f, 1.f};
  const auto on_major = [&](double v) { return std::abs(v / major - std::round(v / major)) < 1e-6; };
  for (double x = std::ceil(f.x0 / step) * step; x <= f.x1; x += step)
    if (!on_major(x)) c.line({f.px(x), f.plot.y, 0}, {f.px(x), f.plot.bottom(), 0}, 0.6 * st.line, col);
  for (double y = std::ceil(f.y0 / step) * step; y <= f.y1; y += step)
    if (!on_major(y)) c.line({f.plot.x, f.py(y), 0}, {f.plot.right(), f.py(y), 0}, 0.6 * st.line, col);
}

}  // namespace

void drawTopView(Canvas& c, const Style& st, const SceneContent& s, const Rect& area,
                 const ViewOptions& opt) {
  const double top = area.y + headerHeight(c, st, s, area, opt);
  const std::vector<TopOutline> outlines = topOutlines(s, opt);
  const Bounds3 b = topBounds(s, outlines, opt);
  AxisSpec ax, ay;
  ax.label = "x [m]";
  ay.label = "y [m]";
  ay.ticks = niceTicks(b.lo.y(), b.hi.y(), 6);
  ay.step = niceStep(b.lo.y(), b.hi.y(), 6);
  const double left = leftMargin(st, ay) + st.pad;
  const double bottom = bottomMargin(st, ax) + st.pad * 0.5;
  Rect plot{area.x + left, top + st.pad, area.w - left - 2.5 * st.pad, area.bottom() - bottom - top - st.pad};
  plot.w = std::max(plot.w, 10.0);
  plot.h = std::max(plot.h, 10.0);
  // Equal scale in x and y: widen the range of the shorter side to fill the plot.
  const double xr = b.hi.x() - b.lo.x(), yr = b.hi.y() - b.lo.y();
  const double k = std::min(plot.w / xr, plot.h / yr);
  const double cx = (b.lo.x() + b.hi.x()) / 2, cy = (b.lo.y() + b.hi.y()) / 2;
  Frame f;
  f.plot = plot;
  f.x0 = cx - plot.w / k / 2;
  f.x1 = cx + plot.w / k / 2;
  f.y0 = cy - plot.h / k / 2;
  f.y1 = cy + plot.h / k / 2;
  const int nx = std::clamp(int(plot.w / (st.tick_font * 5)), 3, 10);
  const int ny = std::clamp(int(plot.h / (st.tick_font * 3)), 3, 10);
  // The same step on both axes keeps the grid square, as the scale is.
  double step = std::min(niceStep(f.x0, f.x1, nx), niceStep(f.y0, f.y1, ny));
  if ((f.x1 - f.x0) / step > plot.w / (st.tick_font * 3.2)) step = niceStep(f.x0, f.x1, nx);
  for (double v = std::ceil(f.x0 / step) * step; v <= f.x1 + 1e-9; v += step) ax.ticks.push_back(v);
  ay.ticks.clear();
  for (double v = std::ceil(f.y0 / step) * step; v <= f.y1 + 1e-9; v += step) ay.ticks.push_back(v);
  ax.step = ay.step = step;
  drawFrame(c, st, f, ax, ay);
  const Project proj = [&f](const Eigen::Vector3d& p) { return P{f.px(p.x()), f.py(p.y()), 0}; };
  c.setClip(plot);
  drawMinorGrid(c, st, f, opt.grid_step, step);
  const std::size_t drawn = std::count_if(outlines.begin(), outlines.end(), [](auto& o) { return !o.faint; });
  const double w = 1.3 * st.line * (drawn > 50 ? 0.45 : 1.0);
  for (const auto& o : outlines) {
    std::vector<P> outline;
    for (const auto& q : o.points) outline.push_back(proj(Eigen::Vector3d(q.x(), q.y(), 0)));
    const SceneObstacle& so = *o.obstacle;
    if (o.faint) {  // outside the band: a faint outline, so the floor plan stays readable
      c.polyline(outline, 0.6 * st.line, so.edge.withAlpha(0.18f), {}, true);
      continue;
    }
    c.polygon(outline, so.fill.withAlpha(std::min(1.f, so.fill.a * 1.6f)));
    c.polyline(outline, w, so.edge, dashFor(so.edge_style, w), true);
  }
  drawContentLines(c, st, s, proj);
  c.setClip(std::nullopt);
  drawLabels(c, st, s, proj, true);
}

namespace {

using V = Eigen::Vector3d;

// The perspective camera of the 3D view: the content's box (padded, a flat flight given some
// height, heights exaggerated up to 3× since flights are flat compared with their length; ticks
// stay true metres) seen from the view's azimuth and elevation with a 26° field of view.
struct Camera3d {
  Bounds3 b;
  double hext = 1, zs = 1, zc = 0;
  V dir, eye, weye;  // weye: the eye in world (unscaled) coordinates
  Eigen::Matrix4d vp;
  V scaled(const V& p) const { return V(p.x(), p.y(), zc + (p.z() - zc) * zs); }
  V ndc(const V& w) const {
    const Eigen::Vector4d q = vp * scaled(w).homogeneous();
    return V(q.x() / q.w(), q.y() / q.w(), q.z() / q.w());
  }
};

Camera3d makeCamera(const SceneContent& s, const ViewOptions& opt) {
  Camera3d cam;
  Bounds3& b = cam.b;
  b = contentBounds(s);
  cam.hext = std::max({b.hi.x() - b.lo.x(), b.hi.y() - b.lo.y(), 1.0});
  const double hext = cam.hext;
  b.lo -= V(0.03 * hext, 0.03 * hext, 0);
  b.hi += V(0.03 * hext, 0.03 * hext, 0);
  if (b.hi.z() - b.lo.z() < 0.05 * hext) {
    const double zc = (b.hi.z() + b.lo.z()) / 2;
    b.lo.z() = zc - 0.025 * hext;
    b.hi.z() = zc + 0.025 * hext;
  }
  cam.zs = std::clamp(0.3 * hext / (b.hi.z() - b.lo.z()), 1.0, 3.0);
  cam.zc = (b.lo.z() + b.hi.z()) / 2;
  const V ctr = cam.scaled((b.lo + b.hi) / 2);
  const double R = (cam.scaled(b.hi) - cam.scaled(b.lo)).norm() / 2;
  const double az = opt.azimuth_deg * kPi / 180, el = opt.elevation_deg * kPi / 180;
  cam.dir = V(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
  const double fov = 26 * kPi / 180;
  const double D = R / std::sin(fov / 2) * 1.05;
  cam.eye = ctr + cam.dir * D;
  cam.weye = V(cam.eye.x(), cam.eye.y(), cam.zc + (cam.eye.z() - cam.zc) / cam.zs);
  const V fwd = (ctr - cam.eye).normalized();
  const V side = fwd.cross(V::UnitZ()).normalized();
  const V up = side.cross(fwd);
  Eigen::Matrix4d view = Eigen::Matrix4d::Identity();
  view.block<1, 3>(0, 0) = side.transpose();
  view.block<1, 3>(1, 0) = up.transpose();
  view.block<1, 3>(2, 0) = -fwd.transpose();
  view(0, 3) = -side.dot(cam.eye);
  view(1, 3) = -up.dot(cam.eye);
  view(2, 3) = fwd.dot(cam.eye);
  const double n = std::max(0.05 * D, D - 1.5 * R), fr = D + 1.5 * R;
  const double t = 1.0 / std::tan(fov / 2);
  Eigen::Matrix4d proj = Eigen::Matrix4d::Zero();
  proj(0, 0) = t;
  proj(1, 1) = t;
  proj(2, 2) = -(fr + n) / (fr - n);
  proj(2, 3) = -2 * fr * n / (fr - n);
  proj(3, 2) = -1;
  cam.vp = proj * view;
  return cam;
}

// Fits the projected box into `avail`, leaving room for tick and axis labels: the projection to
// panel pixels (depth in NDC z).
Project fitToPanel(const Camera3d& cam, const Rect& avail) {
  const Bounds3& b = cam.b;
  double nx0 = 1e300, nx1 = -1e300, ny0 = 1e300, ny1 = -1e300;
  for (int k = 0; k < 8; ++k) {
    const V p = cam.ndc(V((k & 1) ? b.hi.x() : b.lo.x(), (k & 2) ? b.hi.y() : b.lo.y(), (k & 4) ? b.hi.z() : b.lo.z()));
    nx0 = std::min(nx0, p.x());
    nx1 = std::max(nx1, p.x());
    ny0 = std::min(ny0, p.y());
    ny1 = std::max(ny1, p.y());
  }
  const double k =
      std::min(avail.w / std::max(nx1 - nx0, 1e-9), std::max(avail.h, 10.0) / std::max(ny1 - ny0, 1e-9));
  const double ox = avail.x + avail.w / 2 - k * (nx0 + nx1) / 2;
  const double oy = avail.y + avail.h / 2 + k * (ny0 + ny1) / 2;
  return [cam, k, ox, oy](const V& w) {
    const auto p = cam.ndc(w);
    return P{ox + k * p.x(), oy - k * p.y(), p.z()};
  };
}

std::vector<double> ticksIn(double lo, double hi, double step) {
  std::vector<double> v;
  for (double x = std::ceil(lo / step - 1e-9) * step; x <= hi + 1e-9 * std::abs(step); x += step) v.push_back(x);
  return v;
}

// The back panes of matplotlib's 3D axes: which box faces are behind the content, and the ticks.
struct Panes {
  double x_back, x_front, y_back, y_front, z_floor, hstep, zstep;
  std::vector<double> xt, yt, zt;
  V wc;  // the box's centre
};

Panes layOutPanes(const Camera3d& cam, const Style& st, const Rect& avail) {
  const Bounds3& b = cam.b;
  Panes p;
  p.wc = (b.lo + b.hi) / 2;
  p.x_back = cam.weye.x() > p.wc.x() ? b.lo.x() : b.hi.x();
  p.x_front = p.x_back == b.lo.x() ? b.hi.x() : b.lo.x();
  p.y_back = cam.weye.y() > p.wc.y() ? b.lo.y() : b.hi.y();
  p.y_front = p.y_back == b.lo.y() ? b.hi.y() : b.lo.y();
  p.z_floor = b.lo.z();
  const int nt = std::clamp(int(avail.w / (st.tick_font * 7)), 3, 8);
  p.hstep = std::max(niceStep(b.lo.x(), b.hi.x(), nt), niceStep(b.lo.y(), b.hi.y(), nt));
  p.xt = ticksIn(b.lo.x(), b.hi.x(), p.hstep);
  p.yt = ticksIn(b.lo.y(), b.hi.y(), p.hstep);
  p.zstep = niceStep(b.lo.z(), b.hi.z(), 4);
  p.zt = ticksIn(b.lo.z(), b.hi.z(), p.zstep);
  return p;
}

// Floor and the two back walls with the metric grid, drawn first without depth.
void drawPanes(Canvas& c, const Style& st, const Bounds3& b, const Panes& p, const Project& prj) {
  auto quad = [&](const V& a, const V& b2, const V& c2, const V& d) {
    c.polygon({prj(a), prj(b2), prj(c2), prj(d)}, kPane);
    c.polyline({prj(a), prj(b2), prj(c2), prj(d)}, st.line * 0.8, kPaneEdge, {}, true);
  };
  const double zf = p.z_floor, xb = p.x_back, yb = p.y_back;
  quad(V(b.lo.x(), b.lo.y(), zf), V(b.hi.x(), b.lo.y(), zf), V(b.hi.x(), b.hi.y(), zf), V(b.lo.x(), b.hi.y(), zf));
  quad(V(xb, b.lo.y(), b.lo.z()), V(xb, b.hi.y(), b.lo.z()), V(xb, b.hi.y(), b.hi.z()), V(xb, b.lo.y(), b.hi.z()));
  quad(V(b.lo.x(), yb, b.lo.z()), V(b.hi.x(), yb, b.lo.z()), V(b.hi.x(), yb, b.hi.z()), V(b.lo.x(), yb, b.hi.z()));
  const double gw = st.line * 0.8;
  for (double x : p.xt) {
    c.line(prj(V(x, b.lo.y(), zf)), prj(V(x, b.hi.y(), zf)), gw, kPaneGrid);
    c.line(prj(V(x, yb, b.lo.z())), prj(V(x, yb, b.hi.z())), gw, kPaneGrid);
  }
  for (double y : p.yt) {
    c.line(prj(V(b.lo.x(), y, zf)), prj(V(b.hi.x(), y, zf)), gw, kPaneGrid);
    c.line(prj(V(xb, y, b.lo.z())), prj(V(xb, y, b.hi.z())), gw, kPaneGrid);
  }
  for (double z : p.zt) {
    c.line(prj(V(xb, b.lo.y(), z)), prj(V(xb, b.hi.y(), z)), gw, kPaneGrid);
    c.line(prj(V(b.lo.x(), yb, z)), prj(V(b.hi.x(), yb, z)), gw, kPaneGrid);
  }
}

// One axis from a to b2 with ticks along dimension `dim`, labels pushed `outward` far enough that
// their boxes clear the axis.
void drawAxis(Canvas& c, const Style& st, const Project& prj, const V& a, const V& b2, const V& outward,
              const std::vector<double>& ticks, int dim, double step, const std::string& label) {
  c.line(prj(a), prj(b2), st.line, colors::kBlack);
  double far = 0;
  P mid_out{0, 0, 0};
  for (double tv : ticks) {
    V p = a;
    p[dim] = tv;
    const P sp = prj(p), so = prj(p + outward);
    double dx = so.x - sp.x, dy = so.y - sp.y;
    const double len = std::max(std::hypot(dx, dy), 1e-9);
    dx /= len;
    dy /= len;
    c.line(sp, {sp.x + dx * st.pad * 0.8, sp.y + dy * st.pad * 0.8}, st.line, colors::kBlack);
    TextItem ti;
    ti.text = formatTick(tv, step);
    const TextExtent e = measureText(ti.text, st.tick_font);
    const double off = st.pad * 1.2 + 0.5 * (std::abs(dx) * e.width + std::abs(dy) * e.height());
    ti.x = sp.x + dx * off;
    ti.y = sp.y + dy * off;
    ti.size_px = st.tick_font;
    ti.h = HAlign::Center;
    ti.v = VAlign::Middle;
    c.text(ti);
    far = std::max(far, off + 0.5 * (std::abs(dx) * e.width + std::abs(dy) * e.height()));
    mid_out = {dx, dy, 0};
  }
  const P sm = prj((a + b2) / 2);
  TextItem tl;
  tl.text = label;
  const TextExtent e = measureText(label, st.label_font);
  const double off = far + st.pad * 0.8 + 0.5 * (std::abs(mid_out.x) * e.width + std::abs(mid_out.y) * e.height());
  tl.x = sm.x + mid_out.x * off;
  tl.y = sm.y + mid_out.y * off;
  tl.size_px = st.label_font;
  tl.h = HAlign::Center;
  tl.v = VAlign::Middle;
  c.text(tl);
}

// x and y along the front floor edges, z on the side corner further left on screen.
void drawAxes(Canvas& c, const Style& st, const Camera3d& cam, const Panes& p, const Project& prj) {
  const Bounds3& b = cam.b;
  const double hext = cam.hext, zf = p.z_floor;
  const double oy_sign = p.y_front > p.wc.y() ? 1 : -1, ox_sign = p.x_front > p.wc.x() ? 1 : -1;
  drawAxis(c, st, prj, V(b.lo.x(), p.y_front, zf), V(b.hi.x(), p.y_front, zf), V(0, oy_sign * 0.05 * hext, 0), p.xt,
           0, p.hstep, "x [m]");
  drawAxis(c, st, prj, V(p.x_front, b.lo.y(), zf), V(p.x_front, b.hi.y(), zf), V(ox_sign * 0.05 * hext, 0, 0), p.yt,
           1, p.hstep, "y [m]");
  const V side1(p.x_front, p.y_back, 0), side2(p.x_back, p.y_front, 0);
  const V corner = prj(V(side1.x(), side1.y(), zf)).x < prj(V(side2.x(), side2.y(), zf)).x ? side1 : side2;
  const V zout = (V(corner.x() - p.wc.x(), corner.y() - p.wc.y(), 0)).normalized() * 0.05 * hext;
  drawAxis(c, st, prj, V(corner.x(), corner.y(), b.lo.z()), V(corner.x(), corner.y(), b.hi.z()), zout, p.zt, 2,
           p.zstep, "z [m]");
}

// Translucent obstacle faces, back to front (NDC z grows with distance), shaded by a light from
// behind the camera; then the edges: those of faces turned towards the camera dark, hidden ones
// faint.
void drawObstacles3d(Canvas& c, const Style& st, const SceneContent& s, const Camera3d& cam, const Project& prj) {
  struct Tri {
    P a, b, c;
    Color col;
    double depth;
  };
  std::vector<Tri> tris;
  const V light = (cam.dir + V(0.3, 0.2, 1.6)).normalized();
  for (const auto& o : s.obstacles) {
    for (std::size_t i = 0; i < o.hull.triangles.size(); ++i) {
      const auto& tr = o.hull.triangles[i];
      const double shade = 0.6 + 0.4 * std::max(0.0, o.hull.normals[i].dot(light));
      const Color col{float(o.fill.r * shade), float(o.fill.g * shade), float(o.fill.b * shade), o.fill.a};
      const P a = prj(o.hull.vertices[tr[0]]), b2 = prj(o.hull.vertices[tr[1]]), c2 = prj(o.hull.vertices[tr[2]]);
      tris.push_back({a, b2, c2, col, (a.z + b2.z + c2.z) / 3});
    }
  }
  std::stable_sort(tris.begin(), tris.end(), [](const Tri& x, const Tri& y) { return x.depth > y.depth; });
  c.setDepth(DepthMode::Translucent);
  for (const auto& tr : tris) c.triangle(tr.a, tr.b, tr.c, tr.col);
  // Maps with hundreds of hulls would turn black with full-width edges.
  const double thin = s.obstacles.size() > 50 ? 0.45 : 1.0;
  for (const auto& o : s.obstacles) {
    auto facing = [&](int f) {
      const auto& v = o.hull.vertices[o.hull.triangles[f][0]];
      return o.hull.normals[f].dot(cam.weye - v) > 0;
    };
    for (const auto& e : o.hull.edges) {
      const bool f0 = facing(e.face0), f1 = facing(e.face1);
      if (e.silhouette && f0 == f1) continue;  // inside the round side's outline: no line there
      const bool front = f0 || f1;
      const double w = (front ? 1.3 : 0.8) * st.line * thin;
      const Color col = front ? o.edge : o.edge.withAlpha(0.35f);
      c.line(prj(o.hull.vertices[e.a]), prj(o.hull.vertices[e.b]), w, col, dashFor(o.edge_style, w));
    }
  }
}

}  // namespace

namespace {

// The content with its obstacles cut to the view's frame and below its cut (those with nothing
// left dropped).
SceneContent cutContent(const SceneContent& s, const ViewOptions& opt) {
  if (!opt.frame && !opt.cut_above) return s;
  ClipBox box;
  if (opt.frame) {
    box.lo.head<2>() = opt.frame->first;
    box.hi.head<2>() = opt.frame->second;
  }
  if (opt.cut_above) box.hi.z() = *opt.cut_above;
  SceneContent out = s;
  out.obstacles.clear();
  for (const auto& o : s.obstacles) {
    SceneObstacle c = o;
    c.hull = clippedObstacleHull(o.source, o.hull, box);
    if (!c.hull.vertices.empty()) out.obstacles.push_back(std::move(c));
  }
  if (opt.cut_above)  // a label on an obstacle's top moves down to its cut top
    for (auto& l : out.labels) l.position.z() = std::min(l.position.z(), *opt.cut_above);
  return out;
}

// Whether the segment a -> b passes through the hull's inside (a outside it).
bool crosses(const DrawHull& h, const V& a, const V& b) {
  double t0 = 0, t1 = 1;
  for (std::size_t i = 0; i < h.triangles.size() && t0 < t1; ++i) {
    const V& n = h.normals[i];
    const double num = n.dot(h.vertices[h.triangles[i][0]] - a), den = n.dot(b - a);
    if (std::abs(den) < 1e-12) {
      if (num < 0) return false;
    } else if (den > 0) {
      t1 = std::min(t1, num / den);
    } else {
      t0 = std::max(t0, num / den);
    }
  }
  return t1 - t0 > 1e-9;
}

}  // namespace

double hiddenPathShare(const SceneContent& scene, const ViewOptions& opt) {
  const SceneContent s = cutContent(scene, opt);
  const Camera3d cam = makeCamera(s, opt);
  int points = 0, hidden = 0;
  for (const auto& p : s.paths) {
    // Up to 200 points a path: enough for a share to 1 %, cheap for maps of hundreds of hulls.
    const std::size_t every = std::max<std::size_t>(1, p.points.size() / 200);
    for (std::size_t i = 0; i < p.points.size(); i += every) {
      int layers = 0;
      for (const auto& o : s.obstacles)
        if (layers < 2 && crosses(o.hull, p.points[i], cam.weye)) ++layers;
      ++points;
      hidden += layers >= 2;
    }
  }
  return points == 0 ? 0.0 : double(hidden) / points;
}

void drawPerspectiveView(Canvas& c, const Style& st, const SceneContent& scene, const Rect& area,
                         const ViewOptions& opt) {
  const SceneContent s = cutContent(scene, opt);
  const RasterScope raster(c, area);  // depth-tested 3D: an image in vector output
  const double top = area.y + headerHeight(c, st, s, area, opt);
  const Camera3d cam = makeCamera(s, opt);
  const double mx = st.tick_font * 5.0, my = st.tick_font * 3.2;
  const Rect avail{area.x + mx, top + st.pad, area.w - 2 * mx, area.bottom() - top - st.pad - my};
  const Project prj = fitToPanel(cam, avail);
  const Panes panes = layOutPanes(cam, st, avail);
  c.setDepth(DepthMode::None);
  drawPanes(c, st, cam.b, panes, prj);
  drawAxes(c, st, cam, panes, prj);
  c.setDepth(DepthMode::Opaque);  // opaque content with depth
  drawContentLines(c, st, s, prj);
  drawObstacles3d(c, st, s, cam, prj);
  c.setDepth(DepthMode::None);
  drawLabels(c, st, s, prj, false);
}

}  // namespace vleader::render::detail
