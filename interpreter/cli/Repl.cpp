// SPDX-License-Identifier: GPL-3.0-or-later
#include "interpreter/cli/Repl.h"

#include <ostream>

#include "interpreter/cli/Interrupt.h"
#include "lang/Source.h"

namespace btsynth::cli {
namespace {

bool isBlank(const std::string& s) {
  return s.find_first_not_of(" \t\r\n") == std::string::npos;
}

}  // namespace

Repl::Repl(LineReader& reader, lang::StatementRunner& runner, std::ostream& out)
    : reader_(reader), runner_(runner), out_(out) {
  reader_.setCompleter(
      [&runner = runner_](std::string_view prefix) { return runner.completions(prefix); });
}

int Repl::run() {
  for (;;) {
    out_.flush();
    std::optional<std::string> text = reader_.readLine(entry_.empty() ? kPrompt : kContinuationPrompt);
    if (!text) {
      // Ctrl-C, or Ctrl-D in a continuation: drop the entry, prompt afresh.
      // Ctrl-D at the main prompt: leave.
      if (reader_.interrupted() || !entry_.empty()) {
        entry_.clear();
        continue;
      }
      return 0;
    }
    // A pasted block may arrive as one text; feeding it line by line runs
    // each statement as soon as it is complete, as if typed.
    size_t start = 0;
    for (;;) {
      const size_t nl = text->find('\n', start);
      if (!feedLine(text->substr(start, nl == std::string::npos ? std::string::npos : nl - start)))
        return 0;
      if (nl == std::string::npos) break;
      start = nl + 1;
    }
  }
}

bool Repl::feedLine(const std::string& line) {
  if (entry_.empty() && isBlank(line)) return true;
  if (!entry_.empty()) entry_ += '\n';
  entry_ += line;
  if (runner_.inputIncomplete(entry_)) return true;
  reader_.addHistory(entry_);
  const lang::RunStatus status = runEntry();
  entry_.clear();
  return status != lang::RunStatus::Quit;
}

lang::RunStatus Repl::runEntry() {
  lang::RunStatus status;
  {
    CancelScope cancel(runner_);
    status = runner_.runSource(lang::SourceBuffer("<stdin>", entry_));
  }
  // A Ctrl-C that stopped the computation must not also discard the next line.
  takeInterrupt();
  return status;
}

}  // namespace btsynth::cli
