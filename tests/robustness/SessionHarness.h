// SPDX-License-Identifier: GPL-3.0-or-later
// An in-process session fed the way the prompt feeds it: one runSource per
// input, output kept for the test to compare.
#pragma once

#include <sstream>
#include <string>

#include "interpreter/session/Session.h"
#include "lang/Source.h"

namespace btsynth::robustness {

class SessionHarness {
 public:
  explicit SessionHarness(interp::SessionOptions options = {}) : session_(std::move(options), out_, err_) {}

  // Runs `text` as one input named <stdin>, like one line at the prompt.
  lang::RunStatus run(const std::string& text) {
    return session_.runSource(lang::SourceBuffer("<stdin>", text));
  }
  // What the session printed since the last take.
  std::string takeOut() { return take(out_); }
  std::string takeErr() { return take(err_); }
  interp::Session& session() { return session_; }

 private:
  static std::string take(std::ostringstream& s) {
    std::string t = s.str();
    s.str("");
    return t;
  }
  std::ostringstream out_, err_;
  interp::Session session_;
};

}  // namespace btsynth::robustness
