// SPDX-License-Identifier: GPL-3.0-or-later
// The paper's winning-set fixpoints (Algorithms 5, 6 and 8), each in time
// linear in |S| + |δ| with a worklist instead of the paper's repeated
// whole-set iteration. docs/algorithms.md maps each to the paper;
// docs/performance.md measures them against the literal iteration
// (bench/winning keeps it and checks that both give the same sets).
#pragma once

#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

#include "interpreter/winning/CellBits.h"
#include "interpreter/winning/Game.h"

namespace btsynth::interp {

constexpr uint32_t kNoLayer = std::numeric_limits<uint32_t>::max();

// The free cells as a bitset (the world keeps them per cell, not as words).
CellBits freeCells(const Game& g);

// CPre(X) = { c free | ∃a: δ(c, a) ⊆ X }, with `stay` among the actions.
CellBits controlledPredecessor(const Game& g, const CellBits& x);

// Algorithm 6, Safety: νX. good ∩ CPre(X). Because `stay` is always an
// action, this is good ∩ free; it is spelled out as the fixpoint so the
// baseline in bench/ can check it against the literal iteration. `free`:
// freeCells(g) when the caller has it (it costs a pass over the world).
CellBits safetyFixpoint(const Game& g, const CellBits& good, const CellBits* free = nullptr);

// Algorithm 5, Response (next-step): νX. { c ∈ X | c ∉ trigger or
// ∃a: δ(c,a) ⊆ answer ∩ X }: wherever q may hold, the robot can put itself
// into s at the next step without leaving the set.
CellBits responseFixpoint(const Game& g, const CellBits& within, const CellBits& trigger,
                          const CellBits& answer, const CellBits* free = nullptr);

// The Γ layers of an attractor in half a byte a cell: 10^8 cells in 56 MB
// where 32-bit layers take 400 MB. Layers are assigned in increasing order,
// so each 8×8 tile keeps the layer of its first cell (its smallest) and
// each cell its offset from that in 4 bits. Without obstacles a tile spans
// at most 14 layers (corner to corner); larger offsets go to a sorted list.
class LayerMap {
 public:
  LayerMap() = default;
  LayerMap(size_t cells, int32_t rows, int32_t cols);

  // Layers must be set in non-decreasing order (a BFS does), each cell once.
  void set(CellIndex c, uint32_t layer) {
    const size_t t = tileOf(c);
    if (base_[t] == kNoLayer) base_[t] = layer;
    const uint32_t off = layer - base_[t];
    uint32_t code = off;
    if (off >= kEscape) {
      code = kEscape;
      escapes_.emplace_back(c, layer);
    }
    uint8_t& b = nibbles_[c >> 1];
    const unsigned shift = (c & 1) * 4;
    b = uint8_t((b & ~(0xFu << shift)) | (code << shift));
  }
  void finish();   // sorts the escapes: get() works before, but slowly
  // The layer of a cell that was set.
  uint32_t get(CellIndex c) const {
    const uint32_t code = (nibbles_[c >> 1] >> ((c & 1) * 4)) & 0xF;
    if (code != kEscape) return base_[tileOf(c)] + code;
    return escaped(c);
  }
  size_t bytes() const {
    return nibbles_.capacity() + base_.capacity() * sizeof(uint32_t) +
           escapes_.capacity() * sizeof(escapes_[0]);
  }
  size_t escapes() const { return escapes_.size(); }

 private:
  static constexpr uint32_t kEscape = 15;
  size_t tileOf(CellIndex c) const {
    // row = c / cols by a multiply (Lemire's fastdiv: exact for 32-bit c).
    const uint64_t row = cols_ == 1 ? c : uint64_t((unsigned __int128)magic_ * c >> 64);
    const uint64_t col = c - row * cols_;
    return size_t((row >> 3) * tiles_per_row_ + (col >> 3));
  }
  uint32_t escaped(CellIndex c) const;

  uint64_t cols_ = 1, tiles_per_row_ = 1, magic_ = 0;
  bool sorted_ = true;
  std::vector<uint8_t> nibbles_;                          // two cells a byte
  std::vector<uint32_t> base_;                            // per tile, kNoLayer before its first cell
  std::vector<std::pair<CellIndex, uint32_t>> escapes_;   // offsets >= 15
};

// Algorithm 8, ReachablePath: the attractor of `target` inside `within`,
// μX. (target ∩ within) ∪ (within ∩ CPre_move(X)), with its Γ layers:
// layer 0 is the target; from a cell in layer k > 0 some move reaches
// layers < k whatever the environment does (a deterministic cell's layer is
// 1 + its lowest successor's, a slippery cell's 1 + its highest).
struct Attractor {
  CellBits cells;
  LayerMap layers;                // read with layerOf
  uint32_t depth = 0;             // the largest layer
  // The Γ layer of c, kNoLayer outside: what callers read.
  uint32_t layerOf(CellIndex c) const { return cells.test(c) ? layers.get(c) : kNoLayer; }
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
