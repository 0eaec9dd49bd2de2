#pragma once
// The version of vleader, as `vleader --version` prints it and every JSON output records it
// (docs/outputs.md, "Provenance"). A function, not a macro: the number lives in one object file.

namespace vleader {

/// "MAJOR.MINOR.PATCH" of the project (CMakeLists.txt's project version).
const char* vleaderVersion();

}  // namespace vleader
