// SPDX-License-Identifier: GPL-3.0-or-later
// The baselines the product is checked and timed against.
//
// Literal: Algorithms 6 and 8 as the paper writes them, on sets: CPre over
// every state of the grid each round, Γ[m] = CPre(Γ[m-1]) restricted to
// W_A, until S_cur stops growing. Algorithm 8's early return once s_start
// is in S_cur is left out: the product needs the whole attractor (W is
// the union over the MoveTo actions, and later legs start anywhere in it),
// and the check compares whole sets.
//
// Worklist: the product's previous reachFixpoint (a queue BFS with 32-bit
// layers and a countdown byte per cell), kept to check the compact one at
// sizes where the literal iteration takes too long.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "interpreter/winning/CellBits.h"
#include "interpreter/winning/Fixpoints.h"
#include "interpreter/winning/Game.h"

namespace btsynth::bench {

using interp::CellBits;
using interp::CellIndex;
using interp::Game;

// The game as the baselines read it: a move byte per cell, row-major, as
// GridWorld stored moves before its tile planes. Built once from a Game,
// outside the timed loops, so that the baselines pay nothing for the
// product's layout (a cell's mask from the planes is a gather of 4 or 8
// bits; here it is one load, as the baselines were measured before).
class ByteGame {
 public:
  explicit ByteGame(const Game& g);
  size_t cellCount() const { return g_->cellCount(); }
  bool isFree(CellIndex c) const { return g_->isFree(c); }
  bool isSlippery(CellIndex c) const { return g_->isSlippery(c); }
  uint8_t moveMask(CellIndex c) const { return masks_[c]; }
  template <class F> void forEachSuccessor(CellIndex c, F&& f) const {
    const unsigned m = masks_[c];
    for (int d = 0; d < dirs_; ++d)
      if (m & (1u << d)) f(g_->step(c, d));
  }
  template <class F> void forEachPredecessor(CellIndex c, F&& f) const { forEachSuccessor(c, f); }

 private:
  const Game* g_;
  std::vector<uint8_t> masks_;
  int dirs_;
};

// CPre(X) = { b ∈ S | ∃a: δ(b, a) ⊆ X } over every free cell, stay included.
CellBits literalCPre(const ByteGame& g, const CellBits& x);

// Algorithm 6: W_A = W_R; for each □C: S_pre = [[C]] ∩ W_A, iterated
// S_pre = S_pre ∩ CPre(S_pre) to its fixpoint, W_A = W_A ∩ S_pre.
CellBits literalSafety(const ByteGame& g, const CellBits& wr, const std::vector<CellBits>& goods);

struct LiteralReach {
  CellBits cells;
  std::vector<uint32_t> layer;   // the m of the first Γ[m] holding the cell; kNoLayer outside
  uint32_t depth = 0;
  uint32_t rounds = 0;
};
// Algorithm 8 from Γ[0] = target ∩ W_A ∩ S.
LiteralReach literalReach(const ByteGame& g, const CellBits& wa, const CellBits& target);

struct WorklistReach {
  CellBits cells;
  std::vector<uint32_t> layer;
  uint32_t depth = 0;
};
WorklistReach worklistReach(const ByteGame& g, const CellBits& within, const CellBits& target);

// "" when `a` has exactly these cells, layers and depth; else the first difference.
std::string compareAttractor(const interp::Attractor& a, const CellBits& cells,
                             const std::vector<uint32_t>& layer, uint32_t depth);

}  // namespace btsynth::bench
