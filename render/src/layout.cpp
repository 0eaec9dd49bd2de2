#include "layout.hpp"

#include <algorithm>
#include <cmath>

namespace vleader::render::detail {

Style::Style(double scale) : s(scale) {
  tick_font = std::max(10.0, 11.0 * s);
  label_font = std::max(11.0, 12.5 * s);
  title_font = std::max(12.0, 14.5 * s);
  legend_font = std::max(10.0, 11.0 * s);
  note_font = std::max(10.0, 10.5 * s);
  line = std::max(0.8, s);
  pad = std::max(4.0, 6.0 * s);
}

namespace {

constexpr Color kGridColor{0.86f, 0.86f, 0.86f, 1.f};

double swatchWidth(const Style& st) { return 2.6 * st.legend_font; }

void drawSwatch(Canvas& c, const Style& st, const LegendItem& it, double x, double ymid) {
  const double w = swatchWidth(st);
  switch (it.kind) {
    case LegendItem::Line: {
      const double lw = it.width * st.line;
      c.line({x, ymid}, {x + w, ymid}, lw, it.color, dashFor(it.style, lw));
      if (it.marker != MarkerShape::None)
        c.marker(it.marker, {x + w / 2, ymid}, 0.8 * st.legend_font, it.color);
      break;
    }
    case LegendItem::Patch: {
      const double h = 0.75 * st.legend_font;
      const Rect r{x + w * 0.15, ymid - h / 2, w * 0.7, h};
      c.rect(r, Color{1, 1, 1, 1});
      c.rect(r, it.color);
      const double lw = 1.2 * st.line;
      const std::vector<P> pts{{r.x, r.y}, {r.right(), r.y}, {r.right(), r.bottom()}, {r.x, r.bottom()}};
      c.polyline(pts, lw, it.edge, dashFor(it.style, lw * 0.8), true);
      break;
    }
    case LegendItem::Marker:
      c.marker(it.marker, {x + w / 2, ymid}, 0.9 * st.legend_font, it.color);
      break;
  }
}

}  // namespace

double legendStrip(Canvas& c, const Style& st, const std::vector<LegendItem>& items, double x, double y,
                   double width, bool draw) {
  if (items.empty()) return 0;
  const double row_h = st.legend_font * 1.5;
  const double gap = st.legend_font * 1.6;
  // Greedy rows, each centred.
  std::vector<std::vector<std::pair<const LegendItem*, double>>> rows(1);
  double row_w = 0;
  std::vector<double> widths{0};
  for (const auto& it : items) {
    const double w = swatchWidth(st) + st.pad * 0.6 + measureText(it.label, st.legend_font).width;
    if (!rows.back().empty() && row_w + gap + w > width) {
      rows.emplace_back();
      widths.push_back(0);
      row_w = 0;
    }
    if (!rows.back().empty()) row_w += gap;
    rows.back().push_back({&it, w});
    row_w += w;
    widths.back() = row_w;
  }
  const double h = rows.size() * row_h + st.pad * 0.5;
  if (!draw) return h;
  for (std::size_t r = 0; r < rows.size(); ++r) {
    double cx = x + (width - widths[r]) / 2;
    const double ymid = y + st.pad * 0.25 + (r + 0.5) * row_h;
    for (const auto& [it, w] : rows[r]) {
      drawSwatch(c, st, *it, cx, ymid);
      TextItem t;
      t.text = it->label;
      t.x = cx + swatchWidth(st) + st.pad * 0.6;
      t.y = ymid;
      t.size_px = st.legend_font;
      t.v = VAlign::Middle;
      c.text(t);
      cx += w + gap;
    }
  }
  return h;
}

double title(Canvas& c, const Style& st, const std::string& text, const Rect& area) {
  if (text.empty()) return 0;
  TextItem t;
  t.text = text;
  t.x = area.x + area.w / 2;
  t.y = area.y + st.pad * 0.6;
  t.size_px = st.title_font;
  t.h = HAlign::Center;
  t.v = VAlign::Top;
  c.text(t);
  return st.title_font * 1.2 + st.pad;
}

static std::string tickText(const AxisSpec& a, std::size_t i) {
  if (!a.tick_labels.empty()) return i < a.tick_labels.size() ? a.tick_labels[i] : std::string();
  return formatTick(a.ticks[i], a.step);
}

double leftMargin(const Style& st, const AxisSpec& y) {
  double w = 0;
  for (std::size_t i = 0; i < y.ticks.size(); ++i)
    w = std::max(w, measureText(tickText(y, i), st.tick_font).width);
  return w + st.pad * 1.5 + (y.label.empty() ? 0 : st.label_font * 1.2 + st.pad);
}

double bottomMargin(const Style& st, const AxisSpec& x) {
  return st.tick_font * 1.2 + st.pad * 1.5 + (x.label.empty() ? 0 : st.label_font * 1.2 + st.pad * 0.5);
}

void drawFrame(Canvas& c, const Style& st, const Frame& f, const AxisSpec& x, const AxisSpec& y, bool grid) {
  const double tick_len = st.pad * 0.7;
  const double lw = st.line;
  c.rect(f.plot, Color{1, 1, 1, 1});
  for (double v : x.ticks) {
    if (v < f.x0 - 1e-9 * std::abs(f.x1 - f.x0) || v > f.x1 + 1e-9 * std::abs(f.x1 - f.x0)) continue;
    const double px = f.px(v);
    if (grid) c.line({px, f.plot.y}, {px, f.plot.bottom()}, lw * 0.8, kGridColor);
  }
  for (double v : y.ticks) {
    if (v < f.y0 - 1e-9 * std::abs(f.y1 - f.y0) || v > f.y1 + 1e-9 * std::abs(f.y1 - f.y0)) continue;
    const double py = f.py(v);
    if (grid) c.line({f.plot.x, py}, {f.plot.right(), py}, lw * 0.8, kGridColor);
  }
  c.rectOutline(f.plot, lw, colors::kBlack);
  double max_w = 0;
  for (std::size_t i = 0; i < y.ticks.size(); ++i) {
    const double v = y.ticks[i];
    if (v < f.y0 - 1e-9 * std::abs(f.y1 - f.y0) || v > f.y1 + 1e-9 * std::abs(f.y1 - f.y0)) continue;
    const double py = f.py(v);
    c.line({f.plot.x, py}, {f.plot.x + tick_len, py}, lw, colors::kBlack);
    TextItem t;
    t.text = tickText(y, i);
    max_w = std::max(max_w, measureText(t.text, st.tick_font).width);
    t.x = f.plot.x - st.pad * 0.8;
    t.y = py;
    t.size_px = st.tick_font;
    t.h = HAlign::Right;
    t.v = VAlign::Middle;
    c.text(t);
  }
  for (std::size_t i = 0; i < x.ticks.size(); ++i) {
    const double v = x.ticks[i];
    if (v < f.x0 - 1e-9 * std::abs(f.x1 - f.x0) || v > f.x1 + 1e-9 * std::abs(f.x1 - f.x0)) continue;
    const double px = f.px(v);
    c.line({px, f.plot.bottom()}, {px, f.plot.bottom() - tick_len}, lw, colors::kBlack);
    TextItem t;
    t.text = tickText(x, i);
    t.x = px;
    t.y = f.plot.bottom() + st.pad * 0.8;
    t.size_px = st.tick_font;
    t.h = HAlign::Center;
    t.v = VAlign::Top;
    c.text(t);
  }
  if (!x.label.empty()) {
    TextItem t;
    t.text = x.label;
    t.x = f.plot.x + f.plot.w / 2;
    t.y = f.plot.bottom() + st.pad * 1.6 + st.tick_font * 1.1;
    t.size_px = st.label_font;
    t.h = HAlign::Center;
    t.v = VAlign::Top;
    c.text(t);
  }
  if (!y.label.empty()) {
    TextItem t;
    t.text = y.label;
    t.x = f.plot.x - st.pad * 1.8 - max_w - st.label_font * 0.8;
    t.y = f.plot.y + f.plot.h / 2;
    t.size_px = st.label_font;
    t.h = HAlign::Center;
    t.v = VAlign::Middle;
    t.vertical = true;
    c.text(t);
  }
}

}  // namespace vleader::render::detail
