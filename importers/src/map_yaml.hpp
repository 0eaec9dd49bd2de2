#pragma once
// The obstacle list of a map file (docs/scenario-format.md, "map"), written for mesh and world
// imports alike: one writer, so both maps read back the same way.

#include <ostream>
#include <string>

#include "vleader/scene/obstacle.hpp"

namespace vleader::detail {

/// A YAML double-quoted string.
std::string yamlQuoted(const std::string& s);

/// One entry of `obstacles:` (two-space list indent; the name quoted unless plain), 6 decimals: convex {vertices}, box
/// {center, size, yaw}, sphere {center, radius}, cylinder {center, radius, length}.
void writeObstacleYaml(std::ostream& y, const Obstacle& o);

}  // namespace vleader::detail
