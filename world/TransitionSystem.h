// SPDX-License-Identifier: GPL-3.0-or-later
// The read-only view of a GridWorld that the game solver walks: states are
// cells, actions are the moves in a cell's mask, and delta(c, d) is
// c + offset(d) (moveMask only holds in-grid moves, so no edge checks). A
// slippery cell's delta is non-deterministic; the solver applies that, this
// view only flags it. Every call is inline and reads the world's own arrays.
//
// The view sees later obstacle updates; it must not outlive its world, nor be
// used after the world is moved from.
#pragma once

#include <cstddef>
#include <cstdint>

#include "world/GridWorld.h"

namespace btsynth::world {

class TransitionSystem {
 public:
  explicit TransitionSystem(const GridWorld& w)
      : free_(w.free_.data()),
        slippery_(w.slippery_.data()),
        world_(&w),
        cellCount_(w.cellCount_),
        rows_(w.spec_.rows),
        cols_(w.spec_.cols),
        moveCount_(w.spec_.moves) {
    for (int d = 0; d < kDirCount; ++d) offset_[d] = w.offset_[d];
  }

  size_t cellCount() const { return cellCount_; }
  int32_t rows() const { return rows_; }
  int32_t cols() const { return cols_; }
  int moves() const { return moveCount_; }    // 4 or 8

  bool isFree(CellIndex c) const { return (free_[c >> 6] >> (c & 63)) & 1u; }
  uint8_t moveMask(CellIndex c) const { return world_->moveMask(c); }
  bool isSlippery(CellIndex c) const { return (slippery_[c >> 6] >> (c & 63)) & 1u; }

  // Signed index delta of a move: -cols for N, +1 for E, -cols+1 for NE, ...
  int64_t offset(Dir d) const { return offset_[unsigned(d)]; }
  // The cell a move in c's mask leads to.
  CellIndex successor(CellIndex c, Dir d) const { return CellIndex(int64_t(c) + offset_[unsigned(d)]); }

 private:
  const uint64_t* free_;
  const uint64_t* slippery_;
  const GridWorld* world_;
  size_t cellCount_;
  int32_t rows_, cols_;
  int moveCount_;
  int64_t offset_[kDirCount];
};

}  // namespace btsynth::world
