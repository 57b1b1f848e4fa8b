// SPDX-License-Identifier: GPL-3.0-or-later
// The reachability attractor (Algorithm 8) with its Γ layers, the strategy
// read off it and where legs end, on grids worked out by hand. Layer maps
// are drawn like the world: one base-36 digit per cell, '#' blocked, 'x'
// outside the attractor.
#include <gtest/gtest.h>

#include "CoreTestUtil.h"

namespace btsynth::interp::test {
namespace {

using Map = std::vector<std::string>;
using world::Dir;

// 4 moves, no obstacles: the layer is the Manhattan distance.
TEST(ReachFixpoint, FourMoveLayersAreManhattanDistances) {
  auto t = makeWorld({"....", "....", "...."});
  Attractor a = reachFixpoint(*t.game, t.all(), t.bits({{1, 1}}));
  EXPECT_EQ(layerMap(t, a), (Map{"0123", "1234", "2345"}));
  EXPECT_EQ(a.depth, 5u);
  EXPECT_EQ(a.cells, t.all());
}

// 8 moves, no obstacles: the Chebyshev distance.
TEST(ReachFixpoint, EightMoveLayersAreChebyshevDistances) {
  auto t = makeWorld({"....", "....", "...."}, 8);
  Attractor a = reachFixpoint(*t.game, t.all(), t.bits({{1, 1}}));
  EXPECT_EQ(layerMap(t, a), (Map{"0123", "1123", "2223"}));
  EXPECT_EQ(a.depth, 3u);
}

// The way round a wall.
TEST(ReachFixpoint, FourMoveAroundObstacles) {
  auto t = makeWorld({".#.", ".#.", "..."});
  Attractor a = reachFixpoint(*t.game, t.all(), t.bits({{1, 1}}));
  EXPECT_EQ(layerMap(t, a), (Map{"0#6", "1#5", "234"}));
  EXPECT_EQ(a.depth, 6u);
  EXPECT_FALSE(a.cells.test(t.at(1, 2)));
  EXPECT_EQ(a.layerOf(t.at(1, 2)), kNoLayer);
}

// 8 moves with an obstacle at (2,2): every diagonal through a corner of
// (2,2) is blocked (the swept footprint touches it), so (1,2)->(2,3),
// (2,1)->(3,2), (1,1)->(2,2)... are gone; the diagonals elsewhere remain:
// (1,3)->(2,4), (3,1)->(4,2), (2,4)->(3,3), (3,2)->(4,3).
TEST(ReachFixpoint, EightMoveAroundObstacle) {
  auto t = makeWorld({"....", ".#..", "....", "...."}, 8);
  EXPECT_FALSE(t.world->moveMask(t.at(1, 2)) & world::dirBit(Dir::SE));
  EXPECT_TRUE(t.world->moveMask(t.at(1, 3)) & world::dirBit(Dir::SE));
  Attractor a = reachFixpoint(*t.game, t.all(), t.bits({{1, 1}}));
  EXPECT_EQ(layerMap(t, a), (Map{"0123", "1#33", "2344", "3345"}));
  EXPECT_EQ(a.depth, 5u);
}

// A walled-in target is reached from nowhere else.
TEST(ReachFixpoint, WalledInTarget) {
  auto t = makeWorld({"...#.", "...##", "....."});
  Attractor a = reachFixpoint(*t.game, t.all(), t.bits({{1, 5}}));
  EXPECT_EQ(layerMap(t, a), (Map{"xxx#0", "xxx##", "xxxxx"}));
  EXPECT_EQ(a.depth, 0u);
}

// Only target cells inside `within` and free are layer 0; cells outside
// `within` never join, and the way must go round them.
TEST(ReachFixpoint, TargetAndWayStayWithin) {
  auto t = makeWorld({"....", "....", "...#"});
  CellBits within = t.all();
  within.reset(t.at(2, 2));
  within.reset(t.at(1, 4));   // a target cell outside `within`
  Attractor a = reachFixpoint(*t.game, within, t.bits({{1, 1}, {1, 4}, {3, 4}}));
  EXPECT_EQ(layerMap(t, a), (Map{"012x", "1x34", "234#"}));
  EXPECT_FALSE(reachFixpoint(*t.game, within, CellBits(t.cells())).cells.any());
}

// The centre (2,2) is slippery: a move from it may end at (1,2), (2,1)
// (layer 1) or (2,3), (3,2) (layer 3), so it joins only after all four
// have, at max + 1 = 4 — not at 2, as it would deterministically. No other
// cell's layer goes through it.
TEST(ReachFixpoint, SlipperyCellJoinsAtMaxPlusOne) {
  auto t = makeWorld({"...", ".~.", "..."});
  Attractor a = reachFixpoint(*t.game, t.all(), t.bits({{1, 1}}));
  EXPECT_EQ(layerMap(t, a), (Map{"012", "143", "234"}));
  EXPECT_EQ(a.depth, 4u);
  auto plain = makeWorld({"...", "...", "..."});
  EXPECT_EQ(layerMap(plain, reachFixpoint(*plain.game, plain.all(), plain.bits({{1, 1}}))),
            (Map{"012", "123", "234"}));
}

// A slippery cell one of whose outcomes lies outside `within` never joins.
TEST(ReachFixpoint, SlipperyCellWithAnOutcomeOutsideWithin) {
  auto t = makeWorld({"...", ".~.", "..."});
  CellBits within = t.all();
  within.reset(t.at(3, 2));
  Attractor a = reachFixpoint(*t.game, within, t.bits({{1, 1}}));
  EXPECT_EQ(layerMap(t, a), (Map{"012", "1x3", "2x4"}));
}

// A slippery cell looked at in the round in which its last successor
// joins waits one more round. Targets (1,1) and (2,1): in round 1, (2,2)
// joins (from (2,1)) while the slippery (1,2) is looked at (next to (1,1));
// (1,2) may slide to (2,2), so it joins in round 2. At layer 1 its outcome
// (2,2) would not be lower.
TEST(ReachFixpoint, SlipperyCellWaitsForSuccessorOfTheSameRound) {
  auto t = makeWorld({".~", ".."});
  Attractor a = reachFixpoint(*t.game, t.all(), t.bits({{1, 1}, {2, 1}}));
  EXPECT_EQ(layerMap(t, a), (Map{"02", "01"}));
  // With one target, (2,2) joins at 2 by way of (2,1), and (1,2) at 3.
  EXPECT_EQ(layerMap(t, reachFixpoint(*t.game, t.all(), t.bits({{1, 1}}))), (Map{"03", "12"}));
}

// Two slippery cells next to each other can bounce the robot between them
// for ever, so neither joins even though each touches the target.
TEST(ReachFixpoint, NeighbouringSlipperyCellsNeverJoin) {
  auto t = makeWorld({".~~."});
  Attractor a = reachFixpoint(*t.game, t.all(), t.bits({{1, 1}, {1, 4}}));
  EXPECT_EQ(layerMap(t, a), (Map{"0xx0"}));
  auto one = makeWorld({"..~.."});
  EXPECT_EQ(layerMap(one, reachFixpoint(*one.game, one.all(), one.bits({{1, 1}, {1, 5}}))),
            (Map{"01210"}));
}

// (1,2) and (2,1) are slippery and each may slide to (2,2), which can only
// leave through them: on 4 moves nothing joins; on 8, (2,2) steps NW to
// the target, but the two slippery cells are diagonal neighbours.
TEST(ReachFixpoint, SlipperyDeadlock) {
  auto four = makeWorld({".~", "~."});
  EXPECT_EQ(layerMap(four, reachFixpoint(*four.game, four.all(), four.bits({{1, 1}}))), (Map{"0x", "xx"}));
  auto eight = makeWorld({".~", "~."}, 8);
  EXPECT_EQ(layerMap(eight, reachFixpoint(*eight.game, eight.all(), eight.bits({{1, 1}}))), (Map{"0x", "x1"}));
}

// A slippery target cell is simply reached.
TEST(ReachFixpoint, SlipperyTargetIsLayerZero) {
  auto t = makeWorld({"~.."});
  EXPECT_EQ(layerMap(t, reachFixpoint(*t.game, t.all(), t.bits({{1, 1}}))), (Map{"012"}));
}

// A snake inside one 8x8 tile: layers up to 35, far more than a tile's
// 4-bit offsets hold, so most of them are stored as escapes.
TEST(ReachFixpoint, LongLayersInsideOneTile) {
  auto t = makeWorld({"........", "#######.", "........", ".#######", "........", "#######.", "........",
                      ".#######"});
  Attractor a = reachFixpoint(*t.game, t.all(), t.bits({{1, 1}}));
  EXPECT_EQ(layerMap(t, a), (Map{"01234567", "#######8", "gfedcba9", "h#######", "ijklmnop", "#######q",
                                 "yxwvutsr", "z#######"}));
  EXPECT_EQ(a.depth, 35u);
  EXPECT_GT(a.layers.escapes(), 0u);
}

// The target given as a list: the same attractor as from the bitset, and
// cells of the list outside `within` or blocked are not layer 0.
TEST(ReachFixpoint, TargetListGivesTheSameAttractor) {
  auto t = makeWorld({"..#..", ".....", "....."});
  CellBits within = t.all();
  within.reset(t.at(3, 5));
  const CellSet target = t.set({{1, 1}, {1, 3}, {3, 5}});
  Attractor fromBits = reachFixpoint(*t.game, within, t.bits({{1, 1}, {1, 3}, {3, 5}}));
  Attractor fromList = reachFixpoint(*t.game, within, target);
  EXPECT_EQ(layerMap(t, fromList), layerMap(t, fromBits));
  EXPECT_EQ(fromList.cells, fromBits.cells);
  EXPECT_EQ(fromList.depth, fromBits.depth);
  EXPECT_EQ(fromList.layerOf(t.at(1, 3)), kNoLayer);
}

// A set cancel flag stops the search at its next check (the first round)
// and says so; progress hears the share reached.
TEST(ReachFixpoint, SearchControlCancelsAndReportsProgress) {
  auto t = makeWorld({"....", "....", "...."});
  std::atomic<bool> cancel{true};
  SearchControl stop;
  stop.cancel = &cancel;
  Attractor a = reachFixpoint(*t.game, t.all(), t.set({{1, 1}}), &stop);
  EXPECT_TRUE(a.cancelled);
  EXPECT_FALSE(a.cells == t.all());

  cancel = false;
  std::vector<std::pair<size_t, size_t>> heard;
  SearchControl watch;
  watch.cancel = &cancel;
  watch.progress = [&](size_t reached, size_t of) { heard.emplace_back(reached, of); };
  Attractor b = reachFixpoint(*t.game, t.all(), t.set({{1, 1}}), &watch);
  EXPECT_FALSE(b.cancelled);
  EXPECT_EQ(b.cells, t.all());
  ASSERT_EQ(heard.size(), 1u);   // every 64 rounds: the first only, here
  EXPECT_EQ(heard[0], (std::pair<size_t, size_t>{1, 12}));
}

// ---- The strategy ------------------------------------------------------------

// The lowest successor layer wins; ties go to the first direction in the
// order N E S W NE SE SW NW.
TEST(StrategyMove, LowestLayerFirstDirectionOnTies) {
  auto t = makeWorld({"....", "....", "...."});
  Attractor a = reachFixpoint(*t.game, t.all(), t.bits({{1, 1}}));
  EXPECT_EQ(strategyMove(*t.game, a, t.at(3, 4)), int(Dir::N));   // N and W both 4
  EXPECT_EQ(strategyMove(*t.game, a, t.at(1, 4)), int(Dir::W));
  EXPECT_EQ(strategyMove(*t.game, a, t.at(1, 1)), -1);            // in the target
  auto e = makeWorld({"....", "....", "...."}, 8);
  Attractor b = reachFixpoint(*e.game, e.all(), e.bits({{1, 1}}));
  EXPECT_EQ(strategyMove(*e.game, b, e.at(3, 4)), int(Dir::W));   // W and NW both 2: W first
  EXPECT_EQ(strategyMove(*e.game, b, e.at(3, 3)), int(Dir::NW));  // NW is the only 1
}

TEST(StrategyMove, OutsideTheAttractorIsMinusOne) {
  auto t = makeWorld({"...#.", "...##", "....."});
  Attractor a = reachFixpoint(*t.game, t.all(), t.bits({{1, 5}}));
  EXPECT_EQ(strategyMove(*t.game, a, t.at(1, 1)), -1);
  EXPECT_EQ(strategyMove(*t.game, a, t.at(1, 5)), -1);
}

// In a slippery cell the strategy still names a move; every outcome of it
// lies in a lower layer.
TEST(StrategyMove, SlipperyCellEveryOutcomeIsLower) {
  auto t = makeWorld({"...", ".~.", "..."});
  Attractor a = reachFixpoint(*t.game, t.all(), t.bits({{1, 1}}));
  const CellIndex c = t.at(2, 2);
  EXPECT_EQ(strategyMove(*t.game, a, c), int(Dir::N));
  t.game->forEachSuccessor(c, [&](CellIndex n) { EXPECT_LT(a.layerOf(n), a.layerOf(c)); });
}

// On every hand-made grid above, the move the strategy picks goes down.
TEST(StrategyMove, AlwaysDecreasesTheLayer) {
  struct Case { Map rows; int moves; std::pair<int32_t, int32_t> target; };
  const std::vector<Case> cases = {
      {{"....", "....", "...."}, 4, {1, 1}},  {{"....", "....", "...."}, 8, {3, 4}},
      {{".#.", ".#.", "..."}, 4, {1, 1}},    {{"....", ".#..", "....", "...."}, 8, {4, 4}},
      {{"...", ".~.", "..."}, 4, {1, 1}},    {{"~~.", "...", ".~."}, 8, {2, 2}},
  };
  for (const auto& k : cases) {
    auto t = makeWorld(k.rows, k.moves);
    Attractor a = reachFixpoint(*t.game, t.all(), t.bits({k.target}));
    a.cells.forEach([&](CellIndex c) {
      if (a.layerOf(c) == 0) return;
      const int d = strategyMove(*t.game, a, c);
      ASSERT_GE(d, 0);
      ASSERT_TRUE(t.world->moveMask(c) & (1u << d));
      EXPECT_LT(a.layerOf(t.game->step(c, d)), a.layerOf(c));
    });
  }
}

// ---- Leg ends -----------------------------------------------------------------

// Targets at both ends of a row of five. From the middle the strategy goes
// E (it comes before W); slippery, the robot may end at either end.
TEST(LegEnds, DeterministicAndSlippery) {
  auto t = makeWorld({"....."});
  Attractor a = reachFixpoint(*t.game, t.all(), t.bits({{1, 1}, {1, 5}}));
  CellBits visited(t.cells());
  EXPECT_EQ(legEnds(*t.game, a, t.set({{1, 3}}), &visited), t.set({{1, 5}}));
  EXPECT_EQ(cellsText(t, visited), "(1,3) (1,4) (1,5)");

  auto s = makeWorld({"..~.."});
  Attractor b = reachFixpoint(*s.game, s.all(), s.bits({{1, 1}, {1, 5}}));
  CellBits seen(s.cells());
  EXPECT_EQ(legEnds(*s.game, b, s.set({{1, 3}}), &seen), s.set({{1, 1}, {1, 5}}));
  EXPECT_EQ(seen, s.all());
}

// Several starts; a start in the target ends there; a start outside the
// attractor is dropped; `visited` is added to, not replaced.
TEST(LegEnds, SeveralStarts) {
  auto t = makeWorld({"...#.", "...##", "....."});
  Attractor a = reachFixpoint(*t.game, t.all(), t.bits({{1, 1}, {3, 5}}));
  CellBits visited = t.bits({{1, 5}});
  CellSet ends = legEnds(*t.game, a, t.set({{1, 1}, {2, 3}, {1, 5}}), &visited);
  // (2,3): layer 3 both ways; N (1,3) is 2 and S (3,3) is 2: N first -> (1,3)
  // -> W (1,2) -> (1,1).
  EXPECT_EQ(ends, t.set({{1, 1}}));
  EXPECT_EQ(cellsText(t, visited), "(1,1) (1,2) (1,3) (1,5) (2,3)");
  EXPECT_TRUE(legEnds(*t.game, a, t.set({{1, 5}})).empty());
}

// A slip may carry the robot to another slippery-free path whose end
// differs: (2,2) slides to any of its four neighbours and each goes on by
// the strategy to (1,1) or (3,3).
TEST(LegEnds, SlipOutcomesFanOut) {
  auto t = makeWorld({"...", ".~.", "..."});
  Attractor a = reachFixpoint(*t.game, t.all(), t.bits({{1, 1}, {3, 3}}));
  EXPECT_EQ(layerMap(t, a), (Map{"012", "121", "210"}));
  // (1,2) and (2,1) go to (1,1); (2,3) goes S to (3,3) (N (1,3) is 2, S is 0);
  // (3,2) goes E to (3,3).
  EXPECT_EQ(legEnds(*t.game, a, t.set({{2, 2}})), t.set({{1, 1}, {3, 3}}));
  EXPECT_EQ(legEnds(*t.game, a, t.set({{1, 3}})), t.set({{3, 3}}));   // S (2,3) before W (1,2)
}

}  // namespace
}  // namespace btsynth::interp::test
