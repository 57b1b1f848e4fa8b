// SPDX-License-Identifier: GPL-3.0-or-later
// Runs a program (the real btsynth, or a test double of it) in a child
// process, on pipes or on a pseudo-terminal,
// with a timeout on every wait so that a hang fails the test instead of
// stalling the suite.
#pragma once

#include <sys/types.h>

#include <string>
#include <string_view>
#include <vector>

namespace btsynth::support {

constexpr int kTimeoutMs = 20000;

// The whole run of a child: its output and how it ended.
struct ChildResult {
  std::string out, err;
  int exitCode = -1;     // -1: killed by a signal or timed out
  int signal = 0;
  bool timedOut = false;
};

// Runs `binary args...` with stdin from /dev/null in `dir` (when not empty).
ChildResult runChild(const std::string& binary, const std::vector<std::string>& args,
                     const std::string& dir = "", int timeoutMs = kTimeoutMs);

// A child started on pipes that the test kills at a moment of its choosing.
class BackgroundChild {
 public:
  BackgroundChild(const std::string& binary, const std::vector<std::string>& args);
  ~BackgroundChild();   // SIGKILLs and reaps a child still running
  BackgroundChild(const BackgroundChild&) = delete;
  BackgroundChild& operator=(const BackgroundChild&) = delete;

  pid_t pid() const { return pid_; }
  // Sends `sig` and reaps the child; the signal that ended it, or 0 when it
  // had exited on its own.
  int killAndWait(int sig);

 private:
  pid_t pid_ = -1;
  bool reaped_ = false;
};

// A child on the slave side of a pseudo-terminal (forkpty).
class PtyChild {
 public:
  PtyChild(const std::string& binary, const std::vector<std::string>& args,
           const std::vector<std::string>& env);
  ~PtyChild();
  PtyChild(const PtyChild&) = delete;
  PtyChild& operator=(const PtyChild&) = delete;

  bool started() const { return pid_ > 0 && master_ >= 0; }
  bool send(std::string_view keys);
  // Reads until `needle` appears after the previous match and moves past it;
  // false on timeout or when the child has gone.
  bool expect(std::string_view needle, int timeoutMs = kTimeoutMs);
  // The exit status, or -1 (a signal, or no exit within the timeout).
  int wait(int timeoutMs = kTimeoutMs);
  const std::string& output() const { return out_; }
  std::string sinceLastMatch() const { return out_.substr(pos_); }

 private:
  bool readSome(int timeoutMs);

  pid_t pid_ = -1;
  int master_ = -1;
  bool exited_ = false;
  std::string out_;
  size_t pos_ = 0;
};

// The file's whole contents ("" when it cannot be read).
std::string slurp(const std::string& path);
// A fresh directory under /tmp, removed by the destructor.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::string& path() const { return path_; }
  std::string file(const std::string& name) const { return path_ + "/" + name; }
  // Writes `text` to `name` inside the directory; returns its path.
  std::string write(const std::string& name, std::string_view text) const;

 private:
  std::string path_;
};

}  // namespace btsynth::support
