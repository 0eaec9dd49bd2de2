// Convex hulls: vertices, outward triangles, volume, containment and rejection of degenerate input.

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>
#include <stdexcept>

#include "vleader/scene/convex_hull.hpp"
#include "vleader/scene/polytope.hpp"

namespace vleader {
namespace {

std::vector<Eigen::Vector3d> unitCube() {
  std::vector<Eigen::Vector3d> pts;
  for (int k = 0; k < 8; ++k) pts.emplace_back(k & 1, (k >> 1) & 1, (k >> 2) & 1);
  return pts;
}

void expectOutwardTriangles(const ConvexHull& h) {
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (const auto& v : h.vertices) centroid += v;
  centroid /= static_cast<double>(h.vertices.size());
  for (const auto& t : h.triangles) {
    const Eigen::Vector3d& a = h.vertices[t[0]];
    const Eigen::Vector3d n = (h.vertices[t[1]] - a).cross(h.vertices[t[2]] - a);
    // Counter-clockwise seen from outside = the right-hand normal points away from the interior.
    EXPECT_GT(n.dot(a - centroid), 0.0);
  }
}

TEST(ConvexHull, CubeWithInteriorPoints) {
  auto pts = unitCube();
  pts.emplace_back(0.5, 0.5, 0.5);  // interior
  pts.emplace_back(0.2, 0.7, 0.4);  // interior
  const ConvexHull h = computeConvexHull(pts);
  EXPECT_EQ(h.vertices.size(), 8u);
  EXPECT_EQ(h.triangles.size(), 12u);
  // Sum of tetrahedra over exact corners: a few ulps.
  EXPECT_NEAR(h.volume(), 1.0, 1e-12);
  expectOutwardTriangles(h);
  for (const auto& t : h.triangles)
    for (int i : t) {
      EXPECT_GE(i, 0);
      EXPECT_LT(i, 8);
    }
}

TEST(ConvexHull, ItsPolytopeContainsWithTolerance) {
  const Polytope h(computeConvexHull(unitCube()));
  EXPECT_TRUE(h.contains({0.5, 0.5, 0.5}));
  EXPECT_TRUE(h.contains({1.0, 0.5, 0.5}));  // on a face
  EXPECT_FALSE(h.contains({1.001, 0.5, 0.5}));
  EXPECT_TRUE(h.contains({1.001, 0.5, 0.5}, 0.01));
  EXPECT_FALSE(h.contains({-0.5, -0.5, -0.5}));
  EXPECT_FALSE(Polytope{}.contains({0, 0, 0}));
  EXPECT_EQ(ConvexHull{}.volume(), 0.0);
}

TEST(ConvexHull, RandomPointsAreAllInside) {
  std::mt19937 rng(7);
  std::normal_distribution<double> g(0.0, 3.0);
  std::vector<Eigen::Vector3d> pts;
  for (int i = 0; i < 200; ++i) pts.emplace_back(g(rng) + 100.0, g(rng) - 40.0, g(rng));
  const ConvexHull h = computeConvexHull(pts);
  EXPECT_GE(h.vertices.size(), 4u);
  EXPECT_LT(h.vertices.size(), pts.size());
  // Closed triangulated surface: Euler V - E + F = 2 with E = 3F/2.
  EXPECT_EQ(static_cast<int>(h.vertices.size()) - static_cast<int>(h.triangles.size()) / 2, 2);
  expectOutwardTriangles(h);
  // Input points lie on or inside; 1e-9 m absorbs rounding of the face normals at ~100 m.
  const Polytope solid(h);
  for (const auto& p : pts) EXPECT_TRUE(solid.contains(p, 1e-9));
  EXPECT_GT(h.volume(), 0.0);
}

TEST(ConvexHull, TetrahedronVolume) {
  const ConvexHull h = computeConvexHull({{0, 0, 0}, {2, 0, 0}, {0, 3, 0}, {0, 0, 4}});
  EXPECT_NEAR(h.volume(), 2.0 * 3.0 * 4.0 / 6.0, 1e-12);
  EXPECT_EQ(h.triangles.size(), 4u);
}

void expectRejected(const std::vector<Eigen::Vector3d>& pts, const std::string& words) {
  try {
    computeConvexHull(pts);
    ADD_FAILURE() << "no exception for " << words;
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
  }
}

TEST(ConvexHull, RejectsDegenerateInput) {
  expectRejected({}, "at least 4 points");
  expectRejected({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, "at least 4 points");
  expectRejected({{1, 1, 1}, {1, 1, 1}, {1, 1, 1}, {1, 1, 1}}, "coincide");
  expectRejected({{0, 0, 0}, {1, 1, 1}, {2, 2, 2}, {3, 3, 3}, {0, 0, 0}}, "collinear");
  expectRejected({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}, {0.3, 0.2, 0}}, "coplanar");
  // Not exactly flat, but 1e-13 m thick over 1 m: no usable face planes.
  expectRejected({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}, {0.5, 0.5, 1e-13}}, "nearly coplanar");
  expectRejected({{0, 0, 0}, {1, 0, 0}, {0, NAN, 0}, {0, 0, 1}}, "not finite");
  expectRejected({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, INFINITY}}, "not finite");
}

}  // namespace
}  // namespace vleader
