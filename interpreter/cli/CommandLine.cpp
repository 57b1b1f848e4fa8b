// SPDX-License-Identifier: GPL-3.0-or-later
// A hand-written argv scanner rather than getopt_long: getopt prints its own
// messages and keeps global state, and we want exact, testable errors.
#include "interpreter/cli/CommandLine.h"

#include <charconv>
#include <optional>
#include <string_view>

namespace btsynth::cli {
namespace {

// Scans one argv vector. Each option function consumes its value, if any,
// from the argument itself (`--seed=3`, `-eshow world`) or the next one.
class Scanner {
 public:
  explicit Scanner(const std::vector<std::string>& args) : args_(args) {}

  CommandLineResult scan() {
    CommandLineResult r;
    bool optionsEnded = false;
    while (pos_ < args_.size() && r.ok()) {
      const std::string& arg = args_[pos_++];
      if (optionsEnded || arg.empty() || arg[0] != '-') {
        r.commandLine.scripts.push_back({ScriptItem::Kind::File, arg});
      } else if (arg == "--") {
        optionsEnded = true;
      } else if (arg == "-") {
        if (sawStdin_) r.error = "standard input ('-') can be read only once";
        sawStdin_ = true;
        r.commandLine.scripts.push_back({ScriptItem::Kind::Stdin, ""});
      } else if (arg.starts_with("--")) {
        longOption(arg, r);
        if (r.commandLine.help || r.commandLine.version) break;
      } else {
        shortOption(arg, r);
        if (r.commandLine.help) break;
      }
    }
    // --replay is a mode of its own: a trace in, a page out, nothing run.
    const CommandLine& cl = r.commandLine;
    if (r.ok() && !cl.help && !cl.version) {
      if (!cl.replayTrace.empty() && cl.outputPath.empty())
        r.error = "--replay needs the page to write: -o FILE.html";
      else if (cl.replayTrace.empty() && !cl.outputPath.empty())
        r.error = "-o names the page that --replay writes; use it with --replay TRACE.jsonl";
      else if (!cl.replayTrace.empty() && (!cl.scripts.empty() || cl.stayInteractive))
        r.error = "--replay runs no scripts: give either --replay TRACE.jsonl -o FILE.html or scripts";
    }
    return r;
  }

 private:
  // --NAME or --NAME=VALUE
  void longOption(const std::string& arg, CommandLineResult& r) {
    const size_t eq = arg.find('=');
    const std::string name = arg.substr(0, eq);
    std::optional<std::string> attached;
    if (eq != std::string::npos) attached = arg.substr(eq + 1);

    CommandLine& cl = r.commandLine;
    if (name == "--help" || name == "--version" || name == "--timing" || name == "--trace-nodes") {
      if (attached) {
        r.error = "option '" + name + "' takes no argument";
        return;
      }
      if (name == "--help") cl.help = true;
      else if (name == "--version") cl.version = true;
      else if (name == "--timing") cl.timing = true;
      else cl.traceNodes = true;
      return;
    }
    if (name != "--trace" && name != "--seed" && name != "--render" && name != "--slides" && name != "--replay" &&
        name != "--output") {
      r.error = "unknown option '" + name + "'";
      return;
    }
    std::optional<std::string> value = attached ? attached : next();
    if (!value) {
      r.error = "option '" + name + "' needs an argument";
      return;
    }
    if (name == "--trace") {
      if (value->empty()) r.error = "option '--trace' needs a file name";
      cl.tracePath = *value;
    } else if (name == "--replay") {
      if (value->empty()) r.error = "option '--replay' needs a trace file";
      cl.replayTrace = *value;
    } else if (name == "--output") {
      if (value->empty()) r.error = "option '--output' needs a file name";
      cl.outputPath = *value;
    } else if (name == "--slides") {
      if (*value == "random" || *value == "worst") cl.worstSlides = *value == "worst";
      else r.error = "invalid slide choice '" + *value + "': expected random or worst";
    } else if (name == "--seed") {
      if (auto seed = parseSeed(*value)) cl.seed = *seed;
      else r.error = "invalid seed '" + *value + "': expected an unsigned 64-bit integer";
    } else {
      if (*value == "auto" || *value == "osmesa" || *value == "egl") cl.renderBackend = *value;
      else r.error = "invalid render backend '" + *value + "': expected auto, osmesa or egl";
    }
  }

  // -h, -e STATEMENTS, -eSTATEMENTS, -i FILE, -iFILE
  void shortOption(const std::string& arg, CommandLineResult& r) {
    const std::string name = arg.substr(0, 2);
    CommandLine& cl = r.commandLine;
    if (name == "-h" && arg.size() == 2) {
      cl.help = true;
      return;
    }
    if (name != "-e" && name != "-i" && name != "-o") {
      r.error = "unknown option '" + arg + "'";
      return;
    }
    std::optional<std::string> value = arg.size() > 2 ? arg.substr(2) : next();
    if (!value) {
      r.error = "option '" + name + "' needs an argument";
      return;
    }
    if (name == "-o") {
      if (value->empty()) r.error = "option '-o' needs a file name";
      cl.outputPath = *value;
    } else if (name == "-e") {
      cl.scripts.push_back({ScriptItem::Kind::Statements, *value});
    } else if (value->empty()) {
      r.error = "option '-i' needs a file name";
    } else {
      cl.stayInteractive = true;
      cl.scripts.push_back({ScriptItem::Kind::File, *value});
    }
  }

  std::optional<std::string> next() {
    if (pos_ >= args_.size()) return std::nullopt;
    return args_[pos_++];
  }

  // Decimal digits only: no sign, no base prefix, no spaces, no overflow.
  static std::optional<uint64_t> parseSeed(std::string_view text) {
    uint64_t v = 0;
    const char* end = text.data() + text.size();
    if (text.empty() || text[0] < '0' || text[0] > '9') return std::nullopt;
    auto [ptr, ec] = std::from_chars(text.data(), end, v);
    if (ec != std::errc() || ptr != end) return std::nullopt;
    return v;
  }

  const std::vector<std::string>& args_;
  size_t pos_ = 0;
  bool sawStdin_ = false;
};

}  // namespace

CommandLineResult parseCommandLine(const std::vector<std::string>& args) {
  return Scanner(args).scan();
}

std::string usageText() {
  return R"(usage: btsynth [OPTIONS] [FILE.bts | -e STATEMENTS | -i FILE.bts | -]...

Synthesizes behavior trees for F-LTL missions and runs them in a grid world.
With no script, starts the interactive prompt when stdin is a terminal, and
otherwise runs the script read from stdin. Scripts run in order, in one
session; the first that fails stops the run (exit status 1).

Scripts:
  FILE.bts                 run a script file
  -e STATEMENTS            run statements given here (repeatable)
  -i FILE.bts              run a script file, then stay at the prompt
  -                        run the script read from standard input
  --                       the arguments after this are files

Options:
  --trace FILE.jsonl       write the event trace to FILE.jsonl
  --seed N                 seed of the environment's choices (default 1)
  --slides random|worst    slides drawn from the seed (default), or each the
                           one the robot's strategy likes least
  --timing                 print how long synthesis, winning sets and
                           execution took
  --render auto|osmesa|egl off-screen renderer for snapshots (default auto)
  --trace-nodes            record the trees and their node states in the
                           trace (for the replay page)
  --replay TRACE.jsonl -o FILE.html
                           write the replay page of a saved trace (one
                           self-contained HTML file) and run nothing
  -h, --help               print this help and exit
  --version                print the version and exit

Exit status: 0 on success or quit, 1 when a script fails or a file cannot be
read, 2 on a usage error.

Environment: NO_COLOR (non-empty: no colour in diagnostics); XDG_STATE_HOME
or HOME locate the prompt's history ($XDG_STATE_HOME/btsynth/history).
At the prompt, `help` lists the statements and `help cli` the prompt keys.
)";
}

// The version comes from project() in the top-level CMakeLists.txt.
std::string versionText() { return "btsynth " BTSYNTH_VERSION "\n"; }

std::string usageErrorText(const std::string& error) {
  return "btsynth: error: " + error + "\nRun 'btsynth --help' for usage.\n";
}

}  // namespace btsynth::cli
