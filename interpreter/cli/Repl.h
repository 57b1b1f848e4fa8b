// SPDX-License-Identifier: GPL-3.0-or-later
// The interactive prompt: lines from a LineReader gathered into entries and
// run by a StatementRunner. The runner decides when an entry is complete
// (its parser knows the grammar; the prompt never counts brackets). No error
// ends the prompt; only `quit` or end of input do.
#pragma once

#include <iosfwd>
#include <string>

#include "interpreter/cli/LineReader.h"
#include "lang/StatementRunner.h"

namespace btsynth::cli {

inline constexpr const char* kPrompt = "btsynth> ";
inline constexpr const char* kContinuationPrompt = "...> ";

class Repl {
 public:
  // `out` is flushed before each prompt, so output written by the runner
  // appears before the prompt that follows it.
  Repl(LineReader& reader, lang::StatementRunner& runner, std::ostream& out);

  // Runs until `quit` or end of input; returns the exit status (always 0).
  // Ctrl-C is handled when an InterruptGuard is installed by the caller.
  int run();

 private:
  // Feeds one physical line; returns false once `quit` has run.
  bool feedLine(const std::string& line);
  lang::RunStatus runEntry();

  LineReader& reader_;
  lang::StatementRunner& runner_;
  std::ostream& out_;
  std::string entry_;   // the lines of the unfinished entry, joined by '\n'
};

}  // namespace btsynth::cli
