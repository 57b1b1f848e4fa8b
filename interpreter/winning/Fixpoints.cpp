// SPDX-License-Identifier: GPL-3.0-or-later
#include "interpreter/winning/Fixpoints.h"

#include <cassert>
#include <deque>

namespace btsynth::interp {

CellBits controlledPredecessor(const Game& g, const CellBits& x) {
  CellBits out(g.cellCount());
  for (CellIndex c = 0; c < g.cellCount(); ++c) {
    if (!g.isFree(c)) continue;
    bool ok = x.test(c);                 // stay
    if (!ok) {
      if (g.isSlippery(c)) {
        bool all = g.moveMask(c) != 0;
        g.forEachSuccessor(c, [&](CellIndex n) { all = all && x.test(n); });
        ok = all;
      } else {
        g.forEachSuccessor(c, [&](CellIndex n) { ok = ok || x.test(n); });
      }
    }
    if (ok) out.set(c);
  }
  return out;
}

CellBits safetyFixpoint(const Game& g, const CellBits& good) {
  // νX. good ∩ CPre(X): every c ∈ good ∩ free keeps itself in X by staying,
  // so the first round is already the fixpoint.
  CellBits x = good;
  for (CellIndex c = 0; c < g.cellCount(); ++c)
    if (x.test(c) && !g.isFree(c)) x.reset(c);
  return x;
}

namespace {

// Can the robot in c put itself into answer ∩ x at the next step?
bool canAnswer(const Game& g, CellIndex c, const CellBits& answer, const CellBits& x) {
  if (answer.test(c) && x.test(c)) return true;                 // stay
  bool ok = false;
  if (g.isSlippery(c)) {
    ok = g.moveMask(c) != 0;
    g.forEachSuccessor(c, [&](CellIndex n) { ok = ok && answer.test(n) && x.test(n); });
  } else {
    g.forEachSuccessor(c, [&](CellIndex n) { ok = ok || (answer.test(n) && x.test(n)); });
  }
  return ok;
}

}  // namespace

CellBits responseFixpoint(const Game& g, const CellBits& within, const CellBits& trigger,
                          const CellBits& answer) {
  CellBits x = within;
  for (CellIndex c = 0; c < g.cellCount(); ++c)
    if (x.test(c) && !g.isFree(c)) x.reset(c);
  // Worklist: a removal can only spoil the options of the cell's neighbours.
  std::vector<CellIndex> work;
  x.forEach([&](CellIndex c) { if (trigger.test(c)) work.push_back(c); });
  while (!work.empty()) {
    CellIndex c = work.back();
    work.pop_back();
    if (!x.test(c) || !trigger.test(c) || canAnswer(g, c, answer, x)) continue;
    x.reset(c);
    g.forEachPredecessor(c, [&](CellIndex p) { if (x.test(p) && trigger.test(p)) work.push_back(p); });
  }
  return x;
}

Attractor reachFixpoint(const Game& g, const CellBits& within, const CellBits& target) {
  const size_t n = g.cellCount();
  Attractor a;
  a.cells = CellBits(n);
  a.layer.assign(n, kNoLayer);
  // A slippery cell joins once every successor has; count them down.
  std::vector<uint8_t> missing(n, 0);
  std::deque<CellIndex> queue;
  for (CellIndex c = 0; c < n; ++c) {
    if (!within.test(c) || !g.isFree(c)) continue;
    if (target.test(c)) {
      a.cells.set(c);
      a.layer[c] = 0;
      queue.push_back(c);
    } else if (g.isSlippery(c)) {
      missing[c] = static_cast<uint8_t>(std::popcount(g.moveMask(c)));
    }
  }
  while (!queue.empty()) {
    CellIndex c = queue.front();
    queue.pop_front();
    const uint32_t next = a.layer[c] + 1;
    g.forEachPredecessor(c, [&](CellIndex p) {
      if (a.cells.test(p) || !within.test(p)) return;
      if (g.isSlippery(p) && --missing[p] != 0) return;
      a.cells.set(p);
      a.layer[p] = next;
      a.depth = next;
      queue.push_back(p);
    });
  }
  return a;
}

int strategyMove(const Game& g, const Attractor& a, CellIndex c) {
  if (!a.cells.test(c) || a.layer[c] == 0) return -1;
  int best = -1;
  uint32_t bestLayer = kNoLayer;
  const uint8_t m = g.moveMask(c);
  for (int d = 0; d < g.directions(); ++d) {
    if (!(m & (1u << d))) continue;
    uint32_t l = a.layer[g.step(c, d)];
    if (l < bestLayer) { bestLayer = l; best = d; }
  }
  assert(best >= 0 && bestLayer < a.layer[c]);
  return best;
}

CellSet legEnds(const Game& g, const Attractor& a, const CellSet& starts, CellBits* visited) {
  std::vector<CellIndex> ends, work;
  CellBits seen(g.cellCount());
  for (CellIndex s : starts)
    if (a.cells.test(s) && !seen.test(s)) { seen.set(s); work.push_back(s); }
  while (!work.empty()) {
    CellIndex c = work.back();
    work.pop_back();
    if (a.layer[c] == 0) { ends.push_back(c); continue; }
    auto visit = [&](CellIndex n) { if (!seen.test(n)) { seen.set(n); work.push_back(n); } };
    if (g.isSlippery(c)) g.forEachSuccessor(c, visit);
    else visit(g.step(c, strategyMove(g, a, c)));
  }
  if (visited) *visited |= seen;
  return CellSet(std::move(ends));
}

}  // namespace btsynth::interp
