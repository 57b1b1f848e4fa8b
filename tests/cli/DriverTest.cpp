// SPDX-License-Identifier: GPL-3.0-or-later
// The program's policy (Driver.h) with a fake runner: scripts in order, the
// first error stops with 1, quit with 0, unreadable files, stdin, -e, -i,
// the prompt, usage errors (2), --help, --version, startup errors.
#include "interpreter/cli/Driver.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <unistd.h>

#include "interpreter/cli/Repl.h"
#include "interpreter/cli/ScriptedLineReader.h"
#include "tests/cli/FakeRunner.h"

namespace btsynth::cli {
namespace {

namespace fs = std::filesystem;
using test::FakeRunner;
using FakeRun = FakeRunner::Run;
using Strings = std::vector<std::string>;

// Lets the prompt own a reader that the test keeps, to look at afterwards.
class BorrowedReader final : public LineReader {
 public:
  explicit BorrowedReader(LineReader& r) : r_(r) {}
  std::optional<std::string> readLine(const std::string& prompt) override {
    return r_.readLine(prompt);
  }
  bool interrupted() const override { return r_.interrupted(); }
  void addHistory(const std::string& entry) override { r_.addHistory(entry); }
  void setCompleter(Completer c) override { r_.setCompleter(std::move(c)); }

 private:
  LineReader& r_;
};

class Driver : public ::testing::Test {
 protected:
  void SetUp() override {
    char tmpl[] = "/tmp/btsynth-driver-XXXXXX";
    ASSERT_NE(mkdtemp(tmpl), nullptr);
    dir_ = tmpl;
    previous_ = fs::current_path();
    fs::current_path(dir_);
  }
  void TearDown() override {
    fs::current_path(previous_);
    fs::remove_all(dir_);
    if (stdinFds_[0] >= 0) close(stdinFds_[0]);
  }

  void write(const std::string& name, const std::string& text) {
    std::ofstream(name, std::ios::binary) << text;
  }

  // Standard input becomes a pipe holding `text`.
  int pipeStdin(const std::string& text) {
    EXPECT_EQ(pipe(stdinFds_), 0);
    EXPECT_EQ(::write(stdinFds_[1], text.data(), text.size()), static_cast<ssize_t>(text.size()));
    close(stdinFds_[1]);
    return stdinFds_[0];
  }

  // Runs the command line against one FakeRunner; lines feed the prompt.
  int run(const Strings& args, bool terminal = false, Strings promptLines = {}) {
    DriverRequest req;
    req.stdinIsTerminal = terminal;
    req.stdinFd = stdinFds_[0] >= 0 ? stdinFds_[0] : pipeStdin("");
    req.maxScriptBytes = maxBytes_;
    req.promptOut = promptOut_;
    reader_ = std::make_unique<ScriptedLineReader>(promptLines);
    req.makeLineReader = [this]() -> std::unique_ptr<LineReader> {
      ++readersMade_;
      return std::make_unique<BorrowedReader>(*reader_);
    };
    auto start = [this](const CommandLine& cl, bool interactive) {
      ++runnersMade_;
      seenCommandLine_ = cl;
      seenInteractive_ = interactive;
      if (!startError_.empty()) return RunnerStart{nullptr, startError_};
      return RunnerStart{std::make_unique<test::BorrowedRunner>(runner_), ""};
    };
    status_ = btsynthMain(args, std::move(req), start, out_, err_);
    return status_;
  }

  const std::vector<FakeRun>& runs() const { return runner_.runs(); }

  fs::path dir_, previous_;
  int stdinFds_[2] = {-1, -1};
  size_t maxBytes_ = kMaxScriptBytes;
  std::ostream* promptOut_ = nullptr;
  std::string startError_;
  std::ostringstream out_, err_;
  FakeRunner runner_{out_, err_};
  std::unique_ptr<ScriptedLineReader> reader_;
  int readersMade_ = 0, runnersMade_ = 0, status_ = -1;
  CommandLine seenCommandLine_;
  bool seenInteractive_ = false;
};

TEST_F(Driver, FilesRunInOrderInOneSession) {
  write("a.bts", "world 3 by 3\n");
  write("b.bts", "show world\n");
  EXPECT_EQ(run({"a.bts", "b.bts"}), 0);
  EXPECT_EQ(runs(), (std::vector<FakeRun>{{"a.bts", "world 3 by 3\n"}, {"b.bts", "show world\n"}}));
  EXPECT_EQ(runnersMade_, 1);
  EXPECT_EQ(readersMade_, 0);
  EXPECT_EQ(err_.str(), "");
}

TEST_F(Driver, TheFirstFailingFileStopsWithOne) {
  write("a.bts", "ok");
  write("b.bts", "bad");
  write("c.bts", "never");
  EXPECT_EQ(run({"a.bts", "b.bts", "c.bts"}), 1);
  EXPECT_EQ(runs(), (std::vector<FakeRun>{{"a.bts", "ok"}, {"b.bts", "bad"}}));
  EXPECT_EQ(err_.str(), "b.bts:1:1: error: unknown statement\n");
}

TEST_F(Driver, QuitStopsWithZero) {
  write("a.bts", "quit");
  write("b.bts", "never");
  EXPECT_EQ(run({"a.bts", "b.bts"}), 0);
  EXPECT_EQ(runs(), (std::vector<FakeRun>{{"a.bts", "quit"}}));
}

TEST_F(Driver, AnUnreadableFileStopsWithOne) {
  write("a.bts", "ok");
  write("c.bts", "never");
  EXPECT_EQ(run({"a.bts", "missing.bts", "c.bts"}), 1);
  EXPECT_EQ(err_.str(), "btsynth: error: cannot read 'missing.bts': No such file or directory\n");
  EXPECT_EQ(runs(), (std::vector<FakeRun>{{"a.bts", "ok"}}));
}

TEST_F(Driver, ADirectoryIsNotAScript) {
  fs::create_directory("sub");
  EXPECT_EQ(run({"sub"}), 1);
  EXPECT_EQ(err_.str(), "btsynth: error: cannot read 'sub': Is a directory\n");
}

TEST_F(Driver, AScriptOverTheSizeCapIsRefused) {
  maxBytes_ = size_t{1} << 20;
  write("big.bts", std::string((size_t{1} << 20) + 1, '#'));
  write("fits.bts", std::string(size_t{1} << 20, '#'));
  EXPECT_EQ(run({"fits.bts", "big.bts"}), 1);
  EXPECT_EQ(err_.str(), "btsynth: error: 'big.bts' is larger than the 1 MiB limit for a script\n");
  ASSERT_EQ(runs().size(), 1u);
  EXPECT_EQ(runs()[0].name, "fits.bts");
}

TEST_F(Driver, StatementsAndStdinMixWithFilesInOrder) {
  write("a.bts", "from a");
  pipeStdin("from stdin\n");
  EXPECT_EQ(run({"-e", "first", "a.bts", "-", "-e", "last"}), 0);
  EXPECT_EQ(runs(), (std::vector<FakeRun>{{"<command line>", "first"},
                                      {"a.bts", "from a"},
                                      {"<stdin>", "from stdin\n"},
                                      {"<command line>", "last"}}));
}

TEST_F(Driver, AFailingStatementOptionStopsWithOne) {
  EXPECT_EQ(run({"-e", "bad", "-e", "never"}), 1);
  EXPECT_EQ(err_.str(), "<command line>:1:1: error: unknown statement\n");
  EXPECT_EQ(runs().size(), 1u);
}

TEST_F(Driver, NoScriptAndAPipeRunsStdinWithoutAPrompt) {
  pipeStdin("world 3 by 3\nshow world\n");
  EXPECT_EQ(run({}), 0);
  EXPECT_EQ(runs(), (std::vector<FakeRun>{{"<stdin>", "world 3 by 3\nshow world\n"}}));
  EXPECT_EQ(readersMade_, 0);
  EXPECT_FALSE(seenInteractive_);
  EXPECT_EQ(out_.str(), "ran: world 3 by 3\nshow world\n\n");
}

TEST_F(Driver, AFailingPipedScriptExitsOne) {
  pipeStdin("bad\n");
  EXPECT_EQ(run({"--seed", "5"}), 1);
  EXPECT_EQ(err_.str(), "<stdin>:1:1: error: unknown statement\n");
}

TEST_F(Driver, APipedScriptOverTheCapIsRefused) {
  maxBytes_ = 100;
  pipeStdin(std::string(101, '#'));
  EXPECT_EQ(run({}), 1);
  EXPECT_EQ(err_.str(), "btsynth: error: '<stdin>' is larger than the 100-byte limit for a script\n");
  EXPECT_TRUE(runs().empty());
}

TEST_F(Driver, NoScriptAtATerminalStartsThePrompt) {
  EXPECT_EQ(run({}, /*terminal=*/true, {"world 3 by 3", "quit"}), 0);
  EXPECT_EQ(readersMade_, 1);
  EXPECT_TRUE(seenInteractive_);
  EXPECT_EQ(runs(), (std::vector<FakeRun>{{"<stdin>", "world 3 by 3"}, {"<stdin>", "quit"}}));
  EXPECT_EQ(out_.str(),
            "btsynth 0.1.0 - 'help' lists the statements, 'quit' or Ctrl-D leaves.\n"
            "ran: world 3 by 3\n");
  EXPECT_EQ(reader_->prompts(), (Strings{kPrompt, kPrompt}));
}

TEST_F(Driver, TheGreetingGoesWhereThePromptIs) {
  std::ostringstream terminal;
  promptOut_ = &terminal;
  EXPECT_EQ(run({}, /*terminal=*/true, {"world 3 by 3"}), 0);
  EXPECT_EQ(terminal.str(),
            "btsynth 0.1.0 - 'help' lists the statements, 'quit' or Ctrl-D leaves.\n");
  EXPECT_EQ(out_.str(), "ran: world 3 by 3\n");
}

TEST_F(Driver, FilesAtATerminalDoNotPrompt) {
  write("a.bts", "ok");
  EXPECT_EQ(run({"a.bts"}, /*terminal=*/true), 0);
  EXPECT_EQ(readersMade_, 0);
  EXPECT_FALSE(seenInteractive_);
}

TEST_F(Driver, InteractiveRunsTheFileThenPrompts) {
  write("w.bts", "world 3 by 3");
  EXPECT_EQ(run({"-i", "w.bts"}, /*terminal=*/true, {"show"}), 0);
  EXPECT_TRUE(seenInteractive_);
  EXPECT_EQ(runs(), (std::vector<FakeRun>{{"w.bts", "world 3 by 3"}, {"<stdin>", "show"}}));
}

TEST_F(Driver, InteractiveStillPromptsAfterAnError) {
  write("w.bts", "bad");
  write("x.bts", "never");
  EXPECT_EQ(run({"-i", "w.bts", "x.bts"}, /*terminal=*/true, {"show"}), 0);
  EXPECT_EQ(runs(), (std::vector<FakeRun>{{"w.bts", "bad"}, {"<stdin>", "show"}}));
  EXPECT_EQ(err_.str(), "w.bts:1:1: error: unknown statement\n");
}

TEST_F(Driver, InteractiveQuitInTheFileEndsAtOnce) {
  write("w.bts", "quit");
  EXPECT_EQ(run({"-i", "w.bts"}, /*terminal=*/true, {"show"}), 0);
  EXPECT_EQ(readersMade_, 0);
}

TEST_F(Driver, InteractiveWithoutATerminalReadsStdinAsAScript) {
  write("w.bts", "world 3 by 3");
  pipeStdin("show");
  EXPECT_EQ(run({"-i", "w.bts"}), 0);
  EXPECT_EQ(readersMade_, 0);
  EXPECT_FALSE(seenInteractive_);
  EXPECT_EQ(runs(), (std::vector<FakeRun>{{"w.bts", "world 3 by 3"}, {"<stdin>", "show"}}));
}

TEST_F(Driver, UsageErrorsExitTwoBeforeAnythingStarts) {
  EXPECT_EQ(run({"--seed", "x", "a.bts"}), 2);
  EXPECT_EQ(err_.str(),
            "btsynth: error: invalid seed 'x': expected an unsigned 64-bit integer\n"
            "Run 'btsynth --help' for usage.\n");
  EXPECT_EQ(out_.str(), "");
  EXPECT_EQ(runnersMade_, 0);
}

TEST_F(Driver, EachUsageErrorExitsTwoWithItsMessage) {
  const std::vector<std::pair<Strings, std::string>> cases = {
      {{"--nope"}, "unknown option '--nope'"},
      {{"-z"}, "unknown option '-z'"},
      {{"--trace"}, "option '--trace' needs an argument"},
      {{"--render", "gl"}, "invalid render backend 'gl': expected auto, osmesa or egl"},
      {{"-e"}, "option '-e' needs an argument"},
      {{"-", "-"}, "standard input ('-') can be read only once"},
  };
  for (const auto& [args, message] : cases) {
    out_.str("");
    err_.str("");
    EXPECT_EQ(run(args), 2) << message;
    EXPECT_EQ(err_.str(), "btsynth: error: " + message + "\nRun 'btsynth --help' for usage.\n");
  }
  EXPECT_EQ(runnersMade_, 0);
}

TEST_F(Driver, HelpAndVersionPrintOnStdoutAndExitZero) {
  EXPECT_EQ(run({"--help"}), 0);
  EXPECT_EQ(out_.str(), usageText());
  out_.str("");
  EXPECT_EQ(run({"--version"}), 0);
  EXPECT_EQ(out_.str(), "btsynth 0.1.0\n");
  EXPECT_EQ(err_.str(), "");
  EXPECT_EQ(runnersMade_, 0);
}

TEST_F(Driver, TheRunnerGetsTheOptions) {
  write("a.bts", "ok");
  EXPECT_EQ(run({"--seed", "99", "--timing", "--trace", "t.jsonl", "--render", "egl", "a.bts"}), 0);
  EXPECT_EQ(seenCommandLine_.seed, 99u);
  EXPECT_TRUE(seenCommandLine_.timing);
  EXPECT_EQ(seenCommandLine_.tracePath, "t.jsonl");
  EXPECT_EQ(seenCommandLine_.renderBackend, "egl");
}

TEST_F(Driver, AStartupErrorExitsOne) {
  startError_ = "cannot open trace file '/nonexistent/t.jsonl': No such file or directory";
  EXPECT_EQ(run({"--trace", "/nonexistent/t.jsonl", "-e", "show"}), 1);
  EXPECT_EQ(err_.str(), "btsynth: error: cannot open trace file '/nonexistent/t.jsonl': "
                        "No such file or directory\n");
}

TEST(WillPrompt, OnlyAtATerminalWithoutScriptsOrWithDashI) {
  CommandLine none;
  CommandLine file;
  file.scripts.push_back({ScriptItem::Kind::File, "a.bts"});
  CommandLine interactive = file;
  interactive.stayInteractive = true;
  EXPECT_TRUE(willPrompt(none, true));
  EXPECT_FALSE(willPrompt(none, false));
  EXPECT_FALSE(willPrompt(file, true));
  EXPECT_TRUE(willPrompt(interactive, true));
  EXPECT_FALSE(willPrompt(interactive, false));
}

}  // namespace
}  // namespace btsynth::cli
