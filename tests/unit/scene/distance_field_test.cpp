// Distance field: signed distances, witnesses and gradients against independent computations.
//
// Tolerances:
//  - boxes and spheres are closed form in the library too, so only rounding separates them from the
//    reference: 1e-9 m at coordinates of ~100 m (~1e5 ulps of slack, still far below any use);
//  - convex hulls go through GJK (libccd, tolerance 1e-9) plus a witness projection: the 1e-6 m target
//    of docs/dependencies.md (~1e-6 m at tolerance 1e-9) bounds it;
//  - gradients: central differences with h = 1e-4 m. Truncation is O(h^2 / d) <= 1e-7 for d >= 0.1 m;
//    GJK noise of ~1e-9 m gives ~1e-5 in the quotient; 1e-4 covers both (about h^(1/3) * 1e-3).

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <thread>

#include "vleader/scene/box.hpp"
#include "vleader/scene/convex_hull.hpp"
#include "vleader/scene/polytope.hpp"
#include "vleader/scene/distance_field.hpp"

namespace vleader {
namespace {

constexpr double kExact = 1e-9;
constexpr double kGjk = 1e-6;

// ---- independent references ------------------------------------------------------------------

/// Closed-form signed distance to a yawed box, written in its own frame.
double boxReference(const Eigen::Vector3d& c, const Eigen::Vector3d& size, double yaw,
                    const Eigen::Vector3d& p) {
  const Eigen::Vector3d q = Eigen::AngleAxisd(-yaw, Eigen::Vector3d::UnitZ()) * (p - c);
  const Eigen::Vector3d e = q.cwiseAbs() - 0.5 * size;
  return e.cwiseMax(0.0).norm() + std::min(e.maxCoeff(), 0.0);
}

Eigen::Vector3d closestOnSegment(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                 const Eigen::Vector3d& b) {
  const Eigen::Vector3d ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return a + t * ab;
}

/// Nearest point of a triangle: the plane projection if it falls inside, else the nearest edge point.
Eigen::Vector3d closestOnTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                  const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d n = (b - a).cross(c - a).normalized();
  const Eigen::Vector3d q = p - n.dot(p - a) * n;
  auto left = [&](const Eigen::Vector3d& u, const Eigen::Vector3d& v) {
    return (v - u).cross(q - u).dot(n) >= 0.0;
  };
  if (left(a, b) && left(b, c) && left(c, a)) return q;
  Eigen::Vector3d best = closestOnSegment(p, a, b);
  for (const Eigen::Vector3d& s : {closestOnSegment(p, b, c), closestOnSegment(p, c, a)})
    if ((s - p).norm() < (best - p).norm()) best = s;
  return best;
}

/// Brute force over the hull's triangles; the sign from Polytope::contains.
double hullReference(const ConvexHull& h, const Eigen::Vector3d& p, Eigen::Vector3d* witness = nullptr) {
  double best = INFINITY;
  for (const auto& t : h.triangles) {
    const Eigen::Vector3d w = closestOnTriangle(p, h.vertices[t[0]], h.vertices[t[1]], h.vertices[t[2]]);
    if ((w - p).norm() < best) {
      best = (w - p).norm();
      if (witness) *witness = w;
    }
  }
  return Polytope(h).contains(p) ? -best : best;
}

/// Largest signed face-plane distance: 0 for a point on the hull's surface.
double surfaceResidual(const ConvexHull& h, const Eigen::Vector3d& p) {
  double s = -INFINITY;
  for (const auto& t : h.triangles) {
    const Eigen::Vector3d& a = h.vertices[t[0]];
    const Eigen::Vector3d n = (h.vertices[t[1]] - a).cross(h.vertices[t[2]] - a).normalized();
    s = std::max(s, n.dot(p - a));
  }
  return s;
}

std::vector<Eigen::Vector3d> randomPoints(std::mt19937& rng, int n, const Eigen::Vector3d& c, double spread) {
  std::uniform_real_distribution<double> u(-spread, spread);
  std::vector<Eigen::Vector3d> pts;
  for (int i = 0; i < n; ++i) pts.push_back(c + Eigen::Vector3d(u(rng), u(rng), u(rng)));
  return pts;
}

// ---- empty field, basic shapes ----------------------------------------------------------------

TEST(DistanceField, EmptyFieldIsInfinitelyFar) {
  const DistanceField f({});
  EXPECT_TRUE(f.empty());
  const DistanceResult r = f.query({1, 2, 3}, 0.5);
  EXPECT_EQ(r.distance, std::numeric_limits<double>::infinity());
  EXPECT_EQ(r.obstacle, -1);
}

// An obstacle far beyond any map once crashed inside the broad phase's tree; it is refused instead.
TEST(DistanceField, RefusesAnObstacleBeyondTheSupportedExtent) {
  const std::vector<Obstacle> far = {makeBox("near", {2.5, 3, 1.5}, {1, 1, 1}),
                                     makeBox("far", {2e154, 0, 1.5}, {1, 1, 1}),
                                     makeSphere("ball", {2.5, -3, 1.5}, 0.5)};
  EXPECT_THROW(DistanceField{far}, std::invalid_argument);
  EXPECT_THROW(DistanceField({makeSphere("huge", {0, 0, 0}, 1e200)}), std::invalid_argument);
  const DistanceField edge({makeBox("edge", {DistanceField::kMaxExtent - 1, 0, 0}, {1, 1, 1})});
  EXPECT_FALSE(edge.empty());
}

TEST(DistanceField, AxisAlignedBoxFaceEdgeCornerInside) {
  const DistanceField f({makeBox("b", {1, 2, 3}, {2, 4, 6})});  // x in [0,2], y in [0,4], z in [0,6]
  EXPECT_FALSE(f.empty());
  DistanceResult r = f.query({4, 2, 3});  // face
  EXPECT_NEAR(r.distance, 2.0, kExact);
  EXPECT_TRUE(r.witness.isApprox(Eigen::Vector3d(2, 2, 3), kExact));
  EXPECT_TRUE(r.gradient.isApprox(Eigen::Vector3d(1, 0, 0), kExact));
  EXPECT_EQ(r.obstacle, 0);

  r = f.query({3, 5, 3});  // edge
  EXPECT_NEAR(r.distance, std::sqrt(2.0), kExact);
  EXPECT_TRUE(r.witness.isApprox(Eigen::Vector3d(2, 4, 3), kExact));
  EXPECT_TRUE(r.gradient.isApprox(Eigen::Vector3d(1, 1, 0).normalized(), kExact));

  r = f.query({3, 5, 7});  // corner
  EXPECT_NEAR(r.distance, std::sqrt(3.0), kExact);
  EXPECT_TRUE(r.witness.isApprox(Eigen::Vector3d(2, 4, 6), kExact));

  r = f.query({1.5, 2, 3});  // inside, nearest face x = 2
  EXPECT_NEAR(r.distance, -0.5, kExact);
  EXPECT_TRUE(r.witness.isApprox(Eigen::Vector3d(2, 2, 3), kExact));
  EXPECT_TRUE(r.gradient.isApprox(Eigen::Vector3d(1, 0, 0), kExact));

  r = f.query({1, 0.25, 3});  // inside, nearest face y = 0: gradient points outward (-y)
  EXPECT_NEAR(r.distance, -0.25, kExact);
  EXPECT_TRUE(r.gradient.isApprox(Eigen::Vector3d(0, -1, 0), kExact));

  r = f.query({2, 2, 3});  // on the surface
  EXPECT_NEAR(r.distance, 0.0, kExact);
  EXPECT_TRUE(r.gradient.isApprox(Eigen::Vector3d(1, 0, 0), kExact));
}

TEST(DistanceField, RotatedBoxMatchesClosedForm) {
  const Eigen::Vector3d c(20, -10, 5), size(3, 1, 2);
  const double yaw = 0.7;
  const Obstacle box = makeBox("b", c, size, yaw);
  const DistanceField f({box});
  std::mt19937 rng(3);
  auto pts = randomPoints(rng, 2000, c, 4.0);
  // Points within 1e-4 m of the corners and edge midpoints: where the nearest feature switches.
  std::normal_distribution<double> jitter(0.0, 1e-4);
  for (const auto& v : box.vertices())
    for (int k = 0; k < 20; ++k) pts.push_back(v + Eigen::Vector3d(jitter(rng), jitter(rng), jitter(rng)));
  const auto corners = box.vertices();
  for (int a = 0; a < 8; ++a)
    for (int b = a + 1; b < 8; ++b)
      for (int k = 0; k < 5; ++k)
        pts.push_back(0.5 * (corners[a] + corners[b]) +
                      Eigen::Vector3d(jitter(rng), jitter(rng), jitter(rng)));

  const Eigen::Matrix3d rot = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  int inside = 0;
  for (const auto& p : pts) {
    const double ref = boxReference(c, size, yaw, p);
    const DistanceResult r = f.query(p);
    ASSERT_NEAR(r.distance, ref, kExact) << p.transpose();
    // The witness is on the box surface and |p - witness| = |distance|.
    const Eigen::Vector3d wl = rot.transpose() * (r.witness - c);
    EXPECT_NEAR((wl.cwiseAbs() - 0.5 * size).maxCoeff(), 0.0, kExact);
    EXPECT_NEAR((p - r.witness).norm(), std::abs(ref), kExact);
    EXPECT_NEAR(r.gradient.norm(), 1.0, kExact);
    inside += ref < 0.0;
  }
  EXPECT_GT(inside, 50);  // both sides were exercised
}

TEST(DistanceField, SphereMatchesClosedForm) {
  const Eigen::Vector3d c(-3, 4, 12);
  const DistanceField f({makeSphere("s", c, 2.5)});
  std::mt19937 rng(5);
  for (const auto& p : randomPoints(rng, 1000, c, 5.0)) {
    const DistanceResult r = f.query(p);
    EXPECT_NEAR(r.distance, (p - c).norm() - 2.5, kExact);
    EXPECT_NEAR((r.witness - c).norm(), 2.5, kExact);
    EXPECT_TRUE(r.gradient.isApprox((p - c).normalized(), kExact));
  }
  const DistanceResult centre = f.query(c);  // every direction is a least-penetration direction
  EXPECT_NEAR(centre.distance, -2.5, kExact);
  EXPECT_NEAR(centre.gradient.norm(), 1.0, kExact);
}

TEST(DistanceField, SphereQuerySubtractsRadius) {
  const DistanceField f({makeBox("b", {0, 0, 0}, {2, 2, 2}), makeSphere("s", {10, 0, 0}, 1),
                         makeConvex("c", {{0, 10, 0}, {1, 10, 0}, {0, 11, 0}, {0, 10, 1}})});
  for (const Eigen::Vector3d& p : {Eigen::Vector3d(0, 0, 3), Eigen::Vector3d(10, 0, 2.2),
                                   Eigen::Vector3d(-0.5, 10.2, 0.3), Eigen::Vector3d(0.1, 0.2, 0.3)}) {
    const DistanceResult point = f.query(p);
    for (double radius : {0.1, 0.5, 2.0}) {
      const DistanceResult s = f.query(p, radius);
      EXPECT_NEAR(s.distance, point.distance - radius, kGjk);
      EXPECT_EQ(s.obstacle, point.obstacle);
      EXPECT_TRUE(s.witness.isApprox(point.witness, 1e-9));
    }
  }
}

// ---- convex hulls -----------------------------------------------------------------------------

// Both narrow-phase paths: a small hull is measured face by face, a large one (more than 48
// triangles) by GJK.
void expectHullMatchesBruteForce(const std::vector<Eigen::Vector3d>& cloud, const Eigen::Vector3d& c) {
  std::mt19937 rng(12);
  const ConvexHull h = computeConvexHull(cloud);
  const DistanceField f({makeConvex("c", cloud)});
  int inside = 0;
  for (const auto& p : randomPoints(rng, 3000, c, 5.0)) {
    Eigen::Vector3d w_ref;
    const double ref = hullReference(h, p, &w_ref);
    const DistanceResult r = f.query(p);
    ASSERT_NEAR(r.distance, ref, kGjk) << p.transpose();
    EXPECT_NEAR(surfaceResidual(h, r.witness), 0.0, kGjk);
    EXPECT_NEAR((p - r.witness).norm(), std::abs(ref), kGjk);
    EXPECT_NEAR(r.gradient.norm(), 1.0, kExact);
    EXPECT_EQ(r.obstacle, 0);
    inside += ref < 0.0;
  }
  EXPECT_GT(inside, 30);
}

TEST(DistanceField, ConvexHullMatchesBruteForce) {
  std::mt19937 rng(11);
  const Eigen::Vector3d c(60, -25, 8);
  const auto cloud = randomPoints(rng, 25, c, 2.0);
  ASSERT_LE(computeConvexHull(cloud).triangles.size(), 48u);
  expectHullMatchesBruteForce(cloud, c);
}

TEST(DistanceField, LargeConvexHullMatchesBruteForce) {
  std::mt19937 rng(13);
  const Eigen::Vector3d c(-20, 5, 3);
  std::vector<Eigen::Vector3d> cloud;
  for (const auto& d : randomPoints(rng, 300, Eigen::Vector3d::Zero(), 1.0))
    if (d.norm() > 0.1) cloud.push_back(c + 2.0 * d.normalized());
  ASSERT_GT(computeConvexHull(cloud).triangles.size(), 48u);
  expectHullMatchesBruteForce(cloud, c);
}

TEST(DistanceField, EightPointHullEqualsBox) {
  // The thesis' boxes are 8-point hulls: both representations must agree.
  const Obstacle box = makeBox("b", {5, 5, 1}, {2, 3, 2}, 0.3);
  const DistanceField as_box({box});
  const DistanceField as_hull({makeConvex("h", box.vertices())});
  std::mt19937 rng(13);
  for (const auto& p : randomPoints(rng, 1000, box.center, 4.0)) {
    const DistanceResult a = as_box.query(p), b = as_hull.query(p);
    EXPECT_NEAR(a.distance, b.distance, kGjk);
    EXPECT_TRUE(a.witness.isApprox(b.witness, kGjk) || (a.witness - b.witness).norm() < kGjk);
  }
}

// ---- gradients --------------------------------------------------------------------------------

TEST(DistanceField, GradientMatchesCentralDifferences) {
  const double h = 1e-4;
  const double tol = 1e-4;
  std::mt19937 rng(17);
  const auto cloud = randomPoints(rng, 15, {0, 0, 0}, 1.5);
  const std::vector<std::pair<const char*, Obstacle>> cases = {
      {"box", makeBox("b", {0, 0, 0}, {2, 1, 1.5}, 0.4)},
      {"sphere", makeSphere("s", {0, 0, 0}, 1.2)},
      {"convex", makeConvex("c", cloud)}};
  for (const auto& [label, obstacle] : cases) {
    const DistanceField f({obstacle});
    int checked = 0, total = 0;
    for (const auto& p : randomPoints(rng, 400, {0, 0, 0}, 3.0)) {
      const DistanceResult r = f.query(p);
      if (std::abs(r.distance) < 0.1) continue;  // truncation bound above needs d >= 0.1 m
      ++total;
      Eigen::Vector3d fd, fwd, bwd;
      const double d0 = r.distance;
      for (int i = 0; i < 3; ++i) {
        const Eigen::Vector3d e = Eigen::Vector3d::Unit(i) * h;
        const double dp = f.query(p + e).distance, dm = f.query(p - e).distance;
        fd[i] = (dp - dm) / (2 * h);
        fwd[i] = (dp - d0) / h;
        bwd[i] = (d0 - dm) / h;
      }
      // Inside a polytope the distance is a max of planes: skip points within h of a kink, where
      // one-sided differences disagree and no derivative exists.
      if ((fwd - bwd).norm() > 1e-3) continue;
      ++checked;
      EXPECT_LT((fd - r.gradient).norm(), tol) << label << " at " << p.transpose() << ": fd "
                                               << fd.transpose() << " analytic " << r.gradient.transpose();
    }
    EXPECT_GT(checked, 0.9 * total) << label;
  }
}

// ---- several obstacles, broad phase -----------------------------------------------------------

TEST(DistanceField, NearestObstacleAmongSeveral) {
  std::vector<Obstacle> obs = {makeBox("b0", {0, 0, 0}, {1, 1, 1}), makeSphere("s1", {5, 0, 0}, 1),
                               makeConvex("c2", {{0, 5, 0}, {1, 5, 0}, {0, 6, 0}, {0, 5, 1}}),
                               makeBox("b3", {5, 5, 0}, {2, 2, 2}, 0.5)};
  const DistanceField f(obs);
  EXPECT_EQ(f.obstacles().size(), 4u);
  EXPECT_EQ(f.obstacles()[2].name, "c2");
  EXPECT_EQ(f.query({-2, 0, 0}).obstacle, 0);
  EXPECT_EQ(f.query({7, 0, 0}).obstacle, 1);
  EXPECT_EQ(f.query({0.2, 5.2, 0.2}).obstacle, 2);
  EXPECT_EQ(f.query({5, 5, 3}).obstacle, 3);
  EXPECT_NEAR(f.query({7, 0, 0}).distance, 1.0, kExact);
  EXPECT_NEAR(f.query({5, 5, 3}).distance, 2.0, kExact);
}

TEST(DistanceField, OverlappingObstaclesReportDeepestPenetration) {
  // The point is inside both; the larger box penetrates more and must not be pruned away.
  const DistanceField f({makeBox("small", {0, 0, 0}, {1, 1, 1}), makeBox("big", {0.4, 0, 0}, {4, 4, 4})});
  const DistanceResult r = f.query({0.4, 0, 0});
  EXPECT_EQ(r.obstacle, 1);
  EXPECT_NEAR(r.distance, -2.0, kExact);
}

TEST(DistanceField, BroadPhaseEqualsBruteForceOverManyObstacles) {
  std::mt19937 rng(19);
  std::uniform_real_distribution<double> u(-50, 50), s(0.5, 4), yaw(-3, 3);
  std::vector<Obstacle> obs;
  for (int i = 0; i < 300; ++i) {
    const Eigen::Vector3d c(u(rng), u(rng), u(rng) * 0.2);
    switch (i % 3) {
      case 0:
        obs.push_back(makeBox("b", c, {s(rng), s(rng), s(rng)}, yaw(rng)));
        break;
      case 1:
        obs.push_back(makeSphere("s", c, s(rng)));
        break;
      default:
        obs.push_back(makeConvex("c", randomPoints(rng, 10, c, s(rng))));
    }
  }
  const DistanceField f(obs);
  for (const auto& p : randomPoints(rng, 500, {0, 0, 0}, 55.0)) {
    for (double radius : {0.0, 0.3}) {
      double best = INFINITY;
      int arg = -1;
      for (int i = 0; i < static_cast<int>(obs.size()); ++i) {
        const double d = f.queryOne(i, p, radius).distance;
        if (d < best) best = d, arg = i;
      }
      const DistanceResult r = f.query(p, radius);
      ASSERT_NEAR(r.distance, best, kGjk) << p.transpose();
      EXPECT_TRUE(r.obstacle == arg || std::abs(f.queryOne(r.obstacle, p, radius).distance - best) < kGjk);
    }
  }
}

TEST(DistanceField, ConcurrentQueriesAgreeWithSerial) {
  std::mt19937 rng(23);
  std::vector<Obstacle> obs;
  for (int i = 0; i < 100; ++i)
    obs.push_back(makeConvex("c", randomPoints(rng, 8, randomPoints(rng, 1, {0, 0, 0}, 30)[0], 2)));
  const DistanceField f(std::move(obs));
  const auto pts = randomPoints(rng, 2000, {0, 0, 0}, 35.0);
  std::vector<double> serial;
  for (const auto& p : pts) serial.push_back(f.query(p, 0.2).distance);
  std::vector<std::vector<double>> parallel(4, std::vector<double>(pts.size()));
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([&, t] {
      for (std::size_t i = 0; i < pts.size(); ++i) parallel[t][i] = f.query(pts[i], 0.2).distance;
    });
  for (auto& th : threads) th.join();
  for (const auto& run : parallel) EXPECT_EQ(run, serial);  // same code, same inputs: bit-identical
}

// DistanceField::box's promise, which keeps the leader problem's results bit-identical: the inline
// box distance minus the radius is queryOne's distance, and its gradient queryOne's, to the last bit
// (outside, on and inside yawed boxes); the other shapes have no box.
TEST(DistanceField, BoxIsQueryOneBitForBit) {
  const DistanceField f({makeBox("yawed", {1.5, -2.0, 1.0}, {3.0, 0.2, 2.0}, 0.7),
                         makeBox("aligned", {-4.0, 3.0, 1.5}, {0.2, 6.0, 3.0}), makeSphere("s", {0, 0, 5}, 1)});
  ASSERT_NE(f.box(0), nullptr);
  ASSERT_NE(f.box(1), nullptr);
  EXPECT_EQ(f.box(2), nullptr);
  EXPECT_THROW(f.box(3), std::out_of_range);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-6.0, 6.0);
  for (int i = 0; i < 2000; ++i) {
    const int oi = i % 2;
    const Eigen::Vector3d c = f.obstacles()[oi].center;
    // Half the points near the box (inside it too), half anywhere.
    const Eigen::Vector3d p = i % 4 < 2 ? Eigen::Vector3d(c + 0.3 * Eigen::Vector3d(u(rng), u(rng), u(rng)))
                                        : Eigen::Vector3d(u(rng), u(rng), u(rng));
    const DistanceResult r = f.queryOne(oi, p, 0.15);
    Eigen::Vector3d g;
    EXPECT_EQ(f.box(oi)->distance(p, g) - 0.15, r.distance) << p.transpose();
    EXPECT_EQ(g, r.gradient) << p.transpose();
  }
}

TEST(DistanceField, MovedFieldStillAnswers) {
  DistanceField a({makeSphere("s", {0, 0, 0}, 1)});
  DistanceField b(std::move(a));
  EXPECT_NEAR(b.query({3, 0, 0}).distance, 2.0, kExact);
  DistanceField c({});
  c = std::move(b);
  EXPECT_NEAR(c.query({0, 3, 0}).distance, 2.0, kExact);
}

TEST(DistanceField, BadInputThrows) {
  try {
    DistanceField f({makeBox("ok", {0, 0, 0}, {1, 1, 1}),
                     makeConvex("flat", {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}})});
    ADD_FAILURE() << "degenerate hull accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'flat'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("coplanar"), std::string::npos) << e.what();
  }
  Obstacle box;
  box.shape = ObstacleShape::Box;  // size zero, set directly without makeBox
  EXPECT_THROW(DistanceField({box}), std::invalid_argument);
  const DistanceField f({makeSphere("s", {0, 0, 0}, 1)});
  EXPECT_THROW(f.queryOne(1, {0, 0, 0}), std::out_of_range);
  EXPECT_THROW(f.queryOne(-1, {0, 0, 0}), std::out_of_range);
  EXPECT_THROW(f.query({NAN, 0, 0}), std::invalid_argument);
  EXPECT_THROW(f.query({0, 0, 0}, -1.0), std::invalid_argument);
}

// ---- discoveries (thesis 6.2) ------------------------------------------------------------------

TEST(Discoveries, TimeRangeAndPermanence) {
  std::vector<Obstacle> all = {makeBox("start", {0, 0, 0}, {1, 1, 1}), makeSphere("timed", {10, 0, 0}, 1),
                               makeBox("sensed", {20, 0, 0}, {2, 2, 2}, 0.3),
                               makeConvex("sensed_hull", {{30, 0, 0}, {31, 0, 0}, {30, 1, 0}, {30, 0, 1}})};
  all[1].discovered_at = 5.0;
  all[2].discovered_within = 3.0;
  all[3].discovered_within = 2.0;
  std::vector<bool> known;
  updateDiscoveries(all, 0.0, {{0, 0, 0}}, known);
  EXPECT_EQ(known, (std::vector<bool>{true, false, false, false}));
  updateDiscoveries(all, 5.0, {{0, 0, 0}}, known);
  EXPECT_EQ(known, (std::vector<bool>{true, true, false, false}));
  updateDiscoveries(all, 6.0, {{15.5, 0, 0}}, known);  // > 3 m from the box
  EXPECT_FALSE(known[2]);
  updateDiscoveries(all, 6.0, {{17.5, 0, 0}, {100, 0, 0}}, known);  // ~1.4 m from the box's surface
  EXPECT_TRUE(known[2]);
  // 2.02 m from the hull's slanted face, though only 0.87 m from its bounding box: the range is
  // measured to the surface, not to the bounds.
  updateDiscoveries(all, 7.0, {{31.5, 1.5, 1.5}}, known);
  EXPECT_FALSE(known[3]);
  updateDiscoveries(all, 7.0, {{31.3, 1.3, 1.3}}, known);  // 1.67 m
  EXPECT_TRUE(known[3]);
  // Once known, always known, even with the robots gone and the time reset.
  updateDiscoveries(all, 0.0, {}, known);
  EXPECT_EQ(known, (std::vector<bool>{true, true, true, true}));
}

TEST(Discoveries, ResizesTheKnownList) {
  std::vector<Obstacle> all = {makeSphere("a", {0, 0, 0}, 1), makeSphere("b", {9, 0, 0}, 1)};
  all[1].discovered_at = 1.0;
  std::vector<bool> known;
  updateDiscoveries(all, 0.5, {}, known);
  ASSERT_EQ(known.size(), 2u);
  EXPECT_TRUE(known[0]);
  EXPECT_FALSE(known[1]);
}

}  // namespace
}  // namespace vleader
