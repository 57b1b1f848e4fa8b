// SPDX-License-Identifier: GPL-3.0-or-later
// Ctrl-C during a long `run` at a real prompt (a pseudo-terminal), and a
// process killed mid-run: either way the trace on disk is whole lines of
// valid JSON, a prefix of the run.
#include <signal.h>
#include <sys/stat.h>

#include <chrono>
#include <string>
#include <thread>

#include <gtest/gtest.h>

#include "interpreter/check/Trace.h"
#include "interpreter/check/TraceCheck.h"
#include "tests/support/Child.h"

namespace btsynth::robustness {

using namespace btsynth::support;
namespace {

#ifdef BTSYNTH_BINARY

const char* const kPatrol =
    "world 10 by 10\n"
    "region p1 = (2,9)\n"
    "region p2 = (9,2)\n"
    "robot R at (1,1)\n"
    "action MoveTo(p)     pre -          eff at(R, p)\n"
    "action TakeImage(p)  pre at(R, p)   emits image(p)   takes 1\n"
    "mission patrol: GF image(p1) & GF image(p2)\n";

// A terminal session with no history or readline setup of the user's.
std::vector<std::string> promptEnvironment(const TempDir& dir) {
  return {"PATH=/usr/bin:/bin", "TERM=xterm", "INPUTRC=/dev/null", "NO_COLOR=1", "HOME=" + dir.path(),
          "XDG_STATE_HOME=" + dir.path()};
}

// Every line of the file is complete and parses as a trace event.
void expectWholeValidLines(const std::string& path, size_t atLeast) {
  const std::string text = slurp(path);
  ASSERT_FALSE(text.empty());
  EXPECT_EQ(text.back(), '\n') << "the last line is cut";
  check::TraceParseResult parsed = check::parseTraceText(text);
  EXPECT_TRUE(parsed.errors.empty()) << "line " << parsed.errors[0].line << ": " << parsed.errors[0].message;
  EXPECT_GE(parsed.events.size(), atLeast);
  check::TraceCheckResult checked = check::checkTrace(parsed, path);
  EXPECT_TRUE(checked.ok) << checked.report;
}

// The text between `from` and the next `to` in `s`, after position `at`.
std::string between(const std::string& s, const std::string& from, const std::string& to, size_t at = 0) {
  size_t b = s.find(from, at);
  if (b == std::string::npos) return "";
  b += from.size();
  return s.substr(b, s.find(to, b) - b);
}

TEST(Interrupt, CtrlCStopsARunAtATickBoundary) {
  TempDir dir;
  const std::string script = dir.write("patrol.bts", kPatrol);
  const std::string trace = dir.file("t.jsonl");
  PtyChild p(BTSYNTH_BINARY, {"--trace", trace, "-i", script}, promptEnvironment(dir));
  ASSERT_TRUE(p.started());
  ASSERT_TRUE(p.expect("btsynth> ")) << p.output();
  // 10^6 ticks (the cap), printing as it goes: far longer than the test
  // waits. Once it prints, the test stops reading, so the run soon blocks
  // writing to the terminal, and Ctrl-C arrives in the middle of it.
  ASSERT_TRUE(p.send("run 100000 s\r"));
  ASSERT_TRUE(p.expect("TakeImage(p2) starts")) << p.output();
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  ASSERT_TRUE(p.send("\x03"));
  ASSERT_TRUE(p.expect("interrupted at t=")) << p.sinceLastMatch();
  const std::string t = between(p.output(), "interrupted at t=", " s");
  ASSERT_TRUE(p.expect("; the state is consistent")) << p.sinceLastMatch();
  ASSERT_TRUE(p.expect("btsynth> ")) << p.sinceLastMatch();
  // The session goes on where the run stopped.
  ASSERT_TRUE(p.send("show facts\r"));
  ASSERT_TRUE(p.expect("at t=" + t + " s")) << "interrupted at t=" << t << "; then:\n" << p.sinceLastMatch();
  ASSERT_TRUE(p.expect("btsynth> ")) << p.sinceLastMatch();
  ASSERT_TRUE(p.send("\x04"));
  EXPECT_EQ(p.wait(), 0) << p.sinceLastMatch();
  expectWholeValidLines(trace, 20);
  // Nothing in the trace is later than the tick the run stopped at.
  check::TraceParseResult parsed = check::parseTraceFile(trace);
  ASSERT_FALSE(parsed.events.empty());
  EXPECT_LE(parsed.events.back().t, std::stod(t));
}

// Solving a mission on the largest grid takes seconds: past half a second
// it shows its progress, and Ctrl-C stops it with nothing added.
TEST(Interrupt, CtrlCStopsSolvingAMissionAndAddsNothing) {
  TempDir dir;
  const std::string script = dir.write("big.bts",
                                       "world 10000 by 10000\n"
                                       "region p1 = (9000,9000)\n"
                                       "region p2 = (9999,2)\n"
                                       "robot R at (1,1)\n"
                                       "action MoveTo(p)     pre -          eff at(R, p)\n"
                                       "action TakeImage(p)  pre at(R, p)   emits image(p)   takes 1\n");
  PtyChild p(BTSYNTH_BINARY, {"-i", script}, promptEnvironment(dir));
  ASSERT_TRUE(p.started());
  ASSERT_TRUE(p.expect("btsynth> ")) << p.output();
  ASSERT_TRUE(p.send("mission m: F image(p1) & GF image(p2)\r"));
  ASSERT_TRUE(p.expect("solving m: MoveTo(")) << p.sinceLastMatch();
  ASSERT_TRUE(p.expect("of its safe set (Ctrl-C stops)")) << p.sinceLastMatch();
  ASSERT_TRUE(p.send("\x03"));
  ASSERT_TRUE(p.expect("error: interrupted while solving the winning set of m; the mission is not added"))
      << p.sinceLastMatch();
  ASSERT_TRUE(p.expect("btsynth> ")) << p.sinceLastMatch();
  // Nothing was added: the name is free, and the session goes on.
  ASSERT_TRUE(p.send("show missions\r"));
  ASSERT_TRUE(p.expect("no missions yet")) << p.sinceLastMatch();
  ASSERT_TRUE(p.expect("btsynth> ")) << p.sinceLastMatch();
  ASSERT_TRUE(p.send("\x04"));
  p.wait();
}

// 300 000 obstacle cells are as many FCL objects, seconds of work: past
// half a second the prompt shows the count, and Ctrl-C takes them all back.
TEST(Interrupt, CtrlCStopsAddingObstaclesAndAddsNone) {
  TempDir dir;
  PtyChild p(BTSYNTH_BINARY, {}, promptEnvironment(dir));
  ASSERT_TRUE(p.started());
  ASSERT_TRUE(p.expect("btsynth> ")) << p.output();
  ASSERT_TRUE(p.send("world 2000 by 2000\r"));
  ASSERT_TRUE(p.expect("btsynth> ")) << p.sinceLastMatch();
  ASSERT_TRUE(p.send("obstacle (1,1)..(300,1000)\r"));
  ASSERT_TRUE(p.expect("adding obstacles: ")) << p.sinceLastMatch();
  ASSERT_TRUE(p.expect("cells (Ctrl-C stops)")) << p.sinceLastMatch();
  ASSERT_TRUE(p.send("\x03"));
  ASSERT_TRUE(p.expect("error: interrupted while adding 300000 obstacle cells; none is added")) << p.sinceLastMatch();
  ASSERT_TRUE(p.expect("btsynth> ")) << p.sinceLastMatch();
  // (1,1) is free again: a robot can stand there.
  ASSERT_TRUE(p.send("robot R at (1,1)\r"));
  ASSERT_TRUE(p.expect("btsynth> ")) << p.sinceLastMatch();
  EXPECT_EQ(p.sinceLastMatch().find("error"), std::string::npos);
  EXPECT_EQ(p.output().find("error", p.output().find("none is added") + 14), std::string::npos) << p.output();
  ASSERT_TRUE(p.send("\x04"));
  p.wait();
}

TEST(Interrupt, KilledMidRunLeavesAValidPrefix) {
  TempDir dir;
  const std::string script = dir.write("patrol.bts", kPatrol);
  const std::string trace = dir.file("t.jsonl");
  BackgroundChild child(BTSYNTH_BINARY, {"--trace", trace, script, "-e", "run 100000 s"});
  ASSERT_GT(child.pid(), 0);
  // Killed once the run has written 100 kB of its ~15 MB.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(kTimeoutMs);
  struct stat st {};
  while (std::chrono::steady_clock::now() < deadline) {
    if (stat(trace.c_str(), &st) == 0 && st.st_size > 100'000) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  ASSERT_GT(st.st_size, 100'000) << "the run wrote too little in time";
  EXPECT_EQ(child.killAndWait(SIGKILL), SIGKILL) << "the run ended before it was killed";
  expectWholeValidLines(trace, 1000);
}

#endif

}  // namespace
}  // namespace btsynth::robustness
