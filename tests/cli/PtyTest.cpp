// SPDX-License-Identifier: GPL-3.0-or-later
// The prompt at a real pseudo-terminal: readline's echo, the continuation
// prompt, history recall across sessions, Tab, Ctrl-C on a line and during a
// computation, Ctrl-D. cli_fake_prompt (the real driver and readline over a
// FakeRunner) is always tested; the real `btsynth` too when it is built.
// Every wait has a timeout, so a broken binary fails instead of hanging.
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "tests/support/Child.h"

namespace {

namespace fs = std::filesystem;


using btsynth::support::PtyChild;
using btsynth::support::slurp;

// Keys. Tests wait for the prompt before ^D: typed ahead while a statement
// runs, the terminal is in canonical mode and takes ^D for itself.
const std::string kUp = "\x1b[A";
const std::string kCtrlC = "\x03";
const std::string kCtrlD = "\x04";

// A temporary HOME with its own state directory, and the environment that
// points the binary at it (and away from the user's inputrc and colours).
class PromptTest : public ::testing::Test {
 protected:
  void SetUp() override {
    char tmpl[] = "/tmp/btsynth-pty-XXXXXX";
    ASSERT_NE(mkdtemp(tmpl), nullptr);
    home_ = tmpl;
    state_ = home_ / "state";
  }
  void TearDown() override { fs::remove_all(home_); }

  std::vector<std::string> env(bool withXdg = true) const {
    std::vector<std::string> e = {"PATH=/usr/bin:/bin", "TERM=xterm", "INPUTRC=/dev/null",
                                  "NO_COLOR=1", "HOME=" + home_.string()};
    if (withXdg) e.push_back("XDG_STATE_HOME=" + state_.string());
    return e;
  }

  fs::path home_, state_;
};

#define EXPECT_SEES(p, text) \
  EXPECT_TRUE((p).expect(text)) << "waiting for [" << (text) << "]; got:\n" << (p).output()

class FakePrompt : public PromptTest {
 protected:
  std::string binary() const { return BTSYNTH_FAKE_PROMPT; }
};

TEST_F(FakePrompt, RunsAStatementAndCtrlDExitsZero) {
  PtyChild p(binary(), {}, env());
  ASSERT_TRUE(p.started());
  EXPECT_SEES(p, "btsynth> ");
  ASSERT_TRUE(p.send("hello\r"));
  EXPECT_SEES(p, "ran: hello");
  EXPECT_SEES(p, "btsynth> ");
  ASSERT_TRUE(p.send(kCtrlD));
  EXPECT_EQ(p.wait(), 0) << p.output();
}

TEST_F(FakePrompt, QuitExitsZero) {
  PtyChild p(binary(), {}, env());
  EXPECT_SEES(p, "btsynth> ");
  ASSERT_TRUE(p.send("bad\r"));
  EXPECT_SEES(p, "<stdin>:1:1: error: unknown statement");
  EXPECT_SEES(p, "btsynth> ");
  ASSERT_TRUE(p.send("quit\r"));
  EXPECT_EQ(p.wait(), 0) << p.output();
}

TEST_F(FakePrompt, ContinuationPromptWhileUnfinished) {
  PtyChild p(binary(), {}, env());
  EXPECT_SEES(p, "btsynth> ");
  ASSERT_TRUE(p.send("mission m: G !a &\r"));
  EXPECT_SEES(p, "...> ");
  ASSERT_TRUE(p.send("F b\r"));
  EXPECT_SEES(p, "ran: mission m: G !a &\r\nF b");
  EXPECT_SEES(p, "btsynth> ");
  ASSERT_TRUE(p.send(kCtrlD));
  EXPECT_EQ(p.wait(), 0);
}

TEST_F(FakePrompt, CtrlDInAContinuationDiscardsTheEntry) {
  PtyChild p(binary(), {}, env());
  EXPECT_SEES(p, "btsynth> ");
  ASSERT_TRUE(p.send("mission m: G (a\r"));
  EXPECT_SEES(p, "...> ");
  ASSERT_TRUE(p.send(kCtrlD));
  EXPECT_SEES(p, "btsynth> ");
  ASSERT_TRUE(p.send("after\r"));
  EXPECT_SEES(p, "ran: after");
  EXPECT_EQ(p.output().find("ran: mission"), std::string::npos);
  EXPECT_SEES(p, "btsynth> ");
  ASSERT_TRUE(p.send(kCtrlD));
  EXPECT_EQ(p.wait(), 0);
}

TEST_F(FakePrompt, UpArrowRecallsHistoryWithinAndAcrossSessions) {
  {
    PtyChild p(binary(), {}, env());
    EXPECT_SEES(p, "btsynth> ");
    ASSERT_TRUE(p.send("first\r"));
    EXPECT_SEES(p, "ran: first");
    EXPECT_SEES(p, "btsynth> ");
    ASSERT_TRUE(p.send("second\r"));
    EXPECT_SEES(p, "ran: second");
    EXPECT_SEES(p, "btsynth> ");
    ASSERT_TRUE(p.send(kUp));
    EXPECT_SEES(p, "second");
    ASSERT_TRUE(p.send("\r"));
    EXPECT_SEES(p, "ran: second");
    EXPECT_SEES(p, "btsynth> ");
    ASSERT_TRUE(p.send(kCtrlD));
    EXPECT_EQ(p.wait(), 0);
  }
  // The repeat of "second" is kept once.
  EXPECT_EQ(slurp(state_ / "btsynth/history"), "first\nsecond\n");
  PtyChild p(binary(), {}, env());
  EXPECT_SEES(p, "btsynth> ");
  ASSERT_TRUE(p.send(kUp + kUp));
  EXPECT_SEES(p, "first");
  ASSERT_TRUE(p.send("\r"));
  EXPECT_SEES(p, "ran: first");
  EXPECT_SEES(p, "btsynth> ");
  ASSERT_TRUE(p.send(kCtrlD));
  EXPECT_EQ(p.wait(), 0);
}

TEST_F(FakePrompt, HistoryDefaultsToHomeLocalState) {
  PtyChild p(binary(), {}, env(/*withXdg=*/false));
  EXPECT_SEES(p, "btsynth> ");
  ASSERT_TRUE(p.send("kept\r"));
  EXPECT_SEES(p, "ran: kept");
  EXPECT_SEES(p, "btsynth> ");
  ASSERT_TRUE(p.send(kCtrlD));
  EXPECT_EQ(p.wait(), 0);
  EXPECT_EQ(slurp(home_ / ".local/state/btsynth/history"), "kept\n");
}

TEST_F(FakePrompt, AHistoryThatCannotBeWrittenIsNoError) {
  std::ofstream(state_.string()) << "a file, not a directory";
  PtyChild p(binary(), {}, env());
  EXPECT_SEES(p, "btsynth> ");
  ASSERT_TRUE(p.send("still works\r"));
  EXPECT_SEES(p, "ran: still works");
  EXPECT_SEES(p, "btsynth> ");
  ASSERT_TRUE(p.send(kCtrlD));
  EXPECT_EQ(p.wait(), 0);
  EXPECT_EQ(p.output().find("error"), std::string::npos) << p.output();
}

TEST_F(FakePrompt, CtrlCOnAHalfTypedLineGivesAFreshPrompt) {
  PtyChild p(binary(), {}, env());
  EXPECT_SEES(p, "btsynth> ");
  ASSERT_TRUE(p.send("wor"));
  EXPECT_SEES(p, "wor");
  ASSERT_TRUE(p.send(kCtrlC));
  EXPECT_SEES(p, "^C");
  EXPECT_SEES(p, "btsynth> ");
  ASSERT_TRUE(p.send("ok\r"));
  EXPECT_SEES(p, "ran: ok");
  EXPECT_EQ(p.output().find("ran: wor"), std::string::npos);
  // In a continuation it drops the whole entry: the next prompt is the main one.
  EXPECT_SEES(p, "btsynth> ");
  ASSERT_TRUE(p.send("mission m: G (a\r"));
  EXPECT_SEES(p, "...> ");
  ASSERT_TRUE(p.send(kCtrlC));
  EXPECT_SEES(p, "^C");
  EXPECT_SEES(p, "btsynth> ");
  ASSERT_TRUE(p.send("x\r"));
  EXPECT_SEES(p, "ran: x");
  EXPECT_SEES(p, "btsynth> ");
  ASSERT_TRUE(p.send(kCtrlD));
  EXPECT_EQ(p.wait(), 0);
}

TEST_F(FakePrompt, CtrlCDuringAComputationCancelsIt) {
  PtyChild p(binary(), {}, env());
  EXPECT_SEES(p, "btsynth> ");
  ASSERT_TRUE(p.send("spin\r"));
  EXPECT_SEES(p, "spinning");
  ASSERT_TRUE(p.send(kCtrlC));
  EXPECT_SEES(p, "cancelled");
  EXPECT_SEES(p, "btsynth> ");
  ASSERT_TRUE(p.send("next\r"));
  EXPECT_SEES(p, "ran: next");
  EXPECT_SEES(p, "btsynth> ");
  ASSERT_TRUE(p.send(kCtrlD));
  EXPECT_EQ(p.wait(), 0);
}

TEST_F(FakePrompt, TabCompletesFromTheRunner) {
  PtyChild p(binary(), {}, env());
  EXPECT_SEES(p, "btsynth> ");
  ASSERT_TRUE(p.send("wo\t"));
  EXPECT_SEES(p, "world");
  ASSERT_TRUE(p.send("\r"));
  EXPECT_SEES(p, "ran: world");
  EXPECT_SEES(p, "btsynth> ");
  ASSERT_TRUE(p.send(kCtrlD));
  EXPECT_EQ(p.wait(), 0);
}

TEST_F(FakePrompt, WithStdoutRedirectedThePromptGoesToStderr) {
  const fs::path log = home_ / "out.log";
  PtyChild p("/bin/sh", {"-c", "exec " + binary() + " > " + log.string()}, env());
  EXPECT_SEES(p, "btsynth> ");
  ASSERT_TRUE(p.send("hello\r"));
  EXPECT_SEES(p, "btsynth> ");
  ASSERT_TRUE(p.send(kCtrlD));
  EXPECT_EQ(p.wait(), 0);
  EXPECT_EQ(p.output().find("ran: hello"), std::string::npos) << p.output();
  EXPECT_EQ(slurp(log), "ran: hello\n");
  EXPECT_NE(p.output().find("btsynth 0.1.0 - 'help' lists"), std::string::npos);
}

TEST_F(FakePrompt, DashIRunsTheFileThenPrompts) {
  const fs::path script = home_ / "w.bts";
  std::ofstream(script) << "from file";
  PtyChild p(binary(), {"-i", script.string()}, env());
  EXPECT_SEES(p, "ran: from file");
  EXPECT_SEES(p, "btsynth> ");
  ASSERT_TRUE(p.send(kCtrlD));
  EXPECT_EQ(p.wait(), 0);
}

TEST_F(FakePrompt, AFileAtATerminalDoesNotPrompt) {
  const fs::path script = home_ / "w.bts";
  std::ofstream(script) << "bad";
  PtyChild p(binary(), {script.string()}, env());
  EXPECT_EQ(p.wait(), 1);
  EXPECT_EQ(p.output().find("btsynth> "), std::string::npos) << p.output();
}

#ifdef BTSYNTH_BINARY
class RealPrompt : public PromptTest {
 protected:
  std::string binary() const { return BTSYNTH_BINARY; }
};

TEST_F(RealPrompt, PromptErrorsHistoryContinuationCtrlCAndCtrlD) {
  PtyChild p(binary(), {}, env());
  ASSERT_TRUE(p.started());
  EXPECT_SEES(p, "btsynth> ");
  // An error is reported the LANGUAGE.md way and the prompt goes on.
  ASSERT_TRUE(p.send("frobnicate\r"));
  EXPECT_SEES(p, "<stdin>:1:1: error:");
  EXPECT_SEES(p, "btsynth> ");
  ASSERT_TRUE(p.send("world 3 by 3\r"));
  EXPECT_SEES(p, "btsynth> ");
  ASSERT_TRUE(p.send(kUp + kUp));
  EXPECT_SEES(p, "frobnicate");
  ASSERT_TRUE(p.send("\r"));
  EXPECT_SEES(p, "<stdin>:1:1: error:");
  EXPECT_SEES(p, "btsynth> ");
  // A line ending after a binary operator is unfinished.
  ASSERT_TRUE(p.send("mission m: G !a &\r"));
  EXPECT_SEES(p, "...> ");
  ASSERT_TRUE(p.send(kCtrlC));
  EXPECT_SEES(p, "^C");
  EXPECT_SEES(p, "btsynth> ");
  ASSERT_TRUE(p.send("wor"));
  EXPECT_SEES(p, "wor");
  ASSERT_TRUE(p.send(kCtrlC));
  EXPECT_SEES(p, "^C");
  EXPECT_SEES(p, "btsynth> ");
  // Tab completes a keyword from the session.
  ASSERT_TRUE(p.send("slipp\t"));
  EXPECT_SEES(p, "slippery");
  ASSERT_TRUE(p.send(kCtrlC));
  EXPECT_SEES(p, "btsynth> ");
  ASSERT_TRUE(p.send(kCtrlD));
  EXPECT_EQ(p.wait(), 0) << p.output();
  EXPECT_EQ(slurp(state_ / "btsynth/history"), "frobnicate\nworld 3 by 3\nfrobnicate\n");
}

// A patrol that never ends by itself, in the test's home folder.
fs::path writePatrolIn(const fs::path& home) {
  const fs::path script = home / "patrol.bts";
  std::ofstream(script) << "world 10 by 10\n"
                           "region p1 = (2,9)\n"
                           "region p2 = (9,2)\n"
                           "robot R at (1,1)\n"
                           "action MoveTo(p)     pre -          eff at(R, p)\n"
                           "action TakeImage(p)  pre at(R, p)   emits image(p)   takes 1\n"
                           "mission patrol: GF image(p1) & GF image(p2)\n";
  return script;
}

TEST_F(RealPrompt, CtrlCStopsALongRunAndTheSessionGoesOn) {
  const fs::path script = writePatrolIn(home_);
  PtyChild p(binary(), {"-i", script.string()}, env());
  EXPECT_SEES(p, "btsynth> ");
  // Ten million simulated seconds: many minutes of work unless cancelled.
  ASSERT_TRUE(p.send("run 100000000 ticks\r"));
  EXPECT_SEES(p, "TakeImage(p2)");
  ASSERT_TRUE(p.send(kCtrlC));
  EXPECT_SEES(p, "btsynth> ");
  ASSERT_TRUE(p.send("step\r"));
  EXPECT_SEES(p, "btsynth> ");
  ASSERT_TRUE(p.send(kCtrlD));
  EXPECT_EQ(p.wait(), 0);
}

// During a patrol that never ends by itself: Ctrl-C stops the run, an
// obstacle put down and taken back re-plans it, and `cancel` stops it at
// the next cell centre; the session goes on.
TEST_F(RealPrompt, RemoveAndCancelDuringARun) {
  const fs::path script = writePatrolIn(home_);
  PtyChild p(binary(), {"-i", script.string()}, env());
  EXPECT_SEES(p, "btsynth> ");
  ASSERT_TRUE(p.send("run 100000000 ticks\r"));
  EXPECT_SEES(p, "TakeImage(p2)");
  ASSERT_TRUE(p.send(kCtrlC));
  EXPECT_SEES(p, "btsynth> ");
  ASSERT_TRUE(p.send("obstacle crate = (5,5)\r"));
  EXPECT_SEES(p, "patrol re-planned");
  EXPECT_SEES(p, "btsynth> ");
  ASSERT_TRUE(p.send("remove obstacle crate\r"));
  EXPECT_SEES(p, "after removing obstacle crate");
  EXPECT_SEES(p, "btsynth> ");
  // At a cell centre it stops at once, else on arrival during the run.
  ASSERT_TRUE(p.send("cancel patrol\r"));
  EXPECT_SEES(p, "btsynth> ");
  ASSERT_TRUE(p.send("run 2 s\r"));
  EXPECT_SEES(p, "ran 20 ticks");
  EXPECT_SEES(p, "btsynth> ");
  ASSERT_TRUE(p.send("show missions\r"));
  EXPECT_SEES(p, "patrol  cancelled");
  EXPECT_SEES(p, "btsynth> ");
  ASSERT_TRUE(p.send(kCtrlD));
  EXPECT_EQ(p.wait(), 0);
}
#endif

}  // namespace
