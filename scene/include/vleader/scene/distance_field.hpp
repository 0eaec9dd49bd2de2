#pragma once
// Signed distance from points and spheres to the known obstacles (thesis 5.4.1: GJK).
// FCL (GJK/EPA via libccd) over a broad-phase AABB tree, hidden behind a pimpl.

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "vleader/scene/obstacle.hpp"

namespace vleader {

class OrientedBox;

struct DistanceResult {
  double distance = 0.0;                             ///< signed: negative inside (penetration depth)
  Eigen::Vector3d witness = Eigen::Vector3d::Zero(); ///< nearest point on the nearest obstacle
  Eigen::Vector3d gradient = Eigen::Vector3d::Zero();///< d distance / d query point (unit length)
  int obstacle = -1;                                 ///< index into the field's obstacle list, -1 if none
};

/// Distance queries against a fixed set of obstacles. Queries are const and thread-safe.
/// With no obstacles every query returns +infinity and obstacle = -1.
class DistanceField {
 public:
  /// Farthest an obstacle's bounds may reach from the origin [m]: beyond it the broad phase's
  /// squared extents overflow and its tree cannot be built (scenario files allow far less).
  static constexpr double kMaxExtent = 1e12;

  /// Throws std::invalid_argument naming the obstacle whose bounds are not finite or reach
  /// beyond kMaxExtent.
  explicit DistanceField(std::vector<Obstacle> obstacles);
  ~DistanceField();
  DistanceField(DistanceField&&) noexcept;
  DistanceField& operator=(DistanceField&&) noexcept;
  DistanceField(const DistanceField&) = delete;
  DistanceField& operator=(const DistanceField&) = delete;

  /// Signed distance from the surface of a sphere (centre, radius >= 0) to the nearest obstacle.
  DistanceResult query(const Eigen::Vector3d& center, double radius = 0.0) const;

  /// Distance to one obstacle (index into obstacles()).
  DistanceResult queryOne(int obstacle, const Eigen::Vector3d& center, double radius = 0.0) const;
  /// Same, and `hessian` = d² distance / d center² (3 × 3, symmetric; the sphere's radius does not
  /// change it): the second derivatives of the obstacle terms (the leader's exact Hessian). It
  /// depends on the nearest feature (each solid's distanceHessian: a face 0, an edge or a vertex
  /// the curvature of the distance to it, inside the nearest face's 0).
  DistanceResult queryOne(int obstacle, const Eigen::Vector3d& center, double radius, Eigen::Matrix3d& hessian) const;

  /// Obstacle `obstacle`'s solid when it is a box, else nullptr: queryOne's distance to a box is
  /// box->distance(center, gradient) − radius, bit for bit, so a loop of millions of queries (the
  /// leader problem's evaluation) may take it inline, without queryOne's checks and witness. The
  /// box lives as long as the field.
  const OrientedBox* box(int obstacle) const;

  const std::vector<Obstacle>& obstacles() const;
  bool empty() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// The obstacles known at time t given the robots' positions (discovered_at <= t, or some robot
/// within discovered_within of it). `known` is updated in place (once known, always known).
void updateDiscoveries(const std::vector<Obstacle>& all, double t, const std::vector<Eigen::Vector3d>& robots,
                       std::vector<bool>& known);

}  // namespace vleader
