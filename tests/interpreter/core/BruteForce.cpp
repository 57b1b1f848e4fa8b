// SPDX-License-Identifier: GPL-3.0-or-later
#include "BruteForce.h"

#include <limits>

namespace btsynth::interp::test {

namespace {

bool subset(const std::vector<uint32_t>& s, const Cells& x) {
  for (uint32_t c : s)
    if (!x[c]) return false;
  return true;
}

}  // namespace

BruteGame::BruteGame(const world::GridWorld& w)
    : free_(w.cellCount()), succ_(w.cellCount()), actions_(w.cellCount()) {
  const auto& spec = w.spec();
  for (uint32_t c = 0; c < w.cellCount(); ++c) {
    free_[c] = w.isFree(c);
    const int32_t r = w.rowOf(c), col = w.colOf(c);
    for (int d = 0; d < spec.moves; ++d) {
      if (!(w.moveMask(c) & (1u << d))) continue;
      const world::Dir dir = world::Dir(d);
      succ_[c].push_back(w.indexOf(r + world::dirRowStep(dir), col + world::dirColStep(dir)));
    }
    if (!free_[c]) continue;   // a blocked cell has no actions at all
    actions_[c].push_back({c});
    for (uint32_t n : succ_[c]) {
      if (w.isSlippery(c)) actions_[c].push_back(succ_[c]);   // every move: any successor
      else actions_[c].push_back({n});
    }
  }
}

Cells BruteGame::cpre(const Cells& x) const {
  Cells out(size(), false);
  for (uint32_t c = 0; c < size(); ++c)
    for (const auto& a : actions_[c])
      if (subset(a, x)) out[c] = true;
  return out;
}

Cells BruteGame::safety(const Cells& good) const {
  Cells x(size(), true);
  for (;;) {
    Cells p = cpre(x);
    Cells next(size());
    for (uint32_t c = 0; c < size(); ++c) next[c] = good[c] && p[c];
    if (next == x) return x;
    x = next;
  }
}

Cells BruteGame::response(const Cells& within, const Cells& trigger, const Cells& answer, int* rounds) const {
  Cells x(size());
  for (uint32_t c = 0; c < size(); ++c) x[c] = within[c] && free_[c];
  int removing = 0;
  for (;;) {
    Cells ax(size());
    for (uint32_t c = 0; c < size(); ++c) ax[c] = answer[c] && x[c];
    Cells next(size(), false);
    for (uint32_t c = 0; c < size(); ++c) {
      if (!x[c]) continue;
      if (!trigger[c]) { next[c] = true; continue; }
      for (const auto& a : actions_[c])
        if (subset(a, ax)) next[c] = true;
    }
    if (next == x) break;
    ++removing;
    x = next;
  }
  if (rounds) *rounds = removing;
  return x;
}

BruteGame::Reach BruteGame::reach(const Cells& within, const Cells& target) const {
  Reach r;
  r.cells.assign(size(), false);
  r.layer.assign(size(), std::numeric_limits<uint32_t>::max());
  for (uint32_t c = 0; c < size(); ++c)
    if (target[c] && within[c] && free_[c]) {
      r.cells[c] = true;
      r.layer[c] = 0;
    }
  // Round k adds every cell that some action takes into X_{k-1} for sure.
  for (uint32_t k = 1;; ++k) {
    Cells next = r.cells;
    bool grew = false;
    for (uint32_t c = 0; c < size(); ++c) {
      if (r.cells[c] || !within[c]) continue;
      for (const auto& a : actions_[c])
        if (subset(a, r.cells)) {
          next[c] = true;
          r.layer[c] = k;
          grew = true;
          break;
        }
    }
    if (!grew) break;
    r.cells = next;
    r.depth = k;
  }
  return r;
}

Cells BruteGame::buchi(const Cells& safe, const std::vector<Cells>& targets) const {
  Cells within(size());
  for (uint32_t c = 0; c < size(); ++c) within[c] = safe[c] && free_[c];
  return generalizedBuchi(within, targets, [&](const Cells& x) { return cpre(x); }, within);
}

}  // namespace btsynth::interp::test
