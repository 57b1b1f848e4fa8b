// SPDX-License-Identifier: GPL-3.0-or-later
// A LineReader that plays back a fixed list of lines and records what the
// prompt did with them (prompts shown, history added), for tests.
#pragma once

#include <string>
#include <vector>

#include "interpreter/cli/LineReader.h"

namespace btsynth::cli {

class ScriptedLineReader final : public LineReader {
 public:
  // A line equal to kCtrlC stands for pressing Ctrl-C at that prompt.
  static constexpr std::string_view kCtrlC = "\x03";
  // A line equal to kCtrlD stands for Ctrl-D on an empty line, with more
  // lines after it (the end of the list is a final Ctrl-D).
  static constexpr std::string_view kCtrlD = "\x04";

  explicit ScriptedLineReader(std::vector<std::string> lines);

  std::optional<std::string> readLine(const std::string& prompt) override;
  bool interrupted() const override { return interrupted_; }
  void addHistory(const std::string& entry) override { history_.push_back(entry); }
  void setCompleter(Completer completer) override { completer_ = std::move(completer); }

  const std::vector<std::string>& prompts() const { return prompts_; }
  const std::vector<std::string>& history() const { return history_; }
  // What Tab would offer for `prefix` (empty without a completer).
  std::vector<std::string> complete(std::string_view prefix) const;

 private:
  std::vector<std::string> lines_;
  size_t next_ = 0;
  bool interrupted_ = false;
  std::vector<std::string> prompts_;
  std::vector<std::string> history_;
  Completer completer_;
};

}  // namespace btsynth::cli
