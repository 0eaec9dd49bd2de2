#include "vleader/planner/initial_trajectory.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "vleader/planner/formation_geometry.hpp"
#include "vleader/scene/distance_field.hpp"

namespace vleader {

namespace {

double wrapAngle(double a) { return std::remainder(a, 2 * M_PI); }

Eigen::Vector2d rotate2(double a, const Eigen::Vector2d& v) {
  return {std::cos(a) * v.x() - std::sin(a) * v.y(), std::sin(a) * v.x() + std::cos(a) * v.y()};
}

// α such that after migrating by α the leader's heading points at `target` (fixed point: the
// migration moves the leader, which moves the direction to the target).
double maneuverTowards(const Pose& pose, const Eigen::Vector3d& target, const MigrationModel& m) {
  double alpha =
      wrapAngle(std::atan2(target.y() - pose.position.y(), target.x() - pose.position.x()) - pose.yaw);
  for (int it = 0; it < 30; ++it) {
    const Pose q = migrate(pose, alpha, m);
    const double want = std::atan2(target.y() - q.position.y(), target.x() - q.position.x());
    const double next = wrapAngle(want - pose.yaw);
    if (std::abs(next - alpha) < 1e-12) break;
    alpha = next;
  }
  return alpha;
}

// The fastest element within the bounds that flies horizontal length `len`, turning by `turn` and
// climbing `dz`: at `speed` unless the turn rate or the vertical speed bound asks for longer (then
// slower, over the same path). With vn_max = 0 a climb cannot keep its bound: it is flown at
// `speed` along z, and the check of the initial trajectory reports it.
ControlElement fitted(double len, double turn, double dz, double speed, const MotionLimits& lim) {
  const double base = std::max(len / speed, 1e-6);
  double dt = base;
  if (lim.omega_max > 0) dt = std::max(dt, std::abs(turn) / lim.omega_max);
  dt = std::max(dt, std::abs(dz) / (lim.vn_max > 0 ? lim.vn_max : speed));
  ControlElement e;
  e.dt = dt;
  e.vt = dt > base ? len / dt : speed;
  e.vn = dz / dt;
  e.omega = turn / dt;
  return e;
}

ControlElement straightTo(const Pose& pose, const Eigen::Vector3d& target, double speed, const MotionLimits& lim) {
  return fitted((target - pose.position).head<2>().norm(), 0.0, target.z() - pose.position.z(), speed, lim);
}

// Constant curvature from `pose` through `target`: the arc tangent to the heading through it turns
// by twice the bearing error δ and is c·δ/sin δ long (c the horizontal chord); δ = 0: straight.
ControlElement arcThrough(const Pose& pose, const Eigen::Vector3d& target, double speed, const MotionLimits& lim) {
  const Eigen::Vector2d d = (target - pose.position).head<2>();
  const double c = d.norm();
  const double delta = c > 0 ? wrapAngle(std::atan2(d.y(), d.x()) - pose.yaw) : 0.0;
  const double len = std::abs(delta) < 1e-9 ? c : c * delta / std::sin(delta);
  return fitted(len, 2 * delta, target.z() - pose.position.z(), speed, lim);
}

}  // namespace

namespace {

// Intermediate waypoints are corners of the formation centre's path: the formation flies to
// the corner, turns in place about its centre (the migration rotates about it, 5.2.2) and
// flies on, so its centre follows the polyline exactly. The last waypoint is the leader's goal.
std::vector<ControlElement> legsWithManeuvers(const Pose& start, const std::vector<Eigen::Vector3d>& wps,
                                              const MigrationModel& m, const WaypointOptions& o) {
  std::vector<ControlElement> legs;
  Pose pose = start;
  for (size_t i = 0; i < wps.size(); ++i) {
    const bool last = i + 1 == wps.size();
    const Eigen::Vector3d& w = wps[i];
    Eigen::Vector3d target = w;
    double alpha = 0.0;
    if (last) {
      if ((w - pose.position).head<2>().norm() < 1e-6) continue;
      const double heading = std::atan2(w.y() - pose.position.y(), w.x() - pose.position.x());
      if (std::abs(wrapAngle(heading - pose.yaw)) > o.min_turn) alpha = maneuverTowards(pose, w, m);
    } else {
      const Eigen::Vector2d F = pose.position.head<2>() + rotate2(pose.yaw, m.center_offset);
      if ((w.head<2>() - F).norm() < 1e-6) continue;
      const double heading = std::atan2(w.y() - F.y(), w.x() - F.x());
      const double turn = wrapAngle(heading - pose.yaw);
      if (std::abs(turn) > o.min_turn) alpha = turn;
      target.head<2>() = w.head<2>() - rotate2(heading, m.center_offset);
    }
    if (alpha != 0.0) pose = migrate(pose, alpha, m);
    ControlElement leg = straightTo(pose, target, o.speed, o.limits);
    leg.alpha = alpha;
    pose.yaw = std::atan2(target.y() - pose.position.y(), target.x() - pose.position.x());
    pose = propagate(pose, leg.vt, leg.vn, 0.0, leg.dt);
    pose.position = target;
    legs.push_back(leg);
  }
  return legs;
}

// With arcs: the waypoints a leg shorter than `shortest` (3D) ends at are dropped, as is the one
// before the last waypoint when the last leg is short (the last one is the goal: it stays). Such
// a leg takes less than Δt_min at the cruise speed; dropping it moves the path by less than that.
std::vector<Eigen::Vector3d> mergedWaypoints(const Eigen::Vector3d& start, const std::vector<Eigen::Vector3d>& wps,
                                             double shortest) {
  std::vector<Eigen::Vector3d> pts;
  for (size_t i = 0; i < wps.size(); ++i) {
    const Eigen::Vector3d& w = wps[i];
    if (i + 1 == wps.size()) {
      while (!pts.empty() && (w - pts.back()).norm() < shortest) pts.pop_back();
      if ((w - start).norm() > 1e-9) pts.push_back(w);
    } else if ((w - (pts.empty() ? start : pts.back())).norm() >= shortest) {
      pts.push_back(w);
    }
  }
  return pts;
}

// One corner of the rounded polyline: the turn there, how far before and after it the arc starts
// and ends (the cut, along the legs), or a rotation maneuver in its place.
struct Corner {
  double turn = 0.0;  ///< [rad], 0: none
  double cut = 0.0;   ///< [m] horizontal; 0 with a turn: turning in place (a leg without length)
  bool maneuver = false;
};

// The radius a corner's arc is given (before short legs cut it back): arc_radius, or larger where
// the arc flown at the cruise speed would turn faster than ω_max, or faster than its own length
// lets ω be reached from a straight leg and left again (Δω = ω within ω_accel over the mean of the
// two elements' durations, at least half the arc's |turn|/ω: ω ≤ √(ω_accel·|turn|/2)), or last
// less than Δt_min (a small turn: the arc is v·Δt_min long, not slowed down to last Δt_min).
double arcRadius(double turn, const WaypointOptions& o) {
  const double a = std::abs(turn);
  double omega = std::sqrt(o.limits.omega_accel_max * a / 2);
  if (o.limits.omega_max > 0) omega = std::min(omega, o.limits.omega_max);
  double r = std::max(o.arc_radius, o.speed * o.dt_min / a);
  return omega > 0 ? std::max(r, o.speed / omega) : r;
}

// Corners at pts[1..n-2] (pts[0] the leader after its first maneuver, heading `yaw`), every turn
// an arc, one of min_turn or less too (left to the legs, such turns would add up). A leg without
// horizontal length keeps the heading before it. The cut is radius·tan(|turn|/2), at most 0.45 of
// either leg (short legs: a tighter arc, flown slower, its turn rate bounded); at a leg without
// length the formation turns in place. With vt_min > 0 an arc that cannot be flown at vt_min (even
// after the layout stretches it to Δt_min) becomes a rotation maneuver at the waypoint.
std::vector<Corner> cornersOf(const std::vector<Eigen::Vector3d>& pts, double yaw, const WaypointOptions& o) {
  const size_t n = pts.size();
  std::vector<double> heading(n, yaw), length(n, 0.0);  // of the leg ending at pts[i]
  for (size_t i = 1; i < n; ++i) {
    const Eigen::Vector2d d = (pts[i] - pts[i - 1]).head<2>();
    length[i] = d.norm();
    heading[i] = length[i] > 1e-9 ? std::atan2(d.y(), d.x()) : heading[i - 1];
  }
  std::vector<Corner> corners(n);
  for (size_t i = 1; i + 1 < n; ++i) {
    Corner& c = corners[i];
    c.turn = wrapAngle(heading[i + 1] - heading[i]);
    if (std::abs(c.turn) <= 1e-9) {
      c.turn = 0.0;
      continue;
    }
    const double half = std::tan(std::abs(c.turn) / 2);
    if (length[i] > 1e-9 && length[i + 1] > 1e-9)
      c.cut = std::min({arcRadius(c.turn, o) * half, 0.45 * length[i], 0.45 * length[i + 1]});
    if (o.limits.vt_min > 0) {
      // Judged level: a climb only slows the arc further (the check of the guess reports that).
      const ControlElement arc = fitted(c.cut / half * std::abs(c.turn), c.turn, 0.0, o.speed, o.limits);
      if (arc.vt * std::min(1.0, arc.dt / o.dt_min) < o.limits.vt_min) c = Corner{c.turn, 0.0, true};
    }
  }
  return corners;
}

// The point `cut` (horizontal) from `from` along the 3D segment from → to.
Eigen::Vector3d alongLeg(const Eigen::Vector3d& from, const Eigen::Vector3d& to, double cut) {
  const double h = (to - from).head<2>().norm();
  return h > 1e-12 ? Eigen::Vector3d(from + (to - from) * (cut / h)) : from;
}

// Corners as arcs (arcRadius); the formation starts at rest, so a first heading change above
// min_turn is still a maneuver. Every leg and arc aims from the pose the elements so far really
// end in (propagated, not assumed) at its end point: an arc is the one tangent to the heading
// through the next leg's cut point, a leg curves slightly if the heading is off (the start's
// heading below min_turn; an arc's end heading is off by as much, the other way), so errors do not
// add up and the last leg ends at the last waypoint. Heights change linearly along each leg and
// across each arc.
std::vector<ControlElement> legsWithArcs(const Pose& start, const std::vector<Eigen::Vector3d>& wps,
                                         const MigrationModel& m, const WaypointOptions& o) {
  std::vector<ControlElement> legs;
  std::vector<Eigen::Vector3d> pts = mergedWaypoints(start.position, wps, o.speed * o.dt_min);
  if (pts.empty()) return legs;
  Pose pose = start;
  double alpha = 0.0;  // the maneuver at the start of the next element
  const auto aim = std::find_if(pts.begin(), pts.end(),
                                [&](const Eigen::Vector3d& p) { return (p - start.position).head<2>().norm() > 1e-9; });
  if (aim != pts.end()) {
    const double h0 = std::atan2(aim->y() - pose.position.y(), aim->x() - pose.position.x());
    if (std::abs(wrapAngle(h0 - pose.yaw)) > o.min_turn) {
      alpha = maneuverTowards(pose, *aim, m);
      pose = migrate(pose, alpha, m);
    }
  }
  pts.insert(pts.begin(), pose.position);
  const std::vector<Corner> corners = cornersOf(pts, pose.yaw, o);
  auto fly = [&](ControlElement e) {
    e.alpha = alpha;
    alpha = 0.0;
    pose = propagate(pose, e.vt, e.vn, e.omega, e.dt);
    legs.push_back(e);
  };
  for (size_t i = 1; i < pts.size(); ++i) {
    const Corner& c = corners[i];
    const Eigen::Vector3d arc_start = alongLeg(pts[i], pts[i - 1], c.cut);
    if ((arc_start - pose.position).norm() > 1e-9 || alpha != 0.0) fly(arcThrough(pose, arc_start, o.speed, o.limits));
    if (i + 1 == pts.size() || c.turn == 0.0) continue;
    if (c.maneuver) {
      alpha = maneuverTowards(pose, alongLeg(pts[i + 1], pts[i], corners[i + 1].cut), m);
      pose = migrate(pose, alpha, m);
      continue;
    }
    if (c.cut > 0) {  // the arc tangent to the heading through the next leg's cut point
      fly(arcThrough(pose, alongLeg(pts[i], pts[i + 1], c.cut), o.speed, o.limits));
    } else {  // in place, to the next leg's heading (the turn nearest the corner's: its side kept)
      const double next = std::atan2(pts[i + 1].y() - pts[i].y(), pts[i + 1].x() - pts[i].x());
      fly(fitted(0.0, c.turn + wrapAngle(next - pose.yaw - c.turn), 0.0, o.speed, o.limits));
    }
  }
  return legs;
}

}  // namespace

std::vector<ControlElement> legsThroughWaypoints(const Pose& start, const std::vector<Eigen::Vector3d>& wps,
                                                 const MigrationModel& m, const WaypointOptions& o) {
  if (wps.empty()) throw std::invalid_argument("no waypoints");
  if (!(o.speed > 0)) throw std::invalid_argument("initial speed must be positive");
  return o.corners == CornerStyle::Maneuver ? legsWithManeuvers(start, wps, m, o) : legsWithArcs(start, wps, m, o);
}

std::vector<ControlElement> layOutExtendedVector(const std::vector<ControlElement>& legs,
                                                 const LeaderSettings& s, const MotionLimits& lim,
                                                 int* variable_elements) {
  if (legs.empty()) throw std::invalid_argument("empty initial trajectory");
  const int N = s.horizon_fixed;
  std::vector<ControlElement> out;
  std::vector<ControlElement> rest(legs.begin() + 1, legs.end());
  ControlElement first = legs.front();
  // The fixed part flies the start of the first leg, accelerating from rest within the limit
  // (so the guess is feasible, thesis 4.4); the rest of the leg becomes variable elements.
  // The ramp follows the faster of v_t and |v_n| (a climb straight up has no v_t).
  const double accel = std::max(lim.accel_max, 1e-6);
  const bool by_vt = first.vt >= std::abs(first.vn);
  const double lead = by_vt ? first.vt : std::abs(first.vn);
  const double len0 = lead * first.dt;
  double v = 0.0, covered = 0.0;
  for (int k = 0; k < N; ++k) {
    const double vmax_here = std::min(lead, v + accel * s.dt);
    // Do not fly past the leg: leave at least Δt_min of it, or end it exactly at the fixed part.
    double vk = vmax_here;
    const double left = len0 - covered;
    if (left <= 0)
      vk = 0.0;
    else if (vk * s.dt > left)
      vk = left / s.dt;
    ControlElement e = first;
    e.vt = by_vt ? vk : first.vt * vk / lead;
    e.vn = first.dt > 0 ? first.vn * vk / std::max(lead, 1e-9) : 0.0;
    e.omega = first.omega * vk / std::max(lead, 1e-9);
    e.dt = s.dt;
    e.alpha = k == 0 ? first.alpha : 0.0;
    out.push_back(e);
    covered += vk * s.dt;
    v = vk;
  }
  {
    const double left = len0 - covered;
    if (left > 1e-9) {
      ControlElement remainder = first;
      remainder.alpha = 0.0;
      remainder.dt = left / lead;
      rest.insert(rest.begin(), remainder);
    }
  }
  // Variable part: split legs to fit Δt_max, then split the longest until there are M.
  std::vector<ControlElement> var;
  for (const auto& leg : rest) {
    ControlElement e = leg;
    if (e.dt < s.dt_min) {  // too short: fly it slower
      const double k = e.dt / s.dt_min;
      e.vt *= k;
      e.vn *= k;
      e.omega *= k;
      e.dt = s.dt_min;
    }
    const int pieces = static_cast<int>(std::ceil(e.dt / s.dt_max - 1e-9));
    for (int k = 0; k < pieces; ++k) {
      ControlElement p = e;
      p.dt = e.dt / pieces;
      p.alpha = k == 0 ? e.alpha : 0.0;
      var.push_back(p);
    }
  }
  while (static_cast<int>(var.size()) < s.horizon_variable && !var.empty()) {
    auto it =
        std::max_element(var.begin(), var.end(), [](const auto& a, const auto& b) { return a.dt < b.dt; });
    if (it->dt / 2 < s.dt_min) break;
    ControlElement second = *it;
    it->dt /= 2;
    second.dt = it->dt;
    second.alpha = 0.0;
    var.insert(it + 1, second);
  }
  (void)lim;
  if (variable_elements) *variable_elements = static_cast<int>(var.size());
  out.insert(out.end(), var.begin(), var.end());
  return out;
}

std::vector<ControlElement> shiftExtendedVector(const std::vector<ControlElement>& elements, int N, int& M,
                                                const LeaderSettings& s) {
  std::vector<ControlElement> out(elements.begin() + 1, elements.end());
  if (M == 0) {
    // Only fixed elements left: keep the horizon by hovering at the end.
    ControlElement hover;
    hover.dt = s.dt;
    out.push_back(hover);
    return out;
  }
  // out[N-1] is the first variable element: it gives Δt to a new fixed element in front of it.
  ControlElement& v = out[N - 1];
  ControlElement fixed = v;
  fixed.dt = s.dt;
  v.alpha = 0.0;
  v.dt -= s.dt;
  out.insert(out.begin() + (N - 1), fixed);
  ControlElement& rest = out[N];
  if (rest.dt < s.dt_min) {
    const double leftover = std::max(rest.dt, 0.0);
    // Fly the leftover distance within the next element (or drop a sliver at the end).
    if (N + 1 < static_cast<int>(out.size())) {
      ControlElement& next = out[N + 1];
      const double dist = rest.vt * leftover;
      const double nd = next.dt + leftover;
      next.vt = (next.vt * next.dt + dist) / nd;
      next.vn = (next.vn * next.dt + rest.vn * leftover) / nd;
      next.omega = (next.omega * next.dt + rest.omega * leftover) / nd;
      next.dt = std::min(nd, s.dt_max);
    }
    out.erase(out.begin() + N);
    --M;
  }
  return out;
}

ClearanceReport checkClearance(const Pose& start, const std::vector<ControlElement>& elements,
                               const MigrationModel& m, const DistanceField& field, double robot_radius,
                               double spacing) {
  ClearanceReport r;
  Pose pose = start;
  double t0 = 0.0;
  auto visit = [&](const Pose& p, double t) {
    const DistanceResult d = field.query(p.position, robot_radius);
    if (d.distance < r.min_clearance) {
      r.min_clearance = d.distance;
      r.time = t;
      r.where = p.position;
      r.obstacle = d.obstacle;
    }
  };
  for (const auto& e : elements) {
    pose = migrate(pose, e.alpha, m);
    const double len = std::hypot(e.vt, e.vn) * e.dt;
    const int n = std::max(1, static_cast<int>(std::ceil(len / spacing)));
    for (int k = 0; k <= n; ++k) {
      const double tau = e.dt * k / n;
      visit(propagate(pose, e.vt, e.vn, e.omega, tau), t0 + tau);
    }
    pose = propagate(pose, e.vt, e.vn, e.omega, e.dt);
    t0 += e.dt;
  }
  if (elements.empty()) visit(start, 0.0);
  return r;
}

int countManeuvers(const std::vector<ControlElement>& elements, double threshold) {
  return static_cast<int>(std::count_if(elements.begin(), elements.end(),
                                        [&](const auto& e) { return std::abs(e.alpha) > threshold; }));
}

double trajectoryCurvature(const std::vector<ControlElement>& elements) {
  double c = 0.0;
  for (const auto& e : elements) c += std::abs(e.omega) * e.dt;
  return c;
}

double timeOfFlight(const std::vector<ControlElement>& elements, double v0, double accel, double t_mig,
                    double threshold) {
  double t = 0.0;
  for (size_t j = 0; j < elements.size(); ++j) {
    t += elements[j].dt;
    if (std::abs(elements[j].alpha) > threshold) {
      const double before = j == 0 ? v0 : elements[j - 1].vt;
      t += std::abs(before) / accel + t_mig + std::abs(elements[j].vt) / accel;
    }
  }
  return t;
}

std::vector<TimedSample> timedSamples(const Pose& start, const std::vector<ControlElement>& elements,
                                      const MigrationModel& m, double step, double v0, double accel,
                                      double t_mig, double threshold) {
  std::vector<TimedSample> out;
  Pose pose = start;
  double t = 0.0;
  out.push_back({0.0, start, 0.0, 0.0, 0.0});
  for (size_t j = 0; j < elements.size(); ++j) {
    const auto& e = elements[j];
    if (std::abs(e.alpha) > threshold) {
      const double before = j == 0 ? v0 : elements[j - 1].vt;
      t += std::abs(before) / accel + t_mig + std::abs(e.vt) / accel;
    }
    pose = migrate(pose, e.alpha, m);
    const int n = std::max(1, static_cast<int>(std::ceil(e.dt / step - 1e-9)));
    for (int k = 0; k <= n; ++k) {
      if (k == 0 && std::abs(e.alpha) <= threshold) continue;
      const double tau = e.dt * k / n;
      out.push_back({t + tau, propagate(pose, e.vt, e.vn, e.omega, tau), e.vt, e.vn, e.omega});
    }
    pose = propagate(pose, e.vt, e.vn, e.omega, e.dt);
    t += e.dt;
  }
  return out;
}

}  // namespace vleader
