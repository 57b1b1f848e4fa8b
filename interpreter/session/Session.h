// SPDX-License-Identifier: GPL-3.0-or-later
// A Session is one interpreter run: the world, the robot, its action bank,
// the mission queue, the clock and the trace. The prompt, `btsynth FILE...`
// and `-e` all feed it source text through StatementRunner.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "lang/StatementRunner.h"

namespace btsynth::interp {

using lang::RunStatus;
using lang::StatementRunner;

// What one session may cost (docs/robustness.md has the table and messages).
// The command line keeps the defaults; tests and the fuzzers shrink them.
struct Limits {
  uint64_t maxCells = 100'000'000;        // grid cells (10^4 x 10^4)
  uint64_t maxObstacleCells = 1'000'000;  // whole-cell obstacles, each an FCL object
  uint64_t maxRegionCells = 10'000'000;
  int maxLoadDepth = 16;
  uint64_t maxFileBytes = 16u << 20;
  uint64_t tickCap = 1'000'000;           // ticks in one run or step (Executor::kDefaultTickCap)
};

struct SessionOptions {
  uint64_t seed = 1;               // --seed: the environment's choices (slippery cells)
  bool worstSlides = false;        // --slides worst: each slide the one the strategy likes least
  bool timing = false;             // --timing: print how long each phase took
  std::string tracePath;           // --trace FILE.jsonl ("" = no trace)
  bool traceNodes = false;         // --trace-nodes: trees and node states in the trace
  bool colour = false;             // diagnostics in colour (a terminal, no NO_COLOR)
  std::string renderBackend = "auto";  // --render auto|osmesa|egl
  bool interactive = false;        // at the prompt: progress on stderr, Ctrl-C cancels
  Limits limits;
};

// btsynth --replay TRACE.jsonl -o FILE.html: the replay page of a saved
// trace (export/ReplayPage.h). The error names the trace's first bad line
// (TRACE:LINE: message) or the file that cannot be read or written.
std::optional<std::string> writeReplayOfTrace(const std::string& tracePath, const std::string& pagePath);

class SessionState;   // everything a statement can change (interpreter/session/SessionState.h)

class Session final : public StatementRunner {
 public:
  Session(SessionOptions options, std::ostream& out, std::ostream& err);
  ~Session() override;

  // Set when the session could not start (e.g. the trace file cannot be
  // opened); the driver prints it and exits 1.
  const std::optional<std::string>& startupError() const { return startup_error_; }

  RunStatus runSource(const lang::SourceBuffer& source) override;
  bool inputIncomplete(std::string_view text) const override;
  std::vector<std::string> completions(std::string_view prefix) const override;
  void requestCancel() override;
  bool verdictFailed() const override;
  // Every trace line written so far (kept in memory with or without
  // --trace): the fuzzers and property tests hand it to the checker.
  const std::vector<std::string>& traceLines() const;

 private:
  std::unique_ptr<SessionState> state_;
  std::optional<std::string> startup_error_;
};

}  // namespace btsynth::interp
