// SPDX-License-Identifier: GPL-3.0-or-later
// An obviously-correct solver for the winning-set definitions, to check the
// fast fixpoints against: δ(c, a) listed per action as a plain set, and
// every fixpoint iterated from its definition over the whole grid until it
// stops changing. It reads only the world's free flags, move masks and
// slippery flags (not interp::Game), so a mistake in Game shows up too.
#pragma once

#include <cstdint>
#include <vector>

#include "world/GridWorld.h"

namespace btsynth::interp::test {

using Cells = std::vector<bool>;   // one flag per cell

// The generalized Büchi game (Emerson–Lei) over any finite state space,
// iterated from its definition:
//   νZ. ∩_j μY. safe ∩ ((F_j ∩ CPre(Z)) ∪ CPre(Y)),
// Z starting from `from` (a superset of the answer inside `safe`), with
// the caller's CPre over the same states. Every plain solver here (the
// grid's, and the product games of ExactGameTest) is this fixpoint.
template <class CPre>
Cells generalizedBuchi(const Cells& safe, const std::vector<Cells>& sets, CPre&& cpre, Cells from) {
  const size_t n = safe.size();
  Cells z = std::move(from);
  for (;;) {
    const Cells cz = cpre(z);
    Cells next(n, true);
    for (const Cells& f : sets) {
      Cells y(n, false);
      for (;;) {
        const Cells cy = cpre(y);
        Cells grown(n);
        for (size_t st = 0; st < n; ++st) grown[st] = safe[st] && ((f[st] && cz[st]) || cy[st]);
        if (grown == y) break;
        y = std::move(grown);
      }
      for (size_t st = 0; st < n; ++st) next[st] = next[st] && y[st];
    }
    if (next == z) return z;
    z = std::move(next);
  }
}

class BruteGame {
 public:
  explicit BruteGame(const world::GridWorld& w);

  size_t size() const { return free_.size(); }
  bool isFree(uint32_t c) const { return free_[c]; }
  // δ(c, a) for every action a of c: `stay` first, then one per move.
  const std::vector<std::vector<uint32_t>>& actions(uint32_t c) const { return actions_[c]; }
  // The cells a move from c reaches (its successors), by direction.
  const std::vector<uint32_t>& successors(uint32_t c) const { return succ_[c]; }

  // { c free | ∃a: δ(c, a) ⊆ x }.
  Cells cpre(const Cells& x) const;
  // νX. good ∩ CPre(X), from X = every cell.
  Cells safety(const Cells& good) const;
  // νX. { c ∈ X | c ∉ trigger or ∃a: δ(c,a) ⊆ answer ∩ X }, from X = within ∩ free.
  // `rounds` gets the number of rounds that removed something.
  Cells response(const Cells& within, const Cells& trigger, const Cells& answer, int* rounds = nullptr) const;
  // μX. (target ∩ within ∩ free) ∪ { c ∈ within | ∃a: δ(c,a) ⊆ X }, with the
  // round in which each cell joined (UINT32_MAX for none).
  struct Reach {
    Cells cells;
    std::vector<uint32_t> layer;
    uint32_t depth = 0;
  };
  Reach reach(const Cells& within, const Cells& target) const;
  // The generalized Büchi game (Emerson–Lei): the cells from which the
  // robot can stay in `safe` for ever and visit every one of `targets`
  // infinitely often, whatever the slides:
  //   νZ. ∩_j μY. safe ∩ free ∩ ((T_j ∩ CPre(Z)) ∪ CPre(Y)),
  // each fixpoint iterated from its definition over the whole grid.
  Cells buchi(const Cells& safe, const std::vector<Cells>& targets) const;

 private:
  std::vector<bool> free_;
  std::vector<std::vector<uint32_t>> succ_;
  std::vector<std::vector<std::vector<uint32_t>>> actions_;
};

}  // namespace btsynth::interp::test
