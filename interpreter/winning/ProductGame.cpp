// SPDX-License-Identifier: GPL-3.0-or-later
#include "interpreter/winning/ProductGame.h"

#include <algorithm>
#include <bit>
#include <cassert>
#include <cstdlib>
#include <deque>
#include <stdexcept>
#include <thread>

namespace btsynth::interp {

size_t ProductSet::count() const {
  size_t k = 0;
  for (uint64_t w : w_) k += size_t(std::popcount(w));
  return k;
}

namespace {

void setBit(uint64_t* w, size_t i) { w[i >> 6] |= uint64_t{1} << (i & 63); }
void clearBit(uint64_t* w, size_t i) { w[i >> 6] &= ~(uint64_t{1} << (i & 63)); }

// out[r] |= (in[r + o] & mask[r]) for every r of n words (bits past the
// end read as 0): the cells r whose move by offset o lands in `in`. The
// branches are outside the loops, so each loop is plain word arithmetic.
void pullInto(uint64_t* __restrict out, const uint64_t* __restrict in, const uint64_t* __restrict mask, size_t n,
              int64_t o) {
  const size_t q = size_t(o > 0 ? o : -o) >> 6;
  const unsigned sh = unsigned((o > 0 ? o : -o) & 63);
  if (q >= n) return;
  auto put = [&](size_t i, uint64_t v) { out[i] |= v & mask[i]; };
  if (o >= 0) {
    // bit j of word i reads bit i*64 + j + o.
    if (sh == 0) {
      for (size_t i = 0; i + q < n; ++i) put(i, in[i + q]);
      return;
    }
    for (size_t i = 0; i + q + 1 < n; ++i) put(i, (in[i + q] >> sh) | (in[i + q + 1] << (64 - sh)));
    put(n - q - 1, in[n - 1] >> sh);
  } else {
    // bit j of word i reads bit i*64 + j - |o|.
    if (sh == 0) {
      for (size_t i = q; i < n; ++i) put(i, in[i - q]);
      return;
    }
    put(q, in[0] << sh);
    for (size_t i = q + 1; i < n; ++i) put(i, (in[i - q] << sh) | (in[i - q - 1] >> (64 - sh)));
  }
}

// dst = a & b, word by word; dst |= src.
void andInto(uint64_t* __restrict dst, const uint64_t* __restrict y, size_t n) {
  for (size_t i = 0; i < n; ++i) dst[i] &= y[i];
}
void orInto(uint64_t* __restrict dst, const uint64_t* __restrict y, size_t n) {
  for (size_t i = 0; i < n; ++i) dst[i] |= y[i];
}
void andOf(uint64_t* __restrict dst, const uint64_t* __restrict a, const uint64_t* __restrict b, size_t n) {
  for (size_t i = 0; i < n; ++i) dst[i] = a[i] & b[i];
}
// dst = src | src(r+1) where r is not a row's last | src(r-1) where not its
// first: a row's three cells, in one pass (no copy; the edge words apart,
// so the loop has no branch).
void rowDilate(uint64_t* __restrict dst, const uint64_t* __restrict src, const uint64_t* __restrict notLast,
               const uint64_t* __restrict notFirst, size_t n) {
  auto at = [&](size_t i) {
    const uint64_t next = i + 1 < n ? src[i + 1] : 0, prev = i > 0 ? src[i - 1] : 0;
    return src[i] | (((src[i] >> 1) | (next << 63)) & notLast[i]) | (((src[i] << 1) | (prev >> 63)) & notFirst[i]);
  };
  if (n == 0) return;
  dst[0] = at(0);
  for (size_t i = 1; i + 1 < n; ++i)
    dst[i] = src[i] | (((src[i] >> 1) | (src[i + 1] << 63)) & notLast[i]) |
             (((src[i] << 1) | (src[i - 1] >> 63)) & notFirst[i]);
  if (n > 1) dst[n - 1] = at(n - 1);
}
// dst = src | src(r+cols) | src(r-cols): a column's three cells.
void colDilate(uint64_t* __restrict dst, const uint64_t* __restrict src, const uint64_t* __restrict all, int64_t cols,
               size_t n) {
  for (size_t i = 0; i < n; ++i) dst[i] = src[i];
  pullInto(dst, src, all, n, cols);
  pullInto(dst, src, all, n, -cols);
}

}  // namespace

ProductGame::ProductGame(ProductSpec spec) : spec_(std::move(spec)) {
  assert(spec_.rows > 0 && spec_.cols > 0 && spec_.every >= 1);
  const size_t n = cells();
  assert(spec_.robotFree.size() == n && spec_.agentFree.size() == n);
  wpb_ = (n + 63) / 64;
  reach_ = size_t(spec_.cols) / 64 + 2;
  robotFree_.assign(wpb_, 0);
  notLastCol_.assign(wpb_, 0);
  notFirstCol_.assign(wpb_, 0);
  allCells_.assign(wpb_, 0);   // every cell's bit, none past the grid's end (a review finding)
  for (size_t c = 0; c < n; ++c) {
    if (spec_.robotFree[c]) setBit(robotFree_.data(), c);
    setBit(allCells_.data(), c);
    const int32_t col = int32_t(c % size_t(spec_.cols));
    if (col + 1 < spec_.cols) setBit(notLastCol_.data(), c);
    if (col > 0) setBit(notFirstCol_.data(), c);
  }
  assert(spec_.touch < 1 - 1e-7 && "centres a cell apart must not count as touching");
  assert(spec_.robotOkByAgent.empty() || spec_.robotOkByAgent.size() == n * wpb_);
  if (spec_.touch > 0) {
    // The agent at offset (oy, ox) from the robot, up to 2 in each
    // coordinate: farther, a step of each closes at most 2 and leaves a
    // cell between the centres, more than `touch`. Moves m (the robot's)
    // and k (the agent's) are (row, col) steps (m / 3 - 1, m % 3 - 1).
    touchTable_.assign(25 * 81, 0);
    for (int32_t oy = -2; oy <= 2; ++oy)
      for (int32_t ox = -2; ox <= 2; ++ox) {
        bool needed = false;
        for (int32_t m = 0; m < 9; ++m)
          for (int32_t k = 0; k < 9; ++k) {
            const int32_t ry = m / 3 - 1, rx = m % 3 - 1, ay = oy + k / 3 - 1, ax = ox + k % 3 - 1;
            // The agent relative to the robot: o + t v, t in [0, 1].
            const double vy = double((ay - oy) - ry), vx = double((ax - ox) - rx);
            const double vv = vx * vx + vy * vy;
            const double t = vv > 0 ? std::clamp(-(double(ox) * vx + double(oy) * vy) / vv, 0.0, 1.0) : 0.0;
            const double dy = double(oy) + t * vy, dx = double(ox) + t * vx;
            const bool hit = dy * dy + dx * dx <= spec_.touch * spec_.touch + 1e-9;
            touchTable_[size_t(((oy + 2) * 5 + ox + 2) * 81 + m * 9 + k)] = hit;
            // Not ruled out by the cells already: into the agent's cell, or both in one at the end.
            needed = needed || (hit && !(ry == oy && rx == ox) && !(ay == ry && ax == rx));
          }
        if (needed) touchOffsets_.push_back({oy, ox});
      }
  }
  if (!spec_.robotMoves.empty()) {
    assert(spec_.robotMoves.size() == n);
    // Irregular: a free cell whose moves are not every free neighbour.
    for (uint32_t c = 0; c < n; ++c) {
      if (!spec_.robotFree[c]) continue;
      std::vector<uint32_t> all;
      forEachFreeNeighbour(c, [&](uint32_t m) { all.push_back(m); });
      std::vector<uint32_t> given = spec_.robotMoves[c];
      std::sort(given.begin(), given.end());
      if (given != all) irregular_.push_back(c);
    }
  }
  // Per agent column and zone: the robot cells whose column is 2 or more
  // before it, within 1, 2 or more after.
  colZone_.assign(size_t(spec_.cols) * 3 * wpb_, 0);
  for (int32_t ac = 0; ac < spec_.cols; ++ac)
    for (size_t c = 0; c < n; ++c) {
      const int32_t col = int32_t(c % size_t(spec_.cols));
      const int zc = col <= ac - 2 ? 0 : col >= ac + 2 ? 2 : 1;
      setBit(colZone_.data() + (size_t(ac) * 3 + size_t(zc)) * wpb_, c);
    }
  // The agent's answers by zone.
  answers_.assign(n, AgentAnswers{});
  from_.assign(n, {});
  const bool chase = spec_.behaviour == ProductSpec::Behaviour::Chase;
  for (uint32_t a = 0; a < n; ++a) {
    AgentAnswers& aa = answers_[a];
    aa.zone[kWaitZone].count = 1;
    aa.zone[kWaitZone].cell[0] = a;
    aa.zone[kWaitZone].move[0] = 4;   // staying
    if (!spec_.agentFree[a]) continue;
    const int32_t ar = int32_t(a / uint32_t(spec_.cols)), ac = int32_t(a % uint32_t(spec_.cols));
    struct Move { int dr, dc; uint32_t cell; };
    std::vector<Move> valid;
    for (int dr = -1; dr <= 1; ++dr)
      for (int dc = -1; dc <= 1; ++dc) {
        if (!spec_.agentMoves8 && dr != 0 && dc != 0) continue;
        const int32_t r = ar + dr, c = ac + dc;
        if (r < 0 || c < 0 || r >= spec_.rows || c >= spec_.cols) continue;
        const uint32_t cell = uint32_t(r * spec_.cols + c);
        if (spec_.agentFree[cell]) valid.push_back({dr, dc, cell});
      }
    for (int z = 0; z < 9; ++z) {
      // Zone z: the robot 2 or more above (0), within 1 (1), 2 or more below (2), in rows (z / 3) and columns (z % 3).
      const int fr = !chase ? 0 : z / 3 == 0 ? -1 : z / 3 == 2 ? 1 : 0;
      const int fc = !chase ? 0 : z % 3 == 0 ? -1 : z % 3 == 2 ? 1 : 0;
      Answers& out = aa.zone[z];
      auto take = [&](auto&& keep) {
        for (const Move& m : valid)
          if (keep(m)) {
            out.move[out.count] = uint8_t((m.dr + 1) * 3 + (m.dc + 1));
            out.cell[out.count++] = m.cell;
          }
      };
      take([&](const Move& m) { return (!fr || m.dr == fr) && (!fc || m.dc == fc); });
      if (!out.count) take([&](const Move& m) { return (fr && m.dr == fr) || (fc && m.dc == fc); });
      if (!out.count) {
        out.move[out.count] = 4;
        out.cell[out.count++] = a;
      }
      for (uint8_t i = 0; i < out.count; ++i) {
        auto& back = from_[out.cell[i]];
        if (back.empty() || back.back() != a) back.push_back(a);
      }
    }
  }
}

int ProductGame::zoneOf(uint32_t a, uint32_t r) const {
  if (spec_.behaviour == ProductSpec::Behaviour::Free) return 4;
  const int32_t ar = int32_t(a / uint32_t(spec_.cols)), ac = int32_t(a % uint32_t(spec_.cols));
  const int32_t rr = int32_t(r / uint32_t(spec_.cols)), rc = int32_t(r % uint32_t(spec_.cols));
  const int zr = rr <= ar - 2 ? 0 : rr >= ar + 2 ? 2 : 1;
  const int zc = rc <= ac - 2 ? 0 : rc >= ac + 2 ? 2 : 1;
  return zr * 3 + zc;
}

ProductSet ProductGame::safe() const {
  ProductSet s(blocks(), wpb_);
  for (uint32_t phase = 0; phase < spec_.every; ++phase)
    for (uint32_t a = 0; a < cells(); ++a) {
      if (!spec_.agentFree[a]) continue;
      uint64_t* w = s.block(blockOf(a, phase));
      const uint64_t* ok = spec_.robotOkByAgent.empty() ? nullptr : spec_.robotOkByAgent.data() + size_t(a) * wpb_;
      for (size_t i = 0; i < wpb_; ++i) w[i] = robotFree_[i] & (ok ? ok[i] : ~uint64_t{0});
      clearBit(w, a);
    }
  return s;
}

template <class F> void ProductGame::forEachReader(size_t b, F&& f) const {
  const uint32_t phase2 = uint32_t(b / cells()), a2 = uint32_t(b % cells());
  const uint32_t phase = (phase2 + spec_.every - 1) % spec_.every;
  if (phase == 0)
    for (uint32_t a : from_[a2]) f(blockOf(a, phase));
  else
    f(blockOf(a2, phase));
}

// A worklist of blocks, every block (all its words) at first, or only the
// readers of changedFrom's words: `step(b, w)` recomputes words w of block
// b and returns the words that changed; the blocks that read it come
// again, for the words near those. Sound because a CPre word reads only
// the answers' words within reach_ of it: a word not asked for again is
// still what its inputs give (and from changedFrom, a least fixpoint's
// start, a CPre word none of whose inputs has a state is empty: the agent
// always has an answer).
template <class Step> void ProductGame::untilStable(Step&& step) const {
  untilStable(step, [] { return false; }, nullptr);
}

template <class Step, class Stop>
void ProductGame::untilStable(Step&& step, Stop&& stop, const ProductSet* changedFrom) const {
  // Each queued block with the words to recompute (the union of what its
  // readers' changes asked for).
  std::vector<uint8_t> queued(blocks(), 0);
  std::vector<Words> pending(blocks(), Words{wpb_, 0});
  std::deque<size_t> work;
  auto ask = [&](size_t r, Words near) {
    if (!queued[r]) {
      queued[r] = 1;
      pending[r] = near;
      work.push_back(r);
    } else {
      pending[r].lo = std::min(pending[r].lo, near.lo);
      pending[r].hi = std::max(pending[r].hi, near.hi);
    }
  };
  if (!changedFrom) {
    for (size_t b = 0; b < blocks(); ++b) ask(b, Words{0, wpb_});
  } else {
    // As if each block of *changedFrom had just changed from empty in its
    // words that are not: only their readers, only near those words.
    for (size_t b = 0; b < blocks(); ++b) {
      const uint64_t* w = changedFrom->block(b);
      Words set{wpb_, 0};
      for (size_t i = 0; i < wpb_; ++i)
        if (w[i]) {
          set.lo = std::min(set.lo, i);
          set.hi = i + 1;
        }
      if (!set.empty()) forEachReader(b, [&](size_t r) { ask(r, readersWords(set)); });
    }
  }
  while (!work.empty()) {
    const size_t b = work.front();
    work.pop_front();
    queued[b] = 0;
    const Words changed = step(b, pending[b]);
    if (changed.empty()) continue;
    if (stop()) return;
    const Words near = readersWords(changed);
    forEachReader(b, [&](size_t r) { ask(r, near); });
  }
}

bool touches(uint32_t r, uint32_t r2, uint32_t a, uint32_t a2, int32_t cols, double touch) {
  // The agent relative to the robot: o + t·v for t in [0, 1].
  const double ox = double(int32_t(a % uint32_t(cols)) - int32_t(r % uint32_t(cols)));
  const double oy = double(int32_t(a / uint32_t(cols)) - int32_t(r / uint32_t(cols)));
  const double vx = double(int32_t(a2 % uint32_t(cols)) - int32_t(a % uint32_t(cols)) -
                           (int32_t(r2 % uint32_t(cols)) - int32_t(r % uint32_t(cols))));
  const double vy = double(int32_t(a2 / uint32_t(cols)) - int32_t(a / uint32_t(cols)) -
                           (int32_t(r2 / uint32_t(cols)) - int32_t(r / uint32_t(cols))));
  const double vv = vx * vx + vy * vy;
  const double t = vv > 0 ? std::clamp(-(ox * vx + oy * vy) / vv, 0.0, 1.0) : 0.0;
  const double dx = ox + t * vx, dy = oy + t * vy;
  // Touching counts (FCL reports contact at distance 0).
  return dx * dx + dy * dy <= touch * touch + 1e-9;
}

bool ProductGame::moveWins(const ProductSet& x, uint32_t r, uint32_t r2, uint32_t a, uint32_t phase) const {
  if (r2 == a) return false;   // into the agent's cell
  const uint32_t next = (phase + 1) % spec_.every;
  const Answers& z = answersOf(a, phase, r2);
  // The footprint table's row for this offset and robot move, if the agent is near.
  const uint8_t* touch = nullptr;
  if (spec_.touch > 0) {
    const int32_t cols = spec_.cols;
    const int32_t rr = int32_t(r) / cols, rc = int32_t(r) % cols, ar = int32_t(a) / cols, ac = int32_t(a) % cols;
    const int32_t oy = ar - rr, ox = ac - rc;
    if (oy >= -2 && oy <= 2 && ox >= -2 && ox <= 2) {
      const int32_t m = (int32_t(r2) / cols - rr + 1) * 3 + (int32_t(r2) % cols - rc + 1);
      touch = touchTable_.data() + size_t(((oy + 2) * 5 + ox + 2) * 81 + m * 9);
    }
  }
  for (uint8_t i = 0; i < z.count; ++i) {
    const uint32_t a2 = z.cell[i];
    if (a2 == r2 || !test(x, r2, a2, next) || (touch && touch[z.move[i]])) return false;
  }
  return true;
}

bool ProductGame::cpreState(const ProductSet& x, uint32_t r, uint32_t a, uint32_t phase) const {
  if (!spec_.robotFree[r] || !spec_.agentFree[a]) return false;
  bool wins = false;
  forEachRobotMove(r, [&](uint32_t r2) { wins = wins || moveWins(x, r, r2, a, phase); });
  return wins;
}

void ProductGame::cpreBlock(const ProductSet& x, size_t b, uint64_t* out, uint64_t* scratch, Words w,
                            const uint64_t* care) const {
  cpreWords(x, b, out, scratch, w);
  andInto(out + w.lo, robotFree_.data() + w.lo, w.hi - w.lo);   // the robot stands on a free cell
  const uint32_t phase = uint32_t(b / cells()), a = uint32_t(b % cells());
  if (!spec_.agentFree[a]) return;
  // The words' answer allows every move to a free neighbour and rules out
  // meetings in cells only, so it holds at least the true CPre: a state it
  // leaves out stays out, one it keeps may fall to the footprints or to the
  // moves the world forbids.
  auto fix = [&](uint32_t r) {
    const size_t i = r >> 6;
    if (i < w.lo || i >= w.hi || !(out[i] >> (r & 63) & 1) || (care && !(care[i] >> (r & 63) & 1))) return;
    if (!cpreState(x, r, a, phase)) clearBit(out, r);
  };
  for (uint32_t r : irregular_) fix(r);
  const int32_t ar = int32_t(a) / spec_.cols, ac = int32_t(a) % spec_.cols;
  for (auto [oy, ox] : touchOffsets_) {
    const int32_t rr = ar - oy, rc = ac - ox;
    if (rr >= 0 && rc >= 0 && rr < spec_.rows && rc < spec_.cols) fix(uint32_t(rr * spec_.cols + rc));
  }
}

void ProductGame::cpreWords(const ProductSet& x, size_t b, uint64_t* out, uint64_t* scratch, Words w) const {
  const uint32_t phase = uint32_t(b / cells()), a = uint32_t(b % cells());
  if (!spec_.agentFree[a]) {
    for (size_t i = w.lo; i < w.hi; ++i) out[i] = 0;
    return;
  }
  // Everything below runs on the words g = [g.lo, g.hi) around w, as if the
  // block ended there: a word of w reads at most reach_ - 1 words either
  // side through the pull-back, so w comes out exact.
  const Words g = readersWords(w);
  const size_t gn = g.hi - g.lo;
  const uint32_t next = (phase + 1) % spec_.every;
  uint64_t* good = scratch;   // where the robot may move to: every answer keeps it in x, none meets it
  for (size_t i = g.lo; i < g.hi; ++i) good[i] = 0;
  // Words [lo, hi) only (within g): a zone's robot cells lie in its rows' words.
  auto answerSet = [&](const Answers& z, const uint64_t* zoneMask, size_t lo = 0, size_t hi = SIZE_MAX) {
    lo = std::max(lo, g.lo);
    hi = std::min(hi, g.hi);
    if (lo >= hi) return;
    const size_t n = hi - lo;
    uint64_t* t = scratch + wpb_ + lo;
    const uint64_t* m = (zoneMask ? zoneMask : robotFree_.data()) + lo;
    // The first answer's block with the mask in one pass (no copy).
    andOf(t, m, x.block(blockOf(z.cell[0], next)) + lo, n);
    for (uint8_t k = 1; k < z.count; ++k) andInto(t, x.block(blockOf(z.cell[k], next)) + lo, n);
    for (uint8_t k = 0; k < z.count; ++k) {
      const uint32_t c = z.cell[k];   // the agent would move onto the robot
      if ((c >> 6) >= lo && (c >> 6) < hi) clearBit(t - lo, c);
    }
    orInto(good + lo, t, n);
  };
  if (phase != 0) {
    answerSet(answers_[a].zone[kWaitZone], nullptr);
  } else if (spec_.behaviour == ProductSpec::Behaviour::Free) {
    answerSet(answers_[a].zone[4], nullptr);
  } else {
    // The zones around a: rows and columns 2 or more before, within 1, 2
    // or more after; each a box of robot cells.
    const int32_t ar = int32_t(a / uint32_t(spec_.cols)), ac = int32_t(a % uint32_t(spec_.cols));
    const int32_t rlo[3] = {0, std::max(0, ar - 1), ar + 2}, rhi[3] = {ar - 2, std::min(spec_.rows - 1, ar + 1), spec_.rows - 1};
    const int32_t clo[3] = {0, std::max(0, ac - 1), ac + 2}, chi[3] = {ac - 2, std::min(spec_.cols - 1, ac + 1), spec_.cols - 1};
    // One pass over each band of rows (zr), for its three column zones at
    // once: good |= the zone's columns ∩ every answer's block, with the
    // zones' masks disjoint, so a robot cell takes its own zone's answers.
    for (int zr = 0; zr < 3; ++zr) {
      if (rlo[zr] > rhi[zr]) continue;
      const size_t from = size_t(rlo[zr]) * size_t(spec_.cols), to = size_t(rhi[zr] + 1) * size_t(spec_.cols);
      const size_t lo = std::max(from / 64, g.lo), hi = std::min((to + 63) / 64, g.hi);
      if (lo >= hi) continue;
      const uint64_t* cm[3];
      const uint64_t* ans[3][9];
      uint8_t count[3];
      int zones = 0;
      for (int zc = 0; zc < 3; ++zc) {
        if (clo[zc] > chi[zc]) continue;
        const Answers& z = answers_[a].zone[zr * 3 + zc];
        cm[zones] = colZone_.data() + (size_t(ac) * 3 + size_t(zc)) * wpb_;
        count[zones] = z.count;
        for (uint8_t k = 0; k < z.count; ++k) ans[zones][k] = x.block(blockOf(z.cell[k], next));
        ++zones;
      }
      for (size_t i = lo; i < hi; ++i) {
        uint64_t any = 0;
        for (int q = 0; q < zones; ++q) {
          uint64_t v = cm[q][i];
          for (uint8_t k = 0; k < count[q]; ++k) v &= ans[q][k][i];
          any |= v;
        }
        // The band's rows only: its first and last words may hold others.
        uint64_t run = ~uint64_t{0};
        if (from > i * 64) run &= ~uint64_t{0} << (from - i * 64);
        if (to < (i + 1) * 64) run &= ~uint64_t{0} >> ((i + 1) * 64 - to);
        good[i] |= any & run & robotFree_[i];
      }
    }
    // The agent would move onto the robot: a cell c among the answers of
    // c's own zone (only the agent's neighbours can be).
    for (int32_t dr = -1; dr <= 1; ++dr)
      for (int32_t dc = -1; dc <= 1; ++dc) {
        const int32_t r = ar + dr, c = ac + dc;
        if (r < 0 || c < 0 || r >= spec_.rows || c >= spec_.cols) continue;
        const uint32_t cell = uint32_t(r * spec_.cols + c);
        if ((cell >> 6) < g.lo || (cell >> 6) >= g.hi) continue;
        const Answers& z = answers_[a].zone[zoneOf(a, cell)];
        for (uint8_t k = 0; k < z.count; ++k)
          if (z.cell[k] == cell) clearBit(good, cell);
      }
  }
  if ((a >> 6) >= g.lo && (a >> 6) < g.hi) clearBit(good, a);   // the robot would move onto the agent
  // Pulled back through the robot's moves. With 8 the moves are a row's
  // three cells then a column's three (the 3×3 box is their product): four
  // shifts, not eight. With 4: staying and one shift per direction.
  const int64_t cols = spec_.cols;
  uint64_t* o = out + g.lo;
  const uint64_t* gd = good + g.lo;
  if (spec_.robotMoves8) {
    uint64_t* row = scratch + wpb_ + g.lo;
    rowDilate(row, gd, notLastCol_.data() + g.lo, notFirstCol_.data() + g.lo, gn);
    colDilate(o, row, allCells_.data() + g.lo, cols, gn);
    return;
  }
  for (size_t i = 0; i < gn; ++i) o[i] = gd[i];
  pullInto(o, gd, notLastCol_.data() + g.lo, gn, 1);
  pullInto(o, gd, notFirstCol_.data() + g.lo, gn, -1);
  pullInto(o, gd, allCells_.data() + g.lo, gn, cols);
  pullInto(o, gd, allCells_.data() + g.lo, gn, -cols);
}

ProductSet ProductGame::cpre(const ProductSet& x, ProductStats* stats) const {
  ProductSet out(blocks(), wpb_);
  std::vector<uint64_t> scratch(kScratchBlocks * wpb_);
  for (size_t b = 0; b < blocks(); ++b) cpreBlock(x, b, out.block(b), scratch.data(), Words{0, wpb_});
  if (stats) stats->blockUpdates += blocks();
  return out;
}

ProductSet ProductGame::attractor(const ProductSet& target, const ProductSet& within, ProductStats* stats) const {
  return attractorImpl(target, within, stats, nullptr, nullptr);
}

ProductSet ProductGame::rankedAttractor(const ProductSet& target, const ProductSet& within,
                                        std::vector<uint32_t>& rank) const {
  return attractorImpl(target, within, nullptr, &rank, nullptr);
}

ProductSet ProductGame::attractorImpl(const ProductSet& target, const ProductSet& within, ProductStats* stats,
                                      std::vector<uint32_t>* rank, const ProductSet* until, bool* reached) const {
  ProductSet y(blocks(), wpb_);
  const size_t n = cells();
  if (rank) rank->assign(blocks() * n, kNoRank);
  // The states of `until` not yet in y: the search stops when none is left.
  size_t missing = 0;
  for (size_t b = 0; b < blocks(); ++b) {
    const uint64_t* t = target.block(b);
    const uint64_t* s = within.block(b);
    uint64_t* w = y.block(b);
    for (size_t i = 0; i < wpb_; ++i) {
      w[i] = t[i] & s[i];
      if (rank)
        for (uint64_t f = w[i]; f; f &= f - 1) (*rank)[b * n + i * 64 + size_t(std::countr_zero(f))] = 0;
      if (until) missing += size_t(std::popcount(until->block(b)[i] & ~w[i]));
    }
  }
  if (reached) *reached = missing == 0;
  if (until && missing == 0) return y;
  // Chaotic iteration from the target: monotone, so it reaches the least
  // fixpoint. A block already holding all of `within` cannot grow.
  std::vector<uint64_t> scratch(kScratchBlocks * wpb_), next(wpb_), care(wpb_);
  size_t updates = 0;
  untilStable([&](size_t b, Words words) {
    uint64_t* w = y.block(b);
    const uint64_t* s = within.block(b);
    bool full = true;
    for (size_t i = words.lo; i < words.hi && full; ++i) full = (s[i] & ~w[i]) == 0;
    if (full) return Words{};
    // A state already in y stays: its CPre is not asked for.
    for (size_t i = words.lo; i < words.hi; ++i) care[i] = s[i] & ~w[i];
    cpreBlock(y, b, next.data(), scratch.data(), words, care.data());
    ++updates;
    Words grew{wpb_, 0};
    for (size_t i = words.lo; i < words.hi; ++i) {
      const uint64_t v = w[i] | (next[i] & s[i]);
      if (v == w[i]) continue;
      if (rank) {
        // Read from y before this update: every answer ranks lower.
        if (updates >= kNoRank) throw std::length_error("an attractor needs more than 2^32 block updates");
        for (uint64_t f = v & ~w[i]; f; f &= f - 1) (*rank)[b * n + i * 64 + size_t(std::countr_zero(f))] = uint32_t(updates);
      }
      if (until) missing -= size_t(std::popcount(v & ~w[i] & until->block(b)[i]));
      grew.lo = std::min(grew.lo, i);
      grew.hi = i + 1;
      w[i] = v;
    }
    return grew;
  }, [&] { return until && missing == 0; }, &y);
  if (reached) *reached = missing == 0;
  if (stats) stats->blockUpdates += updates;
  return y;
}

ProductSet ProductGame::buchi(const std::vector<std::vector<uint8_t>>& goals, ProductStats* stats) const {
  // Start from the states where the robot can stay safe for ever (νX.
  // safe ∩ CPre(X)), not from the safe set: the winning region is inside it,
  // so the greatest fixpoint is the same, and where the goals are reachable
  // from all of it one round of attractors confirms it (FrozenLake+: one
  // round instead of two, half the time).
  ProductSet z = safety(safe(), stats);
  std::vector<std::vector<uint64_t>> goalWords;
  for (const auto& g : goals) {
    assert(g.size() == cells());
    std::vector<uint64_t> w(wpb_, 0);
    for (size_t c = 0; c < cells(); ++c)
      if (g[c]) setBit(w.data(), c);
    goalWords.push_back(std::move(w));
  }
  // The goals in a tour, each the nearest (its first cell's) to the one
  // before: a goal's attractor that reaches the previous one's target needs
  // few waves (below).
  std::vector<size_t> tour;
  {
    std::vector<int64_t> row(goals.size(), 0), col(goals.size(), 0);
    for (size_t k = 0; k < goals.size(); ++k)
      for (size_t c = 0; c < cells(); ++c)
        if (goals[k][c]) {
          row[k] = int64_t(c) / spec_.cols;
          col[k] = int64_t(c) % spec_.cols;
          break;
        }
    std::vector<uint8_t> taken(goals.size(), 0);
    for (size_t k = 0; k < goals.size(); ++k) {
      size_t best = SIZE_MAX;
      int64_t bestDistance = 0;
      for (size_t j = 0; j < goals.size(); ++j) {
        if (taken[j]) continue;
        const int64_t d = tour.empty() ? int64_t(j)
                                       : std::max(std::abs(row[j] - row[tour.back()]), std::abs(col[j] - col[tour.back()]));
        if (best == SIZE_MAX || d < bestDistance) best = j, bestDistance = d;
      }
      taken[best] = 1;
      tour.push_back(best);
    }
  }
  for (;;) {
    if (stats) ++stats->outerRounds;
    const ProductSet cz = cpre(z, stats);
    // Each goal's attractor inside z (the same greatest fixpoint as inside
    // the safe set: the winning region is a fixpoint of both, and this one
    // is below), their intersection the next z.
    //
    // A shortcut where an attractor fills z: once goal j's attractor A_j is
    // all of z, goal k's attractor A_k is all of z as soon as it holds j's
    // target T_j (then A_k ⊇ Attr(T_j) = A_j = z, attractors being
    // monotone and idempotent in the target). So A_k's search stops there,
    // a few waves from goal k when j came just before it in the tour, where
    // the whole attractor would need as many waves as z is wide. A search
    // that does not reach T_j runs to the end and is A_k itself.
    //
    // The goals' attractors are independent: two threads (the machine's
    // two cores) take a half of the tour each, each into its own
    // intersection; the result is the same in any order.
    auto half = [&](size_t from, size_t to, ProductSet& into, ProductStats& counts) {
      ProductSet filled;   // the target of the last goal whose attractor is all of z
      bool haveFilled = false;
      for (size_t t = from; t < to; ++t) {
        const auto& g = goalWords[tour[t]];
        ProductSet target(blocks(), wpb_);
        for (size_t b = 0; b < blocks(); ++b) {
          const uint64_t* c = cz.block(b);
          const uint64_t* s = z.block(b);
          uint64_t* w = target.block(b);
          for (size_t i = 0; i < wpb_; ++i) w[i] = c[i] & s[i] & g[i];
        }
        bool reached = false;
        const ProductSet y = attractorImpl(target, z, &counts, nullptr, haveFilled ? &filled : nullptr, &reached);
        if (haveFilled && reached) {
          ++counts.shortcuts;
          filled = std::move(target);   // A_k is all of z too
          continue;
        }
        for (size_t b = 0; b < blocks(); ++b) {
          uint64_t* w = into.block(b);
          const uint64_t* v = y.block(b);
          for (size_t i = 0; i < wpb_; ++i) w[i] &= v[i];
        }
        if (y == z) {
          filled = std::move(target);
          haveFilled = true;
        }
      }
    };
    ProductSet next = z, other = z;
    ProductStats mine, theirs;
    const size_t k = goalWords.size();
    if (k >= 2 && states() >= kParallelStates) {
      std::thread helper([&] { half(k / 2, k, other, theirs); });
      half(0, k / 2, next, mine);
      helper.join();
      for (size_t b = 0; b < blocks(); ++b) {
        uint64_t* w = next.block(b);
        const uint64_t* v = other.block(b);
        for (size_t i = 0; i < wpb_; ++i) w[i] &= v[i];
      }
    } else {
      half(0, k, next, mine);
    }
    if (stats) {
      stats->blockUpdates += mine.blockUpdates + theirs.blockUpdates;
      stats->shortcuts += mine.shortcuts + theirs.shortcuts;
    }
    if (next == z) return z;
    z = std::move(next);
  }
}

ProductSet ProductGame::safety(const ProductSet& good, ProductStats* stats) const {
  // As the attractor, from above: a block shrinks only after a block it
  // reads shrank.
  ProductSet x = good;
  std::vector<uint64_t> scratch(kScratchBlocks * wpb_), next(wpb_);
  size_t updates = 0;
  untilStable([&](size_t b, Words words) {
    // A state already out stays out: its CPre is not asked for.
    cpreBlock(x, b, next.data(), scratch.data(), words, x.block(b));
    ++updates;
    uint64_t* w = x.block(b);
    Words shrank{wpb_, 0};
    for (size_t i = words.lo; i < words.hi; ++i) {
      const uint64_t v = w[i] & next[i];
      if (v == w[i]) continue;
      shrank.lo = std::min(shrank.lo, i);
      shrank.hi = i + 1;
      w[i] = v;
    }
    return shrank;
  });
  if (stats) stats->blockUpdates += updates;
  return x;
}

ProductSet ProductGame::reach(const std::vector<uint8_t>& goal, ProductStats* stats) const {
  const ProductSet safeSet = safe();
  ProductSet target = safeSet;
  std::vector<uint64_t> g(wpb_, 0);
  for (size_t c = 0; c < cells(); ++c)
    if (goal[c]) setBit(g.data(), c);
  for (size_t b = 0; b < blocks(); ++b) {
    uint64_t* t = target.block(b);
    for (size_t i = 0; i < wpb_; ++i) t[i] &= g[i];
  }
  return attractor(target, safeSet, stats);
}

}  // namespace btsynth::interp
