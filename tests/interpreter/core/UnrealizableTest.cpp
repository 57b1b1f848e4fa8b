// SPDX-License-Identifier: GPL-3.0-or-later
// GetWinningRegion's verdicts (Algorithm 9) through the session: the
// "UNREALIZABLE: ..." line names the reason in cells and names, and an
// unrealizable mission is not queued. Each reason's exact text is pinned
// once, by its golden case tests/golden/errors/unrealizable_*; the cases
// here are the ones no golden case shows.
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

// Two zones that only together cut every way are both named.
TEST(Unrealizable, TwoZonesTogether) {
  expectUnrealizable(runMission("world 3 by 3\nregion RZ1 = (1,2)\nregion RZ2 = (2,2)..(3,2)\nregion goal = (2,3)\n"
                                "robot R at (2,1)\n",
                                "G !RZ1 & G !RZ2 & F goal"),
                     "MoveTo(goal): goal cannot be reached from (2,1): every way is cut by RZ1 at (1,2) and RZ2 at "
                     "(2,2), (3,2)");
}

// A corridor (row 2; row 1 is a wall) above a zone (3,3): the zone alone
// does not wall the goal off. With a slippery cell at (2,3) it would (the
// kind of errors/unrealizable_safe_slippery, whose reason names the slip).
TEST(Unrealizable, TheZoneBesideTheCorridorAloneDoesNotBlockIt) {
  auto r = runMission("world 3 by 5\nobstacle (1,1)..(1,5)\nregion RZ1 = (3,3)\nregion goal = (2,5)\nrobot R at (2,1)\n",
                      "G !RZ1 & F at(R, goal)");
  ASSERT_EQ(r.status, RunStatus::Ok) << r.err;
  EXPECT_TRUE(r.linesStarting("UNREALIZABLE: ").empty());
  EXPECT_TRUE(r.hasLine("  winning set: 9 of 10 free cells; realizable from (2,1)"));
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
