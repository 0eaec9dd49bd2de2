#include "vleader/common/version.hpp"

namespace vleader {

const char* vleaderVersion() { return VLEADER_VERSION; }

}  // namespace vleader
