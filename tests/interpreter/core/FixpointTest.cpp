// SPDX-License-Identifier: GPL-3.0-or-later
// CPre, the safety fixpoint and the next-step response fixpoint on small
// grids whose answers are worked out by hand in the comments.
#include <gtest/gtest.h>

#include "CoreTestUtil.h"

namespace btsynth::interp::test {
namespace {

// 3x3, 4 moves, no obstacles: CPre({centre}) is the centre (stay) and its
// four neighbours (one move each); the corners need two moves.
TEST(ControlledPredecessor, CentreOnFourMoveGrid) {
  auto t = makeWorld({"...", "...", "..."});
  CellBits got = controlledPredecessor(*t.game, t.bits({{2, 2}}));
  EXPECT_EQ(cellsText(t, got), "(1,2) (2,1) (2,2) (2,3) (3,2)");
}

// With 8 moves every cell of the 3x3 grid touches the centre.
TEST(ControlledPredecessor, CentreOnEightMoveGrid) {
  auto t = makeWorld({"...", "...", "..."}, 8);
  EXPECT_EQ(controlledPredecessor(*t.game, t.bits({{2, 2}})), t.all());
}

// An obstacle is never in CPre, even when X names it; a cell whose only
// way into X is through the obstacle is not either.
TEST(ControlledPredecessor, ObstaclesAreNeverPredecessors) {
  auto t = makeWorld({".#.", "...", "..."});
  CellBits got = controlledPredecessor(*t.game, t.bits({{1, 2}, {3, 3}}));
  // (1,2) is blocked: CPre holds only (3,3) and its neighbours (2,3), (3,2).
  EXPECT_EQ(cellsText(t, got), "(2,3) (3,2) (3,3)");
}

// (2,1) is slippery; its successors are (1,1) N, (2,2) E, (3,1) S. It is in
// CPre(X) only when all three are in X: a move may end in any of them.
TEST(ControlledPredecessor, SlipperyCellNeedsEveryOutcome) {
  auto t = makeWorld({"...", "~..", "..."});
  CellBits all3 = t.bits({{1, 1}, {2, 2}, {3, 1}});
  EXPECT_EQ(cellsText(t, controlledPredecessor(*t.game, all3)),
            "(1,1) (1,2) (2,1) (2,2) (2,3) (3,1) (3,2)");
  CellBits two = t.bits({{1, 1}, {2, 2}});
  // Without (3,1) the slippery cell drops out; (3,1) itself has (2,1) and
  // (3,2) as successors, neither in X, so it is out too.
  EXPECT_EQ(cellsText(t, controlledPredecessor(*t.game, two)), "(1,1) (1,2) (2,2) (2,3) (3,2)");
}

// Staying never slips: a slippery cell in X is in CPre(X) by staying, even
// when none of its successors is.
TEST(ControlledPredecessor, SlipperyCellCanStay) {
  auto t = makeWorld({"...", "~..", "..."});
  CellBits got = controlledPredecessor(*t.game, t.bits({{2, 1}}));
  // (1,1), (2,2), (3,1) reach (2,1) by one deterministic move.
  EXPECT_EQ(cellsText(t, got), "(1,1) (2,1) (2,2) (3,1)");
}

// A slippery cell walled in on every side has no moves: only staying.
TEST(ControlledPredecessor, IsolatedSlipperyCellOnlyStays) {
  auto t = makeWorld({".#.", "#~#", ".#."});
  const CellIndex c = t.at(2, 2);
  EXPECT_EQ(t.world->moveMask(c), 0);
  EXPECT_EQ(cellsText(t, controlledPredecessor(*t.game, t.bits({{2, 2}}))), "(2,2)");
  // Not in CPre of the rest: it can reach nothing.
  CellBits rest = t.bits({{1, 1}, {1, 3}, {3, 1}, {3, 3}});
  EXPECT_EQ(cellsText(t, controlledPredecessor(*t.game, rest)), "(1,1) (1,3) (3,1) (3,3)");
}

// withoutSlips() makes a slippery cell deterministic again.
TEST(ControlledPredecessor, WithoutSlipsIsDeterministic) {
  auto t = makeWorld({"...", "~..", "..."});
  Game plain = t.game->withoutSlips();
  EXPECT_FALSE(plain.isSlippery(t.at(2, 1)));
  EXPECT_TRUE(t.game->isSlippery(t.at(2, 1)));
  CellBits two = t.bits({{1, 1}, {2, 2}});
  EXPECT_EQ(cellsText(t, controlledPredecessor(plain, two)), "(1,1) (1,2) (2,1) (2,2) (2,3) (3,2)");
}

// Safety: staying keeps every good free cell good, so the fixpoint is good
// minus the obstacles, whatever is slippery.
TEST(SafetyFixpoint, GoodMinusObstacles) {
  auto t = makeWorld({".#~", "~..", "..#"});
  CellBits good = t.bits({{1, 1}, {1, 2}, {1, 3}, {2, 1}, {3, 3}});
  EXPECT_EQ(cellsText(t, safetyFixpoint(*t.game, good)), "(1,1) (1,3) (2,1)");
  EXPECT_EQ(cellsText(t, safetyFixpoint(*t.game, t.all())),
            "(1,1) (1,3) (2,1) (2,2) (2,3) (3,1) (3,2)");
  EXPECT_FALSE(safetyFixpoint(*t.game, CellBits(t.cells())).any());
}

// ---- Next-step response --------------------------------------------------------

// A row of five: the trigger (1,2) sits next to the answer (1,1) and keeps
// its place (move W); a trigger at (1,4) has no answer cell within one move.
TEST(ResponseFixpoint, TriggerNextToAnswerStays) {
  auto t = makeWorld({"....."});
  CellBits answer = t.bits({{1, 1}});
  EXPECT_EQ(responseFixpoint(*t.game, t.all(), t.bits({{1, 2}}), answer), t.all());
  EXPECT_EQ(cellsText(t, responseFixpoint(*t.game, t.all(), t.bits({{1, 4}}), answer)),
            "(1,1) (1,2) (1,3) (1,5)");
}

// A trigger cell inside the answer answers by staying.
TEST(ResponseFixpoint, TriggerInsideAnswerStays) {
  auto t = makeWorld({"...", "...", "..."});
  CellBits trigger = t.bits({{2, 2}, {3, 3}});
  EXPECT_EQ(responseFixpoint(*t.game, t.all(), trigger, t.bits({{2, 2}, {3, 3}})), t.all());
}

// The centre of a 3x3 grid is the trigger and the answer is N, W, E of it.
// Deterministic, one move answers; slippery, a move may end at S (3,2),
// outside the answer, so the centre is lost. With S in the answer too the
// slippery centre answers again.
TEST(ResponseFixpoint, SlipperyOutcomesMustAllAnswer) {
  auto plain = makeWorld({"...", "...", "..."});
  auto slip = makeWorld({"...", ".~.", "..."});
  CellBits trigger = plain.bits({{2, 2}});
  CellBits answer = plain.bits({{1, 2}, {2, 1}, {2, 3}});
  EXPECT_EQ(responseFixpoint(*plain.game, plain.all(), trigger, answer), plain.all());
  EXPECT_EQ(cellsText(slip, responseFixpoint(*slip.game, slip.all(), trigger, answer)),
            "(1,1) (1,2) (1,3) (2,1) (2,3) (3,1) (3,2) (3,3)");
  CellBits four = plain.bits({{1, 2}, {2, 1}, {2, 3}, {3, 2}});
  EXPECT_EQ(responseFixpoint(*slip.game, slip.all(), trigger, four), slip.all());
}

// The answer counts only inside `within`: an answer cell the safe set
// excludes is no answer, and cells outside `within` never come back.
TEST(ResponseFixpoint, AnswerOutsideWithinDoesNotCount) {
  auto t = makeWorld({"....."});
  CellBits within = t.bits({{1, 2}, {1, 3}, {1, 4}, {1, 5}});
  CellBits got = responseFixpoint(*t.game, within, t.bits({{1, 2}}), t.bits({{1, 1}}));
  EXPECT_EQ(cellsText(t, got), "(1,3) (1,4) (1,5)");
}

// Obstacles leave the set, and an answer behind an obstacle is out of reach.
TEST(ResponseFixpoint, ObstaclesLeaveAndBlock) {
  auto t = makeWorld({".#..."});
  CellBits got = responseFixpoint(*t.game, t.all(), t.bits({{1, 3}}), t.bits({{1, 1}}));
  EXPECT_EQ(cellsText(t, got), "(1,1) (1,4) (1,5)");
}

// A chain of trigger cells, each next to the one before it, with the answer
// at the start: (1,2) answers into (1,1); (1,3) and (1,4) have only trigger
// cells and themselves within a move, none of them in the answer, so both
// go. Removing them takes nothing from answer ∩ X: a removed cell is never
// an answer cell (an answer cell answers by staying), so with `stay` among
// the actions no removal can cascade; (1,2) keeps its place after its
// neighbour (1,3) is removed. FixpointPropertyTest checks on random worlds
// that the literal iteration never needs a second removing round.
TEST(ResponseFixpoint, RemovalsDoNotCascade) {
  auto t = makeWorld({"....."});
  CellBits trigger = t.bits({{1, 2}, {1, 3}, {1, 4}});
  CellBits got = responseFixpoint(*t.game, t.all(), trigger, t.bits({{1, 1}}));
  EXPECT_EQ(cellsText(t, got), "(1,1) (1,2) (1,5)");
}

// Several answers; a trigger cell keeps its place through any one of them.
TEST(ResponseFixpoint, RemovalsAroundAnAnswerIsland) {
  // 4x4, answer island (2,2),(2,3); triggers on the whole first row and
  // column 4. Row 1: (1,2),(1,3) touch the island (S); (1,1),(1,4) do not.
  // Column 4: (2,4) touches (2,3) (W); (3,4), (4,4) do not.
  auto t = makeWorld({"....", "....", "....", "...."});
  CellBits trigger = t.bits({{1, 1}, {1, 2}, {1, 3}, {1, 4}, {2, 4}, {3, 4}, {4, 4}});
  CellBits answer = t.bits({{2, 2}, {2, 3}});
  CellBits got = responseFixpoint(*t.game, t.all(), trigger, answer);
  CellBits lost = t.bits({{1, 1}, {1, 4}, {3, 4}, {4, 4}});
  CellBits expect = t.all();
  expect.subtract(lost);
  EXPECT_EQ(cellsText(t, got), cellsText(t, expect));
}

}  // namespace
}  // namespace btsynth::interp::test
