// The distance's Hessian (DistanceField::queryOne with hessian) against central differences of
// the distance's gradient, per solid and per region of the nearest feature (face, edge, vertex,
// inside), and its closed values where they are known (a face's 0, a vertex's (I − n nᵀ)/d).
//
// Step and tolerance: (∇d(p + h e_i) − ∇d(p − h e_i))/2h with h = 1e-5 m has truncation
// h²/6 · |∂³d| ≲ h²/d³ ≤ 1e-7 for d ≥ 0.1 m, and round-off ~1e-16/h = 1e-11 for the closed forms
// and the face-by-face hulls; 1e-6 bounds both. GJK's hulls (more than 48 triangles) give a
// witness polished to ~1e-9 m, a gradient noise of ~1e-9/d, so 1e-4 there with h = 1e-4 (truncation
// 1e-5). Points within h of a region boundary (where the distance is C¹ but not C², and the one-
// sided differences disagree) are skipped; each case must check most of its points.

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "vleader/scene/distance_field.hpp"

namespace vleader {
namespace {

struct Check {
  int total = 0, checked = 0;
};

// Compares the Hessian at p with differences of the gradient; false when p is within h of a kink.
bool compareAt(const DistanceField& f, const Eigen::Vector3d& p, double h, double tol, const std::string& label,
               Eigen::Matrix3d* out = nullptr) {
  Eigen::Matrix3d H;
  const DistanceResult r = f.queryOne(0, p, 0.1, H);
  EXPECT_NEAR(r.distance, f.queryOne(0, p, 0.1).distance, 0.0) << "the same distance as the plain query";
  Eigen::Matrix3d fd, fwd, bwd;
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector3d e = Eigen::Vector3d::Unit(i) * h;
    const Eigen::Vector3d gp = f.queryOne(0, p + e).gradient, gm = f.queryOne(0, p - e).gradient;
    fd.col(i) = (gp - gm) / (2 * h);
    fwd.col(i) = (gp - r.gradient) / h;
    bwd.col(i) = (r.gradient - gm) / h;
  }
  if ((fwd - bwd).norm() > 100 * tol) return false;
  EXPECT_LT((H - fd).norm(), tol) << label << " at " << p.transpose() << "\nHessian\n" << H << "\ndifferences\n" << fd;
  EXPECT_LT((H - H.transpose()).norm(), 1e-12) << label;
  if (out) *out = H;
  return true;
}

void randomCase(const Obstacle& o, const Eigen::Vector3d& c, double spread, double h, double tol, const char* label) {
  const DistanceField f({o});
  std::mt19937 rng(29);
  std::uniform_real_distribution<double> u(-spread, spread);
  Check k;
  for (int i = 0; i < 300; ++i) {
    const Eigen::Vector3d p = c + Eigen::Vector3d(u(rng), u(rng), u(rng));
    if (std::abs(f.queryOne(0, p, 0.0).distance) < 0.1) continue;
    ++k.total;
    if (compareAt(f, p, h, tol, label)) ++k.checked;
  }
  EXPECT_GT(k.total, 100) << label;
  EXPECT_GT(k.checked, 0.9 * k.total) << label;
}

// A yawed box, as a box and as its 8-point hull: a point in each region of its local frame.
void boxRegions(const Obstacle& solid, const Obstacle& box, const char* label) {
  const DistanceField f({solid});
  const Eigen::Vector3d h = 0.5 * box.size;
  const Eigen::Matrix3d R = Eigen::AngleAxisd(box.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  auto world = [&](double x, double y, double z) { return Eigen::Vector3d(box.center + R * Eigen::Vector3d(x, y, z)); };
  Eigen::Matrix3d H;
  // Face: the distance is the plane's, linear.
  ASSERT_TRUE(compareAt(f, world(h.x() + 0.5, 0.2 * h.y(), -0.3 * h.z()), 1e-5, 1e-6, label, &H));
  EXPECT_LT(H.norm(), 1e-9) << label << " face";
  // Edge along local z: (I − n nᵀ − t tᵀ)/d.
  const Eigen::Vector3d pe = world(h.x() + 0.4, h.y() + 0.3, 0.1 * h.z());
  ASSERT_TRUE(compareAt(f, pe, 1e-5, 1e-6, label, &H));
  const Eigen::Vector3d ne = R * Eigen::Vector3d(0.8, 0.6, 0.0), te = Eigen::Vector3d::UnitZ();
  EXPECT_LT((H - (Eigen::Matrix3d::Identity() - ne * ne.transpose() - te * te.transpose()) / 0.5).norm(), 1e-9)
      << label << " edge";
  // Vertex: (I − n nᵀ)/d.
  const Eigen::Vector3d pv = world(h.x() + 0.3, -h.y() - 0.5, h.z() + 0.4);
  ASSERT_TRUE(compareAt(f, pv, 1e-5, 1e-6, label, &H));
  const Eigen::Vector3d nv = R * Eigen::Vector3d(0.3, -0.5, 0.4).normalized();
  EXPECT_LT((H - (Eigen::Matrix3d::Identity() - nv * nv.transpose()) / std::sqrt(0.5)).norm(), 1e-9)
      << label << " vertex";
  // Inside: the nearest face's plane, linear.
  ASSERT_TRUE(compareAt(f, world(0.5 * h.x(), 0.1 * h.y(), -0.2 * h.z()), 1e-5, 1e-6, label, &H));
  EXPECT_LT(H.norm(), 1e-12) << label << " inside";
}

TEST(DistanceHessian, BoxInEachRegion) {
  const Obstacle box = makeBox("b", {1, -2, 1.5}, {2, 1, 1.4}, 0.4);
  boxRegions(box, box, "box");
  randomCase(box, box.center, 2.5, 1e-5, 1e-6, "box");
}

TEST(DistanceHessian, HullInEachRegion) {
  const Obstacle box = makeBox("b", {1, -2, 1.5}, {2, 1, 1.4}, 0.4);
  boxRegions(makeConvex("h", box.vertices()), box, "8-point hull");
  std::mt19937 rng(31);
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  std::vector<Eigen::Vector3d> cloud;
  for (int i = 0; i < 20; ++i) cloud.push_back(Eigen::Vector3d(3 + u(rng), u(rng), 1 + u(rng)));
  randomCase(makeConvex("c", cloud), {3, 0, 1}, 3.0, 1e-5, 1e-6, "hull");
}

TEST(DistanceHessian, LargeHullThroughGjk) {
  std::mt19937 rng(37);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Eigen::Vector3d> cloud;
  for (int i = 0; i < 200; ++i) {
    const Eigen::Vector3d d(u(rng), u(rng), u(rng));
    if (d.norm() > 0.1) cloud.push_back(Eigen::Vector3d(-4, 2, 1) + 1.5 * d.normalized());
  }
  randomCase(makeConvex("g", cloud), {-4, 2, 1}, 3.5, 1e-4, 1e-4, "large hull");
}

TEST(DistanceHessian, SphereAndCylinder) {
  randomCase(makeSphere("s", {0, 1, 2}, 0.8), {0, 1, 2}, 2.5, 1e-5, 1e-6, "sphere");
  randomCase(makeCylinder("c", {2, 0, 1}, 0.5, 1.6), {2, 0, 1}, 2.0, 1e-5, 1e-6, "cylinder");
}

}  // namespace
}  // namespace vleader
