// SPDX-License-Identifier: GPL-3.0-or-later
// Back-chaining synthesis (Algorithms 2-4) through the session: the plan
// lines a mission prints, its `show bt` tree, and the errors synthesis
// reports, each matched exactly.
#include <gtest/gtest.h>

#include <chrono>
#include <sstream>
#include <thread>

#include "CoreTestUtil.h"

namespace btsynth::interp::test {
namespace {

using Lines = std::vector<std::string>;

// Table 1's pick-and-place bank on a small grid.
const char* kPickPlace = R"(
action MoveTo(p)     pre -                             eff at(R, p)
action Pick(o, p)    pre free(R), at(R, p), at(o, p)   eff holding(R, o), !at(o, p), !free(R)  takes 1
action Place(o, t)   pre at(R, t), holding(R, o)       eff at(o, t), free(R), !holding(R, o)   takes 1
)";

// The lines of `show bt NAME`, from its "NAME: N nodes" header on, up to
// the first line that is not part of the tree.
Lines treeLines(const SessionRun& r, const std::string& name) {
  Lines out;
  bool in = false;
  for (const auto& l : r.lines()) {
    if (!in && l.rfind(name + ": ", 0) == 0 && l.find(" nodes") != std::string::npos) in = true;
    else if (in && (l.empty() || l.rfind("[", 0) == 0 || l.rfind("mission ", 0) == 0 || l.rfind("ran ", 0) == 0)) break;
    if (in) out.push_back(l);
  }
  return out;
}

// The first line of the error stream (the diagnostic itself).
std::string firstErrorLine(const SessionRun& r) { return r.err.substr(0, r.err.find('\n')); }

// Pick's p binds to where the object is, (1,1), not to where the robot is,
// (3,3); Place(O, T) wants holding(R, O) before at(R, T): written the other
// way round, moving to (1,1) for the pick would undo at(R, T), so the
// holding sub-tree moves first (IncreasePriority).
TEST(Synthesis, PickBindsToTheObjectAndPlaceReorders) {
  auto r = runSession(std::string("world 3 by 3\nregion T = (3,1)\nrobot R at (3,3)\nobject O at (1,1)\nfact free(R)\n") +
                      kPickPlace + "mission deliver: F at(O, T)\nshow bt deliver\n");
  ASSERT_EQ(r.status, RunStatus::Ok) << r.err;
  EXPECT_EQ(r.linesStarting("plan: "), (Lines{"plan: MoveTo((1,1)), Pick(O, (1,1)), MoveTo(T), Place(O, T)"}));
  EXPECT_EQ(treeLines(r, "deliver"), (Lines{
      "deliver: 21 nodes",
      "SequenceWithMemory",
      "└── Fallback",
      "    ├── OneTime OneTime1",
      "    └── Sequence",
      "        ├── ReactiveFallback",
      "        │   ├── Condition at(O, T)",
      "        │   └── ReactiveSequence",
      "        │       ├── ReactiveFallback",
      "        │       │   ├── Condition holding(R, O)",
      "        │       │   └── ReactiveSequence",
      "        │       │       ├── Condition free(R)",
      "        │       │       ├── ReactiveFallback",
      "        │       │       │   ├── Condition at(R, (1,1))",
      "        │       │       │   └── Action MoveTo((1,1))",
      "        │       │       ├── Condition at(O, (1,1))",
      "        │       │       └── Action Pick(O, (1,1))",
      "        │       ├── ReactiveFallback",
      "        │       │   ├── Condition at(R, T)",
      "        │       │   └── Action MoveTo(T)",
      "        │       └── Action Place(O, T)",
      "        └── Action DisableOneTime(OneTime1)",
  }));
  EXPECT_TRUE(r.hasLine("  winning set: 9 of 9 free cells; realizable from (3,3)"));
}

// The robot already stands on the object: Pick binds to that cell, and no
// MoveTo comes before it.
TEST(Synthesis, PickWhereTheRobotAlreadyIs) {
  auto r = runSession(std::string("world 3 by 3\nregion T = (3,1)\nrobot R at (2,2)\nobject O at (2,2)\nfact free(R)\n") +
                      kPickPlace + "mission deliver: F at(O, T)\n");
  ASSERT_EQ(r.status, RunStatus::Ok) << r.err;
  EXPECT_EQ(r.linesStarting("plan: "), (Lines{"plan: Pick(O, (2,2)), MoveTo(T), Place(O, T)"}));
}

// An action whose effect spoils a precondition planned before it moves
// ahead of it: Wash makes dry(R) false, so it runs before Dry.
TEST(Synthesis, EffectThatSpoilsAnEarlierGoalIsReordered) {
  auto r = runSession(
      "world 2 by 2\nrobot R at (1,1)\n"
      "action Dry(x)   pre -  eff dry(x)\n"
      "action Wash(x)  pre -  eff clean(x), !dry(x)\n"
      "mission m: F (dry(R) & clean(R))\nshow bt m\n");
  ASSERT_EQ(r.status, RunStatus::Ok) << r.err;
  EXPECT_EQ(r.linesStarting("plan: "), (Lines{"plan: Wash(R), Dry(R)"}));
  EXPECT_EQ(treeLines(r, "m"), (Lines{
      "m: 14 nodes",
      "SequenceWithMemory",
      "└── Fallback",
      "    ├── OneTime OneTime1",
      "    └── Sequence",
      "        ├── ReactiveFallback",
      "        │   ├── Condition dry(R) & clean(R)",
      "        │   └── ReactiveSequence",
      "        │       ├── ReactiveFallback",
      "        │       │   ├── Condition clean(R)",
      "        │       │   └── Action Wash(R)",
      "        │       └── ReactiveFallback",
      "        │           ├── Condition dry(R)",
      "        │           └── Action Dry(R)",
      "        └── Action DisableOneTime(OneTime1)",
  }));
}

// A and B each undo the other's goal: no order works, and the error says
// which action undoes which condition.
TEST(Synthesis, NoOrderWorks) {
  auto r = runSession(
      "world 2 by 2\nrobot R at (1,1)\n"
      "action A(x)  pre -  eff p(x), !q(x)\n"
      "action B(x)  pre -  eff q(x), !p(x)\n"
      "mission m: F (p(R) & q(R))\n");
  EXPECT_EQ(r.status, RunStatus::Error);
  EXPECT_EQ(firstErrorLine(r),
            "t.bts:5:12: error: cannot synthesize m: F (p(R) & q(R)): no order of the preconditions of "
            "p(R) & q(R) works: B(R) undoes p(R)");
  EXPECT_EQ(r.out, "");
}

// The same inside an action's preconditions: the owner named is the action.
TEST(Synthesis, NoOrderOfAnActionsPreconditionsWorks) {
  auto r = runSession(
      "world 2 by 2\nrobot R at (1,1)\n"
      "action A(x)  pre -  eff p(x), !q(x)\n"
      "action B(x)  pre -  eff q(x), !p(x)\n"
      "action Go(x) pre p(x), q(x)  eff done(x)\n"
      "mission m: F done(R)\n");
  EXPECT_EQ(r.status, RunStatus::Error);
  EXPECT_EQ(firstErrorLine(r),
            "t.bts:6:12: error: cannot synthesize m: F done(R): Go(R): no order of the preconditions of "
            "Go(R) works: B(R) undoes p(R)");
}

TEST(Synthesis, NoActionMakesItTrue) {
  auto r = runSession("world 2 by 2\nrobot R at (1,1)\naction MoveTo(p) pre - eff at(R, p)\nmission m: F done(R)\n");
  EXPECT_EQ(r.status, RunStatus::Error);
  EXPECT_EQ(firstErrorLine(r), "t.bts:4:12: error: cannot synthesize m: F done(R): no action makes done(R) true");
}

// A precondition nothing achieves, one level down: the reason names the action.
TEST(Synthesis, NoActionMakesAPreconditionTrue) {
  auto r = runSession(
      "world 2 by 2\nrobot R at (1,1)\n"
      "action Fire(x) pre armed(x)  eff done(x)\n"
      "mission m: F done(R)\n");
  EXPECT_EQ(r.status, RunStatus::Error);
  EXPECT_EQ(firstErrorLine(r), "t.bts:4:12: error: cannot synthesize m: F done(R): Fire(R): no action makes armed(R) true");
}

// Inputs are the environment's: a goal on one is refused, and so is a
// safety conjunct that reads one.
TEST(Synthesis, GoalOnAnInputIsRefused) {
  auto r = runSession("world 2 by 2\nrobot R at (1,1)\ninput alarm\naction MoveTo(p) pre - eff at(R, p)\nmission m: F alarm\n");
  EXPECT_EQ(r.status, RunStatus::Error);
  EXPECT_EQ(firstErrorLine(r), "t.bts:5:12: error: cannot synthesize m: F alarm: 'alarm' is an input: only the environment sets it, and it may keep it false for ever");
  auto g = runSession("world 2 by 2\nrobot R at (1,1)\ninput alarm\naction MoveTo(p) pre - eff at(R, p)\nmission m: G !alarm\n");
  EXPECT_EQ(g.status, RunStatus::Error);
  EXPECT_EQ(firstErrorLine(g),
            "t.bts:5:14: error: '!alarm' reads an input, which the environment controls: the robot cannot guarantee it");
}

// Two deliveries with one arm: the second Pick needs free(R), which the
// first Place gives back, so the plans run one after the other.
TEST(Synthesis, TwoDeliveriesWithOneArm) {
  auto r = runSession(std::string("world 4 by 4\nregion T1 = (4,1)\nregion T2 = (4,4)\nrobot R at (2,2)\n"
                                  "object O1 at (1,1)\nobject O2 at (1,4)\nfact free(R)\n") +
                      kPickPlace + "mission both: F at(O1, T1) & F at(O2, T2)\nrun\ncheck both\n");
  ASSERT_EQ(r.status, RunStatus::Ok) << r.err;
  EXPECT_EQ(r.linesStarting("plan: "),
            (Lines{"plan: MoveTo((1,1)), Pick(O1, (1,1)), MoveTo(T1), Place(O1, T1), MoveTo((1,4)), "
                   "Pick(O2, (1,4)), MoveTo(T2), Place(O2, T2)"}));
  EXPECT_TRUE(r.hasLine("  behavior tree: 41 nodes (show bt both)"));
  EXPECT_TRUE(r.hasLine("  ok   F at(O1, T1): witnessed at t=7.0"));
  EXPECT_TRUE(r.hasLine("  ok   F at(O2, T2): witnessed at t=18.0"));
  EXPECT_TRUE(r.hasLine("both: satisfied (t=0.0..18.0, done)"));
}

// A G F cycle planned from where the first pass ends: the first pass finds
// film(R) true and only checks it; later cycles reload. The two plans merge
// into one tree whose Reload sits behind a film(R) fallback.
TEST(Synthesis, RecurringGoalsMergeIntoOneTree) {
  auto r = runSession(
      "world 3 by 3\nregion p1 = (1,3)\nregion p2 = (3,1)\nrobot R at (3,3)\nfact film(R)\n"
      "action MoveTo(p)     pre -                  eff at(R, p)\n"
      "action Reload(x)     pre -                  eff film(x)  takes 1\n"
      "action TakeImage(p)  pre at(R, p), film(R)  eff !film(R)  emits image(p)  takes 1\n"
      "mission patrol: GF image(p1) & GF image(p2)\nshow bt patrol\nrun 2 cycles\ncheck patrol\n");
  ASSERT_EQ(r.status, RunStatus::Ok) << r.err;
  EXPECT_EQ(r.linesStarting("plan: "), (Lines{"plan: MoveTo(p1), TakeImage(p1), MoveTo(p2), Reload(R), TakeImage(p2)"}));
  EXPECT_EQ(r.linesStarting("each cycle: "),
            (Lines{"each cycle: MoveTo(p1), Reload(R), TakeImage(p1), MoveTo(p2), Reload(R), TakeImage(p2)"}));
  EXPECT_EQ(treeLines(r, "patrol"), (Lines{
      "patrol: 21 nodes",
      "SequenceWithMemory",
      "├── ReactiveFallback",
      "│   ├── Condition image(p1)",
      "│   └── ReactiveSequence",
      "│       ├── ReactiveFallback",
      "│       │   ├── Condition at(R, p1)",
      "│       │   └── Action MoveTo(p1)",
      "│       ├── ReactiveFallback",
      "│       │   ├── Condition film(R)",
      "│       │   └── Action Reload(R)",
      "│       └── Action TakeImage(p1)",
      "└── ReactiveFallback",
      "    ├── Condition image(p2)",
      "    └── ReactiveSequence",
      "        ├── ReactiveFallback",
      "        │   ├── Condition at(R, p2)",
      "        │   └── Action MoveTo(p2)",
      "        ├── ReactiveFallback",
      "        │   ├── Condition film(R)",
      "        │   └── Action Reload(R)",
      "        └── Action TakeImage(p2)",
  }));
  EXPECT_TRUE(r.hasLine("  ok   GF image(p1): witnessed 2 times (last at t=15.1)"));
  EXPECT_TRUE(r.hasLine("  ok   GF image(p2): witnessed 2 times (last at t=21.1)"));
}

// A cycle that uses up something nothing restores cannot repeat.
TEST(Synthesis, RecurringGoalThatCannotRepeat) {
  auto r = runSession(
      "world 3 by 3\nregion p1 = (1,3)\nrobot R at (3,3)\nfact film(R)\n"
      "action MoveTo(p)     pre -                  eff at(R, p)\n"
      "action TakeImage(p)  pre at(R, p), film(R)  eff !film(R)  emits image(p)  takes 1\n"
      "mission patrol: GF image(p1)\n");
  EXPECT_EQ(r.status, RunStatus::Error);
  EXPECT_EQ(firstErrorLine(r),
            "t.bts:7:17: error: cannot synthesize patrol: GF image(p1) cannot be repeated: TakeImage(p1): no "
            "action makes film(R) true");
}

// Issue 15 (was disabled): the first pass finds film(R) true and plans
// [at(R, p1), film(R)]; from the end of a cycle film(R) is false, reloading
// needs the dock, which undoes at(R, p1), so the cycle plans [film(R),
// at(R, p1)]. The merge refused the two orders; now the whole mission is
// planned again preferring the cycle's order, which serves both (film(R)
// holds in the first pass, so its fallback is skipped).
TEST(Synthesis, RecurringGoalWhoseCycleReordersPreconditions) {
  auto r = runSession(
      "world 3 by 3\nregion p1 = (1,3)\nregion dock = (3,1)\nrobot R at (3,3)\nfact film(R)\n"
      "action MoveTo(p)     pre -                  eff at(R, p)\n"
      "action Reload(x)     pre at(R, dock)        eff film(x)  takes 1\n"
      "action TakeImage(p)  pre at(R, p), film(R)  eff !film(R)  emits image(p)  takes 1\n"
      "mission patrol: GF image(p1)\nrun 2 cycles\ncheck patrol\n");
  ASSERT_EQ(r.status, RunStatus::Ok) << r.err;
  EXPECT_EQ(r.linesStarting("each cycle: "),
            (Lines{"each cycle: MoveTo(dock), Reload(R), MoveTo(p1), TakeImage(p1)"}));
  EXPECT_TRUE(r.out.find("  FAIL") == std::string::npos) << r.out;
}

// A reaction G (alarm -> F at(R, base)) becomes a guard of higher priority
// in front of the mission's SequenceWithMemory, latched by NotTriggered and
// cleared by Acknowledge; its plan is printed on its own line.
TEST(Synthesis, ReactionBecomesAGuard) {
  auto r = runSession(
      "world 3 by 4\nregion base = (3,1)\nregion p1 = (1,4)\nrobot R at (1,1)\ninput alarm\n"
      "action MoveTo(p)     pre -         eff at(R, p)\n"
      "action TakeImage(p)  pre at(R, p)  emits image(p)  takes 1\n"
      "mission guard: G (alarm -> F at(R, base)) & GF image(p1)\nshow bt guard\n");
  ASSERT_EQ(r.status, RunStatus::Ok) << r.err;
  EXPECT_EQ(r.linesStarting("on alarm: "), (Lines{"on alarm: MoveTo(base)"}));
  EXPECT_EQ(treeLines(r, "guard"), (Lines{
      "guard: 16 nodes",
      "ReactiveSequence",
      "├── ReactiveFallback",
      "│   ├── Condition NotTriggered(alarm)",
      "│   └── ReactiveSequence",
      "│       ├── ReactiveFallback",
      "│       │   ├── Condition at(R, base)",
      "│       │   └── Action MoveTo(base)",
      "│       └── Action Acknowledge(alarm)",
      "└── SequenceWithMemory",
      "    └── ReactiveFallback",
      "        ├── Condition image(p1)",
      "        └── ReactiveSequence",
      "            ├── ReactiveFallback",
      "            │   ├── Condition at(R, p1)",
      "            │   └── Action MoveTo(p1)",
      "            └── Action TakeImage(p1)",
  }));
}

// Issue 11: each alternative of a disjunction is a condition of its own,
// named by its formula. Every alternative was once labelled "alternative"
// and the conditions deduplicated by that label, so the second goal's
// `Condition alternative` checked the first goal's a & b: it held once A
// and B had run, E and F1 never ran, and `check` found the mission violated.
TEST(Synthesis, EachAlternativeIsItsOwnCondition) {
  auto r = runSession(
      "world 3 by 3\nrobot R at (1,1)\n"
      "action A() pre - eff a\naction B() pre - eff b\naction C() pre - eff c\naction D() pre - eff d\n"
      "action E() pre - eff e\naction F1() pre - eff f\naction G1() pre - eff g\naction H() pre - eff h\n"
      "mission m: F ((a & b) | (c & d)) & F ((e & f) | (g & h))\nshow bt m\nrun\ncheck m\n");
  ASSERT_EQ(r.status, RunStatus::Ok) << r.err;
  EXPECT_EQ(r.linesStarting("plan: "), (Lines{"plan: A(), B(), E(), F1()"}));
  EXPECT_EQ(treeLines(r, "m"), (Lines{
      "m: 31 nodes",
      "SequenceWithMemory",
      "├── Fallback",
      "│   ├── OneTime OneTime1",
      "│   └── Sequence",
      "│       ├── ReactiveFallback",
      "│       │   ├── Condition a & b | c & d",
      "│       │   └── ReactiveFallback",
      "│       │       ├── Condition a & b",
      "│       │       └── ReactiveSequence",
      "│       │           ├── ReactiveFallback",
      "│       │           │   ├── Condition a",
      "│       │           │   └── Action A()",
      "│       │           └── ReactiveFallback",
      "│       │               ├── Condition b",
      "│       │               └── Action B()",
      "│       └── Action DisableOneTime(OneTime1)",
      "└── Fallback",
      "    ├── OneTime OneTime2",
      "    └── Sequence",
      "        ├── ReactiveFallback",
      "        │   ├── Condition e & f | g & h",
      "        │   └── ReactiveFallback",
      "        │       ├── Condition e & f",
      "        │       └── ReactiveSequence",
      "        │           ├── ReactiveFallback",
      "        │           │   ├── Condition e",
      "        │           │   └── Action E()",
      "        │           └── ReactiveFallback",
      "        │               ├── Condition f",
      "        │               └── Action F1()",
      "        └── Action DisableOneTime(OneTime2)",
  }));
  // One action's effects a tick, none at the start's tick (each state
  // observed): A, B, E, F1 one after another from t=0.1.
  EXPECT_TRUE(r.hasLine("[    0.3 s] E() succeeds"));
  EXPECT_TRUE(r.hasLine("[    0.4 s] F1() succeeds"));
  EXPECT_TRUE(r.hasLine("m: satisfied (t=0.0..0.4, done)"));
}

// The first alternative cannot be planned (b needs an input) but registers
// its condition on the way; the second, c & d, is planned and named, and
// its condition is its own, not the first one's.
TEST(Synthesis, SecondAlternativeIsNamedAndChecked) {
  auto r = runSession(
      "world 3 by 3\nrobot R at (1,1)\ninput x\n"
      "action A() pre - eff a\naction B() pre x eff b\naction C() pre - eff c\naction D() pre - eff d\n"
      "mission m: F ((a & b) | (c & d))\nshow bt m\nrun\ncheck m\n");
  ASSERT_EQ(r.status, RunStatus::Ok) << r.err;
  EXPECT_EQ(r.linesStarting("plan: "), (Lines{"plan: C(), D()"}));
  const Lines tree = treeLines(r, "m");
  ASSERT_GE(tree.size(), 9u);
  EXPECT_EQ(tree[6], "        │   ├── Condition a & b | c & d");
  EXPECT_EQ(tree[8], "        │       ├── Condition c & d");
  EXPECT_TRUE(r.hasLine("m: satisfied (t=0.0..0.2, done)"));   // C at 0.1 (not at the start's tick), D at 0.2
}

// A mission of G conjuncts only has nothing to plan: an empty tree.
TEST(Synthesis, SafetyOnlyMissionHasNoTree) {
  auto r = runSession("world 2 by 2\nregion Z = (2,2)\nrobot R at (1,1)\naction MoveTo(p) pre - eff at(R, p)\n"
                      "mission m: G !Z\nshow bt m\n");
  ASSERT_EQ(r.status, RunStatus::Ok) << r.err;
  EXPECT_TRUE(r.hasLine("  behavior tree: 0 nodes"));
  EXPECT_TRUE(r.linesStarting("plan: ").empty());
  EXPECT_TRUE(r.hasLine("(empty: the mission has only G conjuncts)"));
}

// A synthesis that takes seconds (400 actions, each undoing its left
// neighbour's effect: the conflict handling's worst case, about n^3.6)
// stops at the next order it tries once the session is asked to cancel,
// and adds nothing.
TEST(Synthesis, CancelStopsALongSynthesis) {
  std::string text = "world 1 by 2\nrobot R at (1,1)\n";
  std::string finish;
  for (int i = 1; i <= 400; ++i) {
    const std::string f = "f" + std::to_string(i);
    text += "action A" + std::to_string(i) + "() pre - eff " + f + (i > 1 ? ", !f" + std::to_string(i - 1) : "") + "\n";
    finish += (i > 1 ? ", " : "") + f;
  }
  text += "action Finish() pre " + finish + " eff done\nmission m: F done\nshow missions\n";
  std::ostringstream out, err;
  Session session(SessionOptions{}, out, err);
  std::thread stopper([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    session.requestCancel();
  });
  const auto t0 = std::chrono::steady_clock::now();
  const RunStatus status = session.runSource(lang::SourceBuffer("t.bts", text));
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  stopper.join();
  EXPECT_EQ(status, RunStatus::Error);
  EXPECT_NE(err.str().find("error: interrupted while synthesizing the behavior tree of m; the mission is not added"),
            std::string::npos) << err.str();
  EXPECT_EQ(out.str().find("mission m:"), std::string::npos) << out.str();
  EXPECT_LT(secs, 30.0);
}

}  // namespace
}  // namespace btsynth::interp::test
