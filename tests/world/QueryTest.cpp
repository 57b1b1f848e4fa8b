// SPDX-License-Identifier: GPL-3.0-or-later
// The per-tick queries on hand-computed cases, and the narrow-phase counter
// showing that cells far from every obstacle cost nothing.
#include <gtest/gtest.h>

#include "WorldTestUtil.h"

namespace btsynth::world {
namespace {

using test::boxObstacle;
using test::cellObstacle;
using test::cylinderObstacle;

// Robot 0.3. Obstacle 0: a disk of radius 1 at (5,5). Obstacle 1: a unit
// box at (5.8,5), x in [5.3,6.3], y in [4.5,5.5], overlapping the disk.
GridWorld twoObstacles() {
  GridWorld w({10, 10, 1.0, 8}, 0.3);
  w.addObstacle(cylinderObstacle(5, 5, 1));
  w.addObstacle(boxObstacle(5.8, 5, 1, 1));
  return w;
}

TEST(QueryTest, FootprintCollisionNamesTheLowestId) {
  const GridWorld w = twoObstacles();
  EXPECT_EQ(w.footprintCollision({5, 5}), 0u);       // inside both
  EXPECT_EQ(w.footprintCollision({5.8, 5}), 0u);     // 0.8 from the disk
  EXPECT_EQ(w.footprintCollision({6.5, 5}), 1u);     // 1.5 from the disk, 0.2 from the box
  EXPECT_EQ(w.footprintCollision({5, 6.25}), 0u);    // 1.25 < 1.3 from the disk, 0.75 from the box
  EXPECT_EQ(w.footprintCollision({5, 6.35}), std::nullopt);  // 1.35 and 0.85
  EXPECT_EQ(w.footprintCollision({6.65, 5}), std::nullopt);  // 0.35 from the box
  EXPECT_EQ(w.footprintCollision({1, 1}), std::nullopt);
}

TEST(QueryTest, FootprintCollisionSkipsRemovedObstacles) {
  GridWorld w = twoObstacles();
  w.removeObstacle(0);
  EXPECT_FALSE(w.obstacleAlive(0));
  EXPECT_TRUE(w.obstacleAlive(1));
  EXPECT_EQ(w.obstacleSlots(), 2u);
  EXPECT_EQ(w.footprintCollision({5.8, 5}), 1u);
  EXPECT_EQ(w.footprintCollision({5, 6.25}), std::nullopt);
  EXPECT_EQ(w.footprintCollision({5.1, 5}), 1u);     // 0.2 from the box
  EXPECT_EQ(w.footprintCollision({4.9, 5}), std::nullopt);  // 0.4 from the box
}

TEST(QueryTest, SweptFreeChecksTheWholeSegment) {
  const GridWorld w = twoObstacles();
  // Both ends are free, the middle runs through the disk.
  EXPECT_EQ(w.footprintCollision({2, 5}), std::nullopt);
  EXPECT_EQ(w.footprintCollision({8, 5}), std::nullopt);
  EXPECT_FALSE(w.sweptFree({2, 5}, {8, 5}));
  // Passing 1.25 from the disk's centre touches it, 1.35 does not.
  EXPECT_FALSE(w.sweptFree({2, 6.25}, {8, 6.25}));
  EXPECT_TRUE(w.sweptFree({2, 6.35}, {8, 6.35}));
  // Diagonals: stopping 1.131 from the disk touches it, 1.414 does not.
  EXPECT_FALSE(w.sweptFree({2, 2}, {4.2, 4.2}));
  EXPECT_TRUE(w.sweptFree({2, 2}, {4, 4}));
  EXPECT_TRUE(w.sweptFree({4, 4}, {2, 2}));
  // Odd lengths and directions: vertical past the box's right face at 0.35.
  EXPECT_TRUE(w.sweptFree({6.65, 1}, {6.65, 9}));
  EXPECT_FALSE(w.sweptFree({6.55, 1}, {6.55, 9}));
  // Zero length is the footprint.
  EXPECT_FALSE(w.sweptFree({6.5, 5}, {6.5, 5}));
  EXPECT_TRUE(w.sweptFree({6.65, 5}, {6.65, 5}));
}

TEST(QueryTest, FarCellsPayNoNarrowPhase) {
  GridWorld w({100, 100, 1.0, 8}, 0.3);
  w.addObstacles({cellObstacle(1, 1), cellObstacle(2, 3), cylinderObstacle(1.5, 97.5, 0.7),
                  boxObstacle(2.5, 96.0, 1.5, 0.6, 30)});
  const uint64_t built = w.narrowPhaseQueries();
  EXPECT_GT(built, 0u);
  for (int32_t r = 10; r <= 100; ++r) {
    for (int32_t c = 1; c <= 100; ++c) {
      const CellIndex ci = w.indexOf(r, c);
      ASSERT_TRUE(w.isFree(ci));
      const Eigen::Vector2d p = w.cellCentre(ci);
      ASSERT_EQ(w.footprintCollision(p), std::nullopt);
      ASSERT_TRUE(w.sweptFree(p, p + Eigen::Vector2d(1, -1)));
    }
  }
  EXPECT_EQ(w.moveMask(w.indexOf(50, 50)), 0xFF);
  EXPECT_EQ(w.narrowPhaseQueries(), built);
}

TEST(QueryTest, BuildCostDoesNotGrowWithTheGrid) {
  // One cell obstacle, robot 0.3: only the obstacle's own cell gets a query;
  // its moves go with it and every other move's capsule misses its box.
  GridWorld big({1000, 1000, 1.0, 4}, 0.3);
  big.addObstacle(cellObstacle(500, 500));
  EXPECT_EQ(big.narrowPhaseQueries(), 1u);
  EXPECT_EQ(big.blockedCells(), std::vector<CellIndex>{big.indexOf(500, 500)});

  // A yawed box with 8 moves costs the same on a small and a large grid.
  auto cost = [](int32_t n) {
    GridWorld w({n, n, 1.0, 8}, 0.3);
    const double mid = n / 2.0 + 0.3;
    w.addObstacle(boxObstacle(mid, mid, 1.7, 0.4, 20));
    return w.narrowPhaseQueries();
  };
  const uint64_t small = cost(40);
  EXPECT_EQ(cost(1000), small);
  EXPECT_LE(small, 40u);
}

TEST(QueryTest, RemovalRequeriesOnlyTheWindow) {
  GridWorld w({1000, 1000, 1.0, 4}, 0.3);
  const ObstacleId id = w.addObstacle(cellObstacle(10, 10));
  w.addObstacle(cellObstacle(900, 900));
  const uint64_t before = w.narrowPhaseQueries();
  w.removeObstacle(id);
  // The cell and its moves are asked of the broad phase, which finds nothing
  // near them: no narrow phase at all.
  EXPECT_EQ(w.narrowPhaseQueries(), before);
  EXPECT_TRUE(w.isFree(w.indexOf(10, 10)));
  EXPECT_EQ(w.moveMask(w.indexOf(10, 10)), 0x0F);
  EXPECT_EQ(w.blockedCells(), std::vector<CellIndex>{w.indexOf(900, 900)});
}

}  // namespace
}  // namespace btsynth::world
