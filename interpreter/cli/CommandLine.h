// SPDX-License-Identifier: GPL-3.0-or-later
// The btsynth command line (docs/cli.md): argv in, a plain description of
// what to run out. Parsing never prints and never exits; main() does that
// with the exit codes below.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace btsynth::cli {

inline constexpr int kExitOk = 0;
inline constexpr int kExitError = 1;   // a script failed, a file cannot be read
inline constexpr int kExitUsage = 2;   // the command line itself is wrong

// One thing to run, in command-line order.
struct ScriptItem {
  enum class Kind { File, Statements, Stdin } kind = Kind::File;
  std::string text;   // the path (File) or the statements (Statements)
  friend bool operator==(const ScriptItem&, const ScriptItem&) = default;
};

struct CommandLine {
  std::vector<ScriptItem> scripts;
  bool stayInteractive = false;    // -i: the prompt after the scripts
  std::string tracePath;           // --trace ("" = none)
  bool traceNodes = false;         // --trace-nodes
  std::string replayTrace;         // --replay TRACE.jsonl: write its replay page, run nothing
  std::string outputPath;          // -o FILE.html (with --replay)
  uint64_t seed = 1;               // --seed
  bool worstSlides = false;        // --slides worst
  bool timing = false;             // --timing
  std::string renderBackend = "auto";  // --render
  bool help = false;               // --help: print usageText(), exit 0
  bool version = false;            // --version: print versionText(), exit 0
};

struct CommandLineResult {
  CommandLine commandLine;
  std::string error;   // a usage error, without the "btsynth: error: " prefix
  bool ok() const { return error.empty(); }
};

// `args` excludes argv[0]. Options and files may come in any order; `--`
// ends the options. The first of --help/--version wins, unless a usage
// error comes before it.
CommandLineResult parseCommandLine(const std::vector<std::string>& args);

std::string usageText();      // --help
std::string versionText();    // --version
// The two lines a usage error prints on stderr: the error and the hint.
std::string usageErrorText(const std::string& error);

}  // namespace btsynth::cli
