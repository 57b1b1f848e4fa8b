// SPDX-License-Identifier: GPL-3.0-or-later
// Incremental updates against two references, over many random worlds:
// a rebuild from scratch of the obstacles still alive, and a brute-force
// oracle that asks the broad phase about every cell and move of the grid
// (so a window that is too small shows up even if add and remove agree).
#include <gtest/gtest.h>

#include <atomic>

#include <random>
#include <string>
#include <vector>

#include "WorldTestUtil.h"

namespace btsynth::world {
namespace {

using test::snapshot;

struct RandomWorld {
  std::mt19937 rng;
  GridSpec spec;
  double radius;

  explicit RandomWorld(unsigned seed) : rng(seed) {
    spec.rows = uniformInt(3, 18);
    spec.cols = uniformInt(3, 18);
    spec.cellSize = (seed % 3 == 0) ? 0.5 : 1.0;
    spec.moves = (seed % 2 == 0) ? 4 : 8;
    // Mostly under half a cell, sometimes over it.
    radius = uniform(0.0, 0.75) * spec.cellSize;
  }

  int uniformInt(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); }
  double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); }

  Obstacle obstacle() {
    const double s = spec.cellSize;
    // Centres may lie a little outside the grid.
    const double x = uniform(-1.0, spec.cols + 1.0) * s, y = uniform(-1.0, spec.rows + 1.0) * s;
    switch (uniformInt(0, 2)) {
      case 0: return test::cellObstacle(uniformInt(1, spec.rows), uniformInt(1, spec.cols));
      case 1: return test::boxObstacle(x, y, uniform(0.1, 3.0) * s, uniform(0.1, 2.0) * s, uniform(-180, 180));
      default: return test::cylinderObstacle(x, y, uniform(0.1, 1.6) * s);
    }
  }
};

// Every cell and move decided afresh through the broad phase.
void expectMatchesOracle(const GridWorld& w, const std::string& where) {
  for (CellIndex c = 0; c < w.cellCount(); ++c) {
    const bool free = !w.footprintCollision(w.cellCentre(c)).has_value();
    ASSERT_EQ(w.isFree(c), free) << where << " cell " << w.rowOf(c) << "," << w.colOf(c);
    for (int d = 0; d < w.spec().moves; ++d) {
      const auto n = w.neighbour(c, Dir(d));
      const bool move = free && n && w.isFree(*n) && w.sweptFree(w.cellCentre(c), w.cellCentre(*n));
      ASSERT_EQ((w.moveMask(c) & dirBit(Dir(d))) != 0, move)
          << where << " move " << w.rowOf(c) << "," << w.colOf(c) << " " << dirName(Dir(d));
    }
    ASSERT_EQ(w.moveMask(c) & ~allMovesMask(w.spec().moves), 0) << where;
  }
}

TEST(IncrementalTest, AddAndRemoveMatchARebuild) {
  for (unsigned seed = 1; seed <= 60; ++seed) {
    RandomWorld gen(seed);
    GridWorld w(gen.spec, gen.radius);
    std::vector<Obstacle> all;   // by id, as added
    for (int step = 0; step < 24; ++step) {
      const std::string where = "seed " + std::to_string(seed) + " step " + std::to_string(step);
      size_t alive = 0;
      for (ObstacleId id = 0; id < w.obstacleSlots(); ++id) alive += w.obstacleAlive(id);
      const int op = gen.uniformInt(0, 9);
      if (alive > 0 && op < 4) {
        // Remove a random live obstacle.
        ObstacleId id;
        do id = ObstacleId(gen.uniformInt(0, int(w.obstacleSlots()) - 1));
        while (!w.obstacleAlive(id));
        w.removeObstacle(id);
      } else if (op < 7) {
        all.push_back(gen.obstacle());
        ASSERT_EQ(w.addObstacle(all.back()), all.size() - 1);
      } else {
        std::vector<Obstacle> batch;
        for (int i = gen.uniformInt(1, 4); i > 0; --i) batch.push_back(gen.obstacle());
        w.addObstacles(batch);
        all.insert(all.end(), batch.begin(), batch.end());
      }
      ASSERT_EQ(w.obstacleSlots(), all.size());

      // Rebuilt in one batch and one by one, from the live obstacles.
      std::vector<Obstacle> live;
      GridWorld single(gen.spec, gen.radius);
      for (ObstacleId id = 0; id < all.size(); ++id) {
        if (!w.obstacleAlive(id)) continue;
        live.push_back(all[id]);
        single.addObstacle(all[id]);
      }
      GridWorld batch(gen.spec, gen.radius);
      batch.addObstacles(live);
      ASSERT_TRUE(snapshot(w) == snapshot(batch)) << where;
      ASSERT_TRUE(snapshot(w) == snapshot(single)) << where;
      if (step % 6 == 5) expectMatchesOracle(w, where);
    }
    expectMatchesOracle(w, "seed " + std::to_string(seed) + " end");
  }
}

TEST(IncrementalTest, RemovingEverythingRestoresTheEmptyWorld) {
  for (int moves : {4, 8}) {
    GridWorld w({12, 15, 1.0, moves}, 0.45);
    const GridWorld empty({12, 15, 1.0, moves}, 0.45);
    w.addObstacles({test::cellObstacle(3, 3), test::boxObstacle(7.2, 6.1, 2.5, 0.3, 33),
                    test::cylinderObstacle(10.0, 3.0, 1.2), test::cellObstacle(3, 4)});
    const ObstacleId late = w.addObstacle(test::cylinderObstacle(7.0, 6.0, 0.5));
    EXPECT_FALSE(w.blockedCells().empty());
    for (ObstacleId id : {ObstacleId(1), late, ObstacleId(0), ObstacleId(3), ObstacleId(2)}) w.removeObstacle(id);
    EXPECT_TRUE(w.blockedCells().empty());
    EXPECT_TRUE(snapshot(w) == snapshot(empty)) << moves;
  }
}

TEST(IncrementalTest, OverlappingObstaclesKeepACellBlockedUntilTheLastGoes) {
  GridWorld w({5, 5, 1.0, 4}, 0.3);
  const ObstacleId cell = w.addObstacle(test::cellObstacle(3, 3));
  const ObstacleId disk = w.addObstacle(test::cylinderObstacle(2.5, 2.5, 0.4));
  const CellIndex c = w.indexOf(3, 3);
  w.removeObstacle(cell);
  EXPECT_FALSE(w.isFree(c));
  EXPECT_EQ(w.footprintCollision(w.cellCentre(c)), disk);
  w.removeObstacle(disk);
  EXPECT_TRUE(w.isFree(c));
  EXPECT_EQ(w.moveMask(c), 0x0F);
}

// A batch stops at its next 1024-obstacle check once cancel is set, and
// says so; without a cancel flag, or with it clear, it adds everything.
TEST(IncrementalTest, BatchAddStopsWhenCancelled) {
  std::vector<Obstacle> os;
  for (int32_t r = 1; r <= 40; ++r)
    for (int32_t c = 1; c <= 60; ++c) os.push_back(test::cellObstacle(r, c));
  std::atomic<bool> cancel{true};
  GridWorld stopped({50, 60, 1.0, 4}, 0.3);
  EXPECT_FALSE(stopped.addObstacles(os, &cancel));
  cancel = false;
  GridWorld whole({50, 60, 1.0, 4}, 0.3);
  EXPECT_TRUE(whole.addObstacles(os, &cancel));
  EXPECT_EQ(whole.blockedCells().size(), 2400u);
  GridWorld plain({50, 60, 1.0, 4}, 0.3);
  EXPECT_TRUE(plain.addObstacles(os));
  EXPECT_EQ(plain.blockedCells(), whole.blockedCells());
}

}  // namespace
}  // namespace btsynth::world
