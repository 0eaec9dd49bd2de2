#include "vleader/common/atomic_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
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
    case fs::file_type::regular:  // refused where a directory is wanted
      return "a regular file";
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
  // A dangling link is refused rather than written through: its target can be anywhere (a stale
  // link into another tree, or one planted to make us create a file there).
  if (target != fs::path(path) && !fs::exists(st))
    refuse(path, "is a symbolic link to " + target.string() +
                     ", which does not exist: refusing to create a file through it (remove the link or create its target)");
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

namespace {
/// "64 MiB" for the limits of readFile.
std::string mebibytes(std::size_t bytes) { return std::to_string(bytes >> 20) + " MiB"; }

struct FdCloser {
  int fd;
  ~FdCloser() {
    if (fd >= 0) ::close(fd);
  }
};
}  // namespace

std::string readFile(const std::string& path, std::size_t max_bytes) {
  // Non-blocking open: opening a FIFO for reading would otherwise wait for a writer forever.
  const FdCloser f{::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC)};
  if (f.fd < 0) refuse(path, errno == ENOENT ? "file not found" : std::string("cannot read file: ") + std::strerror(errno));
  struct stat st {};
  if (::fstat(f.fd, &st) != 0) refuse(path, std::string("cannot read file: ") + std::strerror(errno));
  if (S_ISDIR(st.st_mode)) refuse(path, "is a directory, not a file");
  if (!S_ISREG(st.st_mode)) {
    const auto type = S_ISFIFO(st.st_mode)   ? fs::file_type::fifo
                      : S_ISCHR(st.st_mode)  ? fs::file_type::character
                      : S_ISBLK(st.st_mode)  ? fs::file_type::block
                      : S_ISSOCK(st.st_mode) ? fs::file_type::socket
                                             : fs::file_type::unknown;
    refuse(path, "is " + kindOf(type) + ", not a regular file");
  }
  if (static_cast<unsigned long long>(st.st_size) > max_bytes)
    refuse(path, "is " + std::to_string(st.st_size) + " bytes, more than the limit of " + mebibytes(max_bytes) +
                     " for this kind of file");
  std::string text(static_cast<std::size_t>(st.st_size), '\0');
  std::size_t got = 0;
  while (got < text.size()) {
    const ssize_t k = ::read(f.fd, text.data() + got, text.size() - got);
    if (k < 0 && errno == EINTR) continue;
    if (k < 0) refuse(path, std::string("cannot read file: ") + std::strerror(errno));
    if (k == 0) break;  // shrank while being read: what is there is what there is
    got += static_cast<std::size_t>(k);
  }
  text.resize(got);
  return text;
}

}  // namespace vleader
