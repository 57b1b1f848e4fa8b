// SPDX-License-Identifier: GPL-3.0-or-later
// Reading a whole script: a file named on the command line, or standard
// input when it is not a terminal. Both go through readScriptFd, so a pipe
// and a file behave the same, size cap included.
#pragma once

#include <cstddef>
#include <string>

namespace btsynth::cli {

// Scripts are small; anything bigger is a mistake (a binary, a log file)
// that would otherwise be parsed for a long time.
inline constexpr size_t kMaxScriptBytes = size_t{16} << 20;   // 16 MiB

struct ScriptText {
  std::string text;
  std::string error;   // "" on success, else e.g. "cannot read 'x.bts': No such file or directory"
  bool ok() const { return error.empty(); }
};

// `displayName` appears in errors: the path as given, or "<stdin>".
ScriptText readScriptFd(int fd, const std::string& displayName, size_t maxBytes = kMaxScriptBytes);
ScriptText readScriptFile(const std::string& path, size_t maxBytes = kMaxScriptBytes);

}  // namespace btsynth::cli
