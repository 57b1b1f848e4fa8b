// SPDX-License-Identifier: GPL-3.0-or-later
// GetWinningRegion's verdicts (Algorithm 9) through the session: the
// "UNREALIZABLE: ..." line names the reason in cells and names, and an
// unrealizable mission is not queued.
#include <gtest/gtest.h>

#include "CoreTestUtil.h"

namespace btsynth::interp::test {
namespace {

using Lines = std::vector<std::string>;

const char* kMoveTo = "action MoveTo(p)  pre -  eff at(R, p)\n";

SessionRun runMission(const std::string& world, const std::string& mission) {
  return runSession(world + kMoveTo + "mission m: " + mission + "\nrun\n");
}

void expectUnrealizable(const SessionRun& r, const std::string& reason) {
  ASSERT_EQ(r.status, RunStatus::Ok) << r.err;
  EXPECT_EQ(r.linesStarting("UNREALIZABLE: "), (Lines{"UNREALIZABLE: " + reason}));
  EXPECT_TRUE(r.hasLine("  not queued: it will not run"));
  EXPECT_TRUE(r.hasLine("nothing to run: no mission is queued or running"));
}

// samples/unrealizable.bts: the target corner is walled in.
TEST(Unrealizable, WalledInTarget) {
  expectUnrealizable(runMission("world 5 by 5\nobstacle (1,4) (2,4) (2,5)\nregion goal = (1,5)\nrobot R at (5,1)\n",
                                "F at(R, goal)"),
                     "MoveTo(goal): goal cannot be reached from (5,1): obstacles wall it off");
}

TEST(Unrealizable, TargetInsideAnObstacle) {
  expectUnrealizable(runMission("world 3 by 3\nobstacle (1,3)\nregion goal = (1,3)\nrobot R at (3,1)\n", "F goal"),
                     "MoveTo(goal): goal cannot be reached: every cell of it is blocked by an obstacle");
}

// The only way from the left half to the right passes the restricted zone.
TEST(Unrealizable, EveryWayPassesTheRestrictedZone) {
  expectUnrealizable(runMission("world 3 by 5\nobstacle (1,3) (3,3)\nregion RZ1 = (2,3)\nregion goal = (2,5)\n"
                                "robot R at (2,1)\n",
                                "G !RZ1 & F at(R, goal)"),
                     "MoveTo(goal): goal cannot be reached from (2,1) inside the safe set: every way passes RZ1 or "
                     "an obstacle");
}

// Two zones that only together cut every way are both named.
TEST(Unrealizable, TwoZonesTogether) {
  expectUnrealizable(runMission("world 3 by 3\nregion RZ1 = (1,2)\nregion RZ2 = (2,2)..(3,2)\nregion goal = (2,3)\n"
                                "robot R at (2,1)\n",
                                "G !RZ1 & G !RZ2 & F goal"),
                     "MoveTo(goal): goal cannot be reached from (2,1) inside the safe set: every way passes RZ1 or "
                     "RZ2 or an obstacle");
}

TEST(Unrealizable, RobotStartsInAForbiddenRegion) {
  expectUnrealizable(runMission("world 3 by 3\nregion Z = (2,2)\nregion goal = (1,1)\nrobot R at (2,2)\n",
                                "G !Z & F at(R, goal)"),
                     "the robot starts in (2,2), outside the safe set of G !Z");
}

TEST(Unrealizable, TargetInsideAForbiddenRegion) {
  expectUnrealizable(runMission("world 3 by 3\nregion Z = (1,1)\nrobot R at (3,3)\n", "G !Z & F Z"),
                     "MoveTo(Z): Z cannot be reached: it lies outside the safe set of G !Z");
}

// The only corridor (row 2; row 1 is a wall) has a slippery cell (2,3)
// above the restricted zone (3,3); the way below is the zone itself. A
// slip at (2,3) may end in RZ1, so no way is safe — but RZ1 alone does not
// wall the goal off: without the slip the corridor would do. The reason
// must name the slippery cell, not claim that every way passes RZ1.
TEST(Unrealizable, SlipperyCellNextToTheZoneOnTheOnlyCorridor) {
  expectUnrealizable(runMission("world 3 by 5\nobstacle (1,1)..(1,5)\nregion RZ1 = (3,3)\nregion goal = (2,5)\n"
                                "slippery (2,3)\nrobot R at (2,1)\n",
                                "G !RZ1 & F at(R, goal)"),
                     "MoveTo(goal): goal cannot be reached from (2,1) inside the safe set: every way crosses a "
                     "slippery cell that may slide out of it");
  // Without the slippery cell the corridor is safe.
  auto r = runMission("world 3 by 5\nobstacle (1,1)..(1,5)\nregion RZ1 = (3,3)\nregion goal = (2,5)\nrobot R at (2,1)\n",
                      "G !RZ1 & F at(R, goal)");
  ASSERT_EQ(r.status, RunStatus::Ok) << r.err;
  EXPECT_TRUE(r.linesStarting("UNREALIZABLE: ").empty());
  EXPECT_TRUE(r.hasLine("  winning set: 9 of 10 free cells; realizable from (2,1)"));
}

// A slippery corridor cell with walls on both sides may slide back for
// ever: not even without zones can the robot be sure to get through.
TEST(Unrealizable, SlipperyCorridorCellSlidesBack) {
  expectUnrealizable(runMission("world 3 by 5\nobstacle (1,1)..(1,5) (3,1)..(3,2) (3,4)..(3,5)\nregion goal = (2,5)\n"
                                "slippery (2,3)\nrobot R at (2,1)\n",
                                "F at(R, goal)"),
                     "MoveTo(goal): goal cannot be reached from (2,1): every way crosses a slippery cell that may "
                     "slide off it");
}

// A realizable mission reports its winning set and is queued.
TEST(Unrealizable, RealizableIsQueued) {
  auto r = runSession(std::string("world 3 by 3\nobstacle (2,2)\nregion goal = (1,3)\nrobot R at (3,1)\n") + kMoveTo +
                      "mission m: F goal\n");
  ASSERT_EQ(r.status, RunStatus::Ok) << r.err;
  EXPECT_TRUE(r.hasLine("  winning set: 8 of 8 free cells; realizable from (3,1)"));
  EXPECT_TRUE(r.hasLine("  queued: runs next"));
}

}  // namespace
}  // namespace btsynth::interp::test
