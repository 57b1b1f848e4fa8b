// SPDX-License-Identifier: GPL-3.0-or-later
#include "interpreter/cli/ScriptFile.h"

#include <cerrno>
#include <cstring>

#include <fcntl.h>
#include <unistd.h>

namespace btsynth::cli {
namespace {

std::string cannotRead(const std::string& name, int err) {
  return "cannot read '" + name + "': " + std::strerror(err);
}

std::string sizeText(size_t bytes) {
  constexpr size_t kMiB = size_t{1} << 20;
  if (bytes >= kMiB && bytes % kMiB == 0) return std::to_string(bytes / kMiB) + " MiB";
  return std::to_string(bytes) + "-byte";
}

}  // namespace

ScriptText readScriptFd(int fd, const std::string& displayName, size_t maxBytes) {
  ScriptText r;
  char buf[65536];
  for (;;) {
    const ssize_t n = ::read(fd, buf, sizeof buf);
    if (n == 0) break;
    if (n < 0) {
      if (errno == EINTR) continue;
      r.error = cannotRead(displayName, errno);
      r.text.clear();
      return r;
    }
    // Checked before appending so a huge input never gets buffered whole.
    if (r.text.size() + static_cast<size_t>(n) > maxBytes) {
      r.error = "'" + displayName + "' is larger than the " + sizeText(maxBytes) +
                " limit for a script";
      r.text.clear();
      return r;
    }
    r.text.append(buf, static_cast<size_t>(n));
  }
  return r;
}

ScriptText readScriptFile(const std::string& path, size_t maxBytes) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return {"", cannotRead(path, errno)};
  ScriptText r = readScriptFd(fd, path, maxBytes);
  ::close(fd);
  return r;
}

}  // namespace btsynth::cli
