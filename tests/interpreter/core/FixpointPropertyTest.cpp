// SPDX-License-Identifier: GPL-3.0-or-later
// The fast fixpoints against the brute-force solver (BruteForce.h) on many
// random worlds: random obstacles (whole cells and a few cylinders, which
// cut single diagonals), random slippery cells, 4 and 8 moves. Sets and
// layers must agree exactly; the strategy is then played against every
// slip the environment could choose.
#include <gtest/gtest.h>

#include <iostream>
#include <random>
#include <set>

#include "BruteForce.h"
#include "CoreTestUtil.h"

namespace btsynth::interp::test {
namespace {

struct RandomWorld {
  TextWorld t;
  std::mt19937 rng;
  bool chance(unsigned percent) { return rng() % 100 < percent; }
  Cells randomCells(unsigned percent) {
    Cells c(t.cells());
    for (size_t i = 0; i < c.size(); ++i) c[i] = chance(percent);
    return c;
  }
};

CellBits toBits(const Cells& c) {
  CellBits b(c.size());
  for (size_t i = 0; i < c.size(); ++i)
    if (c[i]) b.set(CellIndex(i));
  return b;
}

Cells toCells(const CellBits& b) {
  Cells c(b.size(), false);
  b.forEach([&](CellIndex i) { c[i] = true; });
  return c;
}

// A world of at most maxSide by maxSide cells drawn from `seed`.
RandomWorld randomWorld(uint32_t seed, int32_t maxSide) {
  RandomWorld r;
  r.rng.seed(seed);
  world::GridSpec spec;
  spec.rows = int32_t(1 + r.rng() % uint32_t(maxSide));
  spec.cols = int32_t(1 + r.rng() % uint32_t(maxSide));
  spec.moves = seed % 2 ? 8 : 4;
  const double radii[] = {0.0, 0.2, 0.3, 0.45};
  r.t.world = std::make_unique<world::GridWorld>(spec, radii[r.rng() % 4]);
  const unsigned blocked = r.rng() % 35, slippery = r.rng() % 40;
  std::vector<world::Obstacle> obstacles;
  for (int32_t row = 1; row <= spec.rows; ++row)
    for (int32_t col = 1; col <= spec.cols; ++col)
      if (r.chance(blocked)) {
        world::Obstacle o;
        o.kind = world::Obstacle::Kind::Cell;
        o.row = row;
        o.col = col;
        o.label = "cell";
        obstacles.push_back(o);
      }
  // Cylinders on cell corners: they take single diagonals (and sometimes
  // whole cells) away, which cell obstacles never do alone.
  for (unsigned k = r.rng() % 3; k-- > 0;) {
    world::Obstacle o;
    o.kind = world::Obstacle::Kind::Cylinder;
    o.x = double(r.rng() % uint32_t(spec.cols + 1));
    o.y = double(r.rng() % uint32_t(spec.rows + 1));
    o.radius = 0.05 + 0.1 * double(r.rng() % 4);
    o.label = "cylinder";
    obstacles.push_back(o);
  }
  if (!obstacles.empty()) r.t.world->addObstacles(obstacles);
  for (CellIndex c = 0; c < r.t.cells(); ++c)
    if (r.chance(slippery)) r.t.world->setSlippery(c, true);
  r.t.game = std::make_unique<Game>(*r.t.world);
  return r;
}

// Every outcome of following the strategy from `start` ends in the
// target within layerOf(start) moves and never leaves `within`; returns
// the target cells reached and every cell passed.
void playAgainstEverySlip(const RandomWorld& r, const BruteGame& b, const Attractor& a, const Cells& within,
                          CellIndex start, std::set<CellIndex>& ends, std::set<CellIndex>& passed) {
  const auto& w = *r.t.world;
  std::set<CellIndex> frontier{start};
  const uint32_t budget = a.layerOf(start);
  for (uint32_t moves = 0;; ++moves) {
    std::set<CellIndex> next;
    for (CellIndex c : frontier) {
      passed.insert(c);
      ASSERT_TRUE(within[c] && w.isFree(c)) << "left `within` at cell " << c;
      if (a.layerOf(c) == 0) {
        ends.insert(c);
        continue;
      }
      ASSERT_LT(moves, budget) << "not at the target after layerOf(start) moves, start " << start;
      const int d = strategyMove(*r.t.game, a, c);
      ASSERT_GE(d, 0);
      ASSERT_TRUE(w.moveMask(c) & (1u << d)) << "the strategy picks a move that does not exist";
      if (w.isSlippery(c)) {
        for (uint32_t n : b.successors(c)) next.insert(n);
      } else {
        next.insert(*w.neighbour(c, world::Dir(d)));
      }
    }
    if (next.empty()) return;
    frontier = std::move(next);
  }
}

// What the random worlds exercised, so that a generator that stops making
// the interesting cases fails the test instead of passing it vacuously.
struct Coverage {
  size_t worlds = 0, slipperyJoined = 0, slipperyRefused = 0, responseRemovals = 0, cutDiagonals = 0,
         deepLayers = 0, escapes = 0;
};

void checkWorld(uint32_t seed, int32_t maxSide, Coverage& cov) {
  RandomWorld r = randomWorld(seed, maxSide);
  const auto& w = *r.t.world;
  const Game& g = *r.t.game;
  BruteGame b(w);
  const size_t n = r.t.cells();
  SCOPED_TRACE("seed " + std::to_string(seed) + ", " + std::to_string(w.spec().rows) + "x" +
               std::to_string(w.spec().cols) + ", " + std::to_string(w.spec().moves) + " moves");

  ++cov.worlds;
  // Moves are symmetric: Game relies on it for predecessors.
  for (CellIndex c = 0; c < n; ++c) {
    if (w.spec().moves == 8 && w.isFree(c))
      for (int d = 4; d < 8; ++d)
        if (auto m = w.neighbour(c, world::Dir(d)); m && w.isFree(*m) && !(w.moveMask(c) & (1u << d)))
          ++cov.cutDiagonals;
  }
  for (CellIndex c = 0; c < n; ++c)
    for (int d = 0; d < w.spec().moves; ++d)
      if (w.moveMask(c) & (1u << d)) {
        const CellIndex m = *w.neighbour(c, world::Dir(d));
        ASSERT_TRUE(w.isFree(c) && w.isFree(m));
        ASSERT_TRUE(w.moveMask(m) & world::dirBit(world::opposite(world::Dir(d))));
      }

  for (int k = 0; k < 3; ++k) {
    Cells x = r.randomCells(20 + 30 * unsigned(k));
    ASSERT_EQ(toCells(controlledPredecessor(g, toBits(x))), b.cpre(x));
  }

  Cells good = r.randomCells(80);
  ASSERT_EQ(toCells(safetyFixpoint(g, toBits(good))), b.safety(good));

  for (int k = 0; k < 3; ++k) {
    Cells within = r.randomCells(85), trigger = r.randomCells(15 + 20 * unsigned(k)),
          answer = r.randomCells(20 + 10 * unsigned(k));
    int rounds = 0;
    Cells expect = b.response(within, trigger, answer, &rounds);
    ASSERT_EQ(toCells(responseFixpoint(g, toBits(within), toBits(trigger), toBits(answer))), expect);
    // With `stay` available a removed trigger cell is never an answer cell,
    // so one removing round is all the literal iteration ever needs.
    ASSERT_LE(rounds, 1);
    cov.responseRemovals += size_t(rounds);
  }

  for (int k = 0; k < 3; ++k) {
    Cells within = k == 0 ? Cells(n, true) : r.randomCells(80);
    Cells target(n, false);
    const unsigned targets = 1 + r.rng() % 3;
    for (unsigned i = 0; i < targets; ++i) target[r.rng() % n] = true;
    const BruteGame::Reach expect = b.reach(within, target);
    const Attractor a = reachFixpoint(g, toBits(within), toBits(target));
    ASSERT_EQ(toCells(a.cells), expect.cells);
    for (CellIndex c = 0; c < n; ++c) ASSERT_EQ(a.layerOf(c), expect.layer[c]) << "cell " << c;
    ASSERT_EQ(a.depth, expect.depth);
    cov.escapes += a.layers.escapes();
    cov.deepLayers += a.depth >= 16;
    for (CellIndex c = 0; c < n; ++c)
      if (w.isSlippery(c) && within[c] && w.isFree(c) && !target[c]) {
        if (expect.cells[c]) ++cov.slipperyJoined;
        else ++cov.slipperyRefused;
      }

    std::set<CellIndex> allEnds, allPassed;
    for (CellIndex c = 0; c < n; ++c) {
      if (!expect.cells[c]) {
        ASSERT_EQ(strategyMove(g, a, c), -1);
        continue;
      }
      std::set<CellIndex> ends, passed;
      playAgainstEverySlip(r, b, a, within, c, ends, passed);
      if (::testing::Test::HasFatalFailure()) return;
      // legEnds from this one start: exactly the ends of every play.
      CellBits visited(n);
      CellSet got = legEnds(g, a, CellSet::single(c), &visited);
      ASSERT_EQ(std::vector<CellIndex>(got.begin(), got.end()), std::vector<CellIndex>(ends.begin(), ends.end()));
      ASSERT_EQ(visited.toCellSet().cells(), std::vector<CellIndex>(passed.begin(), passed.end()));
      allEnds.insert(ends.begin(), ends.end());
      allPassed.insert(passed.begin(), passed.end());
    }
    // From every start at once: the union.
    CellBits visited(n);
    CellSet got = legEnds(g, a, CellSet(std::vector<CellIndex>(allPassed.begin(), allPassed.end())), &visited);
    ASSERT_EQ(std::vector<CellIndex>(got.begin(), got.end()), std::vector<CellIndex>(allEnds.begin(), allEnds.end()));
  }
}

TEST(FixpointProperty, SmallWorldsAgreeWithBruteForce) {
  Coverage cov;
  for (uint32_t seed = 1; seed <= 500; ++seed) {
    checkWorld(seed, 6, cov);
    if (HasFatalFailure()) return;
  }
  EXPECT_EQ(cov.worlds, 500u);
  EXPECT_GE(cov.slipperyJoined, 100u);
  EXPECT_GE(cov.slipperyRefused, 100u);
  EXPECT_GE(cov.responseRemovals, 100u);
  EXPECT_GE(cov.cutDiagonals, 100u);
}

// Larger worlds span several 8x8 tiles of the layer map and long layers.
TEST(FixpointProperty, LargerWorldsAgreeWithBruteForce) {
  Coverage cov;
  for (uint32_t seed = 1001; seed <= 1100; ++seed) {
    checkWorld(seed, 20, cov);
    if (HasFatalFailure()) return;
  }
  EXPECT_GE(cov.deepLayers, 10u);
  EXPECT_GE(cov.escapes, 10u);
  std::cout << "coverage: " << cov.slipperyJoined << " slippery joined, " << cov.escapes << " escapes, "
            << cov.deepLayers << " deep attractors\n";
}

}  // namespace
}  // namespace btsynth::interp::test
