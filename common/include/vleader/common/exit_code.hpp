#pragma once
// The exit codes of every vleader command (docs/outputs.md) and the one place that maps a
// command's exceptions onto them, so that every command ends the same way.

#include <functional>
#include <iosfwd>

namespace vleader {

enum ExitCode : int {
  kSuccess = 0,        ///< the command did what it was asked
  kFlightFailed = 1,   ///< planning or flight did not reach its goal; outputs written
  kBadInput = 2,       ///< bad input or an unusable output path; nothing written
  kInternalError = 3,  ///< a bug of vleader
};

/// Runs `command` and returns its exit code. An InputError prints "vleader: error: <what>" to
/// `err` and gives kBadInput; any other exception is a bug: the message says so and what to
/// report, and gives kInternalError.
int runCommand(const std::function<int()>& command, std::ostream& err);

}  // namespace vleader
