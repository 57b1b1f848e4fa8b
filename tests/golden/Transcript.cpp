// SPDX-License-Identifier: GPL-3.0-or-later
#include "tests/golden/Transcript.h"

#include "interpreter/session/MissionReport.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <map>

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

namespace btsynth::golden {

// ---- Running a subprocess ---------------------------------------------------

namespace {

// The runner's environment with `extra` added or replacing same-named entries.
std::vector<std::string> mergedEnvironment(const std::vector<std::string>& extra) {
  std::map<std::string, std::string> vars;
  auto add = [&vars](const std::string& entry) {
    const size_t eq = entry.find('=');
    if (eq != std::string::npos) vars[entry.substr(0, eq)] = entry;
  };
  for (char** e = environ; *e != nullptr; ++e) add(*e);
  for (const std::string& e : extra) add(e);
  std::vector<std::string> out;
  for (auto& [name, entry] : vars) out.push_back(entry);
  return out;
}

std::vector<char*> pointers(std::vector<std::string>& strings) {
  std::vector<char*> p;
  for (std::string& s : strings) p.push_back(s.data());
  p.push_back(nullptr);
  return p;
}

}  // namespace

ProcessResult runProcess(const ProcessRequest& req) {
  ProcessResult result;
  int outPipe[2], errPipe[2];
  if (pipe2(outPipe, O_CLOEXEC) != 0) {
    result.spawnError = std::strerror(errno);
    return result;
  }
  if (pipe2(errPipe, O_CLOEXEC) != 0) {
    result.spawnError = std::strerror(errno);
    close(outPipe[0]);
    close(outPipe[1]);
    return result;
  }

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_adddup2(&actions, outPipe[1], 1);
  posix_spawn_file_actions_adddup2(&actions, errPipe[1], 2);
  if (!req.workingDirectory.empty())
    posix_spawn_file_actions_addchdir_np(&actions, req.workingDirectory.c_str());

  std::vector<std::string> argvStore = {req.binary};
  argvStore.insert(argvStore.end(), req.args.begin(), req.args.end());
  std::vector<std::string> envStore = mergedEnvironment(req.extraEnv);
  std::vector<char*> argv = pointers(argvStore), envp = pointers(envStore);

  pid_t pid = -1;
  const int rc = posix_spawn(&pid, req.binary.c_str(), &actions, nullptr, argv.data(), envp.data());
  posix_spawn_file_actions_destroy(&actions);
  close(outPipe[1]);
  close(errPipe[1]);
  if (rc != 0) {
    result.spawnError = std::strerror(rc);
    close(outPipe[0]);
    close(errPipe[0]);
    return result;
  }

  // Both pipes are drained together, so a child that fills one while we
  // wait on the other cannot deadlock.
  const auto deadline = std::chrono::steady_clock::now() + req.timeout;
  pollfd fds[2] = {{outPipe[0], POLLIN, 0}, {errPipe[0], POLLIN, 0}};
  std::string* sinks[2] = {&result.out, &result.err};
  int open = 2;
  while (open > 0) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0 && !result.timedOut) {
      result.timedOut = true;
      kill(pid, SIGKILL);   // its pipes close, and the loop ends
    }
    const int n = poll(fds, 2, result.timedOut ? 1000 : static_cast<int>(left.count()));
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) break;
    for (int i = 0; i < 2; ++i) {
      if (fds[i].fd < 0 || fds[i].revents == 0) continue;
      char buf[65536];
      const ssize_t got = read(fds[i].fd, buf, sizeof buf);
      if (got > 0) {
        sinks[i]->append(buf, static_cast<size_t>(got));
      } else if (got == 0 || errno != EINTR) {
        close(fds[i].fd);
        fds[i].fd = -1;
        --open;
      }
    }
    if (n == 0 && result.timedOut) break;   // grandchildren holding the pipes
  }
  for (pollfd& f : fds)
    if (f.fd >= 0) close(f.fd);

  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (WIFEXITED(status)) {
    result.exited = true;
    result.exitCode = WEXITSTATUS(status);
  } else if (WIFSIGNALED(status)) {
    result.termSignal = WTERMSIG(status);
  }
  return result;
}

// ---- The case file ----------------------------------------------------------

std::vector<std::string> argsFromScript(std::string_view text, std::string& error) {
  error.clear();
  std::string_view line = text.substr(0, text.find('\n'));
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  constexpr std::string_view kTag = "# args:";
  if (!line.starts_with(kTag)) return {};
  line.remove_prefix(kTag.size());

  std::vector<std::string> args;
  std::string word;
  bool inWord = false;
  char quote = 0;
  for (size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quote == '\'') {
      if (c == '\'') quote = 0;
      else word += c;
    } else if (quote == '"') {
      if (c == '"') quote = 0;
      else if (c == '\\' && i + 1 < line.size() && (line[i + 1] == '"' || line[i + 1] == '\\'))
        word += line[++i];
      else word += c;
    } else if (c == ' ' || c == '\t') {
      if (inWord) args.push_back(std::move(word));
      word.clear();
      inWord = false;
    } else {
      inWord = true;
      if (c == '\'' || c == '"') quote = c;
      else if (c == '\\' && i + 1 < line.size()) word += line[++i];
      else word += c;
    }
  }
  if (quote != 0) {
    error = std::string("unterminated ") + quote + " in the '# args:' line";
    return {};
  }
  if (inWord) args.push_back(std::move(word));
  return args;
}

// ---- Transcripts ------------------------------------------------------------

namespace {

std::string section(std::string_view name, std::string_view text) {
  std::string s = "--- ";
  s += name;
  s += '\n';
  s += text;
  if (!text.empty() && text.back() != '\n') s += "\n--- no newline at end\n";
  return s;
}

std::vector<std::string_view> splitLines(std::string_view text) {
  std::vector<std::string_view> lines;
  while (!text.empty()) {
    const size_t nl = text.find('\n');
    lines.push_back(text.substr(0, nl));
    if (nl == std::string_view::npos) break;
    text.remove_prefix(nl + 1);
  }
  return lines;
}

struct Edit {
  char op;                 // ' ', '-', '+'
  std::string_view line;
};

// The edit script from a to b: common prefix and suffix as context, a
// longest-common-subsequence diff of the middle when it is small enough,
// else the whole middle as removed-then-added.
std::vector<Edit> editScript(const std::vector<std::string_view>& a,
                             const std::vector<std::string_view>& b) {
  size_t pre = 0;
  while (pre < a.size() && pre < b.size() && a[pre] == b[pre]) ++pre;
  size_t suf = 0;
  while (suf < a.size() - pre && suf < b.size() - pre &&
         a[a.size() - 1 - suf] == b[b.size() - 1 - suf])
    ++suf;
  const size_t n = a.size() - pre - suf, m = b.size() - pre - suf;

  std::vector<Edit> edits;
  for (size_t i = 0; i < pre; ++i) edits.push_back({' ', a[i]});
  if (n * m <= 4'000'000) {
    // lcs[i][j]: LCS length of a-middle[i..] and b-middle[j..].
    std::vector<uint32_t> lcs((n + 1) * (m + 1), 0);
    auto at = [&](size_t i, size_t j) -> uint32_t& { return lcs[i * (m + 1) + j]; };
    for (size_t i = n; i-- > 0;)
      for (size_t j = m; j-- > 0;)
        at(i, j) = a[pre + i] == b[pre + j] ? at(i + 1, j + 1) + 1
                                            : std::max(at(i + 1, j), at(i, j + 1));
    size_t i = 0, j = 0;
    while (i < n || j < m) {
      if (i < n && j < m && a[pre + i] == b[pre + j]) {
        edits.push_back({' ', a[pre + i]});
        ++i, ++j;
      } else if (i < n && (j == m || at(i + 1, j) >= at(i, j + 1))) {
        edits.push_back({'-', a[pre + i++]});   // removals first, as diff -u shows them
      } else {
        edits.push_back({'+', b[pre + j++]});
      }
    }
  } else {
    for (size_t i = 0; i < n; ++i) edits.push_back({'-', a[pre + i]});
    for (size_t j = 0; j < m; ++j) edits.push_back({'+', b[pre + j]});
  }
  for (size_t i = a.size() - suf; i < a.size(); ++i) edits.push_back({' ', a[i]});
  return edits;
}

}  // namespace

std::vector<std::string> reportPinsFromScript(std::string_view text) {
  std::vector<std::string> pins;
  while (!text.empty() && text.front() == '#') {
    std::string_view line = text.substr(0, text.find('\n'));
    text.remove_prefix(std::min(text.size(), line.size() + 1));
    constexpr std::string_view kTag = "# report:";
    if (!line.starts_with(kTag)) continue;
    line.remove_prefix(kTag.size());
    while (!line.empty()) {
      std::string_view item = line.substr(0, line.find(','));
      line.remove_prefix(std::min(line.size(), item.size() + 1));
      while (!item.empty() && (item.front() == ' ' || item.front() == '\t')) item.remove_prefix(1);
      while (!item.empty() && (item.back() == ' ' || item.back() == '\t' || item.back() == '\r')) item.remove_suffix(1);
      if (!item.empty()) pins.emplace_back(item);
    }
  }
  return pins;
}

std::string reportLabel(std::string_view line) {
  if (!line.starts_with("  ") || line.size() < 3 || line[2] == ' ') return "";
  line.remove_prefix(2);
  // The labels are the ones Missions.cpp prints (MissionReport.h): a line
  // with another label is no report line (a `check` right after a mission
  // prints "  ok ..."), and stays.
  for (std::string_view label : interp::report::kLabels) {
    if (!line.starts_with(label) || line.size() == label.size()) continue;
    const char next = line[label.size()];
    if (next == ':' || (next == ' ' && (label == interp::report::kOn || label == interp::report::kQueued)))
      return std::string(label);
  }
  return "";
}

namespace {

// "mission NAME: " with NAME an identifier.
bool isReportHeader(std::string_view line) {
  if (!line.starts_with("mission ")) return false;
  line.remove_prefix(8);
  size_t n = 0;
  while (n < line.size() && (std::isalnum(static_cast<unsigned char>(line[n])) || line[n] == '_')) ++n;
  return n > 0 && !std::isdigit(static_cast<unsigned char>(line[0])) && line.substr(n).starts_with(": ");
}

}  // namespace

std::string narrowMissionReports(std::string_view out, const std::vector<std::string>& keep) {
  const bool all = std::find(keep.begin(), keep.end(), "all") != keep.end();
  std::vector<std::string_view> lines;
  for (size_t begin = 0; begin < out.size();) {
    size_t end = out.find('\n', begin);
    if (end == std::string_view::npos) end = out.size();
    lines.push_back(out.substr(begin, end - begin));
    begin = end + 1;
  }
  std::string result;
  const bool trailingNewline = !out.empty() && out.back() == '\n';
  bool inReport = false;
  size_t lastLabel = 0;   // index in kLabels of the report's previous line + 1
  auto labelIndex = [](const std::string& label) {
    return size_t(std::find(interp::report::kLabels.begin(), interp::report::kLabels.end(), label) -
                  interp::report::kLabels.begin());
  };
  for (size_t i = 0; i < lines.size(); ++i) {
    const std::string_view line = lines[i];
    std::string label = inReport ? reportLabel(line) : "";
    // The lines come in kLabels' order (each cycle and `on` may repeat) and
    // end with `queued` or `not queued`: a label out of order is the next
    // statement's output (a mission named `on` re-planned, say).
    if (!label.empty()) {
      const size_t at = labelIndex(label);
      const bool repeats = at + 1 == lastLabel && label == interp::report::kOn;
      if (at + 1 <= lastLabel && !repeats) label.clear();
      else lastLabel = at + 1;
    }
    if (label.empty()) {
      lastLabel = 0;
      // A report: "mission NAME: ..." at the start of a stdout line, then
      // its detail lines, each indented by two spaces.
      inReport = isReportHeader(line) && i + 1 < lines.size() && !reportLabel(lines[i + 1]).empty();
    } else {
      const bool last = label == interp::report::kQueued || label == interp::report::kNotQueued;
      if (last) inReport = false;
      if (!all && std::find(keep.begin(), keep.end(), label) == keep.end()) continue;
    }
    result.append(line);
    if (i + 1 < lines.size() || trailingNewline) result.push_back('\n');
  }
  return result;
}

std::string renderTranscript(const ProcessResult& r) {
  std::string s = section("stdout", r.out) + section("stderr", r.err);
  if (!r.spawnError.empty()) s += "--- could not start: " + r.spawnError + "\n";
  else if (r.timedOut) s += "--- timed out\n";
  else if (r.exited) s += "--- exit " + std::to_string(r.exitCode) + "\n";
  else s += "--- signal " + std::to_string(r.termSignal) + "\n";
  return s;
}

std::string diffLines(std::string_view expected, std::string_view received, size_t maxLines) {
  if (expected == received) return "";
  const std::vector<Edit> edits = editScript(splitLines(expected), splitLines(received));
  constexpr size_t kContext = 3;

  // Hunks: each change with kContext edits either side, overlapping ones merged.
  std::vector<std::pair<size_t, size_t>> hunks;
  for (size_t i = 0; i < edits.size(); ++i) {
    if (edits[i].op == ' ') continue;
    const size_t begin = i > kContext ? i - kContext : 0;
    const size_t end = std::min(edits.size(), i + 1 + kContext);
    if (!hunks.empty() && begin <= hunks.back().second) hunks.back().second = end;
    else hunks.push_back({begin, end});
  }
  // The expected and received line numbers where each edit stands.
  std::vector<size_t> oldAt(edits.size() + 1, 1), newAt(edits.size() + 1, 1);
  for (size_t i = 0; i < edits.size(); ++i) {
    oldAt[i + 1] = oldAt[i] + (edits[i].op != '+');
    newAt[i + 1] = newAt[i] + (edits[i].op != '-');
  }

  std::string out = "--- expected\n+++ received\n";
  size_t lines = 2;
  for (const auto& [begin, end] : hunks) {
    out += "@@ -" + std::to_string(oldAt[begin]) + "," + std::to_string(oldAt[end] - oldAt[begin]) +
           " +" + std::to_string(newAt[begin]) + "," + std::to_string(newAt[end] - newAt[begin]) +
           " @@\n";
    ++lines;
    for (size_t i = begin; i < end; ++i) {
      if (lines >= maxLines) return out + "... (diff cut here)\n";
      out += edits[i].op;
      out += edits[i].line;
      out += '\n';
      ++lines;
    }
  }
  return out;
}

}  // namespace btsynth::golden
