// SPDX-License-Identifier: GPL-3.0-or-later
// The rules of environment agents (issue 12; docs/trace-check.md, "Agents"),
// one hand-written trace per rule: kept, and broken with the exact message.
// A 3 by 4 world with 8 moves, the robot R and the agent B (both 0.3 m).
#include "CheckTestUtil.h"

namespace btsynth::check {
namespace {

using test::gridViolationsOf;
using Lines = std::vector<std::string>;

// The world line, with B starting in (r, c).
std::string agentWorld(int r, int c) {
  return R"J({"t":0,"ev":"world","rows":3,"cols":4,"cell":1.0,"moves":8,"blocked":[[2,2]],)J"
         R"J("regions":{"yard":[[3,2],[3,3],[3,4]]},"slippery":[],)J"
         R"J("tick":0.1,"inputs":[],"robots":[{"name":"R","radius":0.3,"speed":1.0}],)J"
         R"J("agents":[{"name":"B","cell":[)J" + std::to_string(r) + "," + std::to_string(c) +
         R"J(],"radius":0.3,"moves":8,"every":1}]})J" "\n";
}
const std::string kAgentWorld = agentWorld(3, 4);

std::string line(const std::string& json) { return json + "\n"; }
std::string robotAt(double t, int r, int c) {
  return line(R"({"t":)" + std::to_string(t) + R"(,"ev":"cell","robot":"R","cell":[)" + std::to_string(r) + "," +
              std::to_string(c) + "]}");
}
std::string agentAt(double t, int r, int c, const std::string& name = "B") {
  return line(R"({"t":)" + std::to_string(t) + R"(,"ev":"cell","agent":")" + name + R"(","cell":[)" +
              std::to_string(r) + "," + std::to_string(c) + "]}");
}
std::string move(double t, int r, int c, int r2, int c2) {
  return line(R"({"t":)" + std::to_string(t) + R"(,"ev":"move","robot":"R","from":[)" + std::to_string(r) + "," +
              std::to_string(c) + "],\"to\":[" + std::to_string(r2) + "," + std::to_string(c2) + "]}");
}
// The robot's step from (r,c) to (r2,c2) and the agent's, in one second.
std::string step(double t, int r, int c, int r2, int c2) { return move(t, r, c, r2, c2) + robotAt(t + 1, r2, c2); }

const std::string kStart = kAgentWorld + robotAt(0, 1, 1) + agentAt(0, 3, 4);

TEST(AgentRules, AStepApartKeepsThem) {
  EXPECT_EQ(gridViolationsOf(kStart + step(0, 1, 1, 1, 2) + agentAt(1, 3, 3) + step(1, 1, 2, 1, 3)), Lines{});
}

TEST(AgentRules, TheAgentStepsOntoTheRobot) {
  EXPECT_EQ(gridViolationsOf(kStart + step(0, 1, 1, 1, 2) + agentAt(1, 2, 3) + agentAt(2, 1, 2)),
            Lines{"line 7: R meets the agent B in (1,2)"});
}

TEST(AgentRules, TheRobotStepsOntoTheAgent) {
  // B at (2,3), R steps (1,2) -> (2,3) while B waits: judged once the trace moves on.
  EXPECT_EQ(gridViolationsOf(kStart + agentAt(0.5, 2, 3) + step(1, 1, 1, 1, 2) + step(2, 1, 2, 2, 3) +
                             robotAt(5, 2, 3)),
            Lines{"line 8: R meets the agent B in (2,3)"});
}

TEST(AgentRules, CrossingDiagonalsTouch) {
  // R (1,3) -> (2,4) and B (2,3) -> (1,4): the centres meet half way.
  EXPECT_EQ(gridViolationsOf(agentWorld(2, 3) + robotAt(0, 1, 3) + agentAt(0, 2, 3) + step(0, 1, 3, 2, 4) + agentAt(1, 1, 4)),
            Lines{"line 6: collision: R moving (1,3) -> (2,4) touches the agent B moving (2,3) -> (1,4)"});
}

TEST(AgentRules, PassingADiagonalNeighbourTouchesWhenWide) {
  // R (1,3) -> (2,4) passes B standing at (1,4) at 0.71 m: free with 0.3 + 0.3 m,
  // a touch with 0.45 + 0.45 m.
  const std::string trace = robotAt(0, 1, 3) + agentAt(0, 1, 4) + step(0, 1, 3, 2, 4) + robotAt(3, 2, 4);
  EXPECT_EQ(gridViolationsOf(agentWorld(1, 4) + trace), Lines{});
  std::string wide = agentWorld(1, 4);
  wide.replace(wide.find("\"radius\":0.3"), 12, "\"radius\":0.45");
  wide.replace(wide.find("\"radius\":0.3"), 12, "\"radius\":0.45");
  EXPECT_EQ(gridViolationsOf(wide + trace),
            Lines{"line 5: collision: R moving (1,3) -> (2,4) touches the agent B staying in (1,4)"});
}

TEST(AgentRules, TheAgentJumps) {
  EXPECT_EQ(gridViolationsOf(kStart + agentAt(1, 1, 4)),
            Lines{"line 4: the agent B moves from (3,4) to (1,4), which is not a 8-neighbour"});
}

TEST(AgentRules, TheAgentLeavesItsRegion) {
  std::string boxed = kAgentWorld;
  boxed.replace(boxed.find("\"every\":1}"), 10, "\"every\":1,\"region\":\"yard\"}");
  EXPECT_EQ(gridViolationsOf(boxed + robotAt(0, 1, 1) + agentAt(0, 3, 4) + agentAt(1, 2, 4)),
            Lines{"line 4: the agent B leaves its region yard for (2,4)"});
}

TEST(AgentRules, AnUnknownAgent) {
  EXPECT_EQ(gridViolationsOf(kStart + agentAt(1, 3, 3, "C")),
            Lines{"line 4: the agent C is not in the world line's agents"});
}

TEST(AgentRules, TheAgentStepsWhileTheRobotIsBetweenCells) {
  EXPECT_EQ(gridViolationsOf(kStart + move(0, 1, 1, 1, 2) + agentAt(0.5, 3, 3)),
            Lines{"line 5: the agent B steps while R is between cells (out of step)"});
}

TEST(AgentRules, TheAgentMovesTwiceAtOneInstant) {
  // A two-cell jump written as two one-cell lines at one t (found in review).
  EXPECT_EQ(gridViolationsOf(kStart + agentAt(1, 3, 3) + agentAt(1, 3, 2)),
            Lines{"line 5: the agent B moves twice at t=1.0"});
}

TEST(AgentRules, TheAgentStartsWhereTheWorldLineSays) {
  EXPECT_EQ(gridViolationsOf(kAgentWorld + robotAt(0, 1, 1) + agentAt(0, 3, 3)),
            Lines{"line 3: the agent B is first in (3,3), but the world line starts it in (3,4)"});
}

TEST(AgentRules, TheRobotPlacedOnTheAgentMeetsIt) {
  EXPECT_EQ(gridViolationsOf(kStart + kAgentWorld + robotAt(1, 3, 4)), Lines{"line 5: R meets the agent B in (3,4)"});
}

// Atoms that read the agent (docs/trace-check.md): near(R, B) a king's move
// apart or in one cell, meets(R, B) in one cell, at(B, p) its cell.
std::string missionRun(const std::string& formula, const std::string& body) {
  return kAgentWorld +
         R"J({"t":0,"ev":"mission","name":"m","formula":")J" + formula + R"J(","status":"synthesized","bt_nodes":3})J" "\n" +
         R"J({"t":0,"ev":"start","mission":"m"})J" "\n" + robotAt(0, 1, 1) + agentAt(0, 3, 4) + body;
}

TEST(AgentRules, NearIsAKingsMoveApart) {
  // B steps (3,4) -> (3,3) -> (2,3): a king's move from R at (1,2) only at the end.
  const std::string body = step(0, 1, 1, 1, 2) + agentAt(1, 3, 3) + agentAt(2, 2, 3);
  const std::string report = test::reportOf(missionRun("G !near(R, B)", body), "m");
  EXPECT_NE(report.find("FAIL G !near(R, B): violated at t=2.0: R in (1,2), B in (2,3), near(R, B) true"), std::string::npos) << report;
  EXPECT_NE(test::reportOf(missionRun("G !meets(R, B)", body), "m").find("ok   G !meets(R, B)"), std::string::npos);
}

TEST(AgentRules, AtReadsTheAgentsCell) {
  const std::string body = agentAt(1, 3, 3);
  const std::string report = test::reportOf(missionRun("F at(B, yard) & G at(B, (3,4))", body), "m");
  EXPECT_NE(report.find("ok   F at(B, yard): witnessed at t=0.0"), std::string::npos) << report;
  EXPECT_NE(report.find("FAIL G at(B, (3,4)): violated at t=1.0"), std::string::npos) << report;
}

}  // namespace
}  // namespace btsynth::check
