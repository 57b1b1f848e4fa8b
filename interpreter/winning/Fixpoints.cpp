// SPDX-License-Identifier: GPL-3.0-or-later
#include "interpreter/winning/Fixpoints.h"

#include <algorithm>
#include <bit>
#include <cassert>
#include <type_traits>
#include <unordered_set>

namespace btsynth::interp {

CellBits freeCells(const Game& g) {
  const size_t n = g.cellCount();
  CellBits out(n);
  auto& w = out.words();
  for (size_t i = 0; i < w.size(); ++i) {
    const CellIndex first = CellIndex(i * 64);
    const unsigned k = unsigned(std::min<size_t>(64, n - first));
    uint64_t x = 0;
    for (unsigned j = 0; j < k; ++j) x |= uint64_t(g.isFree(first + j)) << j;
    w[i] = x;
  }
  return out;
}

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

CellBits safetyFixpoint(const Game& g, const CellBits& good, const CellBits* free) {
  // νX. good ∩ CPre(X): every c ∈ good ∩ free keeps itself in X by staying,
  // so the first round is already the fixpoint.
  CellBits x = good;
  if (free) x &= *free;
  else x &= freeCells(g);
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
                          const CellBits& answer, const CellBits* free) {
  CellBits x = within;
  if (free) x &= *free;
  else x &= freeCells(g);
  // Worklist: a removal can only spoil the options of the cell's neighbours.
  std::vector<CellIndex> work;
  CellBits start = x;
  start &= trigger;
  start.forEach([&](CellIndex c) { work.push_back(c); });
  while (!work.empty()) {
    CellIndex c = work.back();
    work.pop_back();
    if (!x.test(c) || !trigger.test(c) || canAnswer(g, c, answer, x)) continue;
    x.reset(c);
    g.forEachPredecessor(c, [&](CellIndex p) { if (x.test(p) && trigger.test(p)) work.push_back(p); });
  }
  return x;
}

// ---- Γ layers -------------------------------------------------------------------

LayerMap::LayerMap(size_t cells, int32_t rows, int32_t cols)
    : cols_(uint64_t(cols)),
      tiles_per_row_((uint64_t(cols) + 7) / 8),
      magic_(cols > 1 ? ~uint64_t{0} / uint64_t(cols) + 1 : 0),
      nibbles_((cells + 1) / 2, 0),
      base_(size_t((uint64_t(rows) + 7) / 8 * tiles_per_row_), kNoLayer) {
  assert(uint64_t(rows) * uint64_t(cols) == cells);
}

void LayerMap::finish() {
  std::sort(escapes_.begin(), escapes_.end());
  escapes_.shrink_to_fit();
  sorted_ = true;
}

uint32_t LayerMap::escaped(CellIndex c) const {
  auto key = std::pair<CellIndex, uint32_t>(c, 0);
  auto it = sorted_ ? std::lower_bound(escapes_.begin(), escapes_.end(), key)
                    : std::find_if(escapes_.begin(), escapes_.end(), [&](const auto& e) { return e.first == c; });
  assert(it != escapes_.end() && it->first == c);
  return it->second;
}

// ---- Algorithm 8 ------------------------------------------------------------------

Attractor reachFixpoint(const Game& g, const CellBits& within, const CellBits& target) {
  const size_t n = g.cellCount();
  const auto& spec = g.world().spec();
  Attractor a;
  a.layers = LayerMap(n, spec.rows, spec.cols);
  // `open`: within and not yet in the attractor. A blocked cell has no
  // moves, so one left in `within` is never reached; at the end the
  // attractor is within minus open, computed in place.
  CellBits open = within;
  std::vector<CellIndex> cur, next, slippery;
  // Layer 0: target ∩ within ∩ free, read a word at a time (no copy).
  const auto& tw = target.words();
  const auto& iw = within.words();
  for (size_t i = 0; i < iw.size(); ++i)
    for (uint64_t w = tw[i] & iw[i]; w; w &= w - 1) {
      const CellIndex c = CellIndex(i * 64 + std::countr_zero(w));
      if (!g.isFree(c)) continue;
      open.reset(c);
      a.layers.set(c, 0);
      cur.push_back(c);
    }

  // Breadth first, one layer a round. A deterministic cell joins with the
  // first successor that has; a slippery one only once all of its
  // successors are in from earlier rounds, so it is checked after the round
  // against `fresh` (the cells that joined in it). `fresh` exists only once
  // a slippery cell shows up. The layers are written after each round, so
  // the scan itself stores nothing but bits and cell numbers.
  const int dirs = g.directions();
  const CellIndex mid = CellIndex(spec.cols) + 1;   // offsets measured from (2,2)
  int64_t delta[8] = {};
  for (int d = 0; d < dirs; ++d) delta[d] = int64_t(g.step(mid, d)) - int64_t(mid);
  uint64_t* ow = open.words().data();
  // The scan of one round, unrolled for the grid's 4 or 8 directions: it
  // takes every open neighbour; slippery ones are sorted out after it.
  auto scan = [&]<int Dirs>(std::integral_constant<int, Dirs>) {
    size_t k = 0;
    CellIndex* out = next.data();
    for (CellIndex c : cur) {
      const unsigned m = g.moveMask(c);
      for (int d = 0; d < Dirs; ++d) {
        if (!(m & (1u << d))) continue;
        const CellIndex p = CellIndex(int64_t(c) + delta[d]);
        const uint64_t bit = uint64_t{1} << (p & 63);
        const uint64_t w = ow[p >> 6];
        if (!(w & bit)) continue;
        ow[p >> 6] = w & ~bit;
        out[k++] = p;
      }
    }
    return k;
  };
  CellBits fresh;
  bool haveFresh = false;
  uint32_t layer = 0;
  while (!cur.empty()) {
    const uint32_t nextLayer = layer + 1;
    next.resize(cur.size() * size_t(dirs));
    slippery.clear();
    size_t k = dirs == 8 ? scan(std::integral_constant<int, 8>{}) : scan(std::integral_constant<int, 4>{});
    // A slippery cell joins only after the check below: open again.
    size_t kept = 0;
    for (size_t i = 0; i < k; ++i) {
      const CellIndex p = next[i];
      if (g.isSlippery(p)) {
        slippery.push_back(p);
        open.set(p);
      } else {
        next[kept++] = p;
      }
    }
    next.resize(kept);
    if (!slippery.empty()) {
      if (!haveFresh) {
        fresh = CellBits(n);
        haveFresh = true;
      }
      for (CellIndex p : next) fresh.set(p);
      for (CellIndex p : slippery) {
        if (!open.test(p)) continue;    // listed twice and already in
        bool all = true;
        g.forEachSuccessor(p, [&](CellIndex q) {
          all = all && !open.test(q) && within.test(q) && !fresh.test(q);
        });
        if (!all) continue;
        open.reset(p);
        next.push_back(p);
        fresh.set(p);
      }
      for (CellIndex p : next) fresh.reset(p);
    }
    for (CellIndex p : next) a.layers.set(p, nextLayer);
    if (!next.empty()) a.depth = nextLayer;
    std::swap(cur, next);
    layer = nextLayer;
  }
  a.layers.finish();
  auto& w = open.words();
  const auto& in = within.words();
  for (size_t i = 0; i < w.size(); ++i) w[i] = in[i] & ~w[i];
  a.cells = std::move(open);
  return a;
}

int strategyMove(const Game& g, const Attractor& a, CellIndex c) {
  const uint32_t own = a.layerOf(c);
  if (own == kNoLayer || own == 0) return -1;
  int best = -1;
  uint32_t bestLayer = kNoLayer;
  const uint8_t m = g.moveMask(c);
  for (int d = 0; d < g.directions(); ++d) {
    if (!(m & (1u << d))) continue;
    uint32_t l = a.layerOf(g.step(c, d));
    if (l < bestLayer) { bestLayer = l; best = d; }
  }
  assert(best >= 0 && bestLayer < own);
  return best;
}

CellSet legEnds(const Game& g, const Attractor& a, const CellSet& starts, CellBits* visited) {
  // The cells this leg touches: a hash set while they are few (a path),
  // a bitset of the grid once they are many (slips fan out), so that a
  // leg on a 10^8-cell grid does not clear 12.5 MB.
  std::vector<CellIndex> ends, work;
  std::unordered_set<CellIndex> few;
  CellBits many;
  bool big = false;
  const size_t limit = std::max<size_t>(1024, g.cellCount() / 256);
  auto mark = [&](CellIndex c) {
    if (big) {
      if (many.test(c)) return false;
      many.set(c);
      return true;
    }
    if (!few.insert(c).second) return false;
    if (few.size() > limit) {
      big = true;
      many = CellBits(g.cellCount());
      for (CellIndex x : few) many.set(x);
      few = {};
    }
    return true;
  };
  for (CellIndex s : starts)
    if (a.cells.test(s) && mark(s)) work.push_back(s);
  while (!work.empty()) {
    CellIndex c = work.back();
    work.pop_back();
    if (a.layerOf(c) == 0) { ends.push_back(c); continue; }
    auto visit = [&](CellIndex n) { if (mark(n)) work.push_back(n); };
    if (g.isSlippery(c)) g.forEachSuccessor(c, visit);
    else visit(g.step(c, strategyMove(g, a, c)));
  }
  if (visited) {
    if (big) *visited |= many;
    else for (CellIndex c : few) visited->set(c);
  }
  return CellSet(std::move(ends));
}

}  // namespace btsynth::interp
