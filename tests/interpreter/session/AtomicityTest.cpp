// SPDX-License-Identifier: GPL-3.0-or-later
// A statement that fails changes nothing: the same session, fed the way the
// prompt feeds it (one entry at a time), shows the state before the failure.
#include <gtest/gtest.h>

#include <sstream>

#include "interpreter/session/Session.h"
#include "lang/Source.h"

namespace btsynth::interp {
namespace {

struct Prompt {
  std::ostringstream out, err;
  Session session{SessionOptions{}, out, err};
  RunStatus enter(const std::string& text) {
    out.str("");
    err.str("");
    return session.runSource(lang::SourceBuffer("<stdin>", text));
  }
};

const char* kWorld =
    "world 4 by 4\nobstacle (2,2)\nregion goal = (4,4)\nrobot R at (1,1)\n"
    "action MoveTo(p) pre - eff at(R, p)\n";

TEST(Atomicity, FailedObstacleLeavesTheWorldAlone) {
  Prompt p;
  ASSERT_EQ(p.enter(kWorld), RunStatus::Ok) << p.err.str();
  ASSERT_EQ(p.enter("show world"), RunStatus::Ok);
  const std::string before = p.out.str();
  // The second cell is outside the grid: the first must not be added either.
  EXPECT_EQ(p.enter("obstacle (3,3) (9,9)"), RunStatus::Error);
  EXPECT_NE(p.err.str().find("<stdin>:1:16: error: cell (9,9) is outside the 4 by 4 grid"), std::string::npos)
      << p.err.str();
  ASSERT_EQ(p.enter("show world"), RunStatus::Ok);
  EXPECT_EQ(p.out.str(), before);
}

TEST(Atomicity, FailedRobotAndMissionLeaveNoTrace) {
  Prompt p;
  ASSERT_EQ(p.enter("world 4 by 4\nobstacle (2,2)\nregion goal = (4,4)\n"), RunStatus::Ok);
  EXPECT_EQ(p.enter("robot R at (2,2)"), RunStatus::Error);   // inside the obstacle
  EXPECT_EQ(p.enter("robot R at (1,1)"), RunStatus::Ok) << p.err.str();   // the name is still free
  ASSERT_EQ(p.enter("action MoveTo(p) pre - eff at(R, p)"), RunStatus::Ok);
  EXPECT_EQ(p.enter("mission m: F G at(R, goal)"), RunStatus::Error);     // outside the fragment
  EXPECT_EQ(p.enter("mission m: F at(R, goal)"), RunStatus::Ok) << p.err.str();
  ASSERT_EQ(p.enter("show missions"), RunStatus::Ok);
  EXPECT_EQ(p.out.str(), "missions:\n  m  queued  F at(R, goal)\n");
}

TEST(Atomicity, TheSessionGoesOnAfterEveryError) {
  Prompt p;
  EXPECT_EQ(p.enter("robot R at (1,1)"), RunStatus::Error);                // before `world`
  EXPECT_EQ(p.enter("world 3 by"), RunStatus::Error);                      // syntax
  EXPECT_EQ(p.enter(std::string("\x01\xff garbage", 10)), RunStatus::Error);
  EXPECT_EQ(p.enter(kWorld), RunStatus::Ok) << p.err.str();
  EXPECT_EQ(p.enter("mission m: F at(R, goal)\nrun"), RunStatus::Ok);
  EXPECT_NE(p.out.str().find("m done"), std::string::npos) << p.out.str();
}

// A refused cancel changes nothing, not even the re-plan a change made just
// before it while the robot was on its way (found by review: the robot went
// on with the old strategy, through the zone's new cell).
TEST(Atomicity, ARefusedCancelKeepsTheRunningMissionsReplan) {
  Prompt p;
  ASSERT_EQ(p.enter("world 3 by 5\nregion RZ = (3,1)\nregion T = (1,5)\nregion S = (1,2)\nregion T2 = (3,5)\n"
                    "robot R at (1,1)\naction MoveTo(p) pre - eff at(R, p)\nmission m: G !RZ & F T\nrun 0.5 s\n"
                    "mission q: G !S & F T2\nregion RZ = (1,4)\n"),
            RunStatus::Ok)
      << p.err.str();
  EXPECT_EQ(p.enter("cancel m"), RunStatus::Error);
  EXPECT_NE(p.err.str().find("would make the queued mission q unrealizable"), std::string::npos) << p.err.str();
  ASSERT_EQ(p.enter("run"), RunStatus::Ok) << p.err.str();
  ASSERT_EQ(p.enter("check m"), RunStatus::Ok) << p.err.str();
  EXPECT_NE(p.out.str().find("m: satisfied"), std::string::npos) << p.out.str();
}

}  // namespace
}  // namespace btsynth::interp
