// SPDX-License-Identifier: GPL-3.0-or-later
// The paper's winning-set fixpoints (Algorithms 5, 6 and 8), each in time
// linear in |S| + |δ| with a worklist instead of the paper's repeated
// whole-set iteration. docs/algorithms.md maps each to the paper.
#pragma once

#include <cstdint>
#include <limits>
#include <vector>

#include "interpreter/winning/CellBits.h"
#include "interpreter/winning/Game.h"

namespace btsynth::interp {

constexpr uint32_t kNoLayer = std::numeric_limits<uint32_t>::max();

// CPre(X) = { c free | ∃a: δ(c, a) ⊆ X }, with `stay` among the actions.
CellBits controlledPredecessor(const Game& g, const CellBits& x);

// Algorithm 6, Safety: νX. good ∩ CPre(X). Because `stay` is always an
// action, this is good ∩ free; it is spelled out as the fixpoint so the
// baseline in bench/ can check it against the literal iteration.
CellBits safetyFixpoint(const Game& g, const CellBits& good);

// Algorithm 5, Response (next-step): νX. { c ∈ X | c ∉ trigger or
// ∃a: δ(c,a) ⊆ answer ∩ X }: wherever q may hold, the robot can put itself
// into s at the next step without leaving the set.
CellBits responseFixpoint(const Game& g, const CellBits& within, const CellBits& trigger,
                          const CellBits& answer);

// Algorithm 8, ReachablePath: the attractor of `target` inside `within`,
// μX. (target ∩ within) ∪ (within ∩ CPre_move(X)), with its Γ layers:
// layer 0 is the target; from a cell in layer k > 0 some move reaches
// layers < k whatever the environment does.
struct Attractor {
  CellBits cells;
  std::vector<uint32_t> layer;    // kNoLayer outside
  uint32_t depth = 0;             // the largest layer
  // The Γ layer of c, kNoLayer outside: what callers read.
  uint32_t layerOf(CellIndex c) const { return layer[c]; }
};
Attractor reachFixpoint(const Game& g, const CellBits& within, const CellBits& target);

// The move the strategy takes from c: the successor with the lowest layer
// (ties: direction order N E S W NE SE SW NW). -1 in the target or outside.
int strategyMove(const Game& g, const Attractor& a, CellIndex c);

// Where a leg can end: the target cells reached from `starts` when the robot
// follows strategyMove and the environment picks any slip outcome.
CellSet legEnds(const Game& g, const Attractor& a, const CellSet& starts,
                CellBits* visited = nullptr);

}  // namespace btsynth::interp
