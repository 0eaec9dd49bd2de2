#include "views.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <functional>
#include <numeric>
#include "vleader/common/constants.hpp"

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

Bounds3 contentBounds(const SceneContent& s) {
  Bounds3 b;
  for (const auto& o : s.obstacles)
    for (const auto& v : o.hull.vertices) b.add(v);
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
  if (b.empty()) {
    b.add(Eigen::Vector3d(-1, -1, 0));
    b.add(Eigen::Vector3d(1, 1, 1));
  }
  return b;
}

// Andrew's monotone chain; counter-clockwise.
std::vector<Eigen::Vector2d> hull2d(std::vector<Eigen::Vector2d> pts) {
  std::sort(pts.begin(), pts.end(), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  if (pts.size() < 3) return pts;
  std::vector<Eigen::Vector2d> h(2 * pts.size());
  std::size_t k = 0;
  auto cross = [](const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x();
  };
  for (std::size_t i = 0; i < pts.size(); ++i) {
    while (k >= 2 && cross(h[k - 2], h[k - 1], pts[i]) <= 0) --k;
    h[k++] = pts[i];
  }
  for (std::size_t i = pts.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && cross(h[k - 2], h[k - 1], pts[i - 1]) <= 0) --k;
    h[k++] = pts[i - 1];
  }
  h.resize(k - 1);
  return h;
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

void drawTopView(Canvas& c, const Style& st, const SceneContent& s, const Rect& area,
                 const ViewOptions& opt) {
  const double top = area.y + headerHeight(c, st, s, area, opt);
  Bounds3 b = contentBounds(s);
  const double ext = std::max({b.hi.x() - b.lo.x(), b.hi.y() - b.lo.y(), 1.0});
  const Eigen::Vector3d margin(0.04 * ext, 0.04 * ext, 0);
  b.lo -= margin;
  b.hi += margin;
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
  // Lower obstacles first, so a tall one is seen on top of a low one.
  std::vector<std::size_t> order(s.obstacles.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b2) {
    return bounds(s.obstacles[a].source).max.z() < bounds(s.obstacles[b2].source).max.z();
  });
  for (std::size_t i : order) {
    const auto& o = s.obstacles[i];
    std::vector<P> outline;
    if (o.source.shape == ObstacleShape::Sphere) {
      outline = projectAll(circlePoints(o.source.center, o.source.radius, 64), proj);
    } else {
      std::vector<Eigen::Vector2d> pts;
      for (const auto& v : o.hull.vertices) pts.push_back(v.head<2>());
      for (const auto& q : hull2d(pts)) outline.push_back(proj(Eigen::Vector3d(q.x(), q.y(), 0)));
    }
    if (outline.size() < 3) continue;
    c.polygon(outline, o.fill.withAlpha(std::min(1.f, o.fill.a * 1.6f)));
    const double w = 1.3 * st.line * (s.obstacles.size() > 50 ? 0.45 : 1.0);
    c.polyline(outline, w, o.edge, dashFor(o.edge_style, w), true);
  }
  drawContentLines(c, st, s, proj);
  c.setClip(std::nullopt);
  drawLabels(c, st, s, proj, true);
}

void drawPerspectiveView(Canvas& c, const Style& st, const SceneContent& s, const Rect& area,
                         const ViewOptions& opt) {
  const double top = area.y + headerHeight(c, st, s, area, opt);
  Bounds3 b = contentBounds(s);
  const double hext = std::max({b.hi.x() - b.lo.x(), b.hi.y() - b.lo.y(), 1.0});
  b.lo -= Eigen::Vector3d(0.03 * hext, 0.03 * hext, 0);
  b.hi += Eigen::Vector3d(0.03 * hext, 0.03 * hext, 0);
  if (b.hi.z() - b.lo.z() < 0.05 * hext) {
    const double zc = (b.hi.z() + b.lo.z()) / 2;
    b.lo.z() = zc - 0.025 * hext;
    b.hi.z() = zc + 0.025 * hext;
  }
  const double zr = b.hi.z() - b.lo.z();
  // Flights are flat compared with their length: exaggerate height (ticks stay true metres).
  const double zs = std::clamp(0.3 * hext / zr, 1.0, 3.0);
  const double zc = (b.lo.z() + b.hi.z()) / 2;
  auto scaled = [&](const Eigen::Vector3d& p) {
    return Eigen::Vector3d(p.x(), p.y(), zc + (p.z() - zc) * zs);
  };
  const Eigen::Vector3d ctr = scaled((b.lo + b.hi) / 2);
  const double R = (scaled(b.hi) - scaled(b.lo)).norm() / 2;
  const double az = opt.azimuth_deg * kPi / 180, el = opt.elevation_deg * kPi / 180;
  const Eigen::Vector3d dir(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
  const double fov = 26 * kPi / 180;
  const double D = R / std::sin(fov / 2) * 1.05;
  const Eigen::Vector3d eye = ctr + dir * D;
  const Eigen::Vector3d fwd = (ctr - eye).normalized();
  const Eigen::Vector3d side = fwd.cross(Eigen::Vector3d::UnitZ()).normalized();
  const Eigen::Vector3d up = side.cross(fwd);
  Eigen::Matrix4d view = Eigen::Matrix4d::Identity();
  view.block<1, 3>(0, 0) = side.transpose();
  view.block<1, 3>(1, 0) = up.transpose();
  view.block<1, 3>(2, 0) = -fwd.transpose();
  view(0, 3) = -side.dot(eye);
  view(1, 3) = -up.dot(eye);
  view(2, 3) = fwd.dot(eye);
  const double n = std::max(0.05 * D, D - 1.5 * R), fr = D + 1.5 * R;
  const double t = 1.0 / std::tan(fov / 2);
  Eigen::Matrix4d proj = Eigen::Matrix4d::Zero();
  proj(0, 0) = t;
  proj(1, 1) = t;
  proj(2, 2) = -(fr + n) / (fr - n);
  proj(2, 3) = -2 * fr * n / (fr - n);
  proj(3, 2) = -1;
  const Eigen::Matrix4d vp = proj * view;
  auto ndc = [&](const Eigen::Vector3d& w) {
    const Eigen::Vector4d q = vp * scaled(w).homogeneous();
    return Eigen::Vector3d(q.x() / q.w(), q.y() / q.w(), q.z() / q.w());
  };
  // Fit the projected box into the panel, leaving room for tick and axis labels.
  std::vector<Eigen::Vector3d> corners;
  for (int k = 0; k < 8; ++k)
    corners.emplace_back((k & 1) ? b.hi.x() : b.lo.x(), (k & 2) ? b.hi.y() : b.lo.y(),
                         (k & 4) ? b.hi.z() : b.lo.z());
  double nx0 = 1e300, nx1 = -1e300, ny0 = 1e300, ny1 = -1e300;
  for (const auto& q : corners) {
    const auto p = ndc(q);
    nx0 = std::min(nx0, p.x());
    nx1 = std::max(nx1, p.x());
    ny0 = std::min(ny0, p.y());
    ny1 = std::max(ny1, p.y());
  }
  const double mx = st.tick_font * 5.0, my = st.tick_font * 3.2;
  const Rect avail{area.x + mx, top + st.pad, area.w - 2 * mx, area.bottom() - top - st.pad - my};
  const double k =
      std::min(avail.w / std::max(nx1 - nx0, 1e-9), std::max(avail.h, 10.0) / std::max(ny1 - ny0, 1e-9));
  const double ox = avail.x + avail.w / 2 - k * (nx0 + nx1) / 2;
  const double oy = avail.y + avail.h / 2 + k * (ny0 + ny1) / 2;
  const Project prj = [&](const Eigen::Vector3d& w) {
    const auto p = ndc(w);
    return P{ox + k * p.x(), oy - k * p.y(), p.z()};
  };

  // Back panes with the metric grid (matplotlib's 3D axes), drawn first without depth.
  const Eigen::Vector3d wc = (b.lo + b.hi) / 2;
  const Eigen::Vector3d weye = Eigen::Vector3d(eye.x(), eye.y(), zc + (eye.z() - zc) / zs);
  const double x_back = weye.x() > wc.x() ? b.lo.x() : b.hi.x(),
               x_front = x_back == b.lo.x() ? b.hi.x() : b.lo.x();
  const double y_back = weye.y() > wc.y() ? b.lo.y() : b.hi.y(),
               y_front = y_back == b.lo.y() ? b.hi.y() : b.lo.y();
  const double z_floor = b.lo.z();
  const int nt = std::clamp(int(avail.w / (st.tick_font * 7)), 3, 8);
  const double hstep = std::max(niceStep(b.lo.x(), b.hi.x(), nt), niceStep(b.lo.y(), b.hi.y(), nt));
  auto ticksIn = [](double lo, double hi, double step) {
    std::vector<double> v;
    for (double x = std::ceil(lo / step - 1e-9) * step; x <= hi + 1e-9 * std::abs(step); x += step)
      v.push_back(x);
    return v;
  };
  const std::vector<double> xt = ticksIn(b.lo.x(), b.hi.x(), hstep), yt = ticksIn(b.lo.y(), b.hi.y(), hstep);
  const double zstep = niceStep(b.lo.z(), b.hi.z(), 4);
  const std::vector<double> zt = ticksIn(b.lo.z(), b.hi.z(), zstep);
  using V = Eigen::Vector3d;
  auto quad = [&](const V& a, const V& b2, const V& c2, const V& d) {
    c.polygon({prj(a), prj(b2), prj(c2), prj(d)}, kPane);
    c.polyline({prj(a), prj(b2), prj(c2), prj(d)}, st.line * 0.8, kPaneEdge, {}, true);
  };
  c.setDepth(DepthMode::None);
  quad(V(b.lo.x(), b.lo.y(), z_floor), V(b.hi.x(), b.lo.y(), z_floor), V(b.hi.x(), b.hi.y(), z_floor),
       V(b.lo.x(), b.hi.y(), z_floor));
  quad(V(x_back, b.lo.y(), b.lo.z()), V(x_back, b.hi.y(), b.lo.z()), V(x_back, b.hi.y(), b.hi.z()),
       V(x_back, b.lo.y(), b.hi.z()));
  quad(V(b.lo.x(), y_back, b.lo.z()), V(b.hi.x(), y_back, b.lo.z()), V(b.hi.x(), y_back, b.hi.z()),
       V(b.lo.x(), y_back, b.hi.z()));
  const double gw = st.line * 0.8;
  for (double x : xt) {
    c.line(prj(V(x, b.lo.y(), z_floor)), prj(V(x, b.hi.y(), z_floor)), gw, kPaneGrid);
    c.line(prj(V(x, y_back, b.lo.z())), prj(V(x, y_back, b.hi.z())), gw, kPaneGrid);
  }
  for (double y : yt) {
    c.line(prj(V(b.lo.x(), y, z_floor)), prj(V(b.hi.x(), y, z_floor)), gw, kPaneGrid);
    c.line(prj(V(x_back, y, b.lo.z())), prj(V(x_back, y, b.hi.z())), gw, kPaneGrid);
  }
  for (double z : zt) {
    c.line(prj(V(x_back, b.lo.y(), z)), prj(V(x_back, b.hi.y(), z)), gw, kPaneGrid);
    c.line(prj(V(b.lo.x(), y_back, z)), prj(V(b.hi.x(), y_back, z)), gw, kPaneGrid);
  }
  // Axes with ticks along the front floor edges and one vertical edge.
  const P screen_ctr = prj(wc);
  auto axis = [&](const V& a, const V& b2, const V& outward, const std::vector<double>& ticks, int dim,
                  double step, const std::string& label) {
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
      // Push the label out far enough that its box clears the axis in the outward direction.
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
    const V m = (a + b2) / 2;
    const P sm = prj(m);
    TextItem tl;
    tl.text = label;
    const TextExtent e = measureText(label, st.label_font);
    const double off =
        far + st.pad * 0.8 + 0.5 * (std::abs(mid_out.x) * e.width + std::abs(mid_out.y) * e.height());
    tl.x = sm.x + mid_out.x * off;
    tl.y = sm.y + mid_out.y * off;
    tl.size_px = st.label_font;
    tl.h = HAlign::Center;
    tl.v = VAlign::Middle;
    c.text(tl);
  };
  const double oy_sign = y_front > wc.y() ? 1 : -1, ox_sign = x_front > wc.x() ? 1 : -1;
  axis(V(b.lo.x(), y_front, z_floor), V(b.hi.x(), y_front, z_floor), V(0, oy_sign * 0.05 * hext, 0), xt, 0,
       hstep, "x [m]");
  axis(V(x_front, b.lo.y(), z_floor), V(x_front, b.hi.y(), z_floor), V(ox_sign * 0.05 * hext, 0, 0), yt, 1,
       hstep, "y [m]");
  // z on the side corner that is further left on screen.
  const V side1(x_front, y_back, 0), side2(x_back, y_front, 0);
  const V zc_corner =
      prj(V(side1.x(), side1.y(), z_floor)).x < prj(V(side2.x(), side2.y(), z_floor)).x ? side1 : side2;
  const V zout = (V(zc_corner.x() - wc.x(), zc_corner.y() - wc.y(), 0)).normalized() * 0.05 * hext;
  axis(V(zc_corner.x(), zc_corner.y(), b.lo.z()), V(zc_corner.x(), zc_corner.y(), b.hi.z()), zout, zt, 2,
       zstep, "z [m]");
  (void)screen_ctr;

  // Opaque content with depth.
  c.setDepth(DepthMode::Opaque);
  drawContentLines(c, st, s, prj);

  // Translucent obstacle faces, back to front (NDC z grows with distance).
  struct Tri {
    P a, b, c;
    Color col;
    double depth;
  };
  std::vector<Tri> tris;
  const Eigen::Vector3d light = (dir + Eigen::Vector3d(0.3, 0.2, 1.6)).normalized();
  for (const auto& o : s.obstacles) {
    for (std::size_t i = 0; i < o.hull.triangles.size(); ++i) {
      const auto& tr = o.hull.triangles[i];
      const double shade = 0.6 + 0.4 * std::max(0.0, o.hull.normals[i].dot(light));
      const Color col{float(o.fill.r * shade), float(o.fill.g * shade), float(o.fill.b * shade), o.fill.a};
      const P a = prj(o.hull.vertices[tr[0]]), b2 = prj(o.hull.vertices[tr[1]]),
              c2 = prj(o.hull.vertices[tr[2]]);
      tris.push_back({a, b2, c2, col, (a.z + b2.z + c2.z) / 3});
    }
  }
  std::stable_sort(tris.begin(), tris.end(), [](const Tri& x, const Tri& y) { return x.depth > y.depth; });
  c.setDepth(DepthMode::Translucent);
  for (const auto& tr : tris) c.triangle(tr.a, tr.b, tr.c, tr.col);
  // Edges: those of faces turned towards the camera dark, hidden ones faint.
  for (const auto& o : s.obstacles) {
    auto facing = [&](int f) {
      const auto& v = o.hull.vertices[o.hull.triangles[f][0]];
      return o.hull.normals[f].dot(weye - v) > 0;
    };
    for (const auto& e : o.hull.edges) {
      const bool front = facing(e.face0) || facing(e.face1);
      // Maps with hundreds of hulls would turn black with full-width edges.
      const double thin = s.obstacles.size() > 50 ? 0.45 : 1.0;
      const double w = (front ? 1.3 : 0.8) * st.line * thin;
      const Color col = front ? o.edge : o.edge.withAlpha(0.35f);
      c.line(prj(o.hull.vertices[e.a]), prj(o.hull.vertices[e.b]), w, col, dashFor(o.edge_style, w));
    }
  }
  c.setDepth(DepthMode::None);
  drawLabels(c, st, s, prj, false);
}

}  // namespace vleader::render::detail
