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

ControlElement straightTo(const Pose& pose, const Eigen::Vector3d& target, double speed) {
  const double len = (target - pose.position).head<2>().norm();
  ControlElement e;
  e.vt = speed;
  e.dt = std::max(len / speed, 1e-6);
  e.vn = (target.z() - pose.position.z()) / e.dt;
  return e;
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
    ControlElement leg = straightTo(pose, target, o.speed);
    leg.alpha = alpha;
    pose.yaw = std::atan2(target.y() - pose.position.y(), target.x() - pose.position.x());
    pose = propagate(pose, leg.vt, leg.vn, 0.0, leg.dt);
    pose.position = target;
    legs.push_back(leg);
  }
  return legs;
}

// Corners as arcs of o.arc_radius (cut back where the legs are short); the formation starts at
// rest, so a first heading change is still a maneuver.
std::vector<ControlElement> legsWithArcs(const Pose& start, const std::vector<Eigen::Vector3d>& wps,
                                         const MigrationModel& m, const WaypointOptions& o) {
  std::vector<ControlElement> legs;
  Pose pose = start;
  std::vector<Eigen::Vector3d> pts;
  for (const auto& w : wps)
    if ((w - (pts.empty() ? start.position : pts.back())).head<2>().norm() > 1e-6) pts.push_back(w);
  if (pts.empty()) return legs;
  double alpha0 = 0.0;
  const double h0 = std::atan2(pts[0].y() - pose.position.y(), pts[0].x() - pose.position.x());
  if (std::abs(wrapAngle(h0 - pose.yaw)) > o.min_turn) {
    alpha0 = maneuverTowards(pose, pts[0], m);
    pose = migrate(pose, alpha0, m);
  }
  pts.insert(pts.begin(), pose.position);
  const size_t n = pts.size();
  std::vector<double> cut(n, 0.0), turn(n, 0.0);
  for (size_t i = 1; i + 1 < n; ++i) {
    const Eigen::Vector2d a = (pts[i] - pts[i - 1]).head<2>(), b = (pts[i + 1] - pts[i]).head<2>();
    turn[i] = wrapAngle(std::atan2(b.y(), b.x()) - std::atan2(a.y(), a.x()));
    if (std::abs(turn[i]) <= o.min_turn) {
      turn[i] = 0.0;
      continue;
    }
    cut[i] = std::min({o.arc_radius * std::tan(std::abs(turn[i]) / 2), 0.45 * a.norm(), 0.45 * b.norm()});
  }
  pose.yaw = std::atan2(pts[1].y() - pts[0].y(), pts[1].x() - pts[0].x());
  for (size_t i = 1; i < n; ++i) {
    const Eigen::Vector3d dir = (pts[i] - pts[i - 1]).normalized();
    const Eigen::Vector3d from = pts[i - 1] + dir * cut[i - 1] / dir.head<2>().norm();
    const Eigen::Vector3d to = pts[i] - dir * cut[i] / dir.head<2>().norm();
    Pose at = pose;
    at.position = from;
    ControlElement leg = straightTo(at, to, o.speed);
    if (i == 1) leg.alpha = alpha0;
    legs.push_back(leg);
    pose.position = to;
    if (i + 1 < n && turn[i] != 0.0) {
      const double R = cut[i] / std::tan(std::abs(turn[i]) / 2);
      ControlElement arc;
      arc.vt = o.speed;
      arc.dt = R * std::abs(turn[i]) / o.speed;
      arc.omega = turn[i] / arc.dt;
      legs.push_back(arc);
      pose = propagate(pose, arc.vt, 0.0, arc.omega, arc.dt);
    }
    if (i + 1 < n) pose.yaw = std::atan2(pts[i + 1].y() - pts[i].y(), pts[i + 1].x() - pts[i].x());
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
  const double accel = std::max(lim.accel_max, 1e-6);
  const double len0 = first.vt * first.dt;
  double v = 0.0, covered = 0.0;
  for (int k = 0; k < N; ++k) {
    const double vmax_here = std::min(first.vt, v + accel * s.dt);
    // Do not fly past the leg: leave at least Δt_min of it, or end it exactly at the fixed part.
    double vk = vmax_here;
    const double left = len0 - covered;
    if (left <= 0)
      vk = 0.0;
    else if (vk * s.dt > left)
      vk = left / s.dt;
    ControlElement e = first;
    e.vt = vk;
    e.vn = first.dt > 0 ? first.vn * vk / std::max(first.vt, 1e-9) : 0.0;
    e.omega = first.omega * vk / std::max(first.vt, 1e-9);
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
      remainder.dt = left / first.vt;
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
