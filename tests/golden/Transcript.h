// SPDX-License-Identifier: GPL-3.0-or-later
// The pieces of the golden runner that are plain functions (and so have
// their own tests): running btsynth as a subprocess, the `# args:` line,
// the transcript a case is compared by, and the diff shown on mismatch.
#pragma once

#include <chrono>
#include <string>
#include <string_view>
#include <vector>

namespace btsynth::golden {

// ---- Running a subprocess ---------------------------------------------------

struct ProcessRequest {
  std::string binary;
  std::vector<std::string> args;       // without argv[0]
  std::string workingDirectory;        // "" = the runner's
  std::vector<std::string> extraEnv;   // NAME=VALUE, added to (or replacing in) the runner's
  std::chrono::milliseconds timeout{60000};
};

struct ProcessResult {
  std::string out;
  std::string err;
  int exitCode = -1;       // valid when exited
  bool exited = false;     // false: killed by a signal (termSignal) or not started
  int termSignal = 0;
  bool timedOut = false;   // killed by the runner after the timeout
  std::string spawnError;  // posix_spawn failed
};

ProcessResult runProcess(const ProcessRequest& request);

// ---- The case file ----------------------------------------------------------

// The arguments of a first line `# args: --seed 3 -e 'show world'`: split at
// blanks, with '...' and "..." quoting and \ escaping as in a shell. Empty
// when the first line is not an args line; `error` is set for an
// unterminated quote.
std::vector<std::string> argsFromScript(std::string_view scriptText, std::string& error);

// `# report: plan, winning set` among the comment lines that open the
// script: the lines of each mission report the case pins (see
// narrowMissionReports). `all` pins every line; no such line pins none.
std::vector<std::string> reportPinsFromScript(std::string_view scriptText);

// ---- Transcripts ------------------------------------------------------------

// The label of a mission report's detail line ("  plan: ..." -> "plan",
// "  on alarm: ..." -> "on", "  queued after 1 mission" -> "queued",
// "  not queued: ..." -> "not queued", "  UNREALIZABLE: ..." ->
// "UNREALIZABLE"), one of interpreter/session/MissionReport.h's labels; ""
// for any other line.
std::string reportLabel(std::string_view line);

// `out` with each mission report (a line "mission NAME: ..." followed by
// its detail lines, each indented by two spaces) cut down to its
// first line and the detail lines whose label is in `keep` ("all" keeps
// them all). A case pins what it tests, so rewording another report line
// changes no transcript but those that pin it.
std::string narrowMissionReports(std::string_view out, const std::vector<std::string>& keep);


// What a case is compared by:
//   --- stdout
//   ...
//   --- stderr
//   ...
//   --- exit 0
// A stream that does not end in a newline gets one, followed by the line
// "--- no newline at end"; a process killed by a signal ends in
// "--- signal N", one killed for taking too long in "--- timed out".
std::string renderTranscript(const ProcessResult& result);

// A unified-style diff (---/+++ header, @@ hunks with 3 lines of context),
// cut after `maxLines` lines of output; "" when the texts are equal.
std::string diffLines(std::string_view expected, std::string_view received, size_t maxLines = 60);

}  // namespace btsynth::golden
