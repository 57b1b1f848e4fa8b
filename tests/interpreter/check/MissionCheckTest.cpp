// SPDX-License-Identifier: GPL-3.0-or-later
// Mission semantics over hand-written traces: each conjunct kind satisfied,
// open and violated, windows, atoms, and the whole-trace report, all with
// the exact report text the interpreter prints.
#include <fstream>

#include "CheckTestUtil.h"

namespace btsynth::check {
namespace {

using test::eventsOf;
using test::kWorld;
using test::reportOf;

std::string missionLine(const std::string& name, const std::string& formula) {
  return R"J({"t":0,"ev":"mission","name":")J" + name + R"J(","formula":")J" + formula +
         R"J(","status":"synthesized","bt_nodes":5})J" "\n";
}

// Lines 1-4: the world, mission m, its start, R placed in (3,3); `body` from line 5.
std::string run(const std::string& formula, const std::string& body) {
  return kWorld + missionLine("m", formula) + R"J({"t":0,"ev":"start","mission":"m"})J" "\n"
         R"J({"t":0,"ev":"cell","robot":"R","cell":[3,3]})J" "\n" + body;
}

const std::string kToGoal =
    R"J({"t":0,"ev":"move","robot":"R","from":[3,3],"to":[3,4],"intended":[3,4]})J" "\n"
    R"J({"t":1,"ev":"cell","robot":"R","cell":[3,4]})J" "\n";
const std::string kDone = R"J({"t":1,"ev":"done","mission":"m","cycles":0})J" "\n";

// (3,3) -> (2,3) -> (1,3) (in RZ) -> (1,4), a second per move.
const std::string kThroughRZ =
    R"J({"t":0,"ev":"move","robot":"R","from":[3,3],"to":[2,3]})J" "\n"
    R"J({"t":1,"ev":"cell","robot":"R","cell":[2,3]})J" "\n"
    R"J({"t":1,"ev":"move","robot":"R","from":[2,3],"to":[1,3]})J" "\n"
    R"J({"t":2,"ev":"cell","robot":"R","cell":[1,3]})J" "\n"
    R"J({"t":2,"ev":"move","robot":"R","from":[1,3],"to":[1,4]})J" "\n"
    R"J({"t":3,"ev":"cell","robot":"R","cell":[1,4]})J" "\n";

// ---- G s ---------------------------------------------------------------------

TEST(MissionCheck, SafetyAndReachSatisfied) {
  EXPECT_EQ(reportOf(run("G !RZ & F goal", kToGoal + kDone), "m"),
            "  ok   grid: 4 events follow the grid rules\n"
            "  ok   G !RZ: held over 2 observations\n"
            "  ok   F goal: witnessed at t=1.0\n"
            "m: satisfied (t=0.0..1.0, done)\n");
}

TEST(MissionCheck, SafetyViolated) {
  CheckReport r = checkMission(eventsOf(run("G !RZ", kThroughRZ)), "m");
  EXPECT_EQ(r.verdict, MissionVerdict::Violated);
  EXPECT_FALSE(r.passed());
  EXPECT_EQ(r.observations, 4u);
  EXPECT_EQ(r.text(),
            "  ok   grid: 8 events follow the grid rules\n"
            "  FAIL G !RZ: violated at t=2.0: R in (1,3), RZ true (1 of 4 observations)\n"
            "m: VIOLATED (t=0.0..3.0, still running)\n");
}

TEST(MissionCheck, SafetyCountsTheDepartureCellWhileInTransit) {
  // R leaves (1,3) at t=2 but is still in it then: the violation is at 2.0,
  // and a state seen mid-move (t=2.5) is the departure cell too.
  std::string body = kThroughRZ;
  body.insert(body.rfind(R"J({"t":3,)J"), R"J({"t":2.5,"ev":"fact","fact":"busy","value":true})J" "\n");
  EXPECT_EQ(reportOf(run("G !RZ", body), "m"),
            "  ok   grid: 9 events follow the grid rules\n"
            "  FAIL G !RZ: violated at t=2.0: R in (1,3), RZ true (2 of 5 observations)\n"
            "m: VIOLATED (t=0.0..3.0, still running)\n");
}

TEST(MissionCheck, FactsAndEvents) {
  // `busy` is a fact from t=1; `beep` an event, true only at t=2.
  std::string body =
      R"J({"t":1,"ev":"fact","fact":"busy","value":true})J" "\n"
      R"J({"t":2,"ev":"emit","event":"beep"})J" "\n"
      R"J({"t":3,"ev":"fact","fact":"busy","value":false})J" "\n";
  EXPECT_EQ(reportOf(run("G !busy & G !beep & F busy & F !busy", body), "m"),
            "  ok   grid: 4 events follow the grid rules\n"
            "  FAIL G !busy: violated at t=1.0: R in (3,3), busy true (2 of 4 observations)\n"
            "  FAIL G !beep: violated at t=2.0: R in (3,3), beep true (1 of 4 observations)\n"
            "  ok   F busy: witnessed at t=1.0\n"
            "  ok   F !busy: witnessed at t=0.0\n"
            "m: VIOLATED (t=0.0..3.0, still running)\n");
}

TEST(MissionCheck, ConjunctsAreShownAsWritten) {
  // Other spellings and a continuation line: the report quotes the text, with
  // its white space collapsed.
  EXPECT_EQ(reportOf(run("[]  !RZ &\\n   <> goal", kToGoal), "m"),
            "  ok   grid: 4 events follow the grid rules\n"
            "  ok   [] !RZ: held over 2 observations\n"
            "  ok   <> goal: witnessed at t=1.0\n"
            "m: satisfied so far (t=0.0..1.0, still running)\n");
}

// ---- F s ---------------------------------------------------------------------

TEST(MissionCheck, ReachOpenWhileRunning) {
  std::string body = R"J({"t":0,"ev":"move","robot":"R","from":[3,3],"to":[2,3]})J" "\n"
                     R"J({"t":1,"ev":"cell","robot":"R","cell":[2,3]})J" "\n";
  CheckReport r = checkMission(eventsOf(run("F goal", body)), "m");
  EXPECT_EQ(r.verdict, MissionVerdict::SatisfiedSoFar);
  EXPECT_TRUE(r.passed());
  EXPECT_EQ(r.text(),
            "  ok   grid: 4 events follow the grid rules\n"
            "  open F goal: not yet witnessed\n"
            "m: satisfied so far (t=0.0..1.0, still running)\n");
  EXPECT_EQ(reportOf(run("F goal", body + kDone), "m"),
            "  ok   grid: 4 events follow the grid rules\n"
            "  FAIL F goal: not witnessed before done at t=1.0\n"
            "m: VIOLATED (t=0.0..1.0, done)\n");
}

TEST(MissionCheck, RobotAndObjectLocations) {
  std::string body =
      R"J({"t":0,"ev":"fact","fact":"at(O, (1,1))","value":true})J" "\n" + kToGoal +
      R"J({"t":1,"ev":"fact","fact":"at(O, (1,1))","value":false})J" "\n"
      R"J({"t":2,"ev":"fact","fact":"at(O,(3,4))","value":true})J" "\n";
  EXPECT_EQ(reportOf(run("F at(O, goal) & F at(R, (3,4)) & F at(R, goal) & G !at(O, (3,3)) & F at(O, top)", body), "m"),
            "  ok   grid: 7 events follow the grid rules\n"
            "  ok   F at(O, goal): witnessed at t=2.0\n"
            "  ok   F at(R, (3,4)): witnessed at t=1.0\n"
            "  ok   F at(R, goal): witnessed at t=1.0\n"
            "  ok   G !at(O, (3,3)): held over 3 observations\n"
            "  ok   F at(O, top): witnessed at t=0.0\n"
            "m: satisfied so far (t=0.0..2.0, still running)\n");
}

// ---- G F s ---------------------------------------------------------------------

TEST(MissionCheck, RecurCountsObservations) {
  std::string body =
      R"J({"t":1,"ev":"emit","event":"image(p1)"})J" "\n"
      R"J({"t":2,"ev":"fact","fact":"busy","value":true})J" "\n"   // the event does not persist
      R"J({"t":2.5,"ev":"emit","event":"image(p1)"})J" "\n"
      R"J({"t":3,"ev":"done","mission":"m","cycles":2})J" "\n";
  EXPECT_EQ(reportOf(run("GF image(p1)", body), "m"),
            "  ok   grid: 3 events follow the grid rules\n"
            "  ok   GF image(p1): witnessed 2 times (last at t=2.5)\n"
            "m: satisfied (t=0.0..3.0, done after 2 cycles)\n");
}

TEST(MissionCheck, RecurNeverWitnessed) {
  std::string body = R"J({"t":1,"ev":"emit","event":"image(p2)"})J" "\n";
  EXPECT_EQ(reportOf(run("G F image(p1)", body), "m"),
            "  ok   grid: 2 events follow the grid rules\n"
            "  open G F image(p1): not yet witnessed\n"
            "m: satisfied so far (t=0.0..1.0, still running)\n");
  EXPECT_EQ(reportOf(run("G F image(p1)", body + R"J({"t":1.5,"ev":"done","mission":"m","cycles":1})J" "\n"), "m"),
            "  ok   grid: 2 events follow the grid rules\n"
            "  FAIL G F image(p1): never witnessed, but done reports 1 cycle\n"
            "m: VIOLATED (t=0.0..1.5, done after 1 cycle)\n");
  EXPECT_EQ(reportOf(run("G F image(p2)", body), "m"),
            "  ok   grid: 2 events follow the grid rules\n"
            "  ok   G F image(p2): witnessed once (at t=1.0)\n"
            "m: satisfied so far (t=0.0..1.0, still running)\n");
}

// ---- G (q -> X s) ----------------------------------------------------------------

// alarm rises at 0.5 with R at rest in (3,3) (it stays: the next decision
// point is 0.6); R departs at 1 (next: the arrival at 2); at 2 it rests
// (next: 2.1, when it departs again for RZ).
const std::string kAlarmWalk =
    R"J({"t":0.5,"ev":"input","name":"alarm","value":true})J" "\n"
    R"J({"t":1,"ev":"move","robot":"R","from":[3,3],"to":[2,3]})J" "\n"
    R"J({"t":1.5,"ev":"fact","fact":"busy","value":true})J" "\n"   // in transit: no decision point
    R"J({"t":2,"ev":"cell","robot":"R","cell":[2,3]})J" "\n";

TEST(MissionCheck, NextResponseAnswered) {
  std::string body = kAlarmWalk +
      R"J({"t":2.1,"ev":"input","name":"alarm","value":false})J" "\n"
      R"J({"t":2.2,"ev":"move","robot":"R","from":[2,3],"to":[1,3]})J" "\n"
      R"J({"t":3.2,"ev":"cell","robot":"R","cell":[1,3]})J" "\n";
  EXPECT_EQ(reportOf(run("G (alarm -> X !RZ)", body), "m"),
            "  ok   grid: 7 events follow the grid rules\n"
            "  ok   G (alarm -> X !RZ): answered all 3 triggers\n"
            "m: satisfied so far (t=0.0..3.2, still running)\n");
}

TEST(MissionCheck, NextResponseViolated) {
  std::string body = kAlarmWalk +
      R"J({"t":2.1,"ev":"move","robot":"R","from":[2,3],"to":[1,3]})J" "\n"
      R"J({"t":3.1,"ev":"cell","robot":"R","cell":[1,3]})J" "\n";
  EXPECT_EQ(reportOf(run("G (alarm -> X !RZ)", body), "m"),
            "  ok   grid: 7 events follow the grid rules\n"
            "  FAIL G (alarm -> X !RZ): violated at t=3.1 (triggered at t=2.1): R in (1,3), RZ true\n"
            "m: VIOLATED (t=0.0..3.1, still running)\n");
}

TEST(MissionCheck, NextResponseStayingIsTheNextTick) {
  // alarm at 0.5 with R resting; at 0.6 beep is emitted: X beep holds.
  std::string ok = R"J({"t":0.5,"ev":"input","name":"alarm","value":true})J" "\n"
                   R"J({"t":0.6,"ev":"emit","event":"beep"})J" "\n"
                   R"J({"t":0.6,"ev":"input","name":"alarm","value":false})J" "\n";
  EXPECT_EQ(reportOf(run("G (alarm -> X beep)", ok), "m"),
            "  ok   grid: 2 events follow the grid rules\n"
            "  ok   G (alarm -> X beep): answered 1 trigger\n"
            "m: satisfied so far (t=0.0..0.6, still running)\n");
  // A rise and fall within one instant is no observation of alarm.
  std::string late = R"J({"t":0.5,"ev":"input","name":"alarm","value":true})J" "\n"
                     R"J({"t":0.5,"ev":"input","name":"alarm","value":false})J" "\n"
                     R"J({"t":0.7,"ev":"emit","event":"beep"})J" "\n";
  EXPECT_EQ(reportOf(run("G (alarm -> X beep)", late), "m"),
            "  ok   grid: 2 events follow the grid rules\n"
            "  ok   G (alarm -> X beep): never triggered\n"
            "m: satisfied so far (t=0.0..0.7, still running)\n");
  // Emitted at 0.7 instead: too late. The state at 0.6 (no line then) is the
  // persisted one, with no event.
  std::string lateTrue = R"J({"t":0.5,"ev":"input","name":"alarm","value":true})J" "\n"
                         R"J({"t":0.7,"ev":"emit","event":"beep"})J" "\n";
  EXPECT_EQ(reportOf(run("G (alarm -> X beep)", lateTrue), "m"),
            "  ok   grid: 2 events follow the grid rules\n"
            "  FAIL G (alarm -> X beep): violated at t=0.6 (triggered at t=0.5): R in (3,3), beep false\n"
            "m: VIOLATED (t=0.0..0.7, still running)\n");
}

TEST(MissionCheck, NextResponsePendingAtTheEnd) {
  EXPECT_EQ(reportOf(run("G (alarm -> X !RZ)", kAlarmWalk), "m"),
            "  ok   grid: 5 events follow the grid rules\n"
            "  ok   G (alarm -> X !RZ): answered all 2 triggers, 1 pending at the end\n"
            "m: satisfied so far (t=0.0..2.0, still running)\n");
}

// ---- G (q -> G s) ----------------------------------------------------------------

TEST(MissionCheck, PersistResponse) {
  std::string before = R"J({"t":0.5,"ev":"input","name":"alarm","value":true})J" "\n"
                       R"J({"t":0.6,"ev":"input","name":"alarm","value":false})J" "\n";
  EXPECT_EQ(reportOf(run("G (alarm -> G !RZ)", kThroughRZ), "m"),
            "  ok   grid: 8 events follow the grid rules\n"
            "  ok   G (alarm -> G !RZ): never triggered\n"
            "m: satisfied so far (t=0.0..3.0, still running)\n");
  // Once triggered it binds for good, though alarm falls again at 0.6.
  std::string body = kThroughRZ;
  body.insert(body.find(R"J({"t":1,)J"), before);
  EXPECT_EQ(reportOf(run("G (alarm -> G !RZ)", body), "m"),
            "  ok   grid: 8 events follow the grid rules\n"
            "  FAIL G (alarm -> G !RZ): violated at t=2.0 (triggered at t=0.5): R in (1,3), RZ true\n"
            "m: VIOLATED (t=0.0..3.0, still running)\n");
  std::string safe = before + R"J({"t":1,"ev":"move","robot":"R","from":[3,3],"to":[3,4]})J" "\n"
                              R"J({"t":2,"ev":"cell","robot":"R","cell":[3,4]})J" "\n";
  EXPECT_EQ(reportOf(run("G (alarm -> G !RZ)", safe), "m"),
            "  ok   grid: 4 events follow the grid rules\n"
            "  ok   G (alarm -> G !RZ): triggered at t=0.5, held over 4 observations\n"
            "m: satisfied so far (t=0.0..2.0, still running)\n");
}

// ---- G (q -> F s) ----------------------------------------------------------------

const std::string kTwoAlarms =
    R"J({"t":0.5,"ev":"input","name":"alarm","value":true})J" "\n"
    R"J({"t":1,"ev":"move","robot":"R","from":[3,3],"to":[3,4]})J" "\n"
    R"J({"t":2,"ev":"cell","robot":"R","cell":[3,4]})J" "\n"
    R"J({"t":2.5,"ev":"input","name":"alarm","value":false})J" "\n"
    R"J({"t":2.5,"ev":"move","robot":"R","from":[3,4],"to":[3,3]})J" "\n"
    R"J({"t":3.5,"ev":"cell","robot":"R","cell":[3,3]})J" "\n"
    R"J({"t":4,"ev":"input","name":"alarm","value":true})J" "\n";

TEST(MissionCheck, ReactionAnsweredAndPending) {
  CheckReport r = checkMission(eventsOf(run("G (alarm -> F goal)", kTwoAlarms)), "m");
  EXPECT_EQ(r.verdict, MissionVerdict::SatisfiedSoFar);
  EXPECT_EQ(r.text(),
            "  ok   grid: 6 events follow the grid rules\n"
            "  open G (alarm -> F goal): alarm at t=0.5 answered at t=2.0; alarm at t=4.0 pending\n"
            "m: satisfied so far (t=0.0..4.0, still running)\n");
  EXPECT_EQ(reportOf(run("G (alarm -> F goal)", kTwoAlarms + R"J({"t":4.5,"ev":"done","mission":"m","cycles":0})J" "\n"), "m"),
            "  ok   grid: 6 events follow the grid rules\n"
            "  FAIL G (alarm -> F goal): alarm at t=0.5 answered at t=2.0; alarm at t=4.0 never answered\n"
            "m: VIOLATED (t=0.0..4.5, done)\n");
}

TEST(MissionCheck, ReactionAnsweredAtOnceAndAtTheWindowStart) {
  // The trigger holds when the window opens; s holds at the same instant.
  std::string text = kWorld + missionLine("m", "G (alarm -> F !RZ)") +
      R"J({"t":0,"ev":"input","name":"alarm","value":true})J" "\n"
      R"J({"t":0,"ev":"cell","robot":"R","cell":[3,3]})J" "\n"
      R"J({"t":0.2,"ev":"start","mission":"m"})J" "\n";
  EXPECT_EQ(reportOf(text, "m"),
            "  ok   grid: 2 events follow the grid rules\n"
            "  ok   G (alarm -> F !RZ): alarm at t=0.2 answered at t=0.2\n"
            "m: satisfied so far (t=0.2..0.2, still running)\n");
  EXPECT_EQ(reportOf(run("G (alarm -> F goal)", ""), "m"),
            "  ok   grid: 2 events follow the grid rules\n"
            "  ok   G (alarm -> F goal): never triggered\n"
            "m: satisfied so far (t=0.0..0.0, still running)\n");
}

TEST(MissionCheck, ReactionListsAtMostFiveTriggers) {
  std::string body;
  for (int i = 1; i <= 8; ++i) {
    body += R"J({"t":)J" + std::to_string(i) + R"J(,"ev":"input","name":"alarm","value":true})J" "\n";
    body += R"J({"t":)J" + std::to_string(i) + R"J(.5,"ev":"input","name":"alarm","value":false})J" "\n";
  }
  body += R"J({"t":9,"ev":"emit","event":"beep"})J" "\n";
  body += R"J({"t":10,"ev":"input","name":"alarm","value":true})J" "\n";
  EXPECT_EQ(reportOf(run("G (alarm -> F beep)", body), "m"),
            "  ok   grid: 2 events follow the grid rules\n"
            "  open G (alarm -> F beep): alarm at t=1.0 answered at t=9.0; alarm at t=2.0 answered at t=9.0; "
            "alarm at t=3.0 answered at t=9.0; alarm at t=4.0 answered at t=9.0; alarm at t=5.0 answered at t=9.0; "
            "and 4 more (1 pending)\n"
            "m: satisfied so far (t=0.0..10.0, still running)\n");
}

// ---- Windows ---------------------------------------------------------------------

TEST(MissionCheck, WindowsSeparateMissions) {
  // m1 keeps R out of the top row until its done line at 1; m2 then leads it
  // there. An event at t=1 written after m1's done line is not m1's.
  std::string text = kWorld + missionLine("m1", "G !top & G !beep") + missionLine("m2", "F top") +
      R"J({"t":0,"ev":"start","mission":"m1"})J" "\n"
      R"J({"t":0,"ev":"cell","robot":"R","cell":[3,3]})J" "\n"
      R"J({"t":0,"ev":"move","robot":"R","from":[3,3],"to":[2,3]})J" "\n"
      R"J({"t":1,"ev":"cell","robot":"R","cell":[2,3]})J" "\n"
      R"J({"t":1,"ev":"done","mission":"m1","cycles":0})J" "\n"
      R"J({"t":1,"ev":"start","mission":"m2"})J" "\n"
      R"J({"t":1,"ev":"emit","event":"beep"})J" "\n"
      R"J({"t":1,"ev":"move","robot":"R","from":[2,3],"to":[1,3]})J" "\n"
      R"J({"t":2,"ev":"cell","robot":"R","cell":[1,3]})J" "\n"
      R"J({"t":2,"ev":"done","mission":"m2","cycles":0})J" "\n";
  std::vector<TraceEvent> events = eventsOf(text);
  EXPECT_EQ(checkMission(events, "m1").text(),
            "  ok   grid: 4 events follow the grid rules\n"
            "  ok   G !top: held over 2 observations\n"
            "  ok   G !beep: held over 2 observations\n"
            "m1: satisfied (t=0.0..1.0, done)\n");
  EXPECT_EQ(checkMission(events, "m2").text(),
            "  ok   grid: 6 events follow the grid rules\n"
            "  ok   F top: witnessed at t=2.0\n"
            "m2: satisfied (t=1.0..2.0, done)\n");
}

TEST(MissionCheck, AWindowEndsAtTheNextStart) {
  std::string text = kWorld + missionLine("m1", "F goal") + missionLine("m2", "G !goal") +
      R"J({"t":0,"ev":"start","mission":"m1"})J" "\n"
      R"J({"t":0,"ev":"cell","robot":"R","cell":[3,3]})J" "\n"
      R"J({"t":0.5,"ev":"start","mission":"m2"})J" "\n"
      R"J({"t":0.5,"ev":"move","robot":"R","from":[3,3],"to":[3,4]})J" "\n"
      R"J({"t":1.5,"ev":"cell","robot":"R","cell":[3,4]})J" "\n";
  std::vector<TraceEvent> events = eventsOf(text);
  EXPECT_EQ(checkMission(events, "m1").text(),
            "  ok   grid: 2 events follow the grid rules\n"
            "  open F goal: not yet witnessed\n"
            "m1: satisfied so far (t=0.0..0.0, ended by the start of m2)\n");
  EXPECT_EQ(checkMission(events, "m2").text(),
            "  ok   grid: 4 events follow the grid rules\n"
            "  FAIL G !goal: violated at t=1.5: R in (3,4), goal true (1 of 2 observations)\n"
            "m2: VIOLATED (t=0.5..1.5, still running)\n");
}

TEST(MissionCheck, TheLatestRunIsChecked) {
  std::string text = run("F goal", kToGoal + kDone) +
      R"J({"t":1,"ev":"start","mission":"m"})J" "\n"
      R"J({"t":1,"ev":"move","robot":"R","from":[3,4],"to":[3,3]})J" "\n"
      R"J({"t":2,"ev":"cell","robot":"R","cell":[3,3]})J" "\n";
  EXPECT_EQ(reportOf(text, "m"),
            "  ok   grid: 6 events follow the grid rules\n"
            "  ok   F goal: witnessed at t=1.0\n"
            "m: satisfied so far (t=1.0..2.0, still running)\n");
}

// ---- Runs that stop without success ------------------------------------------

const std::string kHalfWay =
    R"J({"t":0,"ev":"move","robot":"R","from":[3,3],"to":[3,2]})J" "\n"
    R"J({"t":1,"ev":"cell","robot":"R","cell":[3,2]})J" "\n";

TEST(MissionCheck, AFailedRunIsNeverSatisfiedSoFar) {
  const std::string stop =
      R"J({"t":1,"ev":"failed","mission":"m","reason":"unrealizable after obstacle (3,4)","after_change":true})J" "\n";
  CheckReport r = checkMission(eventsOf(run("G !RZ & F goal", kHalfWay + stop)), "m");
  EXPECT_EQ(r.verdict, MissionVerdict::Failed);
  EXPECT_TRUE(r.passed());   // a change caused it
  EXPECT_EQ(r.text(),
            "  ok   grid: 4 events follow the grid rules\n"
            "  ok   G !RZ: held over 2 observations\n"
            "  open F goal: not yet witnessed\n"
            "m: FAILED (t=0.0..1.0, failed: unrealizable after obstacle (3,4))\n");
}

TEST(MissionCheck, AFailureWithNoChangeBehindItDoesNotPass) {
  const std::string stop = R"J({"t":1,"ev":"failed","mission":"m","reason":"its tree returned failure"})J" "\n";
  CheckReport r = checkMission(eventsOf(run("F goal", kHalfWay + stop)), "m");
  EXPECT_EQ(r.verdict, MissionVerdict::Failed);
  EXPECT_FALSE(r.passed());
  EXPECT_FALSE(checkTrace(parseTraceText(run("F goal", kHalfWay + stop)), "t").ok);
}

TEST(MissionCheck, AStoppedRunThatBrokeAConjunctIsViolated) {
  const std::string stop = R"J({"t":2,"ev":"cancelled","mission":"m","after_change":true})J" "\n";
  CheckReport r = checkMission(eventsOf(run("G !RZ & F goal", kThroughRZ + stop)), "m");
  EXPECT_EQ(r.verdict, MissionVerdict::Violated);
}

TEST(MissionCheck, ACancelledRunClosesItsWindow) {
  const std::string stop = R"J({"t":1,"ev":"cancelled","mission":"m","reason":"cancelled","after_change":true})J" "\n"
                           R"J({"t":1,"ev":"fact","fact":"late","value":true})J" "\n";
  CheckReport r = checkMission(eventsOf(run("G !late & F goal", kHalfWay + stop)), "m");
  EXPECT_EQ(r.verdict, MissionVerdict::Cancelled);
  EXPECT_TRUE(r.passed());
  EXPECT_EQ(r.text(),
            "  ok   grid: 4 events follow the grid rules\n"   // the lines of its window
            "  ok   G !late: held over 2 observations\n"
            "  open F goal: not yet witnessed\n"
            "m: cancelled (t=0.0..1.0, cancelled)\n");
}

TEST(MissionCheck, ARunStoppedAtTheTickCapSaysSo) {
  const std::string end = R"J({"t":1,"ev":"end","reason":"cap","ticks":10})J" "\n";
  EXPECT_EQ(reportOf(run("F goal", kHalfWay + end), "m"),
            "  ok   grid: 4 events follow the grid rules\n"
            "  open F goal: not yet witnessed\n"
            "m: satisfied so far (t=0.0..1.0, still running when the run stopped at the tick cap)\n");
}

TEST(MissionCheck, GridViolationsFailTheMission) {
  std::string body = R"J({"t":0,"ev":"move","robot":"R","from":[3,3],"to":[3,4]})J" "\n"
                     R"J({"t":1,"ev":"cell","robot":"R","cell":[2,4]})J" "\n"
                     R"J({"t":1.05,"ev":"emit","event":"x"})J" "\n";
  CheckReport r = checkMission(eventsOf(run("F true", body)), "m");
  EXPECT_EQ(r.verdict, MissionVerdict::Violated);
  EXPECT_EQ(r.text(),
            "  FAIL grid: line 6: R arrives in (2,4), but its move from (3,3) goes to (3,4) (and 1 more)\n"
            "  ok   F true: witnessed at t=0.0\n"
            "m: VIOLATED (t=0.0..1.1, still running)\n");
  CheckRequest noGrid;
  noGrid.mission = "m";
  noGrid.gridRules = false;
  EXPECT_EQ(checkMission(eventsOf(run("F true", body)), noGrid).text(),
            "  ok   F true: witnessed at t=0.0\n"
            "m: satisfied so far (t=0.0..1.1, still running)\n");
}

// ---- Missions that cannot be checked ----------------------------------------------

TEST(MissionCheck, NotStartedAndNotDeclared) {
  std::string text = kWorld + missionLine("m", "F goal");
  CheckReport r = checkMission(eventsOf(text), "m");
  EXPECT_EQ(r.verdict, MissionVerdict::NotStarted);
  EXPECT_FALSE(r.passed());
  EXPECT_EQ(r.formula, "F goal");
  EXPECT_EQ(r.text(), "m: not started\n");
  EXPECT_EQ(reportOf(text, "other"), "other: no mission of that name in the trace\n");
  EXPECT_EQ(reportOf(kWorld + R"J({"t":0,"ev":"start","mission":"m"})J" "\n", "m"),
            "m: no mission of that name in the trace (started on line 2 with no mission line before)\n");
}

TEST(MissionCheck, UnreadableFormulas) {
  CheckReport bad = checkMission(eventsOf(run("G (", "")), "m");
  EXPECT_EQ(bad.verdict, MissionVerdict::Unreadable);
  EXPECT_EQ(bad.problem.rfind("formula 'G (' does not parse: ", 0), 0u) << bad.problem;
  CheckReport outside = checkMission(eventsOf(run("F G goal", "")), "m");
  EXPECT_EQ(outside.verdict, MissionVerdict::Unreadable);
  EXPECT_EQ(outside.problem.rfind("formula 'F G goal' is outside the fragment: ", 0), 0u) << outside.problem;
  EXPECT_EQ(outside.text(), "  FAIL " + outside.problem + "\nm: cannot be checked\n");
}

// ---- Whole traces ------------------------------------------------------------------

TEST(TraceCheck, AFileWithTwoRuns) {
  std::string path = std::string(CHECK_TEST_TMP) + "/two_runs.jsonl";
  {
    std::ofstream out(path);
    out << run("G !RZ & F goal", kToGoal + kDone) << R"J({"t":1,"ev":"mission","name":"p","formula":"GF goal"})J" "\n"
        << R"J({"t":1,"ev":"start","mission":"p"})J" "\n";
  }
  std::string report;
  EXPECT_TRUE(checkTraceFile(path, report));
  EXPECT_EQ(report,
            path + ": 9 events\n"
            "  ok   grid: 4 events follow the grid rules\n"
            "  ok   G !RZ: held over 2 observations\n"
            "  ok   F goal: witnessed at t=1.0\n"
            "m: satisfied (t=0.0..1.0, done)\n"
            "  ok   GF goal: witnessed once (at t=1.0)\n"
            "p: satisfied so far (t=1.0..1.0, still running)\n" +
            path + ": ok\n");
}

TEST(TraceCheck, AViolatedRunFailsTheTrace) {
  TraceCheckResult r = checkTrace(parseTraceText(run("G !RZ", kThroughRZ) +
                                                 R"J({"t":3,"ev":"collision","robot":"R","with":"wall"})J" "\n"),
                                  "<trace>");
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.report,
            "<trace>: 11 events\n"
            "  FAIL grid: line 11: collision: R touched wall\n"
            "  FAIL G !RZ: violated at t=2.0: R in (1,3), RZ true (1 of 4 observations)\n"
            "m: VIOLATED (t=0.0..3.0, still running)\n"
            "<trace>: FAILED\n");
}

TEST(TraceCheck, MalformedTracesAreNotCheckedFurther) {
  TraceCheckResult r = checkTrace(parseTraceText(run("G !RZ", "{\"t\":1,\"ev\":\"cell\"}\n{oops\n")), "run.jsonl");
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.errors.size(), 2u);
  EXPECT_EQ(r.report,
            "run.jsonl: 4 events\n"
            "run.jsonl:5: error: cell: missing field 'robot'\n"
            "run.jsonl:6: error: not valid JSON (at byte 2)\n"
            "run.jsonl: FAILED (malformed trace, not checked further)\n");
  std::string report;
  EXPECT_FALSE(checkTraceFile("/nonexistent/x.jsonl", report));
  EXPECT_EQ(report,
            "/nonexistent/x.jsonl: 0 events\n"
            "/nonexistent/x.jsonl: error: cannot open trace file '/nonexistent/x.jsonl'\n"
            "/nonexistent/x.jsonl: FAILED (malformed trace, not checked further)\n");
}

TEST(TraceCheck, AStartWithoutAMissionFailsTheTrace) {
  TraceCheckResult r = checkTrace(parseTraceText(kWorld + R"J({"t":0,"ev":"start","mission":"m"})J" "\n"), "<t>");
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.report,
            "<t>: 2 events\n"
            "  ok   grid: 1 event follows the grid rules\n"
            "m: no mission of that name in the trace (started on line 2 with no mission line before)\n"
            "<t>: FAILED\n");
}

}  // namespace
}  // namespace btsynth::check

namespace btsynth::check {
namespace {

// ---- Lassos (issue 15: a counter-strategy's losing run) ----------------------

// (3,3) -> (3,4) -> (3,3), then the run from t=0 repeats for ever.
const std::string kBackAndForth =
    R"J({"t":0,"ev":"move","robot":"R","from":[3,3],"to":[3,4],"intended":[3,4]})J" "\n"
    R"J({"t":1,"ev":"cell","robot":"R","cell":[3,4]})J" "\n"
    R"J({"t":1,"ev":"move","robot":"R","from":[3,4],"to":[3,3],"intended":[3,3]})J" "\n"
    R"J({"t":2,"ev":"cell","robot":"R","cell":[3,3]})J" "\n"
    R"J({"t":2,"ev":"loop","from":0})J" "\n";

TEST(MissionCheck, LassoDecidesReachAndRecurrence) {
  // goal (3,4) is visited inside the repeating part: G F holds, and F too.
  EXPECT_EQ(reportOf(run("G F goal & F goal", kBackAndForth), "m"),
            "  ok   grid: 6 events follow the grid rules\n"
            "  ok   G F goal: witnessed 1 time in the part that repeats from t=0.0\n"
            "  ok   F goal: witnessed at t=1.0\n"
            "m: satisfied (t=0.0..2.0, repeating from t=0.0 for ever)\n");
  // RZ (1,3) is never visited: F fails, for ever.
  CheckReport r = checkMission(eventsOf(run("F RZ", kBackAndForth)), "m");
  EXPECT_EQ(r.verdict, MissionVerdict::Violated);
  EXPECT_EQ(r.conjuncts.at(0).line(), "  FAIL F RZ: never witnessed: the run repeats from t=0.0 for ever");
}

TEST(MissionCheck, LassoGfOnlyBeforeTheLoopFails) {
  // goal is visited at t=1, but the part that repeats (from t=2) stays in (3,3).
  const std::string body = kToGoal +
      R"J({"t":1,"ev":"move","robot":"R","from":[3,4],"to":[3,3],"intended":[3,3]})J" "\n"
      R"J({"t":2,"ev":"cell","robot":"R","cell":[3,3]})J" "\n"
      R"J({"t":2.1,"ev":"loop","from":2})J" "\n";
  CheckReport r = checkMission(eventsOf(run("G F goal", body)), "m");
  EXPECT_EQ(r.verdict, MissionVerdict::Violated);
  EXPECT_EQ(r.conjuncts.at(0).line(),
            "  FAIL G F goal: not witnessed in the part that repeats for ever (from t=2.0), only 1 time before it");
}

TEST(MissionCheck, ALoopThatDoesNotCloseIsAGridViolation) {
  // The run ends in (3,4) but says the state of t=0 (in (3,3)) repeats.
  const std::string body = kToGoal + R"J({"t":1,"ev":"loop","from":0})J" "\n";
  CheckReport r = checkMission(eventsOf(run("G F goal", body)), "m");
  EXPECT_EQ(r.verdict, MissionVerdict::Violated);
  ASSERT_EQ(r.gridViolations.size(), 1u);
  EXPECT_EQ(r.gridViolations[0].message, "loop: the state at t=1.0 is not the state at t=0.0 that it says repeats");
}

}  // namespace
}  // namespace btsynth::check
