// SPDX-License-Identifier: GPL-3.0-or-later
// What the prompt and the script driver need from whatever runs the
// language (interp::Session). The REPL and `btsynth FILE` share one code path
// through this interface, and tests drive the prompt with a fake runner. It
// lives in lang/ so that cli/ and session/ both depend on it, never on each
// other.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "lang/Source.h"

namespace btsynth::lang {

enum class RunStatus {
  Ok,       // every statement succeeded
  Error,    // a diagnostic was printed; the failing statement changed nothing
  Quit,     // a `quit` statement was executed
};

class StatementRunner {
 public:
  virtual ~StatementRunner() = default;

  // Parses and executes `source`. Parse errors are all reported before
  // anything runs; then statements run in order, stopping at the first that
  // fails. Diagnostics go to the session's error stream.
  virtual RunStatus runSource(const lang::SourceBuffer& source) = 0;

  // The parser says the text so far is an unfinished statement.
  virtual bool inputIncomplete(std::string_view text) const = 0;

  // Keywords and names declared so far that start with `prefix`, sorted.
  virtual std::vector<std::string> completions(std::string_view prefix) const = 0;

  // Async-signal-safe: asks a running computation to stop at its next safe
  // point (a tick boundary, a fixpoint round). Cleared when runSource returns.
  virtual void requestCancel() = 0;

  // A mission was reported unrealizable, failed at run time, or a `check`
  // found a violation, so far in this session: a script exits 1
  // (docs/cli.md), as Spot's ltlsynt does for an unrealizable formula.
  virtual bool verdictFailed() const { return false; }
};

}  // namespace btsynth::lang
