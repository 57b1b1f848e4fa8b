// SPDX-License-Identifier: GPL-3.0-or-later
// The btsynth executable: the real Session and the real terminal plugged
// into btsynthMain (Driver.h), which holds all of the program's policy.
#include <cstdio>
#include <exception>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <unistd.h>

#include "interpreter/cli/Colour.h"
#include "interpreter/cli/CommandLine.h"
#include "interpreter/cli/Driver.h"
#include "interpreter/cli/HistoryFile.h"
#include "interpreter/cli/ReadlineLineReader.h"
#include "interpreter/session/Allocator.h"
#include "interpreter/session/Session.h"

using namespace btsynth;

namespace {

cli::RunnerStart startSession(const cli::CommandLine& cl, bool interactive) {
  interp::SessionOptions options;
  options.seed = cl.seed;
  options.worstSlides = cl.worstSlides;
  options.timing = cl.timing;
  options.tracePath = cl.tracePath;
  options.traceNodes = cl.traceNodes;
  options.colour = cli::useColour(STDERR_FILENO);
  options.renderBackend = cl.renderBackend;
  options.interactive = interactive;
  // std::cerr is tied to std::cout, so whatever the session wrote to stdout
  // is flushed before each diagnostic: a transcript of both streams (2>&1)
  // reads in the order things happened.
  auto session = std::make_unique<interp::Session>(options, std::cout, std::cerr);
  if (session->startupError()) return {nullptr, *session->startupError()};
  return {std::move(session), ""};
}

}  // namespace

int main(int argc, char** argv) {
  interp::configureAllocator();
  cli::DriverRequest request;
  request.stdinIsTerminal = ::isatty(STDIN_FILENO) == 1;
  request.stdinFd = STDIN_FILENO;
  // With stdout redirected (btsynth > log), the greeting, prompt and echo
  // go to the terminal on stderr, as a shell's do, and the log gets only
  // the output.
  const bool stdoutIsTerminal = ::isatty(STDOUT_FILENO) == 1;
  request.makeLineReader = [stdoutIsTerminal] {
    return std::make_unique<cli::ReadlineLineReader>(stdin, stdoutIsTerminal ? stdout : stderr,
                                                    cli::historyPathFromEnvironment());
  };
  request.promptOut = stdoutIsTerminal ? &std::cout : &std::cerr;
  request.writeReplay = interp::writeReplayOfTrace;
  // The last line of defence: a bug must not end in an uncaught-exception
  // abort with no word to the user.
  try {
    return cli::btsynthMain(std::vector<std::string>(argv + 1, argv + argc), std::move(request),
                            startSession, std::cout, std::cerr);
  } catch (const std::exception& e) {
    std::cout.flush();
    std::cerr << "btsynth: error: internal error: " << e.what() << '\n';
    return cli::kExitError;
  }
}
