// SPDX-License-Identifier: GPL-3.0-or-later
// The prompt loop through ScriptedLineReader and FakeRunner: which prompt is
// shown when, what is run, what enters the history, how it ends.
#include "interpreter/cli/Repl.h"

#include <sstream>

#include <gtest/gtest.h>

#include "interpreter/cli/Interrupt.h"
#include "interpreter/cli/ScriptedLineReader.h"
#include "tests/cli/FakeRunner.h"

namespace btsynth::cli {
namespace {

using test::FakeRunner;
using Strings = std::vector<std::string>;

const std::string P = kPrompt;
const std::string C = kContinuationPrompt;
const std::string CtrlC(ScriptedLineReader::kCtrlC);
const std::string CtrlD(ScriptedLineReader::kCtrlD);

struct ReplRun {
  std::ostringstream out, err;
  FakeRunner runner{out, err};
  ScriptedLineReader reader;
  int status = -1;

  explicit ReplRun(Strings lines) : reader(std::move(lines)) {
    status = Repl(reader, runner, out).run();
  }
  Strings texts() const {
    Strings t;
    for (const auto& r : runner.runs()) t.push_back(r.text);
    return t;
  }
};

TEST(Repl, PromptsAreExact) {
  EXPECT_EQ(std::string(kPrompt), "btsynth> ");
  EXPECT_EQ(std::string(kContinuationPrompt), "...> ");
}

TEST(Repl, ContinuationPromptExactlyWhileIncomplete) {
  ReplRun r({"world 3 by 3", "mission m: G !a &", "F b", "region A = (1,1),", "(2,2)", "show"});
  EXPECT_EQ(r.reader.prompts(), (Strings{P, P, C, P, C, P, P}));
  EXPECT_EQ(r.texts(),
            (Strings{"world 3 by 3", "mission m: G !a &\nF b", "region A = (1,1),\n(2,2)", "show"}));
  EXPECT_EQ(r.status, 0);
}

TEST(Repl, EveryEntryIsNamedStdin) {
  ReplRun r({"a", "b"});
  ASSERT_EQ(r.runner.runs().size(), 2u);
  for (const auto& run : r.runner.runs()) EXPECT_EQ(run.name, "<stdin>");
}

TEST(Repl, ErrorsDoNotEndThePrompt) {
  ReplRun r({"bad one", "world 3 by 3", "bad two", "show"});
  EXPECT_EQ(r.texts(), (Strings{"bad one", "world 3 by 3", "bad two", "show"}));
  EXPECT_EQ(r.err.str(), "<stdin>:1:1: error: unknown statement\n"
                         "<stdin>:1:1: error: unknown statement\n");
  EXPECT_EQ(r.status, 0);
}

TEST(Repl, QuitEndsWithZeroAndReadsNoFurther) {
  ReplRun r({"world 3 by 3", "quit", "never read"});
  EXPECT_EQ(r.texts(), (Strings{"world 3 by 3", "quit"}));
  EXPECT_EQ(r.reader.prompts(), (Strings{P, P}));
  EXPECT_EQ(r.status, 0);
}

TEST(Repl, EndOfInputAtThePromptEndsWithZero) {
  ReplRun r({"show"});
  EXPECT_EQ(r.reader.prompts(), (Strings{P, P}));
  EXPECT_EQ(r.status, 0);
  ReplRun empty({});
  EXPECT_EQ(empty.reader.prompts(), (Strings{P}));
  EXPECT_TRUE(empty.runner.runs().empty());
  EXPECT_EQ(empty.status, 0);
}

TEST(Repl, CtrlDInAContinuationDiscardsTheEntry) {
  ReplRun r({"mission m: G !a &", CtrlD, "show"});
  EXPECT_EQ(r.reader.prompts(), (Strings{P, C, P, P}));
  EXPECT_EQ(r.texts(), (Strings{"show"}));
  EXPECT_EQ(r.reader.history(), (Strings{"show"}));
}

TEST(Repl, EndOfInputInAContinuationDiscardsTheEntryAndEnds) {
  ReplRun r({"show", "mission m: G (a"});
  EXPECT_EQ(r.texts(), (Strings{"show"}));
  EXPECT_EQ(r.reader.prompts(), (Strings{P, P, C, P}));
  EXPECT_EQ(r.status, 0);
}

TEST(Repl, CtrlCDiscardsTheLineAndTheEntry) {
  ReplRun r({"mission m: G (a", CtrlC, CtrlC, "show"});
  EXPECT_EQ(r.reader.prompts(), (Strings{P, C, P, P, P}));
  EXPECT_EQ(r.texts(), (Strings{"show"}));
  EXPECT_EQ(r.status, 0);
}

TEST(Repl, HistoryHoldsCompleteEntriesOnly) {
  ReplRun r({"world 3 by 3", "", "   ", "mission m: G !a &", "F b", "bad", "obstacle (1,", CtrlC,
             "quit"});
  EXPECT_EQ(r.reader.history(),
            (Strings{"world 3 by 3", "mission m: G !a &\nF b", "bad", "quit"}));
}

TEST(Repl, BlankLinesAreNotRun) {
  ReplRun r({"", "  \t", "show"});
  EXPECT_EQ(r.texts(), (Strings{"show"}));
  EXPECT_EQ(r.reader.prompts(), (Strings{P, P, P, P}));
}

TEST(Repl, APastedBlockRunsStatementByStatement) {
  ReplRun r({"world 3 by 3\nmission m: G !a &\nF b\nbad\nshow", "step"});
  EXPECT_EQ(r.texts(), (Strings{"world 3 by 3", "mission m: G !a &\nF b", "bad", "show", "step"}));
  EXPECT_EQ(r.reader.prompts(), (Strings{P, P, P}));
  EXPECT_EQ(r.reader.history(),
            (Strings{"world 3 by 3", "mission m: G !a &\nF b", "bad", "show", "step"}));
}

TEST(Repl, APastedBlockMayEndInsideAnEntry) {
  ReplRun r({"show\nmission m: G !a &", "F b"});
  EXPECT_EQ(r.texts(), (Strings{"show", "mission m: G !a &\nF b"}));
  EXPECT_EQ(r.reader.prompts(), (Strings{P, C, P}));
}

TEST(Repl, QuitInsideAPastedBlockStopsThere) {
  ReplRun r({"show\nquit\nnever run"});
  EXPECT_EQ(r.texts(), (Strings{"show", "quit"}));
}

TEST(Repl, CompletionAsksTheRunner) {
  ReplRun r({});
  EXPECT_EQ(r.reader.complete("ob"), (Strings{"obstacle", "object"}));
  EXPECT_EQ(r.reader.complete("r"), (Strings{"region", "run"}));
  EXPECT_TRUE(r.reader.complete("zz").empty());
}

TEST(Repl, RunnerOutputComesBeforeTheNextPrompt) {
  ReplRun r({"a", "b"});
  EXPECT_EQ(r.out.str(), "ran: a\nran: b\n");
}

TEST(Repl, CtrlCDuringARunCancelsItAndThePromptGoesOn) {
  InterruptGuard guard;
  ReplRun r({"raise", "show"});
  EXPECT_EQ(r.runner.cancelRequests(), 1);
  EXPECT_EQ(r.out.str(), "cancelled\nran: show\n");
  EXPECT_EQ(r.texts(), (Strings{"raise", "show"}));
  // The Ctrl-C was spent on the computation, not left for the next line.
  EXPECT_FALSE(takeInterrupt());
}

TEST(Repl, CtrlCOutsideARunIsNotACancel) {
  InterruptGuard guard;
  std::raise(SIGINT);   // the process survives: the guard holds it
  EXPECT_TRUE(takeInterrupt());
  EXPECT_FALSE(takeInterrupt());
  ReplRun r({"show"});
  EXPECT_EQ(r.runner.cancelRequests(), 0);
}

}  // namespace
}  // namespace btsynth::cli
