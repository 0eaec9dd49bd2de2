#pragma once
// A progress line on stderr while a long command runs (`run`, `import`): redrawn in place, at most
// ten times a second, only when stderr is a terminal and not quiet (GlobalOptions::progress()),
// and erased when done, so logs and pipes never see it.

#include <chrono>
#include <string>

#include "command.hpp"

namespace vleader::cli {

class ProgressLine {
 public:
  explicit ProgressLine(const GlobalOptions& g) : enabled_(g.progress()) {}
  ~ProgressLine() { clear(); }
  ProgressLine(const ProgressLine&) = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;

  bool enabled() const { return enabled_; }
  /// Redraws the line with `text` unless it was redrawn under 0.1 s ago (`force`: always).
  void show(const std::string& text, bool force = false);
  /// Erases the line (before other output, and at the end).
  void clear();

 private:
  bool enabled_;
  bool shown_ = false;
  std::chrono::steady_clock::time_point last_{};
};

}  // namespace vleader::cli
