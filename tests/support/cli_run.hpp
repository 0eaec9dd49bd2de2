#pragma once
// Runs the real vleader binary for integration tests: exit code and everything it printed.

#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "scratch.hpp"

namespace vleader::test {

/// `vleader ARGS` (ARGS already quoted for the shell) with stdin from /dev/null; its exit code,
/// or -1 when a signal ended it. `output` receives stdout and stderr together. With
/// `timeout_seconds` > 0 a run that takes longer is killed (coreutils' timeout: exit code 124).
inline int runVleader(const std::string& args, std::string* output = nullptr, int timeout_seconds = 0) {
  static std::atomic<int> calls{0};
  const auto log = std::filesystem::temp_directory_path() /
                   ("vleader_run_" + std::to_string(::getpid()) + "_" + std::to_string(calls++) + ".log");
  const std::string limit =
      timeout_seconds > 0 ? "timeout -k 5 " + std::to_string(timeout_seconds) + " " : std::string();
  const std::string cmd =
      limit + std::string(VLEADER_BINARY) + " " + args + " < /dev/null > " + log.string() + " 2>&1";
  const int rc = std::system(cmd.c_str());
  if (output) *output = readText(log);
  std::filesystem::remove(log);
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

}  // namespace vleader::test
