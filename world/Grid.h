// SPDX-License-Identifier: GPL-3.0-or-later
// The vocabulary of the grid: cell indices, the eight move directions and the
// grid's shape. Cells are (row, col), 1-based, row 1 at the top (the paper's
// S_ij); a CellIndex is the row-major 0-based (row-1)*cols + (col-1).
#pragma once

#include <compare>
#include <cstdint>

namespace btsynth::world {

using CellIndex = uint32_t;

// N is towards row 1. A 4-move grid uses N, E, S, W only; the diagonal values
// follow so that the low four bits of a move mask are the 4-move grid's.
enum class Dir : uint8_t { N, E, S, W, NE, SE, SW, NW };

inline constexpr int kDirCount = 8;

// A cell (row, col), 1-based: the way the language, the trace and the
// messages name it. The one place that turns it into an index is GridSpec.
struct Cell {
  int32_t row = 1;
  int32_t col = 1;
  friend auto operator<=>(const Cell&, const Cell&) = default;
};

struct GridSpec {
  int32_t rows = 0;
  int32_t cols = 0;
  double cellSize = 1.0;   // metres, the side s of a square cell
  int moves = 4;           // 4 or 8

  constexpr bool contains(Cell c) const { return c.row >= 1 && c.col >= 1 && c.row <= rows && c.col <= cols; }
  // Row-major, 0-based; `c` must be inside.
  constexpr CellIndex index(Cell c) const { return CellIndex(c.row - 1) * CellIndex(cols) + CellIndex(c.col - 1); }
  constexpr Cell cell(CellIndex i) const { return {int32_t(i / CellIndex(cols)) + 1, int32_t(i % CellIndex(cols)) + 1}; }
};

constexpr uint8_t dirBit(Dir d) { return uint8_t(1u << unsigned(d)); }

// The direction that undoes `d`: N<->S, E<->W, NE<->SW, SE<->NW.
constexpr Dir opposite(Dir d) {
  unsigned i = unsigned(d);
  return Dir(i < 4 ? (i + 2) % 4 : 4 + (i - 4 + 2) % 4);
}

constexpr int32_t dirRowStep(Dir d) {
  constexpr int32_t step[kDirCount] = {-1, 0, 1, 0, -1, 1, 1, -1};
  return step[unsigned(d)];
}

constexpr int32_t dirColStep(Dir d) {
  constexpr int32_t step[kDirCount] = {0, 1, 0, -1, 1, 1, -1, -1};
  return step[unsigned(d)];
}

// "N", "E", ..., "NW": for messages and test names.
const char* dirName(Dir d);

// The mask of every direction a grid with `moves` moves uses (0x0F or 0xFF).
constexpr uint8_t allMovesMask(int moves) { return moves == 8 ? 0xFF : 0x0F; }

}  // namespace btsynth::world
