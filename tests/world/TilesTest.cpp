// SPDX-License-Identifier: GPL-3.0-or-later
// The 8×8 tile layout: index arithmetic and the conversions to and from
// row-major bitsets, on shapes whose rows start on a byte and shapes whose
// rows do not, checked cell by cell against the definition.
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "world/GridWorld.h"
#include "world/Tiles.h"

namespace btsynth::world {
namespace {

struct Shape { int32_t rows, cols; };
const Shape kShapes[] = {{1, 1}, {1, 70}, {70, 1}, {8, 8}, {9, 17}, {16, 64}, {13, 100}, {31, 63}, {64, 65}, {3, 200}};

bool rowMajorBit(const std::vector<uint64_t>& w, size_t c) { return (w[c >> 6] >> (c & 63)) & 1; }

TEST(TilesTest, LocateAndCellOfInvertEachOther) {
  for (const Shape& s : kShapes) {
    const TileGrid tg(s.rows, s.cols);
    EXPECT_EQ(tg.tileCount(), size_t((s.rows + 7) / 8) * size_t((s.cols + 7) / 8));
    for (uint32_t r = 0; r < uint32_t(s.rows); ++r)
      for (uint32_t c = 0; c < uint32_t(s.cols); ++c) {
        const CellIndex i = r * uint32_t(s.cols) + c;
        EXPECT_EQ(tg.rowOf(i), r);
        size_t t;
        unsigned b;
        tg.locate(i, t, b);
        EXPECT_EQ(t, size_t(r / 8) * tg.tileCols() + c / 8);
        EXPECT_EQ(b, (r % 8) * 8 + c % 8);
        EXPECT_EQ(tg.cellOf(t, b), i);
      }
  }
}

TEST(TilesTest, RowOfIsExactForLargeIndices) {
  // The multiply replaces a division; it must hold up to 2^32 - 1.
  for (int32_t cols : {3, 7, 1000, 10000, 65535, 65536, 99991}) {
    const TileGrid tg(int32_t((uint64_t{1} << 32) / uint64_t(cols) - 1), cols);
    for (uint64_t i : {uint64_t{0}, uint64_t(cols) - 1, uint64_t(cols), (uint64_t{1} << 32) - uint64_t(cols) - 1,
                       uint64_t(4000000000u), uint64_t(cols) * 12345 + 17})
      if (i < uint64_t(tg.rows()) * uint64_t(cols)) {
        EXPECT_EQ(tg.rowOf(CellIndex(i)), uint32_t(i / uint64_t(cols))) << cols;
      }
  }
}

TEST(TilesTest, ConversionsRoundTripAndPadWithZeros) {
  std::mt19937_64 rng(7);
  for (const Shape& s : kShapes) {
    const TileGrid tg(s.rows, s.cols);
    const size_t cells = size_t(s.rows) * size_t(s.cols), words = (cells + 63) / 64;
    std::vector<uint64_t> rm(words);
    for (auto& w : rm) w = rng();
    if (cells % 64) rm.back() &= (uint64_t{1} << (cells % 64)) - 1;
    std::vector<uint64_t> tiles(tg.tileCount(), ~uint64_t{0});   // overwritten whole
    tg.toTiles(rm.data(), tiles.data());
    for (uint32_t tr = 0; tr < tg.tileRows(); ++tr)
      for (uint32_t tc = 0; tc < tg.tileCols(); ++tc)
        for (unsigned b = 0; b < 64; ++b) {
          const uint32_t r = tr * 8 + b / 8, c = tc * 8 + b % 8;
          const bool bit = (tiles[size_t(tr) * tg.tileCols() + tc] >> b) & 1;
          if (r >= uint32_t(s.rows) || c >= uint32_t(s.cols)) EXPECT_FALSE(bit) << "padding";
          else EXPECT_EQ(bit, rowMajorBit(rm, size_t(r) * size_t(s.cols) + c)) << r << "," << c;
        }
    std::vector<uint64_t> back(words, ~uint64_t{0});
    tg.fromTiles(tiles.data(), back.data());
    EXPECT_EQ(back, rm) << s.rows << "x" << s.cols;
  }
}

TEST(TilesTest, MovePlanesAgreeWithTheMoveMasks) {
  // The planes are what moveMask reads; this checks them against the
  // definition of an empty world's moves, padding included.
  for (int moves : {4, 8})
    for (const Shape& s : kShapes) {
      GridWorld w({s.rows, s.cols, 1.0, moves}, 0.3);
      const TileGrid& tg = w.tiles();
      for (size_t t = 0; t < tg.tileCount(); ++t)
        for (int d = 0; d < moves; ++d) {
          const uint64_t plane = w.movePlanes()[t * size_t(moves) + size_t(d)];
          for (unsigned b = 0; b < 64; ++b) {
            const int32_t r = int32_t(t / tg.tileCols()) * 8 + int32_t(b / 8), c = int32_t(t % tg.tileCols()) * 8 + int32_t(b % 8);
            const int32_t nr = r + dirRowStep(Dir(d)), nc = c + dirColStep(Dir(d));
            const bool expected = r < s.rows && c < s.cols && nr >= 0 && nr < s.rows && nc >= 0 && nc < s.cols;
            EXPECT_EQ(bool((plane >> b) & 1), expected) << s.rows << "x" << s.cols << " " << dirName(Dir(d));
          }
        }
    }
}

}  // namespace
}  // namespace btsynth::world
