// The arc-cornered initial trajectory (thesis 4.4: the initial trajectory is feasible) on
// synthetic waypoint lists: laid out as the extended vector, it ends at the last waypoint and every
// element keeps the leader problem's bounds (LeaderProblem::bounds: v_t, |v_n|, |ω|, Δt; α in
// [−π, π]), with heights changing, legs shorter than an element, a hairpin and turns too small for
// an arc of their own.

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "vleader/planner/initial_trajectory.hpp"

namespace vleader {
namespace {

// small_house_auto.yaml's limits and planner settings; the migration circle's centre 0.7 m behind
// the leader (office.yaml's formation).
struct ArcGuess {
  MotionLimits limits{0.0, 0.8, 0.4, 1.0, 1.0, 2.0};
  LeaderSettings settings;
  MigrationModel migration;
  WaypointOptions options;
  Pose start;
  ArcGuess() {
    settings.horizon_fixed = 6;
    settings.horizon_variable = 16;
    settings.dt = 0.25;
    settings.dt_min = 0.1;
    settings.dt_max = 2.5;
    migration.center_offset = {-0.7, 0.0};
    options.corners = CornerStyle::Arc;
    options.speed = 0.6;
    options.arc_radius = 0.4;
    start.position = {0.0, 0.0, 1.0};
  }
  std::vector<ControlElement> build(const std::vector<Eigen::Vector3d>& wps) {
    options.limits = limits;
    options.dt_min = settings.dt_min;
    int variable = 0;
    return layOutExtendedVector(legsThroughWaypoints(start, wps, migration, options), settings, limits, &variable);
  }
};

// Rounding only: every leg aims at its end from the pose the elements before it really reach, so
// the end is the last waypoint to a few ulps of the flight's length; 1 µm is 1/300000 of a 0.3 m
// goal tolerance.
constexpr double kEndTolerance = 1e-6;
// The bounds are met by construction up to the rounding of a division (Δt = L / v, v = L / Δt).
constexpr double kBoundSlack = 1e-9;

void expectWithinBounds(const std::vector<ControlElement>& e, const ArcGuess& g, const std::string& what) {
  const MotionLimits& L = g.limits;
  const LeaderSettings& S = g.settings;
  for (size_t j = 0; j < e.size(); ++j) {
    const std::string at = what + ", element " + std::to_string(j);
    EXPECT_GE(e[j].vt, L.vt_min - kBoundSlack) << at;
    EXPECT_LE(e[j].vt, L.vt_max + kBoundSlack) << at;
    EXPECT_LE(std::abs(e[j].vn), L.vn_max + kBoundSlack) << at;
    EXPECT_LE(std::abs(e[j].omega), L.omega_max + kBoundSlack) << at;
    EXPECT_LE(std::abs(e[j].alpha), M_PI) << at;
    if (static_cast<int>(j) < S.horizon_fixed) {
      EXPECT_NEAR(e[j].dt, S.dt, kBoundSlack) << at;
    } else {
      EXPECT_GE(e[j].dt, S.dt_min - kBoundSlack) << at;
      EXPECT_LE(e[j].dt, S.dt_max + kBoundSlack) << at;
    }
  }
}

// Horizontal distance from p to the polyline start → waypoints.
double offPolyline(const Eigen::Vector3d& p, const Eigen::Vector3d& start, const std::vector<Eigen::Vector3d>& wps) {
  double best = 1e300;
  Eigen::Vector2d a = start.head<2>();
  for (const auto& w : wps) {
    const Eigen::Vector2d b = w.head<2>(), ab = b - a;
    const double t = ab.squaredNorm() > 0 ? std::clamp((p.head<2>() - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
    best = std::min(best, (a + t * ab - p.head<2>()).norm());
    a = b;
  }
  return best;
}

// Reaches the last waypoint within bounds and, without maneuvers on the way, keeps to the
// polyline: an arc tangent to two legs lies within its radius (≤ arc_radius) of them, the slight
// curves that take up a small turn within a few centimetres.
void expectSoundGuess(ArcGuess& g, const std::vector<Eigen::Vector3d>& wps, const std::string& what,
                      bool keeps_to_polyline = true) {
  const auto e = g.build(wps);
  ASSERT_FALSE(e.empty()) << what;
  const Pose end = endPose(g.start, e, g.migration);
  EXPECT_LT((end.position - wps.back()).norm(), kEndTolerance)
      << what << ": ends at " << end.position.transpose() << ", the goal is " << wps.back().transpose();
  expectWithinBounds(e, g, what);
  if (!keeps_to_polyline) return;
  const auto samples = timedSamples(g.start, e, g.migration, 0.05, 0.0, g.limits.accel_max, 1.0);
  double worst = 0.0;
  for (size_t k = 1; k < samples.size(); ++k)  // after the start's maneuver
    worst = std::max(worst, offPolyline(samples[k].pose.position, g.start.position, wps));
  EXPECT_LE(worst, g.options.arc_radius) << what;
}

TEST(ArcInitialTrajectory, AClimbingZigZagEndsAtTheGoal) {
  ArcGuess g;
  // ±42° turns every 2.2 m, climbing 0.4 m a leg; the last leg climbs 1.2 m over 1.5 m, faster
  // than vn_max = 0.4 m/s at the cruise speed 0.6 m/s: that leg is flown slower.
  expectSoundGuess(g, {{2, 1, 1.4}, {4, -1, 1.8}, {6, 1, 2.2}, {8, -1, 2.6}, {9.5, -1, 3.8}}, "zig-zag");
}

TEST(ArcInitialTrajectory, VeryShortLegsEndAtTheGoal) {
  ArcGuess g;
  // Legs of 2–15 cm with sharp turns between them (0.06 m is one Δt_min at the cruise speed) and
  // a short last leg.
  expectSoundGuess(g,
                   {{1, 0, 1}, {1.02, 0.01, 1}, {1.1, 0.1, 1.05}, {1.1, 0.25, 1.1}, {0.98, 0.3, 1.1}, {3, 0.3, 1},
                    {3.04, 0.33, 1}},
                   "short legs");
}

TEST(ArcInitialTrajectory, ANearHairpinTurnEndsAtTheGoal) {
  ArcGuess g;
  // 178° at (3, 0): the arc's radius is cut to a few centimetres; flown at ω_max it is slow, never
  // faster than ω_max. Then a right angle.
  expectSoundGuess(g, {{3, 0, 1}, {0.5, 0.09, 1.2}, {0.5, 2, 1.2}}, "hairpin");
}

TEST(ArcInitialTrajectory, TinyTurnsEndAtTheGoal) {
  ArcGuess g;
  // Turns below min_turn (0.05 rad), and a start heading 0.04 rad off the first leg: no arc or
  // maneuver each, the legs curve slightly to their ends instead of flying on in a wrong heading.
  g.start.yaw = 0.04;
  expectSoundGuess(g, {{3, 0.06, 1}, {6, 0.0, 1}, {9, 0.1, 1.1}, {12, 0.05, 1.1}, {15, 0.2, 1.1}}, "tiny turns");
}

TEST(ArcInitialTrajectory, AClimbStraightUpThenATurnEndsAtTheGoal) {
  ArcGuess g;
  // A leg without horizontal length (no v_t; the layout's fixed part climbs), then the formation
  // turns in place by 90° at its top.
  expectSoundGuess(g, {{0, 0, 2.0}, {2, 0, 2.0}, {2, 0, 1.2}, {2, 2, 1.2}}, "climb straight up");
}

TEST(ArcInitialTrajectory, AMinimumSpeedTurnsTightCornersByManeuvers) {
  ArcGuess g;
  // vt_min = 0.2 m/s: the hairpin's arc (a few centimetres' radius) cannot be flown that slowly
  // within ω_max and becomes a rotation maneuver, which moves the leader on its circle (off the
  // polyline); the two right angles keep their arcs (0.4 m at 0.4 m/s). Still at the goal, within
  // bounds.
  g.limits.vt_min = 0.2;
  const std::vector<Eigen::Vector3d> wps{{3, 0, 1}, {0.5, 0.09, 1.2}, {0.5, 2, 1.2}, {3, 2, 1.5}};
  expectSoundGuess(g, wps, "vt_min", false);
  EXPECT_EQ(countManeuvers(g.build(wps)), 1);
}

}  // namespace
}  // namespace vleader
