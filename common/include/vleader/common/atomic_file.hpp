#pragma once
// Outputs are written to a temporary name and renamed into place (docs/outputs.md), so an
// interrupted run never leaves a truncated file that looks complete.

#include <functional>
#include <iosfwd>
#include <string>

namespace vleader {

/// Writes `path` by calling `write` on a stream to "<path>.tmp.<pid>", then renames it over
/// `path`. Creates missing parent directories. Throws std::runtime_error on I/O failure
/// (and removes the temporary file).
void writeFileAtomically(const std::string& path, const std::function<void(std::ostream&)>& write);

/// Same for a ready string.
void writeFileAtomically(const std::string& path, const std::string& contents);

/// Reads a whole file; throws InputError naming the file when it cannot be read.
std::string readFile(const std::string& path);

}  // namespace vleader
