// SPDX-License-Identifier: GPL-3.0-or-later
// The game the winning sets are computed on: the paper's T_E read off a
// GridWorld. The robot's actions in cell c are `stay` (δ = {c}) and one move
// per existing direction. In a slippery cell every move has the same,
// non-deterministic outcome: any cell a move from c reaches (the
// environment's choice). docs/semantics.md explains why staying never slips.
#pragma once

#include <array>
#include <cstdint>

#include "interpreter/model/CellSet.h"
#include "world/GridWorld.h"

namespace btsynth::interp {

class Game {
 public:
  explicit Game(const world::GridWorld& w);
  // The same grid with every slippery cell made deterministic: used only to
  // explain why a mission is unrealizable.
  Game withoutSlips() const { Game g = *this; g.ignore_slips_ = true; return g; }

  const world::GridWorld& world() const { return world_; }
  size_t cellCount() const { return cells_; }
  bool isFree(CellIndex c) const { return world_.isFree(c); }
  bool isSlippery(CellIndex c) const { return !ignore_slips_ && world_.isSlippery(c); }
  // The slippery cells as row-major words; nullptr when slips are ignored.
  const uint64_t* slipperyWords() const { return ignore_slips_ ? nullptr : world_.slipperyWords(); }
  uint8_t moveMask(CellIndex c) const { return world_.moveMask(c); }
  CellIndex step(CellIndex c, int dir) const { return static_cast<CellIndex>(int64_t(c) + delta_[dir]); }
  int directions() const { return dirs_; }

  // f(n) for every cell a move from c can reach (its successors).
  template <class F> void forEachSuccessor(CellIndex c, F&& f) const {
    uint8_t m = moveMask(c);
    for (int d = 0; d < dirs_; ++d)
      if (m & (1u << d)) f(step(c, d));
  }
  // f(n) for every cell a move from c in direction `dir` may end in: on ice
  // any successor (the environment's choice), else the cell in that direction.
  template <class F> void forEachOutcome(CellIndex c, int dir, F&& f) const {
    if (isSlippery(c)) forEachSuccessor(c, f);
    else f(step(c, dir));
  }
  // Moves are symmetric (the swept footprint is the same both ways), so a
  // cell's predecessors are its successors.
  template <class F> void forEachPredecessor(CellIndex c, F&& f) const { forEachSuccessor(c, f); }

 private:
  const world::GridWorld& world_;
  size_t cells_;
  int dirs_;
  std::array<int64_t, 8> delta_{};
  bool ignore_slips_ = false;
};

}  // namespace btsynth::interp
