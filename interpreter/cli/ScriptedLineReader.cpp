// SPDX-License-Identifier: GPL-3.0-or-later
#include "interpreter/cli/ScriptedLineReader.h"

namespace btsynth::cli {

ScriptedLineReader::ScriptedLineReader(std::vector<std::string> lines)
    : lines_(std::move(lines)) {}

std::optional<std::string> ScriptedLineReader::readLine(const std::string& prompt) {
  prompts_.push_back(prompt);
  interrupted_ = false;
  if (next_ >= lines_.size()) return std::nullopt;
  const std::string& line = lines_[next_++];
  if (line == kCtrlC) {
    interrupted_ = true;
    return std::nullopt;
  }
  if (line == kCtrlD) return std::nullopt;
  return line;
}

std::vector<std::string> ScriptedLineReader::complete(std::string_view prefix) const {
  if (!completer_) return {};
  return completer_(prefix);
}

}  // namespace btsynth::cli
