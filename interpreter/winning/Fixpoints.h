// SPDX-License-Identifier: GPL-3.0-or-later
// The paper's winning-set fixpoints (Algorithms 5, 6 and 8), each in time
// linear in |S| + |δ| with a worklist instead of the paper's repeated
// whole-set iteration. docs/algorithms.md maps each to the paper;
// docs/performance.md measures them against the literal iteration
// (bench/winning keeps it and checks that both give the same sets).
#pragma once

#include <array>
#include <atomic>
#include <algorithm>
#include <cstdint>
#include <functional>
#include <limits>
#include <utility>
#include <vector>

#include "interpreter/winning/CellBits.h"
#include "interpreter/winning/Game.h"

namespace btsynth::interp {

constexpr uint32_t kNoLayer = std::numeric_limits<uint32_t>::max();

// The free cells as a bitset (a copy of the world's words).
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

// Several next-step responses at once. One demand per set of responses
// whose triggers may hold together (some valuation of the inputs makes them
// all true): where they may, one move must answer all of them, so
// `answer` is the intersection of their answers. νX. { c ∈ X | for every
// demand d with c ∈ d.trigger, ∃a: δ(c,a) ⊆ d.answer ∩ X }. Solving the
// responses one after the other instead is unsound: it kept a cell where
// two due responses ask for two different cells (found in review, issue 15).
// Can the robot in c put itself into answer ∩ x at the next step (staying,
// or a move whose every outcome is there)?
bool canAnswer(const Game& g, CellIndex c, const CellBits& answer, const CellBits& x);
struct ResponseDemand {
  CellBits trigger, answer;
};
CellBits responseFixpoint(const Game& g, const CellBits& within, const std::vector<ResponseDemand>& demands,
                          const CellBits* free = nullptr);

// The Γ layers of an attractor in half a byte a cell: 10^8 cells in 56 MB
// where 32-bit layers take 400 MB. Layers are assigned in increasing order,
// so each 8×8 tile (world/Tiles.h) keeps the layer of its first cells (its
// smallest) and each cell its offset from that in 4 bits, stored per tile
// (four words of sixteen nibbles) so that a whole tile's new cells are
// written at once. Without obstacles a tile spans at most 15 layers on a
// 4-move grid (corner to corner) and 8 on an 8-move one; larger offsets go
// to a sorted list.
class LayerMap {
 public:
  LayerMap() = default;
  explicit LayerMap(const world::TileGrid& tiles);

  // Layers must be set in non-decreasing order (a BFS does), each cell once.
  // `bits`: cells of `tile` (world/Tiles.h) that all get `layer`.
  void setTile(size_t tile, uint64_t bits, uint32_t layer) {
    uint32_t& base = base_[tile];
    if (base == kNoLayer) base = layer;
    uint64_t code = layer - base;
    if (code >= kEscape) {
      code = kEscape;
      escape(tile, bits, layer);
    }
    uint64_t* w = &nibbles_[tile * 4];
    for (unsigned k = 0; k < 4; ++k)
      if (const uint32_t chunk = uint32_t(bits >> (16 * k)) & 0xFFFF) w[k] |= spreadNibbles(chunk) * code;
  }
  void finish();   // sorts the escapes: get() works before, but slowly
  // The layer of a cell that was set.
  uint32_t get(CellIndex c) const {
    size_t t;
    unsigned b;
    tiles_.locate(c, t, b);
    const uint32_t code = uint32_t(nibbles_[t * 4 + (b >> 4)] >> ((b & 15) * 4)) & 0xF;
    if (code != kEscape) return base_[t] + code;
    return escaped(c);
  }
  size_t bytes() const {
    return nibbles_.capacity() * sizeof(uint64_t) + base_.capacity() * sizeof(uint32_t) +
           escapes_.capacity() * sizeof(escapes_[0]);
  }
  size_t escapes() const { return escapes_.size(); }

 private:
  static constexpr uint32_t kEscape = 15;
  // Bit i of the 16-bit x becomes nibble i, of value 1 (times the code: no carries).
  static constexpr std::array<uint32_t, 256> kSpreadByte = [] {
    std::array<uint32_t, 256> t{};
    for (uint32_t x = 0; x < 256; ++x)
      for (unsigned i = 0; i < 8; ++i) t[x] |= ((x >> i) & 1u) << (4 * i);
    return t;
  }();
  static uint64_t spreadNibbles(uint32_t x16) {
    return uint64_t(kSpreadByte[x16 & 0xFF]) | uint64_t(kSpreadByte[x16 >> 8]) << 32;
  }
  void escape(size_t tile, uint64_t bits, uint32_t layer);
  uint32_t escaped(CellIndex c) const;

  world::TileGrid tiles_;
  bool sorted_ = true;
  world::LargeVector<uint64_t> nibbles_;                  // four words a tile
  world::LargeVector<uint32_t> base_;                           // per tile, kNoLayer before its first cell
  std::vector<std::pair<CellIndex, uint32_t>> escapes_;   // offsets >= 15
};

// Algorithm 8, ReachablePath: the attractor of `target` inside `within`,
// μX. (target ∩ within) ∪ (within ∩ CPre_move(X)), with its Γ layers:
// layer 0 is the target; from a cell in layer k > 0 some move reaches
// layers < k whatever the environment does (a deterministic cell's layer is
// 1 + its lowest successor's, a slippery cell's 1 + its highest). A
// breadth-first search a tile at a time: each round shifts the wavefront
// through the world's move planes, 64 cells a word.
struct Attractor {
  bool cancelled = false;         // stopped by its SearchControl: incomplete
  CellBits cells;
  LayerMap layers;                // read with layerOf
  uint32_t depth = 0;             // the largest layer
  // The Γ layer of c, kNoLayer outside: what callers read.
  uint32_t layerOf(CellIndex c) const { return cells.test(c) ? layers.get(c) : kNoLayer; }
};
// Every cell's Γ layer in index order (row-major), -1 outside: what the
// snapshots and the replay page draw.
inline std::vector<int32_t> layersByCell(const Attractor& a, size_t cellCount) {
  std::vector<int32_t> out(cellCount, -1);
  for (CellIndex c = 0; c < cellCount; ++c)
    if (const uint32_t l = a.layerOf(c); l != kNoLayer) out[c] = int32_t(std::min<uint32_t>(l, INT32_MAX));
  return out;
}
// The highest of c's layers in `strategies` (kNoLayer outside any; 0 with
// none): how the shield ranks a push that every one of them must go on
// from (the push at a G F cycle's end, WinningRegion.cpp's run() and
// Executor::enforceResponses).
inline uint32_t worstLayerOf(const std::vector<const Attractor*>& strategies, CellIndex c) {
  uint32_t worst = 0;
  for (const Attractor* a : strategies) worst = std::max(worst, a->layerOf(c));
  return worst;
}
// How a long search is watched and stopped: progress on a terminal after
// half a second, Ctrl-C at the prompt (docs/cli.md). Both are optional and
// looked at every 64 rounds (about 5 ms on a 10^4×10^4 grid).
struct SearchControl {
  const std::atomic<bool>* cancel = nullptr;
  // Cells in the attractor so far, of the cells of `within`.
  std::function<void(size_t reached, size_t of)> progress;
  bool cancelled() const { return cancel && cancel->load(std::memory_order_relaxed); }
};

Attractor reachFixpoint(const Game& g, const CellBits& within, const CellBits& target);
// The same with the target as a list: no grid-sized set for a few cells.
Attractor reachFixpoint(const Game& g, const CellBits& within, const CellSet& target,
                        const SearchControl* control = nullptr);

// The same where next-step responses limit the moves (issue 15, found in
// review): at a cell where a demand's responses may be due (its trigger),
// a move counts only if every outcome is in the demand's answer — the
// moves the shield lets through when they are due (Executor::startMove) —
// and a cell joins once every demand due there has such a move into the
// attractor so far (the moves may differ: the robot sees which are due
// before it moves). So from a cell of layer k, whatever is due, some
// allowed move reaches layers < k, and the shield's choice (the allowed
// move of lowest layer) makes progress. A plain breadth-first search, a
// cell at a time (the word-parallel one has no per-cell limits).
Attractor reachFixpointLimited(const Game& g, const CellBits& within, const CellSet& target,
                               const std::vector<ResponseDemand>& demands, const SearchControl* control = nullptr);

// The move the strategy takes from c: the successor with the lowest layer
// (ties: direction order N E S W NE SE SW NW). -1 in the target or outside.
int strategyMove(const Game& g, const Attractor& a, CellIndex c);

// Where a leg can end: the target cells reached from `starts` when the robot
// follows strategyMove and the environment picks any slip outcome.
// `anyLower`: follow every move to a lower layer, not only the strategy's
// (where a shield may pick another one).
CellSet legEnds(const Game& g, const Attractor& a, const CellSet& starts,
                CellBits* visited = nullptr, bool anyLower = false);

}  // namespace btsynth::interp
