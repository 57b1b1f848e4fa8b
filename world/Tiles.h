// SPDX-License-Identifier: GPL-3.0-or-later
// 8×8 tiles of cells, one 64-bit word per tile: the layout the move planes
// of a GridWorld and the attractor's bit-parallel search work in. A
// wavefront on a grid is a line (a diagonal one on a 4-move grid); in
// row-major words such a line touches one cell a word, in 8×8 tiles eight.
//
// Rows and columns here are 0-based. Cell (r, c) is bit (r % 8) * 8 + c % 8
// of tile (r / 8) * tileCols + c / 8. Bits of cells past the grid's last
// row or column are padding and kept 0 by everything that writes tiles.
#pragma once

#include <cassert>
#include <cstddef>
#include <cstdint>

#include "world/Grid.h"

namespace btsynth::world {

class TileGrid {
 public:
  // Masks of a tile's edge columns and rows.
  static constexpr uint64_t kCol0 = 0x0101010101010101ull;
  static constexpr uint64_t kCol7 = kCol0 << 7;
  static constexpr uint64_t kRow0 = 0xFFull;
  static constexpr uint64_t kRow7 = kRow0 << 56;

  TileGrid() = default;
  TileGrid(int32_t rows, int32_t cols);

  uint32_t rows() const { return rows_; }
  uint32_t cols() const { return cols_; }
  uint32_t tileRows() const { return tile_rows_; }
  uint32_t tileCols() const { return tile_cols_; }
  size_t tileCount() const { return size_t(tile_rows_) * tile_cols_; }

  // The 0-based row of a cell index, by a multiply instead of a division
  // (Lemire's fastdiv, exact for 32-bit indices).
  uint32_t rowOf(CellIndex c) const {
    return cols_ == 1 ? c : uint32_t((unsigned __int128)magic_ * c >> 64);
  }
  size_t tileOf(uint32_t r, uint32_t c) const { return size_t(r >> 3) * tile_cols_ + (c >> 3); }
  static unsigned bitOf(uint32_t r, uint32_t c) { return (r & 7) * 8 + (c & 7); }
  // Tile and bit of a cell index.
  void locate(CellIndex c, size_t& tile, unsigned& bit) const {
    const uint32_t r = rowOf(c), col = c - r * cols_;
    tile = tileOf(r, col);
    bit = bitOf(r, col);
  }
  CellIndex cellOf(size_t tile, unsigned bit) const {
    const uint32_t r = uint32_t(tile / tile_cols_) * 8 + (bit >> 3);
    const uint32_t c = uint32_t(tile % tile_cols_) * 8 + (bit & 7);
    assert(r < rows_ && c < cols_);
    return r * cols_ + c;
  }

  // Row-major bitset words (bit c of the grid is cell c) to tiles and back.
  // `tiles` has tileCount() words, `rowMajor` (rows*cols + 63) / 64; both
  // are overwritten whole.
  void toTiles(const uint64_t* rowMajor, uint64_t* tiles) const;
  void fromTiles(const uint64_t* tiles, uint64_t* rowMajor) const;

 private:
  uint32_t rows_ = 0, cols_ = 0, tile_rows_ = 0, tile_cols_ = 0;
  uint64_t magic_ = 0;
};

}  // namespace btsynth::world
