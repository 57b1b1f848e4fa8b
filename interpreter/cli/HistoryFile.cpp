// SPDX-License-Identifier: GPL-3.0-or-later
#include "interpreter/cli/HistoryFile.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <system_error>

#include <fcntl.h>
#include <unistd.h>

namespace btsynth::cli {
namespace fs = std::filesystem;

std::string historyPath(const char* xdgStateHome, const char* home) {
  if (xdgStateHome != nullptr && xdgStateHome[0] == '/')
    return std::string(xdgStateHome) + "/btsynth/history";
  if (home != nullptr && home[0] != '\0') return std::string(home) + "/.local/state/btsynth/history";
  return "";
}

std::string historyPathFromEnvironment() {
  return historyPath(std::getenv("XDG_STATE_HOME"), std::getenv("HOME"));
}

std::string encodeHistoryEntry(std::string_view entry) {
  std::string out;
  out.reserve(entry.size());
  for (char c : entry) {
    if (c == '\\') out += "\\\\";
    else if (c == '\n') out += "\\n";
    else out += c;
  }
  return out;
}

std::string decodeHistoryEntry(std::string_view line) {
  std::string out;
  out.reserve(line.size());
  for (size_t i = 0; i < line.size(); ++i) {
    if (line[i] == '\\' && i + 1 < line.size() && (line[i + 1] == '\\' || line[i + 1] == 'n')) {
      out += line[i + 1] == 'n' ? '\n' : '\\';
      ++i;
    } else {
      out += line[i];
    }
  }
  return out;
}

HistoryFile::HistoryFile(std::string path, size_t capacity)
    : path_(std::move(path)), capacity_(capacity) {}

std::vector<std::string> HistoryFile::load() {
  std::vector<std::string> entries;
  if (path_.empty()) return entries;
  std::ifstream in(path_, std::ios::binary);
  if (!in) return entries;
  size_t total = 0;
  for (std::string line; std::getline(in, line);) {
    if (line.empty()) continue;
    entries.push_back(decodeHistoryEntry(line));
    ++total;
  }
  if (entries.size() > capacity_)
    entries.erase(entries.begin(), entries.end() - static_cast<ptrdiff_t>(capacity_));
  if (total > capacity_) {
    // Rewritten beside and renamed over, so a crash leaves the old file.
    const std::string tmp = path_ + ".tmp";
    {
      std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
      for (const std::string& e : entries) out << encodeHistoryEntry(e) << '\n';
      if (!out) return entries;
    }
    std::error_code ec;
    fs::rename(tmp, path_, ec);
  }
  return entries;
}

void HistoryFile::append(std::string_view entry) {
  if (path_.empty() || entry.empty()) return;
  std::error_code ec;
  fs::create_directories(fs::path(path_).parent_path(), ec);
  // Private: the history may hold paths and the like.
  const int fd = ::open(path_.c_str(), O_WRONLY | O_APPEND | O_CREAT | O_CLOEXEC, 0600);
  if (fd < 0) return;
  const std::string line = encodeHistoryEntry(entry) + '\n';
  // One write, so concurrent sessions interleave whole lines.
  [[maybe_unused]] ssize_t n = ::write(fd, line.data(), line.size());
  ::close(fd);
}

}  // namespace btsynth::cli
