// SPDX-License-Identifier: GPL-3.0-or-later
#include "interpreter/winning/ProductStrategy.h"

#include <bit>
#include <cassert>
#include <stdexcept>

namespace btsynth::interp {

ProductStrategy::ProductStrategy(const ProductGame& game, std::vector<std::vector<uint8_t>> goals, ProductSet winning)
    : game_(game), goals_(std::move(goals)), winning_(std::move(winning)), layers_(goals_.size()) {
  assert(!goals_.empty());
}

const std::vector<uint16_t>& ProductStrategy::layersOf(size_t goal) {
  std::vector<uint16_t>& out = layers_[goal];
  if (!out.empty()) return out;
  const size_t cells = game_.cells(), blocks = winning_.blocks(), wpb = winning_.wordsPerBlock();
  out.assign(blocks * cells, kNoLayer);
  // Layer 0: the goal's cells from which the robot can stay in the winning
  // region; layer k: where it can force layer < k (synchronous rounds of
  // CPre, so a state's layer is its distance in the game).
  const ProductSet stay = game_.cpre(winning_);
  ProductSet y = game_.none();
  for (size_t b = 0; b < blocks; ++b) {
    const uint64_t* w = winning_.block(b);
    const uint64_t* c = stay.block(b);
    uint64_t* t = y.block(b);
    for (size_t r = 0; r < cells; ++r)
      if (goals_[goal][r] && ((w[r >> 6] & c[r >> 6]) >> (r & 63) & 1)) {
        t[r >> 6] |= uint64_t{1} << (r & 63);
        out[b * cells + r] = 0;
      }
  }
  for (uint32_t round = 1;; ++round) {
    if (round >= kNoLayer) throw std::length_error("a goal's attractor has more than 65 534 layers");
    const ProductSet c = game_.cpre(y);
    bool grew = false;
    for (size_t b = 0; b < blocks; ++b) {
      const uint64_t* w = winning_.block(b);
      const uint64_t* p = c.block(b);
      uint64_t* t = y.block(b);
      for (size_t i = 0; i < wpb; ++i) {
        uint64_t fresh = w[i] & p[i] & ~t[i];
        if (!fresh) continue;
        grew = true;
        t[i] |= fresh;
        while (fresh) {
          out[b * cells + i * 64 + size_t(std::countr_zero(fresh))] = uint16_t(round);
          fresh &= fresh - 1;
        }
      }
    }
    if (!grew) return out;
  }
}

uint16_t ProductStrategy::layer(size_t goal, const State& s) { return layersOf(goal)[index(s)]; }

std::optional<uint32_t> ProductStrategy::move(const State& s, size_t* goal) {
  if (!wins(s)) return std::nullopt;
  const size_t k = goals_.size();
  uint16_t here = layer(*goal, s);
  for (size_t t = 0; t < k && here == 0 && k > 1; ++t) {
    *goal = (*goal + 1) % k;
    here = layer(*goal, s);
  }
  assert(here != kNoLayer && "the winning region is inside every goal's attractor");
  const ProductSpec& spec = game_.spec();
  const int32_t rr = int32_t(s.robot) / spec.cols, rc = int32_t(s.robot) % spec.cols;
  const uint32_t next = (s.phase + 1) % spec.every;
  std::optional<uint32_t> best;
  uint16_t bestWorst = kNoLayer;
  for (int dr = -1; dr <= 1; ++dr)
    for (int dc = -1; dc <= 1; ++dc) {
      if (!spec.robotMoves8 && dr != 0 && dc != 0) continue;
      const int32_t nr = rr + dr, nc = rc + dc;
      if (nr < 0 || nc < 0 || nr >= spec.rows || nc >= spec.cols) continue;
      const uint32_t to = uint32_t(nr * spec.cols + nc);
      if (!spec.robotFree[to] || to == s.agent) continue;
      bool ok = true;
      uint16_t worst = 0;
      game_.forEachAnswer(s.agent, s.phase, to, [&](uint32_t a2) {
        const State n{to, a2, next};
        if (a2 == to || !wins(n)) {
          ok = false;
          return;
        }
        worst = std::max(worst, layer(*goal, n));
      });
      // Towards the goal: every answer in a lower layer; at the goal (one
      // goal only), any move that keeps the robot winning.
      if (!ok || (here > 0 && worst >= here)) continue;
      if (!best || worst < bestWorst) {
        best = to;
        bestWorst = worst;
      }
    }
  assert(best && "a winning state has a move that makes progress");
  return best;
}

}  // namespace btsynth::interp
