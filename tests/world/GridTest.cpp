// SPDX-License-Identifier: GPL-3.0-or-later
// The grid's index arithmetic, frame, empty-world masks and the transition
// system view.
#include <gtest/gtest.h>

#include "WorldTestUtil.h"

namespace btsynth::world {
namespace {

using test::mask;

TEST(GridTest, IndicesAreRowMajorAndOneBased) {
  GridWorld w({7, 9, 1.0, 4}, 0.3);
  EXPECT_EQ(w.cellCount(), 63u);
  EXPECT_EQ(w.indexOf(1, 1), 0u);
  EXPECT_EQ(w.indexOf(1, 9), 8u);
  EXPECT_EQ(w.indexOf(2, 1), 9u);
  EXPECT_EQ(w.indexOf(7, 9), 62u);
  EXPECT_EQ(w.rowOf(40), 5);
  EXPECT_EQ(w.colOf(40), 5);
}

TEST(GridTest, CentresFollowTheWorldFrame) {
  GridWorld w({7, 9, 0.5, 4}, 0.1);
  // ((c-0.5)s, (rows-r+0.5)s): row 7 is at the bottom, next to the origin.
  EXPECT_EQ(w.cellCentre(w.indexOf(7, 1)), Eigen::Vector2d(0.25, 0.25));
  EXPECT_EQ(w.cellCentre(w.indexOf(1, 1)), Eigen::Vector2d(0.25, 3.25));
  EXPECT_EQ(w.cellCentre(w.indexOf(4, 9)), Eigen::Vector2d(4.25, 1.75));
}

TEST(GridTest, CellAtIsHalfOpen) {
  GridWorld w({7, 9, 1.0, 4}, 0.3);
  EXPECT_EQ(w.cellAt({0.0, 0.0}), w.indexOf(7, 1));
  EXPECT_EQ(w.cellAt({0.999, 0.999}), w.indexOf(7, 1));
  EXPECT_EQ(w.cellAt({1.0, 1.0}), w.indexOf(6, 2));
  EXPECT_EQ(w.cellAt({8.5, 6.5}), w.indexOf(1, 9));
  EXPECT_EQ(w.cellAt({9.0, 3.0}), std::nullopt);
  EXPECT_EQ(w.cellAt({3.0, 7.0}), std::nullopt);
  EXPECT_EQ(w.cellAt({-0.01, 3.0}), std::nullopt);
  EXPECT_EQ(w.cellAt({std::nan(""), 3.0}), std::nullopt);
  for (CellIndex c = 0; c < w.cellCount(); ++c) EXPECT_EQ(w.cellAt(w.cellCentre(c)), c);
}

TEST(GridTest, NeighboursStopAtTheEdge) {
  GridWorld w({3, 4, 1.0, 8}, 0.3);
  const CellIndex corner = w.indexOf(1, 1);
  EXPECT_EQ(w.neighbour(corner, Dir::N), std::nullopt);
  EXPECT_EQ(w.neighbour(corner, Dir::W), std::nullopt);
  EXPECT_EQ(w.neighbour(corner, Dir::NE), std::nullopt);
  EXPECT_EQ(w.neighbour(corner, Dir::E), w.indexOf(1, 2));
  EXPECT_EQ(w.neighbour(corner, Dir::S), w.indexOf(2, 1));
  EXPECT_EQ(w.neighbour(corner, Dir::SE), w.indexOf(2, 2));
  const CellIndex mid = w.indexOf(2, 3);
  EXPECT_EQ(w.neighbour(mid, Dir::NE), w.indexOf(1, 4));
  EXPECT_EQ(w.neighbour(mid, Dir::SW), w.indexOf(3, 2));
  EXPECT_EQ(w.neighbour(mid, Dir::NW), w.indexOf(1, 2));
  EXPECT_EQ(w.neighbour(w.indexOf(3, 4), Dir::SE), std::nullopt);
}

TEST(GridTest, DirectionsPairUp) {
  EXPECT_EQ(opposite(Dir::N), Dir::S);
  EXPECT_EQ(opposite(Dir::E), Dir::W);
  EXPECT_EQ(opposite(Dir::NE), Dir::SW);
  EXPECT_EQ(opposite(Dir::SE), Dir::NW);
  EXPECT_EQ(opposite(Dir::NW), Dir::SE);
  EXPECT_STREQ(dirName(Dir::SW), "SW");
  EXPECT_EQ(allMovesMask(4), 0x0F);
  EXPECT_EQ(allMovesMask(8), 0xFF);
}

TEST(GridTest, EmptyWorldHasEveryInGridMove) {
  GridWorld four({3, 3, 1.0, 4}, 0.3);
  EXPECT_EQ(four.moveMask(four.indexOf(1, 1)), mask({Dir::E, Dir::S}));
  EXPECT_EQ(four.moveMask(four.indexOf(2, 2)), 0x0F);
  EXPECT_EQ(four.moveMask(four.indexOf(3, 2)), mask({Dir::N, Dir::E, Dir::W}));
  EXPECT_TRUE(four.blockedCells().empty());

  GridWorld eight({3, 3, 1.0, 8}, 0.3);
  EXPECT_EQ(eight.moveMask(eight.indexOf(1, 1)), mask({Dir::E, Dir::S, Dir::SE}));
  EXPECT_EQ(eight.moveMask(eight.indexOf(2, 2)), 0xFF);
  EXPECT_EQ(eight.moveMask(eight.indexOf(3, 3)), mask({Dir::N, Dir::W, Dir::NW}));

  GridWorld row({1, 5, 1.0, 8}, 0.3);
  EXPECT_EQ(row.moveMask(0), mask({Dir::E}));
  EXPECT_EQ(row.moveMask(2), mask({Dir::E, Dir::W}));
  EXPECT_EQ(row.moveMask(4), mask({Dir::W}));

  GridWorld tall({5, 1, 1.0, 4}, 0.3);
  EXPECT_EQ(tall.moveMask(0), mask({Dir::S}));
  EXPECT_EQ(tall.moveMask(3), mask({Dir::N, Dir::S}));
  EXPECT_EQ(tall.moveMask(4), mask({Dir::N}));
}

TEST(GridTest, SlipperyIsAFlag) {
  GridWorld w({3, 5, 1.0, 4}, 0.3);
  w.setSlippery(w.indexOf(3, 5), true);
  w.setSlippery(w.indexOf(1, 2), true);
  w.setSlippery(w.indexOf(1, 2), false);
  for (CellIndex c = 0; c < w.cellCount(); ++c) EXPECT_EQ(w.isSlippery(c), c == w.indexOf(3, 5)) << c;
  EXPECT_EQ(w.moveMask(w.indexOf(3, 5)), mask({Dir::N, Dir::W}));
}

TEST(GridTest, StorageIsABitACellPerBitsetAndPerMoveDirection) {
  // Two bitsets of 15625 words, and 125 × 125 tiles of one word per direction.
  GridWorld eight({1000, 1000, 1.0, 8}, 0.3);
  EXPECT_EQ(eight.abstractionBytes(), 2u * 15625u * 8u + 15625u * 8u * 8u);   // 1.25 bytes a cell
  GridWorld four({1000, 1000, 1.0, 4}, 0.3);
  EXPECT_EQ(four.abstractionBytes(), 2u * 15625u * 8u + 15625u * 4u * 8u);    // 0.75 bytes a cell
  // Ragged edges pad the last tile row and column.
  GridWorld ragged({9, 17, 1.0, 4}, 0.3);
  EXPECT_EQ(ragged.abstractionBytes(), 2u * 3u * 8u + 2u * 3u * 4u * 8u);
}

}  // namespace
}  // namespace btsynth::world
