// SPDX-License-Identifier: GPL-3.0-or-later
#include "bench/common/Literal.h"

#include <deque>

namespace btsynth::bench {

using interp::kNoLayer;

ByteGame::ByteGame(const Game& g) : g_(&g), masks_(g.cellCount()), dirs_(g.directions()) {
  for (CellIndex c = 0; c < g.cellCount(); ++c) masks_[c] = g.moveMask(c);
}

CellBits literalCPre(const ByteGame& g, const CellBits& x) {
  CellBits out(g.cellCount());
  for (CellIndex b = 0; b < g.cellCount(); ++b) {
    if (!g.isFree(b)) continue;                 // not a state
    bool some = x.test(b);                      // stay: δ(b, stay) = {b}
    if (!some && g.isSlippery(b)) {
      // Every move has the same outcome set: all of b's successors.
      bool all = g.moveMask(b) != 0;
      g.forEachSuccessor(b, [&](CellIndex n) { all = all && x.test(n); });
      some = all;
    } else if (!some) {
      g.forEachSuccessor(b, [&](CellIndex n) { some = some || x.test(n); });
    }
    if (some) out.set(b);
  }
  return out;
}

CellBits literalSafety(const ByteGame& g, const CellBits& wr, const std::vector<CellBits>& goods) {
  CellBits wa = wr;
  for (const CellBits& good : goods) {
    CellBits pre = good;            // [[C]] restricted to W_A
    pre &= wa;
    for (;;) {
      CellBits temp = pre;
      pre &= literalCPre(g, pre);
      if (pre == temp) break;
    }
    wa &= pre;
  }
  return wa;
}

LiteralReach literalReach(const ByteGame& g, const CellBits& wa, const CellBits& target) {
  LiteralReach r;
  const size_t n = g.cellCount();
  r.layer.assign(n, kNoLayer);
  CellBits gamma = target;
  gamma &= wa;
  for (CellIndex c = 0; c < n; ++c)
    if (gamma.test(c) && !g.isFree(c)) gamma.reset(c);
  gamma.forEach([&](CellIndex c) { r.layer[c] = 0; });
  CellBits cur = gamma;
  for (uint32_t m = 1;; ++m) {
    CellBits prev = cur;
    gamma = literalCPre(g, gamma);
    gamma &= wa;
    cur |= gamma;
    ++r.rounds;
    bool grew = false;
    gamma.forEach([&](CellIndex c) {
      if (r.layer[c] == kNoLayer) { r.layer[c] = m; r.depth = m; grew = true; }
    });
    if (!grew && prev == cur) break;
  }
  r.cells = std::move(cur);
  return r;
}

WorklistReach worklistReach(const ByteGame& g, const CellBits& within, const CellBits& target) {
  const size_t n = g.cellCount();
  WorklistReach a;
  a.cells = CellBits(n);
  a.layer.assign(n, kNoLayer);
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

std::string compareAttractor(const interp::Attractor& a, const CellBits& cells,
                             const std::vector<uint32_t>& layer, uint32_t depth) {
  if (!(a.cells == cells))
    return "cells differ: " + std::to_string(a.cells.count()) + " against " + std::to_string(cells.count());
  for (CellIndex c = 0; c < layer.size(); ++c)
    if (a.layerOf(c) != layer[c])
      return "layer of cell " + std::to_string(c) + ": " + std::to_string(a.layerOf(c)) + " against " +
             std::to_string(layer[c]);
  if (a.depth != depth) return "depth " + std::to_string(a.depth) + " against " + std::to_string(depth);
  return "";
}

}  // namespace btsynth::bench
