// SPDX-License-Identifier: GPL-3.0-or-later
#include "interpreter/cli/Driver.h"

#include <optional>
#include <ostream>

#include "interpreter/cli/Interrupt.h"
#include "interpreter/cli/Repl.h"
#include "lang/Source.h"

namespace btsynth::cli {
namespace {

using lang::RunStatus;

// Reads and runs one script item. A read error is reported like the
// runner's diagnostics and counts as an Error run.
RunStatus runItem(const ScriptItem& item, const DriverRequest& req,
                  lang::StatementRunner& runner, std::ostream& err) {
  std::string name;
  ScriptText script;
  switch (item.kind) {
    case ScriptItem::Kind::File:
      name = item.text;
      script = readScriptFile(item.text, req.maxScriptBytes);
      break;
    case ScriptItem::Kind::Stdin:
      name = "<stdin>";
      script = readScriptFd(req.stdinFd, name, req.maxScriptBytes);
      break;
    case ScriptItem::Kind::Statements:
      name = "<command line>";
      script.text = item.text;
      break;
  }
  if (!script.ok()) {
    err << "btsynth: error: " << script.error << '\n';
    return RunStatus::Error;
  }
  return runner.runSource(lang::SourceBuffer(std::move(name), std::move(script.text)));
}

}  // namespace

bool willPrompt(const CommandLine& commandLine, bool stdinIsTerminal) {
  return stdinIsTerminal && (commandLine.scripts.empty() || commandLine.stayInteractive);
}

int runCommandLine(const DriverRequest& req, lang::StatementRunner& runner,
                   std::ostream& out, std::ostream& err) {
  const CommandLine& cl = req.commandLine;
  const bool prompt = willPrompt(cl, req.stdinIsTerminal);
  // Installed before the -i scripts run, so Ctrl-C cancels them too rather
  // than killing the session the user asked to stay in.
  std::optional<InterruptGuard> guard;
  if (prompt) guard.emplace();

  for (const ScriptItem& item : cl.scripts) {
    std::optional<CancelScope> cancel;
    if (prompt) cancel.emplace(runner);
    const RunStatus status = runItem(item, req, runner, err);
    if (status == RunStatus::Quit) return !prompt && runner.verdictFailed() ? kExitError : kExitOk;
    if (status == RunStatus::Error) {
      if (!prompt) return kExitError;
      break;
    }
  }
  if (prompt) {
    takeInterrupt();
    std::string banner = versionText();
    banner.pop_back();   // its newline
    (req.promptOut ? *req.promptOut : out)
        << banner << " - 'help' lists the statements, 'quit' or Ctrl-D leaves.\n";
    std::unique_ptr<LineReader> reader = req.makeLineReader();
    return Repl(*reader, runner, out).run();
  }
  if (cl.scripts.empty() || cl.stayInteractive) {
    const RunStatus status = runItem({ScriptItem::Kind::Stdin, ""}, req, runner, err);
    return status == RunStatus::Error || runner.verdictFailed() ? kExitError : kExitOk;
  }
  return runner.verdictFailed() ? kExitError : kExitOk;
}

int btsynthMain(const std::vector<std::string>& args, DriverRequest request,
                const RunnerFactory& makeRunner, std::ostream& out, std::ostream& err) {
  CommandLineResult parsed = parseCommandLine(args);
  if (!parsed.ok()) {
    err << usageErrorText(parsed.error);
    return kExitUsage;
  }
  if (parsed.commandLine.help) {
    out << usageText();
    return kExitOk;
  }
  if (parsed.commandLine.version) {
    out << versionText();
    return kExitOk;
  }
  if (!parsed.commandLine.replayTrace.empty()) {
    const auto error = request.writeReplay ? request.writeReplay(parsed.commandLine.replayTrace, parsed.commandLine.outputPath)
                                           : std::optional<std::string>("--replay is not available in this build");
    if (error) {
      err << "btsynth: error: " << *error << '\n';
      return kExitError;
    }
    out << "wrote " << parsed.commandLine.outputPath << '\n';
    return kExitOk;
  }
  request.commandLine = std::move(parsed.commandLine);
  RunnerStart start =
      makeRunner(request.commandLine, willPrompt(request.commandLine, request.stdinIsTerminal));
  if (!start.runner) {
    err << "btsynth: error: " << start.error << '\n';
    return kExitError;
  }
  const int status = runCommandLine(request, *start.runner, out, err);
  out.flush();
  return status;
}

}  // namespace btsynth::cli
