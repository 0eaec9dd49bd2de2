#include "vleader/render/figures.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "canvas.hpp"
#include "layout.hpp"
#include "plot_internal.hpp"
#include "section.hpp"
#include "vector_writer.hpp"
#include "views.hpp"
#include "vleader/common/atomic_file.hpp"
#include "vleader/common/constants.hpp"
#include "vleader/render/image.hpp"
#include "vleader/render/plot.hpp"

namespace vleader::render {
namespace {

using namespace detail;
constexpr Color kCircle{0.30f, 0.30f, 0.62f, 1.f};
constexpr Color kLink{0.55f, 0.55f, 0.55f, 0.8f};
constexpr Color kDiscoveryLine{0.55f, 0.05f, 0.05f, 1.f};
constexpr Color kVolume{0.10f, 0.55f, 0.55f, 1.f};  // the flight volume's box: teal, apart from obstacles and paths

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

std::vector<Eigen::Vector3d> positions(const RobotTrack& t) {
  std::vector<Eigen::Vector3d> out;
  out.reserve(t.samples.size());
  for (const auto& s : t.samples) out.push_back(s.position);
  return out;
}

// The last sample at or before `t` (the first one when t precedes the track).
const TrajectoryRow& sampleAt(const RobotTrack& track, double t) {
  const auto it = std::upper_bound(track.samples.begin(), track.samples.end(), t,
                                   [](double v, const TrajectoryRow& s) { return v < s.t; });
  return it == track.samples.begin() ? track.samples.front() : *(it - 1);
}

std::vector<Event> maneuvers(const ResultData& d) {
  std::vector<Event> out;
  if (d.events)
    for (const auto& e : *d.events)
      if (e.type == EventType::RotationManeuver) out.push_back(e);
  return out;
}

double sceneExtent(const ResultData& d) {
  Aabb b;
  for (const auto& t : d.tracks)
    for (const auto& s : t.samples) b.extend(s.position);
  for (const auto& o : d.scene.obstacles) {
    if (o.shape == ObstacleShape::Sphere || o.shape == ObstacleShape::Cylinder) b.extend(bounds(o));
    for (const auto& p : o.points) b.extend(p);
  }
  if (b.empty()) return 1.0;
  return std::max((b.max - b.min).head<2>().maxCoeff(), 1.0);
}

LegendItem lineItem(const std::string& label, Color c, double w, LineStyle s = LineStyle::Solid) {
  LegendItem it;
  it.label = label;
  it.color = c;
  it.width = w;
  it.style = s;
  return it;
}

LegendItem markerItem(const std::string& label, Color c, MarkerShape m) {
  LegendItem it;
  it.kind = LegendItem::Marker;
  it.label = label;
  it.color = c;
  it.marker = m;
  return it;
}

void addObstacles(SceneContent& s, const ResultData& d) {
  bool any = false, discovered = false;
  for (const auto& o : d.scene.obstacles) {
    SceneObstacle so = sceneObstacle(o);
    if (o.discovered_at) {
      so.edge_style = LineStyle::Dashed;
      so.label = "t = " + fmt("%.1f", *o.discovered_at) + " s";
      const Aabb b = bounds(o);
      const Aabb hb = [&] {
        Aabb h;
        for (const auto& v : so.hull.vertices) h.extend(v);
        return h;
      }();
      const bool round = o.shape == ObstacleShape::Sphere || o.shape == ObstacleShape::Cylinder;
      const Aabb& use = round || hb.empty() ? b : hb;
      if (!use.empty()) {
        const double cx = (use.min.x() + use.max.x()) / 2, cy = (use.min.y() + use.max.y()) / 2;
        SceneLabel l;
        l.position = Eigen::Vector3d(cx, cy, use.max.z());
        l.text = so.label;
        l.color = kDiscoveryLine;
        l.top_view_position = Eigen::Vector3d(cx, use.max.y(), use.max.z());
        s.labels.push_back(l);
      }
      discovered = true;
    } else {
      any = true;
    }
    s.obstacles.push_back(std::move(so));
  }
  if (any) {
    LegendItem it;
    it.kind = LegendItem::Patch;
    it.label = "obstacle";
    it.color = colors::kObstacle;
    it.edge = colors::kObstacleEdge;
    s.legend.push_back(it);
  }
  if (discovered) {
    LegendItem it;
    it.kind = LegendItem::Patch;
    it.label = "discovered (time)";
    it.color = colors::kObstacle;
    it.edge = colors::kObstacleEdge;
    it.style = LineStyle::Dashed;
    s.legend.push_back(it);
  }
}

void addStartGoal(SceneContent& s, const ResultData& d, const RobotTrack* leader) {
  std::optional<Eigen::Vector3d> start = d.scene.start, goal = d.scene.goal;
  if (!start && leader) start = leader->samples.front().position;
  if (start) {
    s.markers.push_back({*start, MarkerShape::Square, colors::kBlack, 10});
    s.legend.push_back(markerItem("start", colors::kBlack, MarkerShape::Square));
  }
  if (goal) {
    if (d.scene.goal_tolerance && *d.scene.goal_tolerance > 0)
      s.circles.push_back({*goal, *d.scene.goal_tolerance, colors::kBlack, 1.0, LineStyle::Dotted});
    s.markers.push_back({*goal, MarkerShape::Star, colors::kBlack, 13});
    s.legend.push_back(markerItem("goal", colors::kBlack, MarkerShape::Star));
  }
}

// The scenario's flight volume as the edges of its box (dashed), with the range in the legend. An
// unbounded horizontal side is drawn 0.5 m beyond the flight, so the box shows the heights the
// flight was held between without claiming a wall that is not there (the legend says which sides
// are bounded).
void addFlightVolume(SceneContent& s, const ResultData& d) {
  if (!d.scene.flight_volume) return;
  const SceneVolume& v = *d.scene.flight_volume;
  Aabb flight;
  for (const auto& p : s.paths)
    for (const auto& q : p.points) flight.extend(q);
  if (flight.empty() || !std::isfinite(v.min.z()) || !std::isfinite(v.max.z())) return;
  Eigen::Vector3d lo = v.min, hi = v.max;
  for (int i = 0; i < 2; ++i) {
    if (!std::isfinite(lo[i])) lo[i] = flight.min[i] - 0.5;
    if (!std::isfinite(hi[i])) hi[i] = flight.max[i] + 0.5;
  }
  const auto corner = [&](int k) {
    return Eigen::Vector3d(k & 1 ? hi.x() : lo.x(), k & 2 ? hi.y() : lo.y(), k & 4 ? hi.z() : lo.z());
  };
  for (int a = 0; a < 8; ++a)
    for (int bit : {1, 2, 4})
      if (!(a & bit)) s.segments.push_back({corner(a), corner(a | bit), kVolume, 1.0, LineStyle::Dashed});
  const bool horizontal = std::isfinite(v.min.x()) || std::isfinite(v.max.x()) || std::isfinite(v.min.y()) ||
                          std::isfinite(v.max.y());
  s.legend.push_back(lineItem("flight volume, z " + fmt("%.2f", v.min.z()) + "\u2013" + fmt("%.2f", v.max.z()) +
                                  " m" + (horizontal ? "" : " (no x, y bounds)"),
                              kVolume, 1.0, LineStyle::Dashed));
}

SceneContent flightContent(const ResultData& d, const FigureOptions& opt) {
  SceneContent s;
  const RobotTrack* leader = d.track("leader");
  const auto followers = d.followers();
  const double ext = sceneExtent(d);
  addObstacles(s, d);
  for (const auto* f : followers)
    s.paths.push_back({positions(*f), colors::kFollower, 1.4, LineStyle::Solid});
  if (leader) s.paths.push_back({positions(*leader), colors::kLeader, 2.2, LineStyle::Solid});
  if (leader) s.legend.insert(s.legend.begin(), lineItem("leader", colors::kLeader, 2.2));
  if (!followers.empty())
    s.legend.insert(s.legend.begin() + (leader ? 1 : 0), lineItem("followers", colors::kFollower, 1.4));

  // Robot glyphs at evenly spaced snapshot times and at every maneuver, linked to the leader.
  const auto mans = maneuvers(d);
  const RobotTrack* ref = leader ? leader : (followers.empty() ? nullptr : followers.front());
  if (ref && opt.snapshots > 0) {
    std::vector<double> times;
    const double t0 = ref->samples.front().t, t1 = ref->samples.back().t;
    const int n = std::max(opt.snapshots, 1);
    for (int i = 0; i < n; ++i) times.push_back(n == 1 ? t0 : t0 + (t1 - t0) * i / (n - 1));
    for (const auto& m : mans) times.push_back(m.t);
    std::sort(times.begin(), times.end());
    times.erase(std::unique(times.begin(), times.end(),
                            [&](double a, double b) { return b - a < 1e-3 * (t1 - t0 + 1); }),
                times.end());
    const double size = std::max(0.75 * d.scene.robot_radius, 0.011 * ext);
    for (double t : times) {
      const TrajectoryRow* ls = leader ? &sampleAt(*leader, t) : nullptr;
      for (const auto* f : followers) {
        const auto& fs = sampleAt(*f, t);
        if (ls) s.segments.push_back({ls->position, fs.position, kLink, 0.8, LineStyle::Solid});
        s.glyphs.push_back({fs.position, fs.yaw, size, colors::kFollower});
      }
      if (ls) s.glyphs.push_back({ls->position, ls->yaw, size, colors::kLeader});
    }
  }

  // Migration circles (thesis 5.2.2, figure 9): centre, radius, the leader before and after.
  for (const auto& m : mans) {
    s.circles.push_back({m.center, m.radius, kCircle, 1.4, LineStyle::Dashed});
    s.segments.push_back({m.center, m.leader_before, kCircle, 0.9, LineStyle::Dotted});
    s.segments.push_back({m.center, m.leader_after, kCircle, 0.9, LineStyle::Dotted});
    s.markers.push_back({m.center, MarkerShape::Plus, kCircle, 9});
    s.markers.push_back({m.leader_before, MarkerShape::Circle, colors::kLeader, 10});
    s.markers.push_back({m.leader_after, MarkerShape::FilledCircle, colors::kLeader, 10});
    SceneLabel l;
    l.position = m.center - Eigen::Vector3d(0, m.radius, 0);
    l.text = "\u03b1 = " + fmt("%.0f", m.alpha * 180 / kPi) + "\u00b0";
    l.color = kCircle;
    l.below = true;
    s.labels.push_back(l);
  }
  if (!mans.empty()) {
    s.legend.push_back(lineItem("migration circle", kCircle, 1.4, LineStyle::Dashed));
    s.legend.push_back(markerItem("leader before", colors::kLeader, MarkerShape::Circle));
    s.legend.push_back(markerItem("leader after", colors::kLeader, MarkerShape::FilledCircle));
  }
  addFlightVolume(s, d);
  addStartGoal(s, d, leader);
  return s;
}

std::string flightTitle(const ResultData& d, const std::string& view) {
  std::string t = "Formation flight, " + view;
  if (!d.metrics) return t;
  t += "  (time of flight " + fmt("%.1f", d.metrics->timeOfFlight()) + " s";
  if (const auto dmin = d.metrics->minObstacleDistance())
    t += ", min. obstacle distance " + fmt("%.2f", *dmin) + " m";
  return t + ")";
}

// How a flight's views are cut, so that a flight in a building reads as one (docs/outputs.md):
// - the top view is a section at the flight's height: each obstacle is drawn as its part within
//   the heights the robots (their radius added: what a robot's body could touch) fly at within
//   kNear of it horizontally, or at all when none passes it; so a lintel above a door, a floor
//   below, a ceiling or a beam the flight passes under neither close the door nor cover the view;
// - when the map at that height is over kFrameAreaRatio times the area around the flight (the
//   flight would fill under a quarter of the image), both views frame the flight with 1.5 m, or a
//   tenth of its extent, around it;
// - the 3D view cuts away what rises more than kCutMargin above the robots' median height when an
//   obstacle lies wholly above that over the flight (a ceiling, a roof), or when, seen whole, more
//   than kHiddenShare of the paths would be behind two or more obstacles (walls hiding a flight,
//   not the open course's blocks beside it). A path that climbs
//   above the cut is still drawn: nothing above the cut hides it.
constexpr double kNear = 1.0;       // [m] beyond the formation's reach of an obstacle it passes
constexpr double kCutMargin = 0.5;  // [m] walls rise a little above the robots: they read as walls
constexpr double kFrameAreaRatio = 4.0;
constexpr double kHiddenShare = 0.1;

struct FlightSection {
  std::optional<std::pair<double, double>> band;  // all the robots' heights, radius added
  double median_z = 0;
  Eigen::Vector2d flight_lo = Eigen::Vector2d::Zero(), flight_hi = Eigen::Vector2d::Zero();  // its footprint
  std::optional<std::pair<Eigen::Vector2d, Eigen::Vector2d>> frame;
};

std::vector<Eigen::Vector3d> flightPoints(const ResultData& d) {
  std::vector<Eigen::Vector3d> pts;
  for (const auto& t : d.tracks)
    for (const auto& p : t.samples) pts.push_back(p.position);
  if (d.scene.start) pts.push_back(*d.scene.start);
  if (d.scene.goal) pts.push_back(*d.scene.goal);
  return pts;
}

// Each obstacle's band: the heights of the flight's points within kNear of its footprint's box.
void setLocalBands(SceneContent& s, const std::vector<Eigen::Vector3d>& pts, double r) {
  for (auto& o : s.obstacles) {
    const Aabb b = bounds(o.source);
    if (b.empty()) continue;
    double lo = 1e300, hi = -1e300;
    for (const auto& p : pts) {
      const Eigen::Vector2d q = p.head<2>().cwiseMax(b.min.head<2>()).cwiseMin(b.max.head<2>());
      if ((q - p.head<2>()).norm() > kNear) continue;
      lo = std::min(lo, p.z() - r);
      hi = std::max(hi, p.z() + r);
    }
    if (lo <= hi) o.band = std::make_pair(lo, hi);
  }
}

FlightSection flightSection(const ResultData& d, SceneContent& s) {
  FlightSection fs;
  const std::vector<Eigen::Vector3d> pts = flightPoints(d);
  if (pts.empty()) return fs;
  Aabb flight;
  std::vector<double> zs;
  for (const auto& p : pts) flight.extend(p), zs.push_back(p.z());
  std::nth_element(zs.begin(), zs.begin() + zs.size() / 2, zs.end());
  fs.median_z = zs[zs.size() / 2];
  fs.flight_lo = flight.min.head<2>();
  fs.flight_hi = flight.max.head<2>();
  const double r = std::max(d.scene.robot_radius, 0.0);
  fs.band = std::make_pair(flight.min.z() - r, flight.max.z() + r);
  setLocalBands(s, pts, r);
  Aabb map;
  for (const auto& o : s.obstacles) {
    const auto band = o.band ? *o.band : *fs.band;
    for (const auto& q : bandOutline(o.source, o.hull, band.first, band.second))
      map.extend(Eigen::Vector3d(q.x(), q.y(), 0));
  }
  const Eigen::Vector2d ext = (flight.max - flight.min).head<2>();
  const double pad = std::max(1.5, 0.1 * ext.maxCoeff());
  const Eigen::Vector2d lo = flight.min.head<2>().array() - pad, hi = flight.max.head<2>().array() + pad;
  if (!map.empty()) {
    map.extend(flight);
    const Eigen::Vector2d mext = (map.max - map.min).head<2>();
    if (mext.x() * mext.y() > kFrameAreaRatio * (hi - lo).prod()) fs.frame = std::make_pair(lo, hi);
  }
  return fs;
}

// Whether an obstacle lies wholly above `z` over the flight (a ceiling, a roof, a beam): seen
// from above it covers the flight, however translucent.
bool covered(const SceneContent& s, const FlightSection& fs, double z) {
  for (const auto& o : s.obstacles) {
    const Aabb b = bounds(o.source);
    if (!b.empty() && b.min.z() >= z && (b.min.head<2>().array() <= fs.flight_hi.array()).all() &&
        (b.max.head<2>().array() >= fs.flight_lo.array()).all())
      return true;
  }
  return false;
}

// The section into a view's options: the band for a top view; the frame for both; for a 3D view
// the cut when the whole would hide the flight.
void applySection(ViewOptions& vo, const FlightSection& fs, const SceneContent& s, bool perspective) {
  vo.frame = fs.frame;
  if (!fs.band) return;
  if (!perspective) {
    vo.band = fs.band;
    return;
  }
  const double cut = fs.median_z + kCutMargin;
  if (covered(s, fs, cut) || hiddenPathShare(s, vo) > kHiddenShare) vo.cut_above = cut;
}

// PNG, SVG or PDF by the file's extension (the names renderResultFigures chooses).
std::string writeCanvas(const Canvas& c, const std::string& path) {
  detail::writeCanvas(c, path, formatOfPath(path));
  return path;
}

std::vector<VerticalLine> eventLines(const ResultData& d) {
  std::vector<VerticalLine> out;
  if (!d.events) return out;
  for (const auto& e : *d.events) {
    if (e.type == EventType::RotationManeuver) {
      out.push_back(
          {e.t, "\u03b1 = " + fmt("%.0f", e.alpha * 180 / kPi) + "\u00b0", kCircle, LineStyle::Dashed});
    } else if (e.type == EventType::Discovery) {
      out.push_back({e.t, "discovery", kDiscoveryLine, LineStyle::Dotted});
    }
  }
  return out;
}

// The flight's 3D or top view (thesis figures 13, 17, 18, 20, 22).
void writeFlightView(const ResultData& d, const FigureOptions& opt, const SceneContent& flight, bool perspective,
                     const std::string& file) {
  Canvas c(opt.width, opt.height);
  const Style st(c.scale());
  ViewOptions vo;
  vo.title = flightTitle(d, perspective ? "3D view" : "top view");
  const Rect all{0, 0, double(opt.width), double(opt.height)};
  vo.azimuth_deg = opt.azimuth_deg;
  vo.elevation_deg = opt.elevation_deg;
  SceneContent cut = flight;
  const FlightSection fs = flightSection(d, cut);
  applySection(vo, fs, cut, perspective);
  if (perspective) {
    drawPerspectiveView(c, st, cut, all, vo);
  } else {
    drawTopView(c, st, cut, all, vo);
  }
  writeCanvas(c, file);
}

// Initial against optimised leader trajectory, top and 3D (thesis figures 14 and 23).
void writePlanFigure(const ResultData& d, const FigureOptions& opt, const RobotTrack& initial,
                     const RobotTrack* leader, const std::string& file) {
  SceneContent s;
  addObstacles(s, d);
  s.paths.push_back({positions(initial), colors::kInitial, 2.0, LineStyle::Solid});
  s.legend.insert(s.legend.begin(), lineItem("initial", colors::kInitial, 2.0));
  if (leader) {
    s.paths.push_back({positions(*leader), colors::kOptimised, 2.4, LineStyle::Solid});
    s.legend.insert(s.legend.begin() + 1, lineItem("optimised", colors::kOptimised, 2.4));
  }
  addStartGoal(s, d, leader ? leader : &initial);
  Canvas c(opt.width, opt.height);
  const Style st(c.scale());
  const auto cells = gridCells(c, st, "Initial and optimised leader trajectory", 2, 2, &c);
  const FlightSection fs = flightSection(d, s);  // s's obstacles get their bands
  ViewOptions top;
  top.title = "top view";
  applySection(top, fs, s, false);
  drawTopView(c, st, s, cells[0], top);
  ViewOptions persp;
  persp.title = "3D view";
  persp.legend = false;
  persp.azimuth_deg = opt.azimuth_deg;
  persp.elevation_deg = opt.elevation_deg;
  applySection(persp, fs, s, true);
  // The 3D panel repeats the legend's height so both panels' plots start at the same place.
  const double lh = legendStrip(c, st, s.legend, 0, 0, cells[0].w - 2 * st.pad, false);
  Rect r = cells[1];
  r.y += lh;
  r.h -= lh;
  drawPerspectiveView(c, st, s, r, persp);
  writeCanvas(c, file);
}

Series objectiveSeries(const ObjectiveTrack& t, const std::string& label, Color c) {
  Series s;
  s.label = label;
  s.color = c;
  s.width_px = 1.8;
  for (const auto& o : t.samples) {
    s.x.push_back(o.t);
    s.y.push_back(o.total);
  }
  return s;
}

LinePlot objectivePlot(const std::string& title, const std::vector<VerticalLine>& lines) {
  LinePlot p;
  p.title = title;
  p.x_label = "t [s]";
  p.y_label = "objective [-]";
  p.vertical_lines = lines;
  return p;
}

// The objectives over time (thesis figures 12, 15, 19, 21): up to four followers get a panel
// each (figure 12), more share one plot; the leader's last. False when there is nothing to draw.
bool writeObjectivesFigure(const ResultData& d, const FigureOptions& opt, const std::string& file) {
  std::vector<Panel> panels;
  const auto lines = eventLines(d);
  std::vector<const ObjectiveTrack*> fol;
  const ObjectiveTrack* lead = nullptr;
  for (const auto& t : *d.objectives) {
    if (t.robot == "leader") {
      lead = &t;
    } else if (t.robot.size() > 1 && t.robot[0] == 'f') {
      fol.push_back(&t);
    }
  }
  if (fol.size() <= 4) {
    for (const auto* t : fol) {
      LinePlot p = objectivePlot("follower " + t->robot.substr(1), lines);
      p.series.push_back(objectiveSeries(*t, "", colors::kFollower));
      p.legend = false;
      panels.push_back(p);
    }
  } else {
    LinePlot p = objectivePlot("followers", lines);
    for (std::size_t i = 0; i < fol.size(); ++i)
      p.series.push_back(objectiveSeries(*fol[i], fol[i]->robot, colors::series(int(i))));
    panels.push_back(p);
  }
  if (lead) {
    LinePlot p = objectivePlot("leader", lines);
    p.series.push_back(objectiveSeries(*lead, "", colors::kLeader));
    p.legend = false;
    panels.push_back(p);
  }
  if (panels.empty()) return false;
  FigureSpec f;
  f.width = opt.width;
  f.height = opt.height;
  f.title = "Objective function in time";
  f.columns = panels.size() == 1 ? 1 : 2;
  f.panels = std::move(panels);
  writeFigure(f, file);
  return true;
}

// The leader's yaw and velocity over time (thesis figures 16 and 21).
void writeLeaderStateFigure(const ResultData& d, const FigureOptions& opt, const RobotTrack& leader,
                            const std::string& file) {
  LinePlot yaw, speed;
  yaw.title = "leader's yaw angle";
  yaw.x_label = "t [s]";
  yaw.y_label = "yaw [rad]";
  speed.title = "leader's velocity";
  speed.x_label = "t [s]";
  speed.y_label = "speed [m/s]";
  Series sy, svt, svn;
  sy.color = colors::kLeader;
  svt.color = colors::kLeader;
  svt.label = "tangential v_t";
  svn.color = colors::kOptimised;
  svn.label = "vertical v_n";
  svn.style = LineStyle::Dashed;
  double prev = 0, offset = 0;
  for (std::size_t i = 0; i < leader.samples.size(); ++i) {
    const auto& s = leader.samples[i];
    // Unwrap 2*pi jumps so a turn reads as a turn; maneuver jumps (|alpha| < pi) stay visible.
    if (i > 0) {
      const double dy = s.yaw - prev;
      if (dy > kPi) offset -= 2 * kPi;
      if (dy < -kPi) offset += 2 * kPi;
    }
    prev = s.yaw;
    sy.x.push_back(s.t);
    sy.y.push_back(s.yaw + offset);
    svt.x.push_back(s.t);
    svt.y.push_back(s.vt);
    svn.x.push_back(s.t);
    svn.y.push_back(s.vn);
  }
  yaw.series.push_back(sy);
  yaw.legend = false;
  speed.series = {svt, svn};
  yaw.vertical_lines = speed.vertical_lines = eventLines(d);
  FigureSpec f;
  f.width = opt.width;
  f.height = opt.height;
  f.title = "Leader's yaw angle and velocity";
  f.columns = 1;
  f.panels = {yaw, speed};
  writeFigure(f, file);
}

}  // namespace

std::vector<std::string> renderResultFigures(const ResultData& d, const FigureOptions& opt,
                                             const std::string& out_dir) {
  namespace fs = std::filesystem;
  checkOutputDirectory(out_dir);
  fs::create_directories(out_dir);
  std::vector<std::string> written;
  // Every figure in the chosen format: flight_top.svg, objectives.pdf, ...
  const auto path = [&](const char* name) {
    return (fs::path(out_dir) / (std::string(name) + "." + extension(opt.format))).string();
  };
  const SceneContent flight = flightContent(d, opt);
  for (const bool perspective : {true, false}) {
    if (!(perspective ? opt.flight_3d : opt.flight_top)) continue;
    written.push_back(path(perspective ? "flight_3d" : "flight_top"));
    writeFlightView(d, opt, flight, perspective, written.back());
  }
  const RobotTrack* initial = d.track("initial");
  const RobotTrack* leader = d.track("leader");
  if (initial && opt.plan) {
    written.push_back(path("plan"));
    writePlanFigure(d, opt, *initial, leader, written.back());
  }
  if (d.objectives && opt.objectives && writeObjectivesFigure(d, opt, path("objectives")))
    written.push_back(path("objectives"));
  if (leader && opt.leader_state) {
    written.push_back(path("leader_state"));
    writeLeaderStateFigure(d, opt, *leader, written.back());
  }
  return written;
}

void renderMapPreview(const std::vector<Obstacle>& obstacles, const std::string& png_path,
                      const PreviewOptions& o) {
  FigureSpec f;
  f.width = o.width;
  f.height = o.height;
  f.title = o.title + " (" + std::to_string(obstacles.size()) + " obstacles)";
  f.columns = 2;
  MapView top;
  top.title = "top view";
  top.obstacles = obstacles;
  top.legend = false;
  MapView persp = top;
  persp.title = "3D view";
  persp.perspective = true;
  persp.azimuth_deg = o.azimuth_deg;
  persp.elevation_deg = o.elevation_deg;
  f.panels = {top, persp};
  writeFigure(f, png_path);
}

int renderMapSlice(const std::vector<Obstacle>& obstacles, double z, const std::string& png_path,
                   const SliceOptions& o) {
  SceneContent s;
  int cut = 0;
  for (const auto& ob : obstacles) {
    s.obstacles.push_back(sceneObstacle(ob));
    if (bandOutline(ob, s.obstacles.back().hull, z, z).size() >= 3) ++cut;
  }
  LegendItem it;
  it.kind = LegendItem::Patch;
  it.label = "cut at z = " + fmt("%.2f", z) + " m";
  it.color = colors::kObstacle;
  it.edge = colors::kObstacleEdge;
  s.legend.push_back(it);
  it.label = "above or below (outline)";
  it.color = Color{1.f, 1.f, 1.f, 0.f};
  it.edge = colors::kObstacleEdge.withAlpha(0.3f);
  s.legend.push_back(it);
  Canvas c(o.width, o.height);
  const Style st(c.scale());
  ViewOptions vo;
  vo.title = o.title + ": section at z = " + fmt("%.2f", z) + " m (" + std::to_string(cut) + " of " +
             std::to_string(obstacles.size()) + " obstacles cut)";
  vo.band = std::make_pair(z, z);
  vo.grid_step = o.grid_step;
  if (o.range)
    vo.frame = std::make_pair(Eigen::Vector2d((*o.range)[0], (*o.range)[1]),
                              Eigen::Vector2d((*o.range)[2], (*o.range)[3]));
  drawTopView(c, st, s, Rect{0, 0, double(o.width), double(o.height)}, vo);
  writeCanvas(c, png_path);
  return cut;
}

}  // namespace vleader::render
