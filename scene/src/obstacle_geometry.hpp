#pragma once
// Private helpers of the scene module shared by obstacle.cpp and distance_field.cpp.

#include <Eigen/Core>

#include "vleader/scene/obstacle.hpp"

namespace vleader::scene_detail {

/// Rotation by yaw about +Z (a box's local frame to the world).
Eigen::Matrix3d yawRotation(double yaw);

/// Throws std::invalid_argument for a box or sphere with non-finite or non-positive dimensions.
void validate(const Obstacle& o);

}  // namespace vleader::scene_detail
