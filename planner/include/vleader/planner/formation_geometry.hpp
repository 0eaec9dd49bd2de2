#pragma once
// Formation geometry as pure functions: followers' desired positions from curvilinear offsets
// (thesis 4.5, Barfoot & Clark), the virtual leader's migration circle (thesis 5.2.2) and the
// recomputation of p_i, q_i after a migration (thesis 5.2.3).

#include <Eigen/Core>
#include <vector>

#include "vleader/planner/control_element.hpp"
#include "vleader/planner/formation.hpp"
#include "vleader/planner/kinematics.hpp"

namespace vleader {

class DistanceField;

/// Unit heading h(θ) = (cos θ, sin θ) and left normal n(θ) = (−sin θ, cos θ), in the plane.
Eigen::Vector2d heading(double yaw);
Eigen::Vector2d leftNormal(double yaw);

/// Desired position of a follower behind a leader flying straight (thesis 5.2.3):
/// x = x_l − p cos θ − q sin θ, y = y_l + q cos θ − p sin θ, z = z_l + r.
Eigen::Vector3d desiredPositionStraight(const Pose& leader, const CurvilinearOffset& offset);

/// The leader's path so far, as horizontal arc length → pose (Barfoot & Clark's curvilinear
/// frame). Before the first pose the path extends straight backwards along the first heading,
/// which is how a formation is defined before it has flown and right after a migration.
class LeaderPath {
 public:
  explicit LeaderPath(const Pose& start);
  /// Appends a pose reached by flight (arc length grows by the horizontal distance).
  void append(const Pose& pose);
  /// Restarts the path at a pose (after a migration: the new offsets are defined on a straight line).
  void restart(const Pose& pose);
  double length() const { return arc_.back(); }
  /// Pose at arc length s (linear interpolation between stored poses, yaw interpolated).
  Pose poseAtArc(double s) const;
  /// Desired position of a follower when the leader is at the path's end: the point p behind
  /// along the path, q along that point's left normal, r above it.
  Eigen::Vector3d desiredPosition(const CurvilinearOffset& offset) const;
  /// The same for the leader at arc length s along the path.
  Eigen::Vector3d desiredPositionAt(double s, const CurvilinearOffset& offset) const;
  /// Where a follower is along its place's path: the leader arc in [from, to] whose desired
  /// position is nearest to `position` (sampled every `step`; the later arc on ties).
  double nearestArc(const Eigen::Vector3d& position, const CurvilinearOffset& offset, double from, double to,
                    double step = 0.02) const;

 private:
  std::vector<Pose> poses_;
  std::vector<double> arc_;
};

/// A follower's reference for one MPC step (thesis 4.5): where its place is along the leader's
/// path and how the place moves.
struct FollowerReference {
  std::vector<double> arcs;              ///< leader arc of the place at t + kΔt, k = 0..N
  std::vector<Eigen::Vector3d> desired;  ///< desired positions at t + kΔt, k = 1..N
  std::vector<ControlElement> controls;  ///< reference controls of elements 0..N−1 (α = 0, Δt)
};

/// The reference of a follower whose place is at leader arc `place_arc` now, with the leader at
/// `leader_arcs[k]` at t + kΔt (k = 0..N) along `path` (flown and predicted). The place keeps up
/// with the leader but advances by at most `catch_up_speed`·Δt per element: a follower that fell
/// behind is led back to its place along the path the leader flew (re-timed), not pulled straight
/// at a place it cannot reach. Controls (thesis 4.5, "p_i and q_i have to be taken into
/// account"): the path where the place is, p behind the leader's arc — the leader's motion of p/v
/// earlier — flown at the place's speed: over an element the place's path turns by Δθ, climbs by
/// Δz and advances by Δs, so v_t = (Δs − qΔθ)/Δt (on a curve v_t(1 − qκ)), v_n = Δz/Δt, ω = Δθ/Δt.
FollowerReference followerReference(const LeaderPath& path, const std::vector<double>& leader_arcs,
                                    double place_arc, const CurvilinearOffset& offset, double dt,
                                    double catch_up_speed);

/// A desired position closer than `clearance` (centre to obstacle) to a known obstacle cannot be
/// flown to; the formation deforms (thesis 6.2): that place moves along its normal toward the
/// leader's own path, which the leader planned clear, keeping the largest share of q that clears
/// it (bisection to 1/64 of q; the path point itself when nothing clears).
void deformAroundObstacles(const LeaderPath& path, const CurvilinearOffset& offset,
                           const DistanceField& field, double clearance, FollowerReference& reference);

/// The leader's migration circle (thesis 5.2.2): centre at the midpoint of the two followers
/// farthest apart, radius r = d_max/2 + r_s.
struct MigrationCircle {
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  double radius = 0.0;
  int follower_a = -1, follower_b = -1;  ///< the farthest pair
};

MigrationCircle migrationCircle(const std::vector<Eigen::Vector3d>& follower_positions, double safety_radius);

/// The leader after migrating by α on its circle: X = F_x + r cos(α + α_c), Y = F_y + r sin(α + α_c),
/// heading α_c + α (thesis 5.2.2). z is kept.
Pose migratedLeader(const Pose& leader, double alpha, const MigrationCircle& circle);

/// New curvilinear offsets after a migration, from the followers' desired positions before it
/// (thesis 5.2.3). r_i is unchanged.
std::vector<CurvilinearOffset> recomputeOffsets(const Pose& leader_before, const Pose& leader_after,
                                                const std::vector<CurvilinearOffset>& offsets);

/// The same from given desired positions (thesis 5.2.3's second formula): the offsets that put
/// every follower's desired position, behind the leader `after` on a straight line, at `desired[i]`.
std::vector<CurvilinearOffset> offsetsFromDesired(const Pose& after,
                                                  const std::vector<Eigen::Vector3d>& desired,
                                                  const std::vector<CurvilinearOffset>& offsets);

/// Heading of every robot rotated by α (thesis 5.2.2, R ← R·R_α; for yaw-only attitudes this adds α).
double rotatedHeading(double yaw, double alpha);

/// A formation prepared for planning: offsets such that the virtual leader sits on its migration
/// circle, so the thesis' migration formula is exactly a rotation about the circle's centre and
/// α = 0 changes nothing (docs/architecture.md).
struct FormationGeometry {
  std::vector<CurvilinearOffset> offsets;
  double safety_radius = 0.0;  ///< r_s
  double circle_radius = 0.0;  ///< d_max/2 + r_s
  MigrationModel migration;    ///< centre offset c in the leader frame (forward, left)
  /// Largest distance of any follower from the leader in the horizontal plane (+ height).
  double bounding_radius = 0.0;
};

/// r_s < 0: keep the offsets, derive r_s = |c| − d_max/2 (must be > 0: the leader in front of the
/// formation, thesis 5.1). r_s ≥ 0: shift the offsets so the centre lies on the leader's axis at
/// distance d_max/2 + r_s behind it. Throws std::invalid_argument when the leader would be inside.
FormationGeometry prepareFormation(const FormationSpec& spec);

/// The formation with new offsets (after a migration, thesis 5.2.3): the migration model's centre is
/// the midpoint of the farthest pair of the new desired positions, in the new leader frame, and r_s
/// the leader's distance from it beyond d_max/2.
FormationGeometry reshapeFormation(const FormationGeometry& formation,
                                   std::vector<CurvilinearOffset> offsets);

/// Offsets after a migration by α expressed through the centre offset: the followers' desired
/// positions stay fixed, so d' = R(−α)(d − c) + c with d = (−p, q) (equivalent to recomputeOffsets).
std::vector<CurvilinearOffset> rotateOffsets(const std::vector<CurvilinearOffset>& offsets,
                                             const MigrationModel& migration, double alpha);

}  // namespace vleader
