#include "vleader/render/plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "canvas.hpp"
#include "layout.hpp"
#include "plot_internal.hpp"
#include "vector_writer.hpp"
#include "views.hpp"

namespace vleader::render {

Color colors::series(int i) {
  static const Color palette[] = {{0.12f, 0.47f, 0.71f, 1.f}, {1.00f, 0.50f, 0.05f, 1.f},
                                  {0.17f, 0.63f, 0.17f, 1.f}, {0.84f, 0.15f, 0.16f, 1.f},
                                  {0.58f, 0.40f, 0.74f, 1.f}, {0.55f, 0.34f, 0.29f, 1.f},
                                  {0.89f, 0.47f, 0.76f, 1.f}, {0.50f, 0.50f, 0.50f, 1.f},
                                  {0.74f, 0.74f, 0.13f, 1.f}, {0.09f, 0.75f, 0.81f, 1.f}};
  return palette[((i % 10) + 10) % 10];
}

double niceStep(double lo, double hi, int target) {
  if (!(hi > lo)) {
    const double m = std::max(std::abs(lo), 1.0);
    lo -= 0.5 * m;
    hi += 0.5 * m;
  }
  target = std::max(target, 2);
  const double raw = (hi - lo) / (target - 1);
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  const double f = raw / mag;
  const double nice = f < 1.5 ? 1 : f < 3 ? 2 : f < 7 ? 5 : 10;
  return nice * mag;
}

std::vector<double> niceTicks(double lo, double hi, int target) {
  if (!std::isfinite(lo) || !std::isfinite(hi)) return {};
  if (lo > hi) std::swap(lo, hi);
  const double step = niceStep(lo, hi, target);
  if (!(hi > lo)) {
    const double m = std::max(std::abs(lo), 1.0);
    lo -= 0.5 * m;
    hi += 0.5 * m;
  }
  const double first = std::floor(lo / step + 1e-9) * step, last = std::ceil(hi / step - 1e-9) * step;
  std::vector<double> out;
  for (int i = 0; first + i * step <= last + step * 1e-6 && i < 1000; ++i) {
    double v = first + i * step;
    if (std::abs(v) < step * 1e-9) v = 0;  // no "-0" or 1e-17
    out.push_back(v);
  }
  return out;
}

std::string formatTick(double value, double step) {
  int decimals = 0;
  if (step > 0 && step < 1) decimals = std::min(9, int(std::ceil(-std::log10(step) - 1e-9)));
  // 0.25 needs two decimals although log10 says one.
  while (decimals < 9) {
    const double scaled = step * std::pow(10.0, decimals);
    if (std::abs(scaled - std::round(scaled)) < 1e-6 * std::max(1.0, scaled)) break;
    ++decimals;
  }
  if (std::abs(value) < std::pow(10.0, -decimals) / 2) value = 0;
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, value);
  std::string s = buf;
  if (s.rfind("-0", 0) == 0 && std::strtod(s.c_str(), nullptr) == 0) s = s.substr(1);
  if (s.size() > 0 && s[0] == '-') s = "\u2212" + s.substr(1);  // a real minus sign
  return s;
}

BoxStats boxStats(std::vector<double> v, double whisker) {
  BoxStats b;
  v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return !std::isfinite(x); }), v.end());
  if (v.empty()) return b;
  std::sort(v.begin(), v.end());
  auto q = [&](double p) {
    const double pos = p * (v.size() - 1);
    const std::size_t i = std::size_t(std::floor(pos));
    const double fr = pos - i;
    return i + 1 < v.size() ? v[i] * (1 - fr) + v[i + 1] * fr : v[i];
  };
  b.q1 = q(0.25);
  b.median = q(0.5);
  b.q3 = q(0.75);
  const double iqr = b.q3 - b.q1;
  const double lo = b.q1 - whisker * iqr, hi = b.q3 + whisker * iqr;
  b.whisker_low = b.q1;
  b.whisker_high = b.q3;
  for (double x : v) {
    if (x < lo || x > hi) {
      b.outliers.push_back(x);
    } else {
      b.whisker_low = std::min(b.whisker_low, x);
      b.whisker_high = std::max(b.whisker_high, x);
    }
  }
  return b;
}

namespace detail {
namespace {

std::vector<double> ticksWithin(double lo, double hi, int target, double& step) {
  step = niceStep(lo, hi, target);
  std::vector<double> out;
  for (double v = std::ceil(lo / step - 1e-9) * step; v <= hi + step * 1e-9; v += step)
    out.push_back(std::abs(v) < step * 1e-9 ? 0.0 : v);
  return out;
}

std::vector<LegendItem> seriesLegend(const std::vector<Series>& series) {
  std::vector<LegendItem> items;
  for (const auto& s : series) {
    if (s.label.empty()) continue;
    LegendItem it;
    it.kind = LegendItem::Line;
    it.label = s.label;
    it.color = s.color;
    it.style = s.style;
    it.marker = s.marker;
    it.width = s.width_px;
    items.push_back(it);
  }
  return items;
}

// The data's extent over finite samples (x from p.x_range when given); unit ranges when empty.
void dataExtent(const LinePlot& p, double& x0, double& x1, double& y0, double& y1) {
  x0 = std::numeric_limits<double>::infinity(), x1 = -x0, y0 = x0, y1 = -x0;
  for (const auto& s : p.series) {
    for (std::size_t i = 0; i < std::min(s.x.size(), s.y.size()); ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) continue;
      x0 = std::min(x0, s.x[i]);
      x1 = std::max(x1, s.x[i]);
      y0 = std::min(y0, s.y[i]);
      y1 = std::max(y1, s.y[i]);
    }
  }
  if (!std::isfinite(x0)) x0 = 0, x1 = 1, y0 = 0, y1 = 1;
  if (p.x_range) x0 = p.x_range->first, x1 = p.x_range->second;
  if (x1 <= x0) x1 = x0 + 1;
}

// The series as polylines (a non-finite sample is a gap in the line), with their markers.
void drawSeries(Canvas& c, const Style& st, const LinePlot& p, const Frame& f) {
  for (const auto& s : p.series) {
    std::vector<P> pts;
    const double w = s.width_px * st.line;
    auto flush = [&]() {
      c.polyline(pts, w, s.color, dashFor(s.style, w));
      pts.clear();
    };
    for (std::size_t i = 0; i < std::min(s.x.size(), s.y.size()); ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) {
        flush();
        continue;
      }
      pts.push_back({f.px(s.x[i]), f.py(s.y[i])});
      if (s.marker != MarkerShape::None) c.marker(s.marker, pts.back(), 0.7 * st.tick_font, s.color);
    }
    flush();
  }
}

// Labels of the vertical lines; labels of nearby lines would overlap, so each goes to the first
// row where it fits.
void drawLineLabels(Canvas& c, const Style& st, const LinePlot& p, const Frame& f) {
  std::vector<double> row_end;
  for (const auto& v : p.vertical_lines) {
    if (v.x < f.x0 || v.x > f.x1 || v.label.empty()) continue;
    TextItem t;
    t.text = v.label;
    const double w = measureText(t.text, st.note_font).width;
    t.x = f.px(v.x) + st.pad * 0.4;
    bool right = t.x + w > f.plot.right();
    if (right) t.x = f.px(v.x) - st.pad * 0.4;
    const double x_begin = right ? t.x - w : t.x;
    std::size_t row = 0;
    while (row < row_end.size() && row_end[row] > x_begin - st.pad) ++row;
    if (row == row_end.size()) row_end.push_back(0);
    row_end[row] = right ? t.x : t.x + w;
    t.h = right ? HAlign::Right : HAlign::Left;
    t.y = f.plot.y + st.pad * 0.4 + row * st.note_font * 1.3;
    t.size_px = st.note_font;
    t.color = v.color;
    t.v = VAlign::Top;
    c.text(t);
  }
}

}  // namespace

void drawLinePlot(Canvas& c, const Style& st, const LinePlot& p, const Rect& area) {
  double top = area.y + title(c, st, p.title, area);
  const auto legend = p.legend ? seriesLegend(p.series) : std::vector<LegendItem>{};
  top += legendStrip(c, st, legend, area.x + st.pad, top, area.w - 2 * st.pad, true);
  double x0, x1, y0, y1;
  dataExtent(p, x0, x1, y0, y1);
  AxisSpec ax, ay;
  ax.label = p.x_label;
  ay.label = p.y_label;
  Frame f;
  f.x0 = x0;
  f.x1 = x1;
  if (p.y_range) {
    f.y0 = p.y_range->first;
    f.y1 = p.y_range->second;
  } else if (y1 <= y0) {
    const double m = std::max(std::abs(y0), 1.0) * 0.5;
    y0 -= m;
    y1 += m;
  }
  const double plot_h_guess = area.bottom() - top - bottomMargin(st, ax);
  const int ny = std::clamp(int(plot_h_guess / (st.tick_font * 3)), 3, 8);
  if (!p.y_range) {
    // Axis ends on ticks, a little headroom above peaks; start at 0 for data close to it.
    if (y0 >= 0 && y0 < 0.3 * (y1 - y0)) y0 = 0;
    const double head = 0.03 * (y1 - y0);
    const double step = niceStep(y0, y1 + head, ny);
    f.y0 = std::floor(y0 / step + 1e-9) * step;
    f.y1 = std::ceil((y1 + head) / step - 1e-9) * step;
  }
  ay.ticks = ticksWithin(f.y0, f.y1, ny, ay.step);
  const double left = leftMargin(st, ay) + st.pad;
  const double bottom = bottomMargin(st, ax) + st.pad * 0.5;
  f.plot = {area.x + left, top + st.pad, area.w - left - 3 * st.pad, area.bottom() - bottom - top - st.pad};
  f.plot.w = std::max(f.plot.w, 10.0);
  f.plot.h = std::max(f.plot.h, 10.0);
  const int nx = std::clamp(int(f.plot.w / (st.tick_font * 5)), 3, 10);
  ax.ticks = ticksWithin(f.x0, f.x1, nx, ax.step);
  drawFrame(c, st, f, ax, ay);
  c.setClip(f.plot);
  for (const auto& v : p.vertical_lines) {
    if (v.x < f.x0 || v.x > f.x1) continue;
    const double w = 1.2 * st.line;
    c.line({f.px(v.x), f.plot.y}, {f.px(v.x), f.plot.bottom()}, w, v.color, dashFor(v.style, w));
  }
  drawSeries(c, st, p, f);
  c.setClip(std::nullopt);
  drawLineLabels(c, st, p, f);
}

void drawBoxPlot(Canvas& c, const Style& st, const BoxPlot& p, const Rect& area) {
  const double top = area.y + title(c, st, p.title, area);
  std::vector<BoxStats> stats;
  double y0 = std::numeric_limits<double>::infinity(), y1 = -y0;
  for (const auto& g : p.groups) {
    stats.push_back(boxStats(g.values, p.whisker));
    for (double v : g.values)
      if (std::isfinite(v)) y0 = std::min(y0, v), y1 = std::max(y1, v);
  }
  if (!std::isfinite(y0)) y0 = 0, y1 = 1;
  if (y1 <= y0) y0 -= 0.5, y1 += 0.5;
  Frame f;
  f.x0 = 0.4;
  f.x1 = p.groups.size() + 0.6;
  if (p.y_range) {
    f.y0 = p.y_range->first;
    f.y1 = p.y_range->second;
  } else {
    f.y0 = y0 - 0.06 * (y1 - y0);
    f.y1 = y1 + 0.06 * (y1 - y0);
  }
  AxisSpec ax, ay;
  ax.label = p.x_label;
  ay.label = p.y_label;
  for (std::size_t i = 0; i < p.groups.size(); ++i) {
    ax.ticks.push_back(double(i + 1));
    ax.tick_labels.push_back(p.groups[i].label);
  }
  const int ny = std::clamp(int((area.bottom() - top) / (st.tick_font * 3)), 3, 8);
  ay.ticks = ticksWithin(f.y0, f.y1, ny, ay.step);
  const double left = leftMargin(st, ay) + st.pad;
  const double bottom = bottomMargin(st, ax) + st.pad * 0.5;
  f.plot = {area.x + left, top + st.pad, area.w - left - 3 * st.pad, area.bottom() - bottom - top - st.pad};
  drawFrame(c, st, f, ax, ay, false);
  c.setClip(f.plot);
  const double lw = 1.3 * st.line;
  for (std::size_t i = 0; i < stats.size(); ++i) {
    if (p.groups[i].values.empty()) continue;
    const auto& b = stats[i];
    const double x = double(i + 1), hw = 0.25;
    const Dash dash = dashFor(LineStyle::Dashed, lw);
    c.line({f.px(x), f.py(b.q3)}, {f.px(x), f.py(b.whisker_high)}, lw, colors::kBlack, dash);
    c.line({f.px(x), f.py(b.q1)}, {f.px(x), f.py(b.whisker_low)}, lw, colors::kBlack, dash);
    c.line({f.px(x - hw / 2), f.py(b.whisker_high)}, {f.px(x + hw / 2), f.py(b.whisker_high)}, lw,
           colors::kBlack);
    c.line({f.px(x - hw / 2), f.py(b.whisker_low)}, {f.px(x + hw / 2), f.py(b.whisker_low)}, lw,
           colors::kBlack);
    const Rect box{f.px(x - hw), f.py(b.q3), f.px(x + hw) - f.px(x - hw), f.py(b.q1) - f.py(b.q3)};
    c.rectOutline(box, lw, colors::kBox);
    c.line({f.px(x - hw), f.py(b.median)}, {f.px(x + hw), f.py(b.median)}, 1.6 * lw, colors::kMedian);
    for (double o : b.outliers)
      c.marker(MarkerShape::Cross, {f.px(x), f.py(o)}, 0.8 * st.tick_font, colors::kMedian);
  }
  c.setClip(std::nullopt);
}

SceneContent mapViewContent(const MapView& m) {
  SceneContent s;
  for (const auto& o : m.obstacles) {
    s.obstacles.push_back(sceneObstacle(o));
    s.obstacles.back().fill = m.obstacle_fill;
    s.obstacles.back().edge = m.obstacle_edge;
  }
  for (const auto& p : m.paths) s.paths.push_back({p.points, p.color, p.width_px, p.style});
  for (const auto& q : m.points) s.markers.push_back({q.position, q.shape, q.color, 9});
  if (!m.obstacles.empty()) {
    LegendItem it;
    it.kind = LegendItem::Patch;
    it.label = "obstacle";
    it.color = m.obstacle_fill;
    it.edge = m.obstacle_edge;
    s.legend.push_back(it);
  }
  for (const auto& p : m.paths) {
    if (p.label.empty()) continue;
    LegendItem it;
    it.label = p.label;
    it.color = p.color;
    it.style = p.style;
    it.width = p.width_px;
    s.legend.push_back(it);
  }
  for (const auto& q : m.points) {
    if (q.label.empty()) continue;
    LegendItem it;
    it.kind = LegendItem::Marker;
    it.label = q.label;
    it.color = q.color;
    it.marker = q.shape;
    s.legend.push_back(it);
  }
  return s;
}

void drawPanel(Canvas& c, const Style& st, const Panel& panel, const Rect& area) {
  if (const auto* lp = std::get_if<LinePlot>(&panel)) {
    drawLinePlot(c, st, *lp, area);
  } else if (const auto* bp = std::get_if<BoxPlot>(&panel)) {
    drawBoxPlot(c, st, *bp, area);
  } else if (const auto* mv = std::get_if<MapView>(&panel)) {
    ViewOptions vo;
    vo.title = mv->title;
    vo.legend = mv->legend;
    vo.azimuth_deg = mv->azimuth_deg;
    vo.elevation_deg = mv->elevation_deg;
    const SceneContent s = mapViewContent(*mv);
    if (mv->perspective) {
      drawPerspectiveView(c, st, s, area, vo);
    } else {
      drawTopView(c, st, s, area, vo);
    }
  }
}

std::vector<Rect> gridCells(const Canvas& c, const Style& st, const std::string& figure_title, int count,
                            int columns, Canvas* draw_title) {
  double top = 0;
  if (!figure_title.empty()) {
    Style big = st;
    big.title_font *= 1.15;
    top = draw_title ? title(*draw_title, big, figure_title, {0, 0, double(c.width()), double(c.height())})
                     : big.title_font * 1.2 + big.pad;
  }
  columns = std::max(1, std::min(columns, std::max(count, 1)));
  const int rows = std::max(1, (count + columns - 1) / columns);
  const double cw = double(c.width()) / columns, ch = (c.height() - top) / rows;
  std::vector<Rect> cells;
  for (int i = 0; i < count; ++i) cells.push_back({(i % columns) * cw, top + (i / columns) * ch, cw, ch});
  return cells;
}

}  // namespace detail

namespace {

detail::Canvas drawFigure(const FigureSpec& figure) {
  detail::Canvas c(figure.width, figure.height);
  const detail::Style st(c.scale());
  const auto cells = detail::gridCells(c, st, figure.title, int(figure.panels.size()), figure.columns, &c);
  for (std::size_t i = 0; i < figure.panels.size(); ++i) detail::drawPanel(c, st, figure.panels[i], cells[i]);
  return c;
}

}  // namespace

Image renderFigure(const FigureSpec& figure) { return detail::rasterize(drawFigure(figure)); }

void writeFigure(const FigureSpec& figure, const std::string& path) {
  detail::writeCanvas(drawFigure(figure), path, formatOfPath(path));
}

}  // namespace vleader::render
