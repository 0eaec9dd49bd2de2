#include "vleader/common/atomic_file.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "vleader/common/input_error.hpp"

namespace vleader {

namespace fs = std::filesystem;

namespace {

[[noreturn]] void refuse(const std::string& path, const std::string& what) {
  throw InputError(InputLocation{path, "", 0, 0}, what);
}

/// What a file that is not regular is, for the message that refuses to replace it.
std::string kindOf(fs::file_type t) {
  switch (t) {
    case fs::file_type::directory:
      return "a directory";
    case fs::file_type::character:
      return "a character device";
    case fs::file_type::block:
      return "a block device";
    case fs::file_type::fifo:
      return "a FIFO";
    case fs::file_type::socket:
      return "a socket";
    default:
      return "not a regular file";
  }
}

// Only the last component is followed: links among the directories above it are walked by the
// kernel anyway, and the temporary file must sit in the target's own directory for the rename.
fs::path followLinks(const std::string& path) {
  fs::path p(path);
  for (int hops = 0; hops < 40; ++hops) {
    std::error_code ec;
    if (!fs::is_symlink(fs::symlink_status(p, ec)) || ec) return p;
    const fs::path next = fs::read_symlink(p, ec);
    if (ec) refuse(path, "cannot read the symbolic link: " + ec.message());
    p = next.is_absolute() ? next : p.parent_path() / next;
  }
  refuse(path, "too many levels of symbolic links");
}

}  // namespace

std::string resolveOutputFile(const std::string& path) {
  if (path.empty()) refuse(path, "an output path must not be empty");
  const fs::path target = followLinks(path);
  std::error_code ec;
  const fs::file_status st = fs::status(target, ec);
  if (fs::exists(st) && !fs::is_regular_file(st))
    refuse(path, "exists and is " + kindOf(st.type()) + ", not a regular file: refusing to replace it");
  for (fs::path dir = target.parent_path(); !dir.empty(); dir = dir.parent_path()) {
    const fs::file_status ds = fs::status(dir, ec);
    if (fs::is_directory(ds)) break;
    if (fs::exists(ds)) refuse(path, dir.string() + " is " + kindOf(ds.type()) + ", not a directory");
    if (dir == dir.parent_path()) break;
  }
  return target.string();
}

void checkOutputDirectory(const std::string& dir) {
  if (dir.empty()) refuse(dir, "an output directory must not be empty");
  std::error_code ec;
  const fs::file_status st = fs::status(dir, ec);
  if (fs::exists(st) && !fs::is_directory(st))
    refuse(dir, "exists and is " + kindOf(st.type()) + ", not a directory: refusing to write into it");
  if (!fs::exists(st)) resolveOutputFile(dir);  // its parents must be directories or missing
}

AtomicTarget prepareAtomicWrite(const std::string& path) {
  AtomicTarget t;
  t.path = path;
  t.target = resolveOutputFile(path);
  const fs::path parent = fs::path(t.target).parent_path();
  std::error_code ec;
  if (!parent.empty()) fs::create_directories(parent, ec);
  if (ec) refuse(path, "cannot create directory " + parent.string() + ": " + ec.message());
  t.temporary = t.target + ".tmp." + std::to_string(::getpid());
  return t;
}

void commitAtomicWrite(const AtomicTarget& t) {
  std::error_code ec;
  fs::rename(t.temporary, t.target, ec);
  if (ec) {
    std::remove(t.temporary.c_str());
    refuse(t.path, "cannot move " + t.temporary + " into place: " + ec.message());
  }
}

void writeFileAtomically(const std::string& path, const std::function<void(std::ostream&)>& write) {
  const AtomicTarget t = prepareAtomicWrite(path);
  {
    std::ofstream out(t.temporary, std::ios::binary | std::ios::trunc);
    if (!out) refuse(path, "cannot write " + t.temporary + ": " + std::strerror(errno));
    try {
      write(out);
    } catch (...) {
      out.close();
      std::remove(t.temporary.c_str());
      throw;
    }
    out.flush();
    if (!out) {
      out.close();
      std::remove(t.temporary.c_str());
      refuse(path, "write failed (is the disk full?)");
    }
  }
  commitAtomicWrite(t);
}

void writeFileAtomically(const std::string& path, const std::string& contents) {
  writeFileAtomically(path, [&](std::ostream& out) { out << contents; });
}

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError({path, "", 0, 0}, "cannot open file");
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace vleader
