// SPDX-License-Identifier: GPL-3.0-or-later
// Where the prompt gets its lines: GNU readline at a terminal
// (ReadlineLineReader.h), a list of lines in tests (ScriptedLineReader.h).
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace btsynth::cli {

class LineReader {
 public:
  // Keywords and names that start with a prefix (StatementRunner::completions).
  using Completer = std::function<std::vector<std::string>(std::string_view prefix)>;

  virtual ~LineReader() = default;

  // Shows `prompt` and returns one line without its newline. nullopt means
  // either end of input (Ctrl-D on an empty line) or Ctrl-C; interrupted()
  // tells them apart. A line may hold newlines when it was pasted whole.
  virtual std::optional<std::string> readLine(const std::string& prompt) = 0;

  // True when the last readLine returned nullopt because of Ctrl-C.
  virtual bool interrupted() const = 0;

  // Remembers one complete entry (possibly several lines) for recall.
  virtual void addHistory(const std::string& entry) = 0;

  // Tab completion; readers without it ignore the completer.
  virtual void setCompleter(Completer completer) = 0;
};

}  // namespace btsynth::cli
