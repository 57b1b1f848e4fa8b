// SPDX-License-Identifier: GPL-3.0-or-later
// The prompt's persistent history: $XDG_STATE_HOME/btsynth/history, else
// ~/.local/state/btsynth/history. One entry a line, with newlines (entries
// of several lines) and backslashes escaped. The file is appended to as
// entries are made, so a crash loses nothing, and trimmed to its capacity
// when it is loaded. Nothing here ever fails loudly: a history that cannot
// be read or written just is not kept.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace btsynth::cli {

inline constexpr size_t kHistoryCapacity = 1000;

// The history file for these environment values (null = unset); "" when
// neither gives a usable directory. A relative XDG_STATE_HOME is ignored,
// as the XDG base directory specification asks.
std::string historyPath(const char* xdgStateHome, const char* home);
std::string historyPathFromEnvironment();

class HistoryFile {
 public:
  explicit HistoryFile(std::string path, size_t capacity = kHistoryCapacity);

  // The newest `capacity` entries, oldest first; rewrites the file when it
  // held more.
  std::vector<std::string> load();
  // Appends one entry, creating the directories as needed.
  void append(std::string_view entry);

  const std::string& path() const { return path_; }

 private:
  std::string path_;
  size_t capacity_;
};

std::string encodeHistoryEntry(std::string_view entry);
std::string decodeHistoryEntry(std::string_view line);

}  // namespace btsynth::cli
