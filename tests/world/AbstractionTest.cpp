// SPDX-License-Identifier: GPL-3.0-or-later
// Free cells and moves decided by FCL, against hand-computed expectations:
// distances in the comments are from cell centres to obstacle geometry.
#include <gtest/gtest.h>

#include <utility>
#include <vector>

#include "WorldTestUtil.h"

namespace btsynth::world {
namespace {

using test::blockedRowCols;
using test::boxObstacle;
using test::cellObstacle;
using test::cylinderObstacle;
using test::mask;
using RowCols = std::vector<std::pair<int32_t, int32_t>>;

TEST(AbstractionTest, CellObstacleBlocksOnlyItsCell) {
  GridWorld w({3, 3, 1.0, 4}, 0.3);
  const ObstacleId id = w.addObstacle(cellObstacle(2, 2));
  EXPECT_EQ(id, 0u);
  EXPECT_EQ(blockedRowCols(w), (RowCols{{2, 2}}));
  EXPECT_EQ(w.moveMask(w.indexOf(2, 2)), 0);
  // Neighbours are 0.5 from the obstacle, more than 0.3: free, and the
  // border moves pass 0.5 from it.
  EXPECT_EQ(w.moveMask(w.indexOf(1, 1)), mask({Dir::E, Dir::S}));
  EXPECT_EQ(w.moveMask(w.indexOf(1, 2)), mask({Dir::E, Dir::W}));
  EXPECT_EQ(w.moveMask(w.indexOf(2, 1)), mask({Dir::N, Dir::S}));
  EXPECT_EQ(w.moveMask(w.indexOf(3, 3)), mask({Dir::N, Dir::W}));
  EXPECT_EQ(w.obstacle(id).label, "obstacle (2,2)");
}

TEST(AbstractionTest, DiagonalsThroughACornerDoNotExist) {
  // Obstacle (1,1) covers x in [0,1], y in [2,3]; its corner (1,2) lies on
  // the diagonal (1,2)-(2,1). The diagonal (2,2)-(1,3) passes 0.707 from it.
  GridWorld w({3, 3, 1.0, 8}, 0.3);
  w.addObstacle(cellObstacle(1, 1));
  EXPECT_EQ(w.moveMask(w.indexOf(1, 1)), 0);
  EXPECT_EQ(w.moveMask(w.indexOf(1, 2)), mask({Dir::E, Dir::S, Dir::SE}));
  EXPECT_EQ(w.moveMask(w.indexOf(1, 3)), mask({Dir::W, Dir::S, Dir::SW}));
  EXPECT_EQ(w.moveMask(w.indexOf(2, 1)), mask({Dir::E, Dir::S, Dir::SE}));
  EXPECT_EQ(w.moveMask(w.indexOf(2, 2)), 0xFF & ~dirBit(Dir::NW));
  EXPECT_EQ(w.moveMask(w.indexOf(2, 3)), mask({Dir::N, Dir::S, Dir::W, Dir::NW, Dir::SW}));
  EXPECT_EQ(w.moveMask(w.indexOf(3, 1)), mask({Dir::N, Dir::E, Dir::NE}));
  EXPECT_EQ(w.moveMask(w.indexOf(3, 2)), mask({Dir::N, Dir::E, Dir::W, Dir::NE, Dir::NW}));
  EXPECT_EQ(w.moveMask(w.indexOf(3, 3)), mask({Dir::N, Dir::W, Dir::NW}));
}

TEST(AbstractionTest, CentreObstacleCutsEveryDiagonalOfTheRing) {
  GridWorld w({3, 3, 1.0, 8}, 0.3);
  w.addObstacle(cellObstacle(2, 2));
  // Each ring diagonal runs through a corner of (2,2), each ring side 0.5 away.
  EXPECT_EQ(w.moveMask(w.indexOf(1, 1)), mask({Dir::E, Dir::S}));
  EXPECT_EQ(w.moveMask(w.indexOf(1, 2)), mask({Dir::E, Dir::W}));
  EXPECT_EQ(w.moveMask(w.indexOf(2, 3)), mask({Dir::N, Dir::S}));
  EXPECT_EQ(w.moveMask(w.indexOf(3, 1)), mask({Dir::N, Dir::E}));
}

TEST(AbstractionTest, FourMovesAroundAnLShapedWall) {
  GridWorld w({4, 4, 1.0, 4}, 0.3);
  w.addObstacles({cellObstacle(2, 2), cellObstacle(2, 3), cellObstacle(3, 2)});
  EXPECT_EQ(blockedRowCols(w), (RowCols{{2, 2}, {2, 3}, {3, 2}}));
  // (3,3) sits in the wall's inner corner: only E and S lead out.
  EXPECT_EQ(w.moveMask(w.indexOf(3, 3)), mask({Dir::E, Dir::S}));
  EXPECT_EQ(w.moveMask(w.indexOf(1, 2)), mask({Dir::E, Dir::W}));
  EXPECT_EQ(w.moveMask(w.indexOf(2, 1)), mask({Dir::N, Dir::S}));
  EXPECT_EQ(w.moveMask(w.indexOf(4, 2)), mask({Dir::E, Dir::W}));
}

TEST(AbstractionTest, BoxBlocksTheCellsAlongItsYaw) {
  // A 2.9 by 0.2 bar centred on (4,4) of a 7x7 grid reaches the centres of
  // the two cells either side along its axis (1.0 or 1.414 away, under 1.45)
  // and passes more than 0.5 (yaw 0/90) or 0.607 (45/135) from the others.
  const std::vector<std::pair<double, RowCols>> cases = {
      {0, {{4, 3}, {4, 4}, {4, 5}}},
      {90, {{3, 4}, {4, 4}, {5, 4}}},
      {45, {{3, 5}, {4, 4}, {5, 3}}},
      {135, {{3, 3}, {4, 4}, {5, 5}}},
  };
  for (const auto& [yaw, expected] : cases) {
    GridWorld w({7, 7, 1.0, 8}, 0.3);
    w.addObstacle(boxObstacle(3.5, 3.5, 2.9, 0.2, yaw));
    EXPECT_EQ(blockedRowCols(w), expected) << "yaw " << yaw;
  }
}

TEST(AbstractionTest, SmallBoxBetweenCentresBlocksMovesNotCells) {
  // A 0.2 square at the corner shared by (2,2),(2,3),(3,2),(3,3) of a 4x4
  // grid: centres are 0.707 from its centre, 0.566 from its corners; the four
  // sides between them pass 0.4 from it, all more than 0.3...
  GridWorld far({4, 4, 1.0, 8}, 0.3);
  far.addObstacle(boxObstacle(2.0, 2.0, 0.2, 0.2));
  EXPECT_TRUE(far.blockedCells().empty());
  EXPECT_EQ(far.moveMask(far.indexOf(2, 2)), 0xFF & ~dirBit(Dir::SE));
  EXPECT_EQ(far.moveMask(far.indexOf(2, 3)), 0xFF & ~dirBit(Dir::SW));
  // ...but not more than 0.45: the sides close too, the cells stay free.
  GridWorld near({4, 4, 1.0, 8}, 0.45);
  near.addObstacle(boxObstacle(2.0, 2.0, 0.2, 0.2));
  EXPECT_TRUE(near.blockedCells().empty());
  EXPECT_EQ(near.moveMask(near.indexOf(2, 2)), mask({Dir::N, Dir::W, Dir::NE, Dir::SW, Dir::NW}));
  EXPECT_EQ(near.moveMask(near.indexOf(3, 3)), mask({Dir::E, Dir::S, Dir::NE, Dir::SE, Dir::SW}));
}

TEST(AbstractionTest, CylinderBlocksByDistance) {
  // Radius 0.8 at the centre of (4,4): 4-neighbours are 1.0 away (< 1.1),
  // diagonal ones 1.414 (> 1.1).
  GridWorld wide({7, 7, 1.0, 4}, 0.3);
  wide.addObstacle(cylinderObstacle(3.5, 3.5, 0.8));
  EXPECT_EQ(blockedRowCols(wide), (RowCols{{3, 4}, {4, 3}, {4, 4}, {4, 5}, {5, 4}}));
  GridWorld narrow({7, 7, 1.0, 4}, 0.3);
  narrow.addObstacle(cylinderObstacle(3.5, 3.5, 0.6));
  EXPECT_EQ(blockedRowCols(narrow), (RowCols{{4, 4}}));
}

TEST(AbstractionTest, CylinderOnACornerBlocksTheMovesAroundIt) {
  // Radius 0.3 at (3,3) of a 5x5 grid, robot 0.3: the four cells around it
  // are 0.707 away (free), the moves between them pass 0.5 or 0 away.
  GridWorld w({5, 5, 1.0, 8}, 0.3);
  w.addObstacle(cylinderObstacle(3.0, 3.0, 0.3));
  EXPECT_TRUE(w.blockedCells().empty());
  EXPECT_EQ(w.moveMask(w.indexOf(2, 3)), 0xFF & ~mask({Dir::E, Dir::S, Dir::SE}));
  EXPECT_EQ(w.moveMask(w.indexOf(2, 4)), 0xFF & ~mask({Dir::W, Dir::S, Dir::SW}));
  EXPECT_EQ(w.moveMask(w.indexOf(3, 3)), 0xFF & ~mask({Dir::N, Dir::E, Dir::NE}));
  EXPECT_EQ(w.moveMask(w.indexOf(3, 4)), 0xFF & ~mask({Dir::N, Dir::W, Dir::NW}));
  EXPECT_EQ(w.moveMask(w.indexOf(1, 3)), 0xFF & ~mask({Dir::N, Dir::NE, Dir::NW}));
}

TEST(AbstractionTest, WideRobotBlocksCellsNextToAnObstacle) {
  // Radius 0.6 > s/2: 4-neighbours of (2,2) are 0.5 from it, corners 0.707.
  for (int moves : {4, 8}) {
    GridWorld w({3, 3, 1.0, moves}, 0.6);
    w.addObstacle(cellObstacle(2, 2));
    EXPECT_EQ(blockedRowCols(w), (RowCols{{1, 2}, {2, 1}, {2, 2}, {2, 3}, {3, 2}})) << moves;
    // The free corners have no free neighbour left.
    for (CellIndex c = 0; c < w.cellCount(); ++c) EXPECT_EQ(w.moveMask(c), 0) << moves << " " << c;
  }
}

TEST(AbstractionTest, TouchingCountsAsCollision) {
  // Radius exactly s/2: the neighbours' footprints only touch the obstacle.
  GridWorld w({3, 3, 1.0, 4}, 0.5);
  w.addObstacle(cellObstacle(2, 2));
  EXPECT_EQ(blockedRowCols(w), (RowCols{{1, 2}, {2, 1}, {2, 2}, {2, 3}, {3, 2}}));
  // And a hair less leaves them free.
  GridWorld v({3, 3, 1.0, 4}, 0.5 - 1e-6);
  v.addObstacle(cellObstacle(2, 2));
  EXPECT_EQ(blockedRowCols(v), (RowCols{{2, 2}}));
}

TEST(AbstractionTest, TouchingAlongAMoveCountsAsCollision) {
  // A 0.2 square whose top edge is y = 2.0, under the middle of the move
  // (1,1)-(1,2) along y = 2.5: robot 0.5 touches it there, while the two
  // cells are 0.64 from it.
  for (double radius : {0.5, 0.5 - 1e-6}) {
    GridWorld w({3, 3, 1.0, 4}, radius);
    w.addObstacle(boxObstacle(1.0, 1.9, 0.2, 0.2));
    EXPECT_TRUE(w.isFree(w.indexOf(1, 1)));
    EXPECT_TRUE(w.isFree(w.indexOf(1, 2)));
    EXPECT_EQ((w.moveMask(w.indexOf(1, 1)) & dirBit(Dir::E)) != 0, radius < 0.5) << radius;
  }
}

TEST(AbstractionTest, CellSizeScalesTheGeometry) {
  // The cylinder case above at s = 0.25: every length scales by a quarter.
  GridWorld w({7, 7, 0.25, 4}, 0.075);
  w.addObstacle(cylinderObstacle(0.875, 0.875, 0.2));
  EXPECT_EQ(blockedRowCols(w), (RowCols{{3, 4}, {4, 3}, {4, 4}, {4, 5}, {5, 4}}));
}

TEST(AbstractionTest, GeometryOutsideTheGridStillBlocksTheEdge) {
  // A disk centred 0.2 left of the grid reaches 0.6 into column 1: 0.7 from
  // the centre of (2,1), 1.22 from those of (1,1) and (3,1).
  GridWorld w({3, 3, 1.0, 4}, 0.3);
  w.addObstacle(cylinderObstacle(-0.2, 1.5, 0.8));
  EXPECT_EQ(blockedRowCols(w), (RowCols{{2, 1}}));
  GridWorld out({3, 3, 1.0, 4}, 0.3);
  out.addObstacle(cylinderObstacle(-5, -5, 1));
  EXPECT_TRUE(out.blockedCells().empty());
  EXPECT_EQ(out.narrowPhaseQueries(), 0u);
}

// /work/shared/spec/examples/paper_scenario1.bts, the paper's Fig. 6.
TEST(AbstractionTest, PaperScenario1) {
  const RowCols cells = {{2, 2}, {2, 3}, {2, 4}, {3, 2}, {3, 4}, {4, 2},
                         {4, 4}, {5, 4}, {5, 5}, {5, 6}, {7, 5}};
  GridWorld w({7, 9, 1.0, 4}, 0.3);
  std::vector<Obstacle> os;
  for (auto [r, c] : cells) os.push_back(cellObstacle(r, c));
  w.addObstacles(os);
  EXPECT_EQ(blockedRowCols(w), cells);
  int moves = 0;
  for (CellIndex c = 0; c < w.cellCount(); ++c) {
    for (Dir d : {Dir::N, Dir::E, Dir::S, Dir::W}) {
      const auto n = w.neighbour(c, d);
      const bool expected = w.isFree(c) && n && w.isFree(*n);
      EXPECT_EQ((w.moveMask(c) & dirBit(d)) != 0, expected) << w.rowOf(c) << "," << w.colOf(c) << " " << dirName(d);
      moves += expected;
    }
  }
  // 52 free cells; the directed moves between free 4-neighbours.
  EXPECT_EQ(moves, 152);
}

}  // namespace
}  // namespace btsynth::world
