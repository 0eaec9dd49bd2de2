#pragma once
// Outputs are written to a temporary name and renamed into place (docs/outputs.md), so an
// interrupted run never leaves a truncated file that looks complete. An output path is never
// allowed to destroy what is not a regular file: a device, FIFO, socket or directory in its place
// is refused, and a symbolic link is written through (its target is replaced, the link stays).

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

/// Reads a whole file; throws InputError naming the file when it cannot be read.
std::string readFile(const std::string& path);

}  // namespace vleader
