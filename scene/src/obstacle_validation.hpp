#pragma once
// Private helper of the scene module shared by obstacle.cpp and obstacle_geometry.cpp.

#include "vleader/scene/obstacle.hpp"

namespace vleader::scene_detail {

/// Throws std::invalid_argument for a box or sphere with non-finite or non-positive dimensions.
void validate(const Obstacle& o);

}  // namespace vleader::scene_detail
