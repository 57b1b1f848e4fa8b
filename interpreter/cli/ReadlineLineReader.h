// SPDX-License-Identifier: GPL-3.0-or-later
// The prompt's LineReader at a terminal: GNU readline (editing, Tab
// completion, history recall) through its callback interface, so that Ctrl-C
// can discard a half-typed line without readline's own signal handling and
// without longjmp. Readline is one global state: one reader at a time.
#pragma once

#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "interpreter/cli/HistoryFile.h"
#include "interpreter/cli/LineReader.h"

namespace btsynth::cli {

class ReadlineLineReader final : public LineReader {
 public:
  // `in` and `out` are the terminal; the history is loaded from and appended
  // to `historyPath` ("" = kept for this session only). Ctrl-C is noticed
  // only while an InterruptGuard is installed.
  ReadlineLineReader(FILE* in, FILE* out, std::string historyPath,
                     size_t historyCapacity = kHistoryCapacity);
  ~ReadlineLineReader() override;
  ReadlineLineReader(const ReadlineLineReader&) = delete;
  ReadlineLineReader& operator=(const ReadlineLineReader&) = delete;

  std::optional<std::string> readLine(const std::string& prompt) override;
  bool interrupted() const override { return interrupted_; }
  void addHistory(const std::string& entry) override;
  void setCompleter(Completer completer) override { completer_ = std::move(completer); }

 private:
  static void onLine(char* line);
  static char** onComplete(const char* text, int start, int end);
  static char* nextMatch(const char* text, int state);
  void abandonLine();

  FILE* in_;
  FILE* out_;
  HistoryFile history_;
  std::string lastEntry_;             // consecutive duplicates are kept once
  Completer completer_;
  std::vector<std::string> matches_;  // of the completion in progress
  size_t nextMatch_ = 0;
  bool done_ = false;
  bool interrupted_ = false;
  std::optional<std::string> line_;
};

}  // namespace btsynth::cli
