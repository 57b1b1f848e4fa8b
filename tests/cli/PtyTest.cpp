// SPDX-License-Identifier: GPL-3.0-or-later
// The prompt at a real pseudo-terminal: readline's echo, the continuation
// prompt, history recall across sessions, Tab, Ctrl-C on a line and during a
// computation, Ctrl-D. cli_fake_prompt (the real driver and readline over a
// FakeRunner) is always tested; the real `btsynth` too when it is built.
// Every wait has a timeout, so a broken binary fails instead of hanging.
#include <poll.h>
#include <pty.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

constexpr int kTimeoutMs = 10000;

// One child process on the slave side of a pseudo-terminal.
class PtyProcess {
 public:
  PtyProcess(const std::string& binary, const std::vector<std::string>& args,
             const std::vector<std::string>& env) {
    // Built before fork: the child may only exec.
    std::vector<std::string> argvStore = {binary};
    argvStore.insert(argvStore.end(), args.begin(), args.end());
    std::vector<char*> argv, envp;
    for (auto& a : argvStore) argv.push_back(a.data());
    argv.push_back(nullptr);
    std::vector<std::string> envStore = env;
    for (auto& e : envStore) envp.push_back(e.data());
    envp.push_back(nullptr);

    winsize ws{};
    ws.ws_row = 24;
    ws.ws_col = 200;   // wide, so readline never wraps a line in the middle of a match
    pid_ = forkpty(&master_, nullptr, nullptr, &ws);
    if (pid_ == 0) {
      execve(binary.c_str(), argv.data(), envp.data());
      _exit(127);
    }
  }

  ~PtyProcess() {
    if (pid_ > 0 && !exited_) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
    }
    if (master_ >= 0) close(master_);
  }

  bool started() const { return pid_ > 0 && master_ >= 0; }

  void send(std::string_view keys) {
    ASSERT_EQ(write(master_, keys.data(), keys.size()), static_cast<ssize_t>(keys.size()));
  }

  // Reads until `needle` appears after the previous match, which it then
  // moves past. False on timeout or when the child has gone.
  bool expect(std::string_view needle, int timeoutMs = kTimeoutMs) {
    const auto deadline = Clock::now() + std::chrono::milliseconds(timeoutMs);
    for (;;) {
      const size_t at = out_.find(needle, pos_);
      if (at != std::string::npos) {
        pos_ = at + needle.size();
        return true;
      }
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now());
      if (left.count() <= 0 || !readSome(static_cast<int>(left.count()))) return false;
    }
  }

  // The exit status, or -1 when the child has not exited within the
  // timeout (it is then killed) or died of a signal.
  int wait(int timeoutMs = kTimeoutMs) {
    const auto deadline = Clock::now() + std::chrono::milliseconds(timeoutMs);
    while (Clock::now() < deadline) {
      int status = 0;
      const pid_t r = waitpid(pid_, &status, WNOHANG);
      if (r == pid_) {
        exited_ = true;
        return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
      }
      readSome(20);   // keep draining, so the child never blocks on output
    }
    return -1;
  }

  const std::string& output() const { return out_; }
  // Output after the last match.
  std::string rest() const { return out_.substr(pos_); }

 private:
  bool readSome(int timeoutMs) {
    pollfd p{master_, POLLIN, 0};
    if (poll(&p, 1, timeoutMs) <= 0) return false;
    char buf[4096];
    const ssize_t n = read(master_, buf, sizeof buf);
    if (n <= 0) {   // EIO: the slave side is closed
      std::this_thread::sleep_for(std::chrono::milliseconds(timeoutMs > 20 ? 20 : timeoutMs));
      return false;
    }
    out_.append(buf, static_cast<size_t>(n));
    return true;
  }

  pid_t pid_ = -1;
  int master_ = -1;
  bool exited_ = false;
  std::string out_;
  size_t pos_ = 0;
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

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
  PtyProcess p(binary(), {}, env());
  ASSERT_TRUE(p.started());
  EXPECT_SEES(p, "btsynth> ");
  p.send("hello\r");
  EXPECT_SEES(p, "ran: hello");
  EXPECT_SEES(p, "btsynth> ");
  p.send(kCtrlD);
  EXPECT_EQ(p.wait(), 0) << p.output();
}

TEST_F(FakePrompt, QuitExitsZero) {
  PtyProcess p(binary(), {}, env());
  EXPECT_SEES(p, "btsynth> ");
  p.send("bad\r");
  EXPECT_SEES(p, "<stdin>:1:1: error: unknown statement");
  EXPECT_SEES(p, "btsynth> ");
  p.send("quit\r");
  EXPECT_EQ(p.wait(), 0) << p.output();
}

TEST_F(FakePrompt, ContinuationPromptWhileUnfinished) {
  PtyProcess p(binary(), {}, env());
  EXPECT_SEES(p, "btsynth> ");
  p.send("mission m: G !a &\r");
  EXPECT_SEES(p, "...> ");
  p.send("F b\r");
  EXPECT_SEES(p, "ran: mission m: G !a &\r\nF b");
  EXPECT_SEES(p, "btsynth> ");
  p.send(kCtrlD);
  EXPECT_EQ(p.wait(), 0);
}

TEST_F(FakePrompt, CtrlDInAContinuationDiscardsTheEntry) {
  PtyProcess p(binary(), {}, env());
  EXPECT_SEES(p, "btsynth> ");
  p.send("mission m: G (a\r");
  EXPECT_SEES(p, "...> ");
  p.send(kCtrlD);
  EXPECT_SEES(p, "btsynth> ");
  p.send("after\r");
  EXPECT_SEES(p, "ran: after");
  EXPECT_EQ(p.output().find("ran: mission"), std::string::npos);
  EXPECT_SEES(p, "btsynth> ");
  p.send(kCtrlD);
  EXPECT_EQ(p.wait(), 0);
}

TEST_F(FakePrompt, UpArrowRecallsHistoryWithinAndAcrossSessions) {
  {
    PtyProcess p(binary(), {}, env());
    EXPECT_SEES(p, "btsynth> ");
    p.send("first\r");
    EXPECT_SEES(p, "ran: first");
    EXPECT_SEES(p, "btsynth> ");
    p.send("second\r");
    EXPECT_SEES(p, "ran: second");
    EXPECT_SEES(p, "btsynth> ");
    p.send(kUp);
    EXPECT_SEES(p, "second");
    p.send("\r");
    EXPECT_SEES(p, "ran: second");
    EXPECT_SEES(p, "btsynth> ");
    p.send(kCtrlD);
    EXPECT_EQ(p.wait(), 0);
  }
  // The repeat of "second" is kept once.
  EXPECT_EQ(slurp(state_ / "btsynth/history"), "first\nsecond\n");
  PtyProcess p(binary(), {}, env());
  EXPECT_SEES(p, "btsynth> ");
  p.send(kUp + kUp);
  EXPECT_SEES(p, "first");
  p.send("\r");
  EXPECT_SEES(p, "ran: first");
  EXPECT_SEES(p, "btsynth> ");
  p.send(kCtrlD);
  EXPECT_EQ(p.wait(), 0);
}

TEST_F(FakePrompt, HistoryDefaultsToHomeLocalState) {
  PtyProcess p(binary(), {}, env(/*withXdg=*/false));
  EXPECT_SEES(p, "btsynth> ");
  p.send("kept\r");
  EXPECT_SEES(p, "ran: kept");
  EXPECT_SEES(p, "btsynth> ");
  p.send(kCtrlD);
  EXPECT_EQ(p.wait(), 0);
  EXPECT_EQ(slurp(home_ / ".local/state/btsynth/history"), "kept\n");
}

TEST_F(FakePrompt, AHistoryThatCannotBeWrittenIsNoError) {
  std::ofstream(state_.string()) << "a file, not a directory";
  PtyProcess p(binary(), {}, env());
  EXPECT_SEES(p, "btsynth> ");
  p.send("still works\r");
  EXPECT_SEES(p, "ran: still works");
  EXPECT_SEES(p, "btsynth> ");
  p.send(kCtrlD);
  EXPECT_EQ(p.wait(), 0);
  EXPECT_EQ(p.output().find("error"), std::string::npos) << p.output();
}

TEST_F(FakePrompt, CtrlCOnAHalfTypedLineGivesAFreshPrompt) {
  PtyProcess p(binary(), {}, env());
  EXPECT_SEES(p, "btsynth> ");
  p.send("wor");
  EXPECT_SEES(p, "wor");
  p.send(kCtrlC);
  EXPECT_SEES(p, "^C");
  EXPECT_SEES(p, "btsynth> ");
  p.send("ok\r");
  EXPECT_SEES(p, "ran: ok");
  EXPECT_EQ(p.output().find("ran: wor"), std::string::npos);
  // In a continuation it drops the whole entry: the next prompt is the main one.
  EXPECT_SEES(p, "btsynth> ");
  p.send("mission m: G (a\r");
  EXPECT_SEES(p, "...> ");
  p.send(kCtrlC);
  EXPECT_SEES(p, "^C");
  EXPECT_SEES(p, "btsynth> ");
  p.send("x\r");
  EXPECT_SEES(p, "ran: x");
  EXPECT_SEES(p, "btsynth> ");
  p.send(kCtrlD);
  EXPECT_EQ(p.wait(), 0);
}

TEST_F(FakePrompt, CtrlCDuringAComputationCancelsIt) {
  PtyProcess p(binary(), {}, env());
  EXPECT_SEES(p, "btsynth> ");
  p.send("spin\r");
  EXPECT_SEES(p, "spinning");
  p.send(kCtrlC);
  EXPECT_SEES(p, "cancelled");
  EXPECT_SEES(p, "btsynth> ");
  p.send("next\r");
  EXPECT_SEES(p, "ran: next");
  EXPECT_SEES(p, "btsynth> ");
  p.send(kCtrlD);
  EXPECT_EQ(p.wait(), 0);
}

TEST_F(FakePrompt, TabCompletesFromTheRunner) {
  PtyProcess p(binary(), {}, env());
  EXPECT_SEES(p, "btsynth> ");
  p.send("wo\t");
  EXPECT_SEES(p, "world");
  p.send("\r");
  EXPECT_SEES(p, "ran: world");
  EXPECT_SEES(p, "btsynth> ");
  p.send(kCtrlD);
  EXPECT_EQ(p.wait(), 0);
}

TEST_F(FakePrompt, WithStdoutRedirectedThePromptGoesToStderr) {
  const fs::path log = home_ / "out.log";
  PtyProcess p("/bin/sh", {"-c", "exec " + binary() + " > " + log.string()}, env());
  EXPECT_SEES(p, "btsynth> ");
  p.send("hello\r");
  EXPECT_SEES(p, "btsynth> ");
  p.send(kCtrlD);
  EXPECT_EQ(p.wait(), 0);
  EXPECT_EQ(p.output().find("ran: hello"), std::string::npos) << p.output();
  EXPECT_EQ(slurp(log), "ran: hello\n");
  EXPECT_NE(p.output().find("btsynth 0.1.0 - 'help' lists"), std::string::npos);
}

TEST_F(FakePrompt, DashIRunsTheFileThenPrompts) {
  const fs::path script = home_ / "w.bts";
  std::ofstream(script) << "from file";
  PtyProcess p(binary(), {"-i", script.string()}, env());
  EXPECT_SEES(p, "ran: from file");
  EXPECT_SEES(p, "btsynth> ");
  p.send(kCtrlD);
  EXPECT_EQ(p.wait(), 0);
}

TEST_F(FakePrompt, AFileAtATerminalDoesNotPrompt) {
  const fs::path script = home_ / "w.bts";
  std::ofstream(script) << "bad";
  PtyProcess p(binary(), {script.string()}, env());
  EXPECT_EQ(p.wait(), 1);
  EXPECT_EQ(p.output().find("btsynth> "), std::string::npos) << p.output();
}

#ifdef BTSYNTH_BINARY
class RealPrompt : public PromptTest {
 protected:
  std::string binary() const { return BTSYNTH_BINARY; }
};

TEST_F(RealPrompt, PromptErrorsHistoryContinuationCtrlCAndCtrlD) {
  PtyProcess p(binary(), {}, env());
  ASSERT_TRUE(p.started());
  EXPECT_SEES(p, "btsynth> ");
  // An error is reported the LANGUAGE.md way and the prompt goes on.
  p.send("frobnicate\r");
  EXPECT_SEES(p, "<stdin>:1:1: error:");
  EXPECT_SEES(p, "btsynth> ");
  p.send("world 3 by 3\r");
  EXPECT_SEES(p, "btsynth> ");
  p.send(kUp + kUp);
  EXPECT_SEES(p, "frobnicate");
  p.send("\r");
  EXPECT_SEES(p, "<stdin>:1:1: error:");
  EXPECT_SEES(p, "btsynth> ");
  // A line ending after a binary operator is unfinished.
  p.send("mission m: G !a &\r");
  EXPECT_SEES(p, "...> ");
  p.send(kCtrlC);
  EXPECT_SEES(p, "^C");
  EXPECT_SEES(p, "btsynth> ");
  p.send("wor");
  EXPECT_SEES(p, "wor");
  p.send(kCtrlC);
  EXPECT_SEES(p, "^C");
  EXPECT_SEES(p, "btsynth> ");
  // Tab completes a keyword from the session.
  p.send("slipp\t");
  EXPECT_SEES(p, "slippery");
  p.send(kCtrlC);
  EXPECT_SEES(p, "btsynth> ");
  p.send(kCtrlD);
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
  PtyProcess p(binary(), {"-i", script.string()}, env());
  EXPECT_SEES(p, "btsynth> ");
  // Ten million simulated seconds: many minutes of work unless cancelled.
  p.send("run 100000000 ticks\r");
  EXPECT_SEES(p, "TakeImage(p2)");
  p.send(kCtrlC);
  EXPECT_SEES(p, "btsynth> ");
  p.send("step\r");
  EXPECT_SEES(p, "btsynth> ");
  p.send(kCtrlD);
  EXPECT_EQ(p.wait(), 0);
}

// During a patrol that never ends by itself: Ctrl-C stops the run, an
// obstacle put down and taken back re-plans it, and `cancel` stops it at
// the next cell centre; the session goes on.
TEST_F(RealPrompt, RemoveAndCancelDuringARun) {
  const fs::path script = writePatrolIn(home_);
  PtyProcess p(binary(), {"-i", script.string()}, env());
  EXPECT_SEES(p, "btsynth> ");
  p.send("run 100000000 ticks\r");
  EXPECT_SEES(p, "TakeImage(p2)");
  p.send(kCtrlC);
  EXPECT_SEES(p, "btsynth> ");
  p.send("obstacle crate = (5,5)\r");
  EXPECT_SEES(p, "patrol re-planned");
  EXPECT_SEES(p, "btsynth> ");
  p.send("remove obstacle crate\r");
  EXPECT_SEES(p, "after removing obstacle crate");
  EXPECT_SEES(p, "btsynth> ");
  // At a cell centre it stops at once, else on arrival during the run.
  p.send("cancel patrol\r");
  EXPECT_SEES(p, "btsynth> ");
  p.send("run 2 s\r");
  EXPECT_SEES(p, "ran 20 ticks");
  EXPECT_SEES(p, "btsynth> ");
  p.send("show missions\r");
  EXPECT_SEES(p, "patrol  cancelled");
  EXPECT_SEES(p, "btsynth> ");
  p.send(kCtrlD);
  EXPECT_EQ(p.wait(), 0);
}
#endif

}  // namespace
