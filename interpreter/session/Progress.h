// SPDX-License-Identifier: GPL-3.0-or-later
// The one progress line of long statements at the prompt: shown on a
// terminal once the work has taken half a second, rewritten in place, and
// erased (its whole width) when the work ends. Scripts and pipes see none.
#pragma once

#include <chrono>
#include <ostream>
#include <string>

namespace btsynth::interp {

class ProgressLine {
 public:
  // `watched`: interactive and standard error is a terminal.
  ProgressLine(std::ostream& err, bool watched)
      : err_(err), watched_(watched), t0_(std::chrono::steady_clock::now()) {}
  ~ProgressLine() { clear(); }
  ProgressLine(const ProgressLine&) = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;

  bool watched() const { return watched_; }
  // `what` and " (Ctrl-C stops)", once half a second has passed.
  void show(const std::string& what) {
    if (!watched_ || std::chrono::steady_clock::now() - t0_ < std::chrono::milliseconds(500)) return;
    std::string line = "  " + what + " (Ctrl-C stops)";
    if (line.size() < width_) line += std::string(width_ - line.size(), ' ');
    width_ = line.size();
    err_ << '\r' << line << std::flush;
  }
  void clear() {
    if (!width_) return;
    err_ << '\r' << std::string(width_, ' ') << '\r' << std::flush;
    width_ = 0;
  }

 private:
  std::ostream& err_;
  bool watched_;
  std::chrono::steady_clock::time_point t0_;
  size_t width_ = 0;
};

}  // namespace btsynth::interp
