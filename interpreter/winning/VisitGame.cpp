// SPDX-License-Identifier: GPL-3.0-or-later
#include "interpreter/winning/VisitGame.h"

#include <cassert>

#include "interpreter/winning/Fixpoints.h"

namespace btsynth::interp {

VisitGameResult solveVisitGame(const VisitGameRequest& request) {
  const Game& g = *request.game;
  const size_t k = request.goals.size();
  assert(k <= kMaxVisitGoals && "the caller keeps the goals within kMaxVisitGoals");
  const uint32_t full = (uint32_t(1) << k) - 1;
  // The goals that hold at c, as a mask; only cells of some goal have any.
  CellBits any(g.cellCount());
  for (const CellBits& goal : request.goals) any |= goal;
  std::vector<std::pair<CellIndex, uint32_t>> goalCells;
  any.forEach([&](CellIndex c) {
    uint32_t m = 0;
    for (size_t i = 0; i < k; ++i)
      if (request.goals[i].test(c)) m |= uint32_t(1) << i;
    goalCells.emplace_back(c, m);
  });
  auto holds = [&](CellIndex c) {
    for (const auto& [cell, m] : goalCells)
      if (cell == c) return m;
    return uint32_t(0);
  };
  // won[V]: the cells from which the robot, having visited V, visits the
  // rest staying where the G conjuncts hold. Arriving at a cell visits
  // its goals, so a cell with a goal outside V is the state (c, V ∪ its
  // goals): a seed where that state wins, else lost.
  std::vector<CellBits> won(size_t(full) + 1);
  won[full] = request.good;
  for (uint32_t V = full; V-- > 0;) {
    CellBits within = request.good;
    std::vector<CellIndex> seeds;
    for (const auto& [c, m] : goalCells) {
      if ((m & ~V) == 0) continue;
      if (request.good.test(c) && won[V | m].test(c)) seeds.push_back(c);
      else within.reset(c);
    }
    won[V] = reachFixpoint(g, within, CellSet(std::move(seeds))).cells;
  }
  VisitGameResult r;
  r.wins = true;
  for (CellIndex s : request.start)
    if (!won[holds(s)].test(s)) {
      r.wins = false;
      r.lostFrom = s;
      break;
    }
  return r;
}

}  // namespace btsynth::interp
