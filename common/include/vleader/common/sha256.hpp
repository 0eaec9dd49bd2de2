#pragma once
// SHA-256 (FIPS 180-4) of bytes: map files name their source file by it, result files their
// scenario file (docs/outputs.md, "Provenance").

#include <string>

namespace vleader {

/// SHA-256 of a byte string as 64 lower-case hex digits.
std::string sha256Hex(const std::string& bytes);

}  // namespace vleader
