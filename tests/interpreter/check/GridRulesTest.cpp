// SPDX-License-Identifier: GPL-3.0-or-later
// The grid rules, one hand-written trace per rule: kept, and broken with
// the exact message.
#include "CheckTestUtil.h"

namespace btsynth::check {
namespace {

using test::gridViolationsOf;
using test::kWorld;
using Lines = std::vector<std::string>;

// R walks (3,3) -> (3,4) -> (2,4) in 1 s moves.
const std::string kWalk = kWorld +
    R"J({"t":0,"ev":"cell","robot":"R","cell":[3,3]})J" "\n"
    R"J({"t":0,"ev":"move","robot":"R","from":[3,3],"to":[3,4],"intended":[3,4]})J" "\n"
    R"J({"t":1,"ev":"cell","robot":"R","cell":[3,4]})J" "\n"
    R"J({"t":1.5,"ev":"move","robot":"R","from":[3,4],"to":[2,4],"intended":[2,4]})J" "\n"
    R"J({"t":2.5,"ev":"cell","robot":"R","cell":[2,4]})J" "\n";

TEST(GridRules, AValidWalkKeepsThem) {
  EXPECT_EQ(gridViolationsOf(kWalk), Lines{});
}

TEST(GridRules, MoveBeforeTheFirstCell) {
  EXPECT_EQ(gridViolationsOf(kWorld + R"J({"t":0,"ev":"move","robot":"R","from":[3,3],"to":[3,4]})J" "\n"),
            Lines{"line 2: R moves before its first cell event"});
}

TEST(GridRules, MoveBeforeAnyWorld) {
  EXPECT_EQ(gridViolationsOf(R"J({"t":0,"ev":"cell","robot":"R","cell":[3,3]})J" "\n"
                             R"J({"t":0,"ev":"move","robot":"R","from":[3,3],"to":[3,4]})J" "\n"),
            (Lines{"line 2: R moves before any world line",
                   "line 1: R is in (3,3), but the trace has no world line"}));
}

TEST(GridRules, CellsBeforeTheWorldAreCheckedAgainstIt) {
  // Facts and the first cell may be declared before the world line is written.
  EXPECT_EQ(gridViolationsOf(R"J({"t":0,"ev":"fact","fact":"at(O, (9,9))","value":true})J" "\n"
                             R"J({"t":0,"ev":"cell","robot":"R","cell":[2,2]})J" "\n" + kWorld),
            (Lines{"line 1: fact at(O, (9,9)) names (9,9), outside the 3 by 4 grid",
                   "line 2: R is in (2,2), which is blocked"}));
}

TEST(GridRules, MoveFromAnotherCell) {
  EXPECT_EQ(gridViolationsOf(kWorld +
                             R"J({"t":0,"ev":"cell","robot":"R","cell":[3,3]})J" "\n"
                             R"J({"t":0,"ev":"move","robot":"R","from":[3,2],"to":[3,1]})J" "\n"),
            Lines{"line 3: R departs (3,2), but it is in (3,3)"});
}

TEST(GridRules, MoveWhileMoving) {
  EXPECT_EQ(gridViolationsOf(kWorld +
                             R"J({"t":0,"ev":"cell","robot":"R","cell":[3,3]})J" "\n"
                             R"J({"t":0,"ev":"move","robot":"R","from":[3,3],"to":[3,4]})J" "\n"
                             R"J({"t":0.5,"ev":"move","robot":"R","from":[3,3],"to":[2,3]})J" "\n"),
            Lines{"line 4: R departs (3,3) while still moving from (3,3) to (3,4)"});
}

TEST(GridRules, DiagonalIsNotAFourNeighbour) {
  EXPECT_EQ(gridViolationsOf(kWorld +
                             R"J({"t":0,"ev":"cell","robot":"R","cell":[3,2]})J" "\n"
                             R"J({"t":0,"ev":"move","robot":"R","from":[3,2],"to":[2,3]})J" "\n"),
            Lines{"line 3: R moves from (3,2) to (2,3), which is not a 4-neighbour"});
}

TEST(GridRules, DiagonalIsAnEightNeighbour) {
  std::string world8 = kWorld;
  world8.replace(world8.find("\"moves\":4"), 9, "\"moves\":8");
  EXPECT_EQ(gridViolationsOf(world8 +
                             R"J({"t":0,"ev":"cell","robot":"R","cell":[3,2]})J" "\n"
                             R"J({"t":0,"ev":"move","robot":"R","from":[3,2],"to":[2,3]})J" "\n"
                             R"J({"t":1.4,"ev":"cell","robot":"R","cell":[2,3]})J" "\n"
                             R"J({"t":1.4,"ev":"move","robot":"R","from":[2,3],"to":[2,5]})J" "\n"),
            Lines{"line 5: R moves to (2,5), outside the 3 by 4 grid"});
}

TEST(GridRules, StayingPutIsNotAMove) {
  EXPECT_EQ(gridViolationsOf(kWorld +
                             R"J({"t":0,"ev":"cell","robot":"R","cell":[3,2]})J" "\n"
                             R"J({"t":0,"ev":"move","robot":"R","from":[3,2],"to":[3,2]})J" "\n"),
            Lines{"line 3: R moves from (3,2) to (3,2), which is not a 4-neighbour"});
}

TEST(GridRules, MoveOutsideTheGrid) {
  EXPECT_EQ(gridViolationsOf(kWorld +
                             R"J({"t":0,"ev":"cell","robot":"R","cell":[3,3]})J" "\n"
                             R"J({"t":0,"ev":"move","robot":"R","from":[3,3],"to":[4,3]})J" "\n"),
            Lines{"line 3: R moves to (4,3), outside the 3 by 4 grid"});
}

TEST(GridRules, MoveIntoABlockedCell) {
  EXPECT_EQ(gridViolationsOf(kWorld +
                             R"J({"t":0,"ev":"cell","robot":"R","cell":[3,2]})J" "\n"
                             R"J({"t":0,"ev":"move","robot":"R","from":[3,2],"to":[2,2]})J" "\n"
                             R"J({"t":1,"ev":"cell","robot":"R","cell":[2,2]})J" "\n"),
            Lines{"line 3: R moves to (2,2), which is blocked"});   // one message, not two
}

TEST(GridRules, IntendedMustBeToOffSlipperyCells) {
  EXPECT_EQ(gridViolationsOf(kWorld +
                             R"J({"t":0,"ev":"cell","robot":"R","cell":[3,3]})J" "\n"
                             R"J({"t":0,"ev":"move","robot":"R","from":[3,3],"to":[3,4],"intended":[2,3]})J" "\n"),
            Lines{"line 3: R was sent to (2,3) but moves to (3,4), and (3,3) is not slippery"});
}

TEST(GridRules, SlipperyCellsMayDivert) {
  std::string slip = kWorld +
      R"J({"t":0,"ev":"cell","robot":"R","cell":[3,1]})J" "\n"
      R"J({"t":0,"ev":"move","robot":"R","from":[3,1],"to":[2,1],"intended":[3,2]})J" "\n"
      R"J({"t":1,"ev":"cell","robot":"R","cell":[2,1]})J" "\n";
  EXPECT_EQ(gridViolationsOf(slip), Lines{});
  // The intended move must itself be a legal one.
  EXPECT_EQ(gridViolationsOf(kWorld +
                             R"J({"t":0,"ev":"cell","robot":"R","cell":[3,1]})J" "\n"
                             R"J({"t":0,"ev":"move","robot":"R","from":[3,1],"to":[2,1],"intended":[2,2]})J" "\n"),
            Lines{"line 3: R's intended move from (3,1) to (2,2), which is not a 4-neighbour"});
  EXPECT_EQ(gridViolationsOf(kWorld +
                             R"J({"t":0,"ev":"cell","robot":"R","cell":[3,1]})J" "\n"
                             R"J({"t":0,"ev":"move","robot":"R","from":[3,1],"to":[3,2],"intended":[4,1]})J" "\n"),
            Lines{"line 3: R's intended move to (4,1), outside the 3 by 4 grid"});
}

TEST(GridRules, ArrivalMustBeWhereTheMoveGoes) {
  EXPECT_EQ(gridViolationsOf(kWorld +
                             R"J({"t":0,"ev":"cell","robot":"R","cell":[3,3]})J" "\n"
                             R"J({"t":0,"ev":"move","robot":"R","from":[3,3],"to":[3,4]})J" "\n"
                             R"J({"t":1,"ev":"cell","robot":"R","cell":[2,3]})J" "\n"),
            Lines{"line 4: R arrives in (2,3), but its move from (3,3) goes to (3,4)"});
}

TEST(GridRules, NoCellWithoutAMove) {
  EXPECT_EQ(gridViolationsOf(kWorld +
                             R"J({"t":0,"ev":"cell","robot":"R","cell":[3,3]})J" "\n"
                             R"J({"t":0.5,"ev":"cell","robot":"R","cell":[3,3]})J" "\n"   // a repeat is harmless
                             R"J({"t":1,"ev":"cell","robot":"R","cell":[1,1]})J" "\n"),
            Lines{"line 4: R appears in (1,1) with no move (it is in (3,3))"});
}

TEST(GridRules, AWorldLineMayReplaceTheRobot) {
  EXPECT_EQ(gridViolationsOf(kWorld +
                             R"J({"t":0,"ev":"cell","robot":"R","cell":[3,3]})J" "\n" + kWorld +
                             R"J({"t":0,"ev":"cell","robot":"R","cell":[1,1]})J" "\n"
                             R"J({"t":0,"ev":"cell","robot":"R","cell":[1,2]})J" "\n"),
            Lines{"line 5: R appears in (1,2) with no move (it is in (1,1))"});
}

TEST(GridRules, FirstCellInsideAndFree) {
  EXPECT_EQ(gridViolationsOf(kWorld + R"J({"t":0,"ev":"cell","robot":"R","cell":[0,3]})J" "\n"),
            Lines{"line 2: R is in (0,3), outside the 3 by 4 grid"});
  EXPECT_EQ(gridViolationsOf(kWorld + R"J({"t":0,"ev":"cell","robot":"R","cell":[2,2]})J" "\n"),
            Lines{"line 2: R is in (2,2), which is blocked"});
}

TEST(GridRules, NoCollisions) {
  EXPECT_EQ(gridViolationsOf(kWalk + R"J({"t":2.5,"ev":"collision","robot":"R","with":"cylinder 1"})J" "\n"),
            Lines{"line 7: collision: R touched cylinder 1"});
  EXPECT_EQ(gridViolationsOf(kWalk + R"J({"t":2.5,"ev":"collision"})J" "\n"),
            Lines{"line 7: collision: a robot touched an obstacle"});
}

TEST(GridRules, TimeNeverGoesBack) {
  EXPECT_EQ(gridViolationsOf(kWalk + R"J({"t":2.4,"ev":"emit","event":"x"})J" "\n"),
            Lines{"line 7: t=2.4 is earlier than the previous t=2.5"});
  EXPECT_EQ(gridViolationsOf(kWorld + R"J({"t":-0.1,"ev":"emit","event":"x"})J" "\n"),
            Lines{"line 2: t=-0.1 is negative"});
}

TEST(GridRules, TimeIsOnTheTickGrid) {
  EXPECT_EQ(gridViolationsOf(kWalk + R"J({"t":2.55,"ev":"emit","event":"x"})J" "\n"),
            Lines{"line 7: t=2.55 is not a multiple of the tick (0.1 s)"});
  // Sums of ticks drift in binary; that is still on the grid.
  EXPECT_EQ(gridViolationsOf(kWalk + R"J({"t":2.7000000000000002,"ev":"emit","event":"x"})J" "\n"), Lines{});
}

TEST(GridRules, LocationFactsNameGridCells) {
  EXPECT_EQ(gridViolationsOf(kWorld + R"J({"t":0,"ev":"fact","fact":"at(O, (1,1))","value":true})J" "\n"
                                      R"J({"t":0,"ev":"fact","fact":"at(O,(3,5))","value":true})J" "\n"
                                      R"J({"t":0,"ev":"fact","fact":"at(O, (7,7))","value":false})J" "\n"
                                      R"J({"t":0,"ev":"fact","fact":"at(O, T)","value":true})J" "\n"),
            Lines{"line 3: fact at(O, (3,5)) names (3,5), outside the 3 by 4 grid"});
}

TEST(GridRules, EveryViolationIsReported) {
  EXPECT_EQ(gridViolationsOf(kWorld +
                             R"J({"t":0,"ev":"cell","robot":"R","cell":[3,3]})J" "\n"
                             R"J({"t":0,"ev":"move","robot":"R","from":[3,3],"to":[3,5]})J" "\n"
                             R"J({"t":1,"ev":"cell","robot":"R","cell":[3,5]})J" "\n"
                             R"J({"t":0.5,"ev":"collision","robot":"R","with":"wall"})J" "\n"),
            (Lines{"line 3: R moves to (3,5), outside the 3 by 4 grid",
                   "line 5: t=0.5 is earlier than the previous t=1",
                   "line 5: collision: R touched wall"}));
}

}  // namespace
}  // namespace btsynth::check
