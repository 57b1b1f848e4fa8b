// SPDX-License-Identifier: GPL-3.0-or-later
#include "world/Tiles.h"

#include <bit>
#include <cstring>
#include <limits>

namespace btsynth::world {

static_assert(std::endian::native == std::endian::little, "bit c of a bitset is bit c % 8 of byte c / 8");

TileGrid::TileGrid(int32_t rows, int32_t cols)
    : rows_(uint32_t(rows)),
      cols_(uint32_t(cols)),
      tile_rows_((uint32_t(rows) + 7) / 8),
      tile_cols_((uint32_t(cols) + 7) / 8),
      magic_(cols > 1 ? std::numeric_limits<uint64_t>::max() / uint64_t(cols) + 1 : 0) {
  assert(rows >= 1 && cols >= 1);
}

namespace {

// The 8 bits of a row-major bitset from bit `pos` on.
uint64_t bitsAt(const uint64_t* words, size_t wordCount, uint64_t pos) {
  const size_t w = size_t(pos >> 6);
  const unsigned s = unsigned(pos & 63);
  uint64_t v = words[w] >> s;
  if (s > 56 && w + 1 < wordCount) v |= words[w + 1] << (64 - s);
  return v & 0xFF;
}

}  // namespace

void TileGrid::toTiles(const uint64_t* rowMajor, uint64_t* tiles) const {
  std::memset(tiles, 0, tileCount() * sizeof(uint64_t));
  const uint64_t lastCols = cols_ % 8 ? (uint64_t{1} << (cols_ % 8)) - 1 : 0xFF;
  if (cols_ % 8 == 0) {
    // Every row starts on a byte: a tile row is a byte of the bitset.
    const auto* bytes = reinterpret_cast<const uint8_t*>(rowMajor);
    for (uint32_t r = 0; r < rows_; ++r) {
      const uint8_t* row = bytes + size_t(r) * (cols_ / 8);
      uint64_t* out = tiles + size_t(r >> 3) * tile_cols_;
      const unsigned shift = (r & 7) * 8;
      for (uint32_t tc = 0; tc < tile_cols_; ++tc) out[tc] |= uint64_t(row[tc]) << shift;
    }
    return;
  }
  const size_t wordCount = (size_t(rows_) * cols_ + 63) / 64;
  for (uint32_t r = 0; r < rows_; ++r) {
    uint64_t* out = tiles + size_t(r >> 3) * tile_cols_;
    const unsigned shift = (r & 7) * 8;
    const uint64_t base = uint64_t(r) * cols_;
    for (uint32_t tc = 0; tc < tile_cols_; ++tc) {
      uint64_t b = bitsAt(rowMajor, wordCount, base + uint64_t(tc) * 8);
      if (tc + 1 == tile_cols_) b &= lastCols;
      out[tc] |= b << shift;
    }
  }
}

void TileGrid::fromTiles(const uint64_t* tiles, uint64_t* rowMajor) const {
  const size_t wordCount = (size_t(rows_) * cols_ + 63) / 64;
  std::memset(rowMajor, 0, wordCount * sizeof(uint64_t));
  const uint64_t lastCols = cols_ % 8 ? (uint64_t{1} << (cols_ % 8)) - 1 : 0xFF;
  if (cols_ % 8 == 0) {
    auto* bytes = reinterpret_cast<uint8_t*>(rowMajor);
    for (uint32_t r = 0; r < rows_; ++r) {
      uint8_t* row = bytes + size_t(r) * (cols_ / 8);
      const uint64_t* in = tiles + size_t(r >> 3) * tile_cols_;
      const unsigned shift = (r & 7) * 8;
      for (uint32_t tc = 0; tc < tile_cols_; ++tc) row[tc] = uint8_t(in[tc] >> shift);
    }
    return;
  }
  for (uint32_t r = 0; r < rows_; ++r) {
    const uint64_t* in = tiles + size_t(r >> 3) * tile_cols_;
    const unsigned shift = (r & 7) * 8;
    const uint64_t base = uint64_t(r) * cols_;
    for (uint32_t tc = 0; tc < tile_cols_; ++tc) {
      uint64_t b = (in[tc] >> shift) & 0xFF;
      if (tc + 1 == tile_cols_) b &= lastCols;
      if (!b) continue;
      const uint64_t pos = base + uint64_t(tc) * 8;
      const size_t w = size_t(pos >> 6);
      const unsigned s = unsigned(pos & 63);
      rowMajor[w] |= b << s;
      // Only cells of the grid spill over, so the next word exists then.
      if (s > 56 && (b >> (64 - s))) rowMajor[w + 1] |= b >> (64 - s);
    }
  }
}

}  // namespace btsynth::world
