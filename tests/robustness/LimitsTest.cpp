// SPDX-License-Identifier: GPL-3.0-or-later
// Every limit of docs/robustness.md ends in its own error, at its default
// and, where SessionOptions::limits can shrink it, at a small value; the
// session goes on afterwards.
#include <string>

#include <gtest/gtest.h>

#include "interpreter/check/Trace.h"
#include "interpreter/check/TraceCheck.h"
#include "interpreter/exec/Executor.h"
#include "lang/Parser.h"
#include "tests/support/Child.h"
#include "tests/robustness/SessionHarness.h"

namespace btsynth::robustness {

using namespace btsynth::support;
namespace {

using lang::RunStatus;

TEST(Limits, DefaultsAreTheDocumentedOnes) {
  interp::Limits l;
  EXPECT_EQ(l.maxCells, 100'000'000u);
  EXPECT_EQ(l.maxObstacleCells, 1'000'000u);
  EXPECT_EQ(l.maxRegionCells, 10'000'000u);
  EXPECT_EQ(l.maxLoadDepth, 16);
  EXPECT_EQ(l.maxFileBytes, 16u << 20);
  EXPECT_EQ(l.tickCap, interp::Executor::kDefaultTickCap);
  EXPECT_EQ(l.tickCap, 1'000'000u);
  lang::ParseLimits p;
  EXPECT_EQ(p.maxNesting, 256u);
  EXPECT_EQ(p.maxFormulaSize, 4096u);
}

TEST(Limits, GridCellsAtTheDefault) {
  SessionHarness h;
  EXPECT_EQ(h.run("world 10001 by 10000"), RunStatus::Error);
  EXPECT_EQ(h.takeErr(),
            "<stdin>:1:1: error: a 10001 by 10000 grid has 100010000 cells; the limit is 100000000\n"
            "world 10001 by 10000\n"
            "^~~~~~~~~~~~~~~~~~~~\n");
  // Nothing was declared: a smaller world is still possible.
  EXPECT_EQ(h.run("world 3 by 3"), RunStatus::Ok);
}

TEST(Limits, GridCellsShrunk) {
  interp::SessionOptions o;
  o.limits.maxCells = 100;
  SessionHarness h(o);
  EXPECT_EQ(h.run("world 10 by 11"), RunStatus::Error);
  EXPECT_EQ(h.takeErr(),
            "<stdin>:1:1: error: a 10 by 11 grid has 110 cells; the limit is 100\n"
            "world 10 by 11\n"
            "^~~~~~~~~~~~~~\n");
  EXPECT_EQ(h.run("world 10 by 10"), RunStatus::Ok);
}

TEST(Limits, ObstacleCellsInOneStatement) {
  interp::SessionOptions o;
  o.limits.maxObstacleCells = 20;
  SessionHarness h(o);
  ASSERT_EQ(h.run("world 10 by 10"), RunStatus::Ok);
  EXPECT_EQ(h.run("obstacle (1,1)..(3,7)"), RunStatus::Error);
  EXPECT_EQ(h.takeErr(),
            "<stdin>:1:10: error: too many cells for obstacles: more than 20 (the limit)\n"
            "obstacle (1,1)..(3,7)\n"
            "         ^~~~~~~~~~~~\n");
}

TEST(Limits, ObstacleCellsAcrossStatements) {
  interp::SessionOptions o;
  o.limits.maxObstacleCells = 20;
  SessionHarness h(o);
  ASSERT_EQ(h.run("world 10 by 10"), RunStatus::Ok);
  ASSERT_EQ(h.run("obstacle (1,1)..(2,10)"), RunStatus::Ok);
  EXPECT_EQ(h.run("obstacle (5,5)"), RunStatus::Error);
  EXPECT_EQ(h.takeErr(),
            "<stdin>:1:1: error: more than 20 obstacle cells in one world (the limit)\n"
            "obstacle (5,5)\n"
            "^~~~~~~~~~~~~~\n");
}

// Each change used to write the whole world as a trace line: 3000 obstacle
// statements on a 100x100 grid wrote 3000 lines of up to 3000 cells each
// (quadratic memory in the trace kept for `check`). The world line is now
// written once, before the first event that reads it.
TEST(Limits, ManyChangesWriteOneWorldLine) {
  SessionHarness h;
  std::string script = "world 100 by 100\n";
  for (int r = 2; r <= 100; r += 2)
    for (int c = 1; c <= 60; ++c) script += "obstacle (" + std::to_string(r) + "," + std::to_string(c) + ")\n";
  script += "robot R at (1,1)\naction MoveTo(p) pre - eff at(R, p)\nmission m: F at(R, (1,5))\nrun\n";
  ASSERT_EQ(h.run(script), RunStatus::Ok) << h.takeErr();
  size_t worlds = 0;
  for (const std::string& line : h.session().traceLines()) worlds += line.find("\"ev\":\"world\"") != std::string::npos;
  EXPECT_EQ(worlds, 1u);
  EXPECT_EQ(h.run("check m"), RunStatus::Ok);
  EXPECT_NE(h.takeOut().find("m: satisfied"), std::string::npos);
}

TEST(Limits, ObstacleCellsAtTheDefault) {
  SessionHarness h;
  ASSERT_EQ(h.run("world 1001 by 1000"), RunStatus::Ok);
  EXPECT_EQ(h.run("obstacle (1,1)..(1001,1000)"), RunStatus::Error);
  EXPECT_EQ(h.takeErr(),
            "<stdin>:1:10: error: too many cells for obstacles: more than 1000000 (the limit)\n"
            "obstacle (1,1)..(1001,1000)\n"
            "         ^~~~~~~~~~~~~~~~~~\n");
}

TEST(Limits, RegionCells) {
  interp::SessionOptions o;
  o.limits.maxRegionCells = 10;
  SessionHarness h(o);
  ASSERT_EQ(h.run("world 10 by 10"), RunStatus::Ok);
  EXPECT_EQ(h.run("region r = (1,1)..(2,6)"), RunStatus::Error);
  EXPECT_EQ(h.takeErr(),
            "<stdin>:1:12: error: too many cells for a region: more than 10 (the limit)\n"
            "region r = (1,1)..(2,6)\n"
            "           ^~~~~~~~~~~~\n");
}

// 200 000 parentheses are one error, found before any recursion: `F` is
// level 1, so the 256th parenthesis (column 14 + 255) is one too many.
TEST(Limits, NestingDepthOfAFormula) {
  SessionHarness h;
  const std::string deep = std::string(200'000, '(') + "a" + std::string(200'000, ')');
  EXPECT_EQ(h.run("mission m: F " + deep), RunStatus::Error);
  const std::string err = h.takeErr();
  EXPECT_EQ(err.substr(0, err.find('\n')),
            "<stdin>:1:269: error: formula nested too deeply (more than 256 levels)");
  // The quoted line is cut around the caret (at most 200 bytes of it).
  EXPECT_LT(err.size(), 600u);
}

TEST(Limits, NestingDepthOfATraceLine) {
  const std::string deep = std::string(200'000, '[') + std::string(200'000, ']');
  auto parsed = check::parseTraceText(deep + "\n");
  ASSERT_EQ(parsed.errors.size(), 1u);
  EXPECT_EQ(parsed.errors[0].message, "JSON nested deeper than 64 levels");
}

TEST(Limits, FormulaSize) {
  SessionHarness h;
  std::string big = "F a0";
  for (int i = 1; i < 3000; ++i) big += " & F a" + std::to_string(i);
  EXPECT_EQ(h.run("mission m: " + big), RunStatus::Error);
  const std::string err = h.takeErr();
  EXPECT_EQ(err.substr(0, err.find('\n')).substr(err.find("error:")),
            "error: formula too large (more than 4096 operators and atoms)");
}

// A long line is no error by itself; the diagnostic quotes 200 bytes of it.
TEST(Limits, ALongLineIsQuotedInPart) {
  SessionHarness h;
  const std::string line = "world 3 by 3 " + std::string(1 << 20, 'x');
  EXPECT_EQ(h.run(line), RunStatus::Error);
  const std::string err = h.takeErr();
  EXPECT_EQ(err.substr(0, err.find('\n')), "<stdin>:1:14: error: unknown option 'xxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxx...' for 'world'; expected 'cell' or 'moves'");
  EXPECT_LT(err.size(), 1000u);
}

// The tick cap ends a run that nothing else would end: a reaction-only
// mission waiting for an input scheduled far away.
TEST(Limits, TickCapOnAnUnboundedRun) {
  interp::SessionOptions o;
  o.limits.tickCap = 50;
  SessionHarness h(o);
  ASSERT_EQ(h.run("world 3 by 3\n"
                  "region base = (3,3)\n"
                  "robot R at (1,1)\n"
                  "input alarm\n"
                  "action MoveTo(p) pre - eff at(R, p)\n"
                  "mission guard: G (alarm -> F at(R, base))\n"
                  "at 100000 s set alarm true"),
            RunStatus::Ok)
      << h.takeErr();
  h.takeOut();
  EXPECT_EQ(h.run("run"), RunStatus::Ok);
  EXPECT_EQ(h.takeOut(),
            "[    0.0 s] guard starts\n"
            "ran 50 ticks to t=5.0 s; R at (1,1)\n"
            "stopped at the tick cap (50 ticks): 'run N s' runs further\n");
  EXPECT_EQ(h.takeErr(), "");
  // The session goes on from where the cap stopped it.
  EXPECT_EQ(h.run("run 1 s"), RunStatus::Ok);
  EXPECT_EQ(h.takeOut(), "ran 10 ticks to t=6.0 s; R at (1,1)\n");
}

TEST(Limits, TickCapOnAStep) {
  interp::SessionOptions o;
  o.limits.tickCap = 7;
  SessionHarness h(o);
  ASSERT_EQ(h.run("world 3 by 3\nrobot R at (1,1)"), RunStatus::Ok);
  EXPECT_EQ(h.run("step 100"), RunStatus::Ok);
  EXPECT_EQ(h.takeOut(),
            "ran 7 ticks to t=0.7 s; R at (1,1)\n"
            "stopped at the tick cap (7 ticks): 'run N s' runs further\n");
}

TEST(Limits, LoadDepth) {
  TempDir dir;
  // f0 loads f1 ... f17 loads f18: 17 nested loads from the prompt.
  for (int i = 0; i <= 18; ++i)
    dir.write("f" + std::to_string(i) + ".bts", i == 18 ? "world 3 by 3\n" : "load \"f" + std::to_string(i + 1) + ".bts\"\n");
  SessionHarness h;
  EXPECT_EQ(h.run("load \"" + dir.file("f0.bts") + "\""), RunStatus::Error);
  EXPECT_EQ(h.takeErr(),
            dir.file("f15.bts") + ":1:1: error: 'load' nests more than 16 files deep\n"
            "load \"f16.bts\"\n"
            "^~~~~~~~~~~~~~\n");
  EXPECT_EQ(h.run("world 2 by 2"), RunStatus::Ok);   // nothing from the chain ran
}

TEST(Limits, LoadedFileSize) {
  TempDir dir;
  const std::string big = dir.write("big.bts", std::string((16u << 20) + 1, '\n'));
  SessionHarness h;
  EXPECT_EQ(h.run("load \"" + big + "\""), RunStatus::Error);
  const std::string quoted = "load \"" + big + "\"";
  EXPECT_EQ(h.takeErr(), "<stdin>:1:6: error: cannot load '" + big + "': larger than 16 MiB (the limit)\n" +
                             quoted + "\n     ^" + std::string(quoted.size() - 6, '~') + "\n");
}

#ifdef BTSYNTH_BINARY
TEST(Limits, ScriptFileSize) {
  TempDir dir;
  const std::string big = dir.write("big.bts", std::string((16u << 20) + 1, '\n'));
  ChildResult r = runChild(BTSYNTH_BINARY, {big});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err, "btsynth: error: '" + big + "' is larger than the 16 MiB limit for a script\n");
}
#endif

}  // namespace
}  // namespace btsynth::robustness
