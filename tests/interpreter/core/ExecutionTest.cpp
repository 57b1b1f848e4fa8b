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
  EXPECT_TRUE(r.hasLine("phi2: satisfied so far (t=21.1..81.3, still running)"));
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

// G (Q -> X Z): whenever the robot stands in Q it must be in Z one step
// later, so the way to the goal leaves the middle row for the top one.
TEST(Execution, NextStepResponseIsKept) {
  auto r = runSession(
      "world 3 by 5\nregion Q = (2,1)..(2,4)\nregion Z = (1,1)..(1,5)\nregion goal = (2,5)\nrobot R at (2,1)\n"
      "action MoveTo(p)  pre -  eff at(R, p)\n"
      "mission m: G (Q -> X Z) & F at(R, goal)\nrun\ncheck m\nshow world\n");
  ASSERT_EQ(r.status, RunStatus::Ok) << r.err;
  EXPECT_TRUE(r.hasLine("  ok   G (Q -> X Z): answered 1 trigger"));
  EXPECT_TRUE(r.hasLine("m: satisfied (t=0.0..6.0, done)"));
  EXPECT_TRUE(r.hasLine("robot R at (2,5), walked 6 moves"));
  expectChecksPass(r);
}

// A reaction pre-empts the delivery mid-Pick, answers, and the delivery
// resumes from the start of the pick (its MoveTo condition holds again).
TEST(Execution, ReactionPreemptsAndTheMissionResumes) {
  auto r = runSession(
      "world 3 by 3\nregion T = (3,1)\nregion base = (3,3)\nrobot R at (1,3)\nobject O at (1,1)\nfact free(R)\n"
      "input alarm\n"
      "action MoveTo(p)     pre -                             eff at(R, p)\n"
      "action Pick(o, p)    pre free(R), at(R, p), at(o, p)   eff holding(R, o), !at(o, p), !free(R)  takes 1\n"
      "action Place(o, t)   pre at(R, t), holding(R, o)       eff at(o, t), free(R), !holding(R, o)   takes 1\n"
      "mission d: G (alarm -> F at(R, base)) & F at(O, T)\n"
      "at 2.5 s set alarm true\nat 2.6 s set alarm false\nrun\ncheck d\n");
  ASSERT_EQ(r.status, RunStatus::Ok) << r.err;
  Lines events;
  for (const auto& l : r.lines())
    if (l.rfind("[", 0) == 0) events.push_back(l);
  EXPECT_EQ(events, (Lines{
      "[    0.0 s] d starts",
      "[    0.0 s] MoveTo((1,1)) starts",
      "[    2.0 s] MoveTo((1,1)) succeeds at (1,1)",
      "[    2.0 s] Pick(O, (1,1)) starts",
      "[    2.5 s] Pick(O, (1,1)) is halted: the reaction G (alarm -> F at(R, base)) comes first",
      "[    2.5 s] MoveTo(base) starts",
      "[    6.5 s] MoveTo(base) succeeds at (3,3)",
      "[    6.5 s] MoveTo((1,1)) starts",
      "[   10.5 s] MoveTo((1,1)) succeeds at (1,1)",
      "[   10.5 s] Pick(O, (1,1)) starts",
      "[   11.5 s] Pick(O, (1,1)) succeeds",
      "[   11.5 s] MoveTo(T) starts",
      "[   13.5 s] MoveTo(T) succeeds at (3,1)",
      "[   13.5 s] Place(O, T) starts",
      "[   14.5 s] Place(O, T) succeeds",
      "[   14.5 s] d done",
  }));
  EXPECT_TRUE(r.hasLine("  ok   G (alarm -> F at(R, base)): alarm at t=2.5 answered at t=6.5"));
  EXPECT_TRUE(r.hasLine("d: satisfied (t=0.0..14.5, done)"));
}

// The robot starts at base, so at(R, base) holds when the mission is
// declared; the answer must still be planned (the alarm finds the robot
// elsewhere). It used to be a bare condition, and the tree failed.
TEST(Execution, ReactionPlannedFromWhereverTheRobotMayBe) {
  auto r = runSession(
      "world 3 by 4\nregion base = (1,1)\nregion p1 = (3,4)\nrobot R at (1,1)\ninput alarm\n"
      "action MoveTo(p)     pre -         eff at(R, p)\n"
      "action TakeImage(p)  pre at(R, p)  emits image(p)  takes 1\n"
      "mission m: G (alarm -> F at(R, base)) & GF image(p1)\n"
      "at 3 s set alarm true\nat 3.2 s set alarm false\nrun 2 cycles\ncheck m\n");
  ASSERT_EQ(r.status, RunStatus::Ok) << r.err;
  EXPECT_EQ(r.linesStarting("on alarm: "), (Lines{"on alarm: MoveTo(base)"}));
  EXPECT_TRUE(r.hasLine("[    3.0 s] MoveTo(p1) is halted: the reaction G (alarm -> F at(R, base)) comes first"));
  EXPECT_TRUE(r.hasLine("[    6.0 s] MoveTo(base) succeeds at (1,1)"));
  EXPECT_TRUE(r.hasLine("  ok   G (alarm -> F at(R, base)): alarm at t=3.0 answered at t=6.0"));
  EXPECT_TRUE(r.hasLine("[   13.1 s] m completes cycle 2"));
  EXPECT_EQ(r.out.find("FAILED"), std::string::npos) << r.out;
}

// The robot starts at p1, so the prediction says at(R, p1) holds. The alarm
// halts TakeImage(p1) and moves the robot to base; back in the main tree
// at(R, p1) must be restorable, so with a reaction in the mission a place
// is always guarded by its move (BackChainer::keepPlaces).
TEST(Execution, ReactionFalsifiesABareCondition) {
  auto r = runSession(
      "world 3 by 3\nregion p1 = (1,1)\nregion base = (3,3)\nrobot R at (1,1)\ninput alarm\n"
      "action MoveTo(p)     pre -         eff at(R, p)\n"
      "action TakeImage(p)  pre at(R, p)  emits image(p)  takes 1\n"
      "mission m: G (alarm -> F at(R, base)) & F image(p1)\n"
      "at 0.5 s set alarm true\nat 0.6 s set alarm false\nrun 20 s\ncheck m\n");
  ASSERT_EQ(r.status, RunStatus::Ok) << r.err;
  EXPECT_TRUE(r.hasLine("  winning set: 9 of 9 free cells; realizable from (1,1)"));
  EXPECT_EQ(r.out.find("FAILED"), std::string::npos) << r.out;
  EXPECT_EQ(r.linesStarting("ok   F image(p1)").size(), 1u) << r.out;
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
      "missions:",
      "  first   done              F at(R, T)",
      "  patrol  running, 1 cycle  GF image(p1)",
  }));
}

}  // namespace
}  // namespace btsynth::interp::test
