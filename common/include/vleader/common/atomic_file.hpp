#pragma once
// Outputs are written to a temporary name and renamed into place (docs/outputs.md), so an
// interrupted run never leaves a truncated file that looks complete. An output path is never
// allowed to destroy what is not a regular file: a device, FIFO, socket or directory in its place
// is refused, and a symbolic link is written through (its target is replaced, the link stays).

#include <cstddef>
#include <functional>
#include <iosfwd>
#include <string>

namespace vleader {

/// Where an atomic write goes: the file the output path names and a temporary name beside it.
struct AtomicTarget {
  std::string path;       ///< as given, for messages
  std::string target;     ///< symbolic links followed
  std::string temporary;  ///< "<target>.tmp.<pid>"
};

/// The file an output path names, with symbolic links followed (relative links against their
/// own directory). Throws InputError naming `path` when that file exists and is not a regular
/// file, or when its directory is not a directory.
std::string resolveOutputFile(const std::string& path);

/// Checks an output directory before any work is done: missing (it is created when written) or a
/// directory (a link to one is followed). Anything else throws InputError naming it.
void checkOutputDirectory(const std::string& dir);

/// Resolves `path` (resolveOutputFile) and creates the target's missing parent directories.
/// Throws InputError when the path is refused or a directory cannot be created.
AtomicTarget prepareAtomicWrite(const std::string& path);

/// Renames the written temporary file over the target; removes it and throws InputError on failure.
void commitAtomicWrite(const AtomicTarget& t);

/// Writes `path` by calling `write` on a stream to the temporary file of prepareAtomicWrite, then
/// commits it. Throws InputError when the output cannot be written (and removes the temporary file).
void writeFileAtomically(const std::string& path, const std::function<void(std::ostream&)>& write);

/// Same for a ready string.
void writeFileAtomically(const std::string& path, const std::string& contents);

/// Largest text input (scenario, map and batch files) readFile accepts: far beyond any
/// real one, and a bound on the memory a hostile file can take.
constexpr std::size_t kMaxTextInputBytes = std::size_t(64) << 20;
/// Largest mesh (`vleader import`) and result log (`vleader render`) readFile is asked to accept.
constexpr std::size_t kMaxLargeInputBytes = std::size_t(1) << 30;

/// Reads a whole input file. Throws InputError naming the file, at once and without blocking,
/// when it is missing, not a regular file (a directory, FIFO, device or socket), larger than
/// `max_bytes`, or unreadable; InputError::problem() is the bare reason.
std::string readFile(const std::string& path, std::size_t max_bytes = kMaxTextInputBytes);

}  // namespace vleader
