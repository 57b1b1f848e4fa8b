// SPDX-License-Identifier: GPL-3.0-or-later
// cli_fake_prompt: the real driver, prompt and readline over a FakeRunner,
// so that the pseudo-terminal tests exercise everything but the Session
// (and can run before the Session exists). Same arguments as btsynth.
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <unistd.h>

#include "interpreter/cli/Driver.h"
#include "interpreter/cli/HistoryFile.h"
#include "interpreter/cli/ReadlineLineReader.h"
#include "tests/cli/FakeRunner.h"

using namespace btsynth;

int main(int argc, char** argv) {
  cli::DriverRequest request;
  request.stdinIsTerminal = ::isatty(STDIN_FILENO) == 1;
  // With stdout redirected (btsynth > log), the greeting, prompt and echo
  // go to the terminal on stderr, as a shell's do, and the log gets only
  // the output.
  const bool stdoutIsTerminal = ::isatty(STDOUT_FILENO) == 1;
  request.makeLineReader = [stdoutIsTerminal] {
    return std::make_unique<cli::ReadlineLineReader>(stdin, stdoutIsTerminal ? stdout : stderr,
                                                    cli::historyPathFromEnvironment());
  };
  request.promptOut = stdoutIsTerminal ? &std::cout : &std::cerr;
  auto start = [](const cli::CommandLine&, bool) {
    return cli::RunnerStart{std::make_unique<cli::test::FakeRunner>(std::cout, std::cerr), ""};
  };
  return cli::btsynthMain(std::vector<std::string>(argv + 1, argv + argc), std::move(request),
                          start, std::cout, std::cerr);
}
