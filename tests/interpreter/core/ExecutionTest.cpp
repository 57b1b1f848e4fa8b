// SPDX-License-Identifier: GPL-3.0-or-later
// Execution through the session: the paper's Scenario 1 end to end, the
// same seed giving the same transcript and trace, and slippery worlds
// whose runs satisfy the mission (by the trace checker) whatever the seed.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <set>
#include <sstream>

#include "CoreTestUtil.h"

namespace btsynth::interp::test {
namespace {

using Lines = std::vector<std::string>;

std::string readFile(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

std::string scenario1() {
  std::string text = readFile(std::string(CORE_TEST_SAMPLES) + "/paper_scenario1.bts");
  if (text.empty()) text = readFile(std::string(CORE_TEST_SAMPLES) + "/../../shared/spec/examples/paper_scenario1.bts");
  return text;
}

// No checker line may fail, and there must be some that passed.
void expectChecksPass(const SessionRun& r) {
  size_t ok = 0;
  for (const auto& l : r.lines()) {
    EXPECT_EQ(l.rfind("  FAIL", 0), std::string::npos) << l;
    ok += l.rfind("  ok   ", 0) == 0;
  }
  EXPECT_GT(ok, 0u);
}

// Scenario 1 of the paper: phi1 delivers O to T and is done; phi2 patrols
// p1, p2, p3 for two cycles; the checker finds both satisfied.
TEST(Execution, PaperScenario1) {
  const std::string text = scenario1();
  ASSERT_FALSE(text.empty()) << "samples/paper_scenario1.bts not found";
  auto r = runSession(text);
  ASSERT_EQ(r.status, RunStatus::Ok) << r.err;
  EXPECT_EQ(r.err, "");
  EXPECT_EQ(r.linesStarting("plan: "),
            (Lines{"plan: MoveTo((1,1)), Pick(O, (1,1)), MoveTo(T), Place(O, T)",
                   "plan: MoveTo(p1), TakeImage(p1), MoveTo(p2), TakeImage(p2), MoveTo(p3), TakeImage(p3)"}));
  EXPECT_TRUE(r.hasLine("[   21.0 s] phi1 done"));
  EXPECT_TRUE(r.hasLine("phi1: satisfied (t=0.0..21.0, done)"));
  EXPECT_EQ(r.linesStarting("ok   F at(O, T)"), (Lines{"ok   F at(O, T): witnessed at t=21.0"}));
  Lines cycles;
  for (const auto& l : r.lines())
    if (l.find("phi2 completes cycle") != std::string::npos) cycles.push_back(l.substr(l.find(']') + 2));
  EXPECT_EQ(cycles, (Lines{"phi2 completes cycle 1", "phi2 completes cycle 2"}));
  EXPECT_EQ(r.linesStarting("ok   GF image(p"),
            (Lines{"ok   GF image(p1): witnessed 2 times (last at t=61.2)",
                   "ok   GF image(p2): witnessed 2 times (last at t=73.2)",
                   "ok   GF image(p3): witnessed 2 times (last at t=81.2)"}));
  EXPECT_TRUE(r.hasLine("phi2: satisfied so far (t=21.1..81.2, still running)"));
  EXPECT_TRUE(r.hasLine("object O at (6,9)"));
  expectChecksPass(r);
}

// A patrol whose three targets are slippery: every leg after the first
// starts with a slip the environment picks, so the seed changes the run.
const char* kSlipperyPatrol = R"(world 5 by 5
obstacle (3,3)
region RZ1 = (5,5)
region p1 = (1,3)
region p2 = (5,1)
region p3 = (3,5)
slippery (1,3) (5,1) (3,5) (2,2)
robot R at (1,1)
action MoveTo(p)     pre -            eff at(R, p)
action TakeImage(p)  pre at(R, p)     emits image(p)  takes 1
mission m: G !RZ1 & GF image(p1) & GF image(p2) & GF image(p3)
run 3 cycles
check m
)";

// A delivery with a slippery pick-up cell and a slippery cell beside the
// restricted zone, then a patrol.
const char* kSlipperyDelivery = R"(world 6 by 6
obstacle (3,2) (3,3) (4,5)
region RZ1 = (6,6)
region T = (6,1)
region p1 = (1,6)
slippery (1,1) (5,5) (2,4) (4,2) (1,6) (6,1)
robot R at (2,6)
object O at (1,1)
fact free(R)
action MoveTo(p)     pre -                             eff at(R, p)
action Pick(o, p)    pre free(R), at(R, p), at(o, p)   eff holding(R, o), !at(o, p), !free(R)  takes 1
action Place(o, t)   pre at(R, t), holding(R, o)       eff at(o, t), free(R), !holding(R, o)   takes 1
action TakeImage(p)  pre at(R, p)                      emits image(p)                          takes 1
mission d: G !RZ1 & F at(O, T)
mission q: G !RZ1 & GF image(p1) & GF image(T)
run
check d
run 3 cycles
check q
)";

std::string tracePathFor(const std::string& name) {
  return std::string(CORE_TEST_TMP) + "/" + name + ".jsonl";
}

SessionRun runWithTrace(const char* text, uint64_t seed, const std::string& trace) {
  SessionOptions o;
  o.seed = seed;
  o.tracePath = trace;
  return runSession(text, o);
}

// The same seed gives the same transcript and the same trace, byte for byte.
TEST(Execution, SameSeedSameTranscriptAndTrace) {
  for (const char* text : {kSlipperyPatrol, kSlipperyDelivery}) {
    const std::string a = tracePathFor("same_a"), b = tracePathFor("same_b");
    auto r1 = runWithTrace(text, 7, a);
    auto r2 = runWithTrace(text, 7, b);
    ASSERT_EQ(r1.status, RunStatus::Ok) << r1.err;
    EXPECT_EQ(r1.out, r2.out);
    EXPECT_EQ(r1.err, r2.err);
    const std::string t1 = readFile(a), t2 = readFile(b);
    EXPECT_GT(t1.size(), 1000u);
    EXPECT_EQ(t1, t2);
    EXPECT_NE(t1.find("\"ev\":\"move\""), std::string::npos);
    std::filesystem::remove(a);
    std::filesystem::remove(b);
  }
}

// Whatever the environment picks, the runs satisfy the missions; and the
// seed does change the runs (otherwise this test would prove nothing).
TEST(Execution, SlipperyWorldsSatisfyTheMissionForEverySeed) {
  // The fewest distinct traces 20 seeds must give (measured: 20 and 20).
  const std::vector<std::pair<const char*, size_t>> worlds = {{kSlipperyPatrol, 15}, {kSlipperyDelivery, 15}};
  const std::string trace = tracePathFor("seeds");
  for (const auto& [text, distinct] : worlds) {
    std::set<std::string> traces;
    for (uint64_t seed = 1; seed <= 20; ++seed) {
      auto r = runWithTrace(text, seed, trace);
      SCOPED_TRACE("seed " + std::to_string(seed));
      ASSERT_EQ(r.status, RunStatus::Ok) << r.err << r.out;
      EXPECT_TRUE(r.linesStarting("UNREALIZABLE").empty());
      expectChecksPass(r);
      for (const auto& l : r.lines()) {
        EXPECT_EQ(l.find("FAILED"), std::string::npos) << l;
        EXPECT_EQ(l.find("fails"), std::string::npos) << l;
        EXPECT_EQ(l.find("halted"), std::string::npos) << l;
      }
      traces.insert(readFile(trace));
    }
    EXPECT_GE(traces.size(), distinct);
  }
  std::filesystem::remove(trace);
}

// `run` with a G F mission queued behind another runs until the G F
// mission has done one full cycle (docs/language.md: "a G F mission: one
// full cycle"), not until it has just started.
TEST(Execution, RunUntilDoneGivesAQueuedPatrolOneCycle) {
  auto r = runSession(
      "world 3 by 4\nregion T = (3,4)\nregion p1 = (1,4)\nrobot R at (1,1)\n"
      "action MoveTo(p)     pre -         eff at(R, p)\n"
      "action TakeImage(p)  pre at(R, p)  emits image(p)  takes 1\n"
      "mission first: F at(R, T)\nmission patrol: GF image(p1)\nrun\nshow missions\n");
  ASSERT_EQ(r.status, RunStatus::Ok) << r.err;
  Lines tail;
  bool after = false;
  for (const auto& l : r.lines()) {
    after = after || l == "[    5.0 s] first done";
    if (after) tail.push_back(l);
  }
  EXPECT_EQ(tail, (Lines{
      "[    5.0 s] first done",
      "[    5.1 s] patrol starts",
      "[    5.1 s] MoveTo(p1) starts",
      "[    7.1 s] MoveTo(p1) succeeds at (1,4)",
      "[    7.1 s] TakeImage(p1) starts",
      "[    8.1 s] TakeImage(p1) succeeds",
      "[    8.1 s] patrol completes cycle 1",
      "ran 82 ticks to t=8.2 s; R at (1,4)",
      "  first   done              F at(R, T)",
      "  patrol  running, 1 cycle  GF image(p1)",
  }));
}

}  // namespace
}  // namespace btsynth::interp::test
