#include "vleader/planner/formation_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "vleader/scene/distance_field.hpp"

namespace vleader {

Eigen::Vector2d heading(double yaw) { return {std::cos(yaw), std::sin(yaw)}; }
Eigen::Vector2d leftNormal(double yaw) { return {-std::sin(yaw), std::cos(yaw)}; }

Eigen::Vector3d desiredPositionStraight(const Pose& leader, const CurvilinearOffset& o) {
  const double c = std::cos(leader.yaw), s = std::sin(leader.yaw);
  return {leader.position.x() - o.p * c - o.q * s, leader.position.y() + o.q * c - o.p * s,
          leader.position.z() + o.r};
}

LeaderPath::LeaderPath(const Pose& start) { restart(start); }

void LeaderPath::restart(const Pose& pose) {
  poses_.assign(1, pose);
  arc_.assign(1, 0.0);
}

void LeaderPath::append(const Pose& pose) {
  const double ds = (pose.position.head<2>() - poses_.back().position.head<2>()).norm();
  if (ds < 1e-9) {
    poses_.back() = pose;  // hovering or yawing in place: keep one pose per place
    return;
  }
  poses_.push_back(pose);
  arc_.push_back(arc_.back() + ds);
}

Pose LeaderPath::poseAtArc(double s) const {
  if (s <= 0.0) {
    Pose p = poses_.front();
    p.position.head<2>() += s * heading(p.yaw);
    return p;
  }
  if (s >= arc_.back()) return poses_.back();
  const auto it = std::upper_bound(arc_.begin(), arc_.end(), s);
  const size_t i = static_cast<size_t>(it - arc_.begin());
  const double w = (s - arc_[i - 1]) / (arc_[i] - arc_[i - 1]);
  Pose p;
  p.position = (1 - w) * poses_[i - 1].position + w * poses_[i].position;
  double dyaw = std::remainder(poses_[i].yaw - poses_[i - 1].yaw, 2 * M_PI);
  p.yaw = poses_[i - 1].yaw + w * dyaw;
  return p;
}

Eigen::Vector3d LeaderPath::desiredPositionAt(double s, const CurvilinearOffset& o) const {
  const Pose back = poseAtArc(s - o.p);
  Eigen::Vector3d d;
  d.head<2>() = back.position.head<2>() + o.q * leftNormal(back.yaw);
  d.z() = back.position.z() + o.r;
  return d;
}

Eigen::Vector3d LeaderPath::desiredPosition(const CurvilinearOffset& o) const {
  return desiredPositionAt(length(), o);
}

double LeaderPath::nearestArc(const Eigen::Vector3d& position, const CurvilinearOffset& o, double from,
                              double to, double step) const {
  double best = to, best_d = (desiredPositionAt(to, o) - position).squaredNorm();
  const int n = from < to ? static_cast<int>(std::ceil((to - from) / step)) : 0;
  for (int k = n - 1; k >= 0; --k) {  // from the leader's end backwards: later arcs win ties
    const double s = from + k * step;
    const double d = (desiredPositionAt(s, o) - position).squaredNorm();
    if (d < best_d) {
      best_d = d;
      best = s;
    }
  }
  return best;
}

FollowerReference followerReference(const LeaderPath& path, const std::vector<double>& leader_arcs,
                                    double place_arc, const CurvilinearOffset& o, double dt,
                                    double catch_up_speed) {
  FollowerReference r;
  const int N = static_cast<int>(leader_arcs.size()) - 1;
  const double start = std::min(place_arc, leader_arcs[0]);
  for (int k = 0; k <= N; ++k) r.arcs.push_back(std::min(leader_arcs[k], start + k * dt * catch_up_speed));
  for (int k = 1; k <= N; ++k) r.desired.push_back(path.desiredPositionAt(r.arcs[k], o));
  for (int k = 0; k < N; ++k) {
    // The place's own path: the leader's path p behind the place's arc.
    const Pose a = path.poseAtArc(r.arcs[k] - o.p), b = path.poseAtArc(r.arcs[k + 1] - o.p);
    const double turn = std::remainder(b.yaw - a.yaw, 2 * M_PI);
    ControlElement c;
    c.vt = (r.arcs[k + 1] - r.arcs[k] - o.q * turn) / dt;
    c.vn = (b.position.z() - a.position.z()) / dt;
    c.omega = turn / dt;
    c.dt = dt;
    r.controls.push_back(c);
  }
  return r;
}

void deformAroundObstacles(const LeaderPath& path, const CurvilinearOffset& o, const DistanceField& field,
                           double clearance, FollowerReference& ref) {
  for (size_t k = 0; k < ref.desired.size(); ++k) {
    if (field.query(ref.desired[k]).distance >= clearance) continue;
    double lo = 0.0, hi = 1.0;  // share of q: lo clears (or is the path itself), hi does not
    for (int it = 0; it < 6; ++it) {
      const double mid = 0.5 * (lo + hi);
      const Eigen::Vector3d d = path.desiredPositionAt(ref.arcs[k + 1], {o.p, mid * o.q, o.r});
      (field.query(d).distance >= clearance ? lo : hi) = mid;
    }
    ref.desired[k] = path.desiredPositionAt(ref.arcs[k + 1], {o.p, lo * o.q, o.r});
  }
}

MigrationCircle migrationCircle(const std::vector<Eigen::Vector3d>& f, double safety_radius) {
  MigrationCircle c;
  double dmax = -1.0;
  for (size_t a = 0; a < f.size(); ++a)
    for (size_t b = a + 1; b < f.size(); ++b) {
      const double d = (f[a] - f[b]).norm();
      if (d > dmax + 1e-12) {
        dmax = d;
        c.follower_a = static_cast<int>(a);
        c.follower_b = static_cast<int>(b);
      }
    }
  if (f.size() == 1) {
    c.center = f[0];
    c.radius = safety_radius;
    c.follower_a = c.follower_b = 0;
    return c;
  }
  c.center = 0.5 * (f[c.follower_a] + f[c.follower_b]);
  c.radius = dmax / 2 + safety_radius;
  return c;
}

Pose migratedLeader(const Pose& leader, double alpha, const MigrationCircle& circle) {
  Pose p;
  p.position.head<2>() = circle.center.head<2>() + circle.radius * heading(alpha + leader.yaw);
  p.position.z() = leader.position.z();
  p.yaw = leader.yaw + alpha;
  return p;
}

std::vector<CurvilinearOffset> offsetsFromDesired(const Pose& after,
                                                  const std::vector<Eigen::Vector3d>& desired,
                                                  const std::vector<CurvilinearOffset>& offsets) {
  std::vector<CurvilinearOffset> out;
  out.reserve(offsets.size());
  const double c1 = std::cos(after.yaw), s1 = std::sin(after.yaw);
  for (size_t i = 0; i < offsets.size(); ++i) {
    const double dx = after.position.x() - desired[i].x(), dy = after.position.y() - desired[i].y();
    out.push_back({dx * c1 + dy * s1, -dy * c1 + dx * s1, offsets[i].r});
  }
  return out;
}

std::vector<CurvilinearOffset> recomputeOffsets(const Pose& before, const Pose& after,
                                                const std::vector<CurvilinearOffset>& offsets) {
  std::vector<Eigen::Vector3d> desired;
  for (const auto& o : offsets) desired.push_back(desiredPositionStraight(before, o));
  return offsetsFromDesired(after, desired, offsets);
}

double rotatedHeading(double yaw, double alpha) { return yaw + alpha; }

namespace {

// Offsets as leader-frame points (forward, left): d = (−p, q).
std::vector<Eigen::Vector3d> followerPointsAtOrigin(const std::vector<CurvilinearOffset>& o) {
  std::vector<Eigen::Vector3d> pts;
  for (const auto& f : o) pts.emplace_back(-f.p, f.q, f.r);
  return pts;
}

// The circle is horizontal (thesis 5.2.2): the farthest pair by horizontal distance, in the leader
// frame (forward, left).
MigrationCircle planarCircle(const std::vector<CurvilinearOffset>& offsets) {
  auto planar = followerPointsAtOrigin(offsets);
  for (auto& p : planar) p.z() = 0.0;
  return migrationCircle(planar, 0.0);
}

double boundingRadius(const std::vector<CurvilinearOffset>& offsets) {
  double r = 0.0;
  for (const auto& o : offsets) r = std::max(r, std::hypot(o.p, o.q, o.r));
  return r;
}

}  // namespace

FormationGeometry prepareFormation(const FormationSpec& spec) {
  if (spec.followers.empty()) throw std::invalid_argument("the formation needs at least one follower");
  FormationGeometry g;
  g.offsets = spec.followers;
  const MigrationCircle circle = planarCircle(g.offsets);
  const double half = circle.radius;  // d_max / 2
  Eigen::Vector2d c = circle.center.head<2>();
  if (spec.safety_radius >= 0.0) {
    // Put the centre on the leader's axis, d_max/2 + r_s behind it.
    const Eigen::Vector2d target(-(half + spec.safety_radius), 0.0);
    const Eigen::Vector2d shift = target - c;
    for (auto& o : g.offsets) {
      o.p -= shift.x();
      o.q += shift.y();
    }
    c = target;
    g.safety_radius = spec.safety_radius;
  } else {
    g.safety_radius = c.norm() - half;
    if (g.safety_radius <= 0.0 || c.x() >= 0.0)
      throw std::invalid_argument("the leader is not in front of the formation (thesis 5.1): its distance " +
                                  std::to_string(c.norm()) +
                                  " m from the migration circle's centre must exceed half " +
                                  "the largest follower distance " + std::to_string(half) +
                                  " m, with the centre behind the leader (p > 0); or give formation." +
                                  "safety_radius r_s to place the leader d_max/2 + r_s ahead of the centre");
  }
  g.circle_radius = c.norm();
  g.migration.center_offset = c;
  g.bounding_radius = boundingRadius(g.offsets);
  return g;
}

FormationGeometry reshapeFormation(const FormationGeometry& formation,
                                   std::vector<CurvilinearOffset> offsets) {
  FormationGeometry g = formation;
  g.offsets = std::move(offsets);
  const MigrationCircle circle = planarCircle(g.offsets);
  g.migration.center_offset = circle.center.head<2>();
  g.circle_radius = g.migration.center_offset.norm();
  g.safety_radius = g.circle_radius - circle.radius;
  g.bounding_radius = boundingRadius(g.offsets);
  return g;
}

std::vector<CurvilinearOffset> rotateOffsets(const std::vector<CurvilinearOffset>& offsets,
                                             const MigrationModel& m, double alpha) {
  const double ca = std::cos(alpha), sa = std::sin(alpha);
  std::vector<CurvilinearOffset> out;
  for (const auto& o : offsets) {
    const Eigen::Vector2d d = Eigen::Vector2d(-o.p, o.q) - m.center_offset;
    const Eigen::Vector2d r(ca * d.x() + sa * d.y(), -sa * d.x() + ca * d.y());  // R(−α) d
    const Eigen::Vector2d n = r + m.center_offset;
    out.push_back({-n.x(), n.y(), o.r});
  }
  return out;
}

}  // namespace vleader
