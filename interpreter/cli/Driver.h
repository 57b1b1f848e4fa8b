// SPDX-License-Identifier: GPL-3.0-or-later
// What `btsynth ...` does once the command line is parsed: run the scripts
// in order through one StatementRunner, then the prompt or the script on
// stdin when asked for. The Session and the terminal come from main(), so
// the whole policy is testable with a fake runner and scripted lines.
#pragma once

#include <functional>
#include <optional>
#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

#include "interpreter/cli/CommandLine.h"
#include "interpreter/cli/LineReader.h"
#include "interpreter/cli/ScriptFile.h"
#include "lang/StatementRunner.h"

namespace btsynth::cli {

struct DriverRequest {
  CommandLine commandLine;
  bool stdinIsTerminal = false;
  int stdinFd = 0;                      // read for `-` and a piped script
  size_t maxScriptBytes = kMaxScriptBytes;
  // Makes the prompt's reader; called only when the prompt starts.
  std::function<std::unique_ptr<LineReader>()> makeLineReader;
  // Where the prompt's greeting goes: the terminal the prompt is on
  // (null = `out`; main() passes stderr when stdout is redirected).
  std::ostream* promptOut = nullptr;
  // --replay TRACE -o FILE: writes the page; returns the error, if any.
  std::function<std::optional<std::string>(const std::string& trace, const std::string& page)> writeReplay;
};

// Whether this command line ends at the prompt: with no script or with -i,
// and only when stdin is a terminal (otherwise stdin is read as a script).
bool willPrompt(const CommandLine& commandLine, bool stdinIsTerminal);

// Runs everything and returns the exit status: 0, or 1 at the first script
// that cannot be read or whose run returned Error (its diagnostics are the
// runner's; a read error is printed on `err`). With -i an error stops the
// scripts but not the prompt that follows.
int runCommandLine(const DriverRequest& request, lang::StatementRunner& runner,
                   std::ostream& out, std::ostream& err);

// A runner for a command line, or why it could not start (e.g. the trace
// file cannot be opened). `interactive` is willPrompt().
struct RunnerStart {
  std::unique_ptr<lang::StatementRunner> runner;
  std::string error;
};
using RunnerFactory = std::function<RunnerStart(const CommandLine&, bool interactive)>;

// The whole program but for the real Session and terminal: parses `args`
// (argv without argv[0]); prints usage errors (exit 2), --help and
// --version (exit 0); starts the runner (its error: exit 1); then
// runCommandLine. `request.commandLine` is ignored; the parsed one is used.
int btsynthMain(const std::vector<std::string>& args, DriverRequest request,
                const RunnerFactory& makeRunner, std::ostream& out, std::ostream& err);

}  // namespace btsynth::cli
