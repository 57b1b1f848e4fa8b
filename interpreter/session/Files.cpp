// SPDX-License-Identifier: GPL-3.0-or-later
#include "interpreter/session/Files.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>

namespace btsynth::interp {

void makeParentFolders(const std::string& path) {
  std::error_code ec;
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  if (!parent.empty()) std::filesystem::create_directories(parent, ec);
}

std::optional<std::string> writeFile(const std::string& path, const std::string& text) {
  makeParentFolders(path);
  std::ofstream f(path, std::ios::binary | std::ios::trunc);
  if (!f) return "cannot write '" + path + "': " + std::strerror(errno);
  f << text;
  f.close();
  if (!f) return "cannot write '" + path + "': " + std::strerror(errno);
  return std::nullopt;
}

}  // namespace btsynth::interp
