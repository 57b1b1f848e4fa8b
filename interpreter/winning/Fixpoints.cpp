// SPDX-License-Identifier: GPL-3.0-or-later
#include "interpreter/winning/Fixpoints.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cassert>
#include <unordered_map>
#include <unordered_set>

namespace btsynth::interp {

CellBits freeCells(const Game& g) {
  CellBits out(g.cellCount());
  auto& w = out.words();
  std::copy_n(g.world().freeWords(), w.size(), w.begin());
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

CellBits responseFixpoint(const Game& g, const CellBits& within, const CellBits& trigger,
                          const CellBits& answer, const CellBits* free) {
  return responseFixpoint(g, within, std::vector<ResponseDemand>{{trigger, answer}}, free);
}

CellBits responseFixpoint(const Game& g, const CellBits& within, const std::vector<ResponseDemand>& demands,
                          const CellBits* free) {
  CellBits x = within;
  if (free) x &= *free;
  else x &= freeCells(g);
  // A demand whose answer holds wherever the robot may be is answered by
  // staying: it removes nothing (a pass over the words, not the cells).
  std::vector<const ResponseDemand*> live;
  for (const ResponseDemand& d : demands)
    if (!x.subsetOf(d.answer)) live.push_back(&d);
  if (live.empty()) return x;
  CellBits any = live.front()->trigger;
  for (size_t i = 1; i < live.size(); ++i) any |= live[i]->trigger;
  auto answers = [&](CellIndex c) {
    for (const ResponseDemand* dp : live) {
      const ResponseDemand& d = *dp;
      if (d.trigger.test(c) && !canAnswer(g, c, d.answer, x)) return false;
    }
    return true;
  };
  // Worklist: a removal can only spoil the options of the cell's neighbours.
  std::vector<CellIndex> work;
  CellBits start = x;
  start &= any;
  start.forEach([&](CellIndex c) { work.push_back(c); });
  while (!work.empty()) {
    CellIndex c = work.back();
    work.pop_back();
    if (!x.test(c) || !any.test(c) || answers(c)) continue;
    x.reset(c);
    g.forEachPredecessor(c, [&](CellIndex p) { if (x.test(p) && any.test(p)) work.push_back(p); });
  }
  return x;
}

// ---- Γ layers -------------------------------------------------------------------

LayerMap::LayerMap(const world::TileGrid& tiles)
    : tiles_(tiles), nibbles_(tiles.tileCount() * 4, 0), base_(tiles.tileCount(), kNoLayer) {}

void LayerMap::escape(size_t tile, uint64_t bits, uint32_t layer) {
  for (uint64_t b = bits; b; b &= b - 1)
    escapes_.emplace_back(tiles_.cellOf(tile, unsigned(std::countr_zero(b))), layer);
  sorted_ = false;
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

using world::TileGrid;

namespace {

// The search of reachFixpoint, a tile at a time. Layer 0 is seeded by the
// caller (seed), then run() does the rounds.
class TiledSearch {
 public:
  TiledSearch(const Game& g, const CellBits& within, const SearchControl* control = nullptr)
      : g_(g), world_(g.world()), tg_(world_.tiles()), within_(within), control_(control),
        open_(tg_.tileCount()), cand_(tg_.tileCount(), 0) {
    // `open`: within and not yet in the attractor. A blocked cell has no
    // moves, so one left in `within` is never reached.
    tg_.toTiles(within.words().data(), open_.data());
    // Slippery cells are few and checked one by one; `slip` exists only if
    // there are any.
    if (const uint64_t* sw = g.slipperyWords()) {
      const size_t words = within.words().size();
      if (std::any_of(sw, sw + words, [](uint64_t w) { return w != 0; })) {
        slip_.resize(tg_.tileCount());
        tg_.toTiles(sw, slip_.data());
      }
    }
    a_.layers = LayerMap(tg_);
  }

  // A cell of layer 0 (the caller checks it is in within and free).
  void seed(CellIndex c) {
    size_t t;
    unsigned b;
    tg_.locate(c, t, b);
    add(t, uint64_t{1} << b);
  }

  Attractor run();

 private:
  // Part of a wavefront: cells of one tile.
  struct TileBits {
    uint32_t tile;
    uint64_t bits;
  };

  void add(size_t t, uint64_t v) {
    if (!v) return;   // also keeps t in range: moves never leave the grid
    uint64_t& c = cand_[t];
    if (!c) touched_.push_back(uint32_t(t));
    c |= v;
  }
  void spread(const TileBits& f);
  void joinSlippery(const TileBits& s);

  const Game& g_;
  const world::GridWorld& world_;
  const TileGrid& tg_;
  const CellBits& within_;
  const SearchControl* control_;
  world::LargeVector<uint64_t> open_;
  // Per tile, the round's candidates; after the round's first pass, the
  // cells that joined in it. Only `touched_` tiles are non-zero.
  world::LargeVector<uint64_t> cand_;
  world::LargeVector<uint64_t> slip_;
  std::vector<uint32_t> touched_;
  std::vector<TileBits> cur_, next_, slippery_;
  Attractor a_;
};

// A frontier cell c with a move in direction d makes c + d a candidate
// (moves are symmetric, so c + d has a move to c): a shift of the tile's
// bits masked by its plane for d; bits that cross the tile's edge go to
// the neighbouring tile.
void TiledSearch::spread(const TileBits& f) {
  constexpr uint64_t kCol0 = TileGrid::kCol0, kCol7 = TileGrid::kCol7;
  constexpr uint64_t kRow0 = TileGrid::kRow0, kRow7 = TileGrid::kRow7;
  const int dirs = g_.directions();
  const size_t t = f.tile, tc = tg_.tileCols();
  const uint64_t* m = world_.movePlanes() + t * size_t(dirs);
  const uint64_t n = f.bits & m[0], e = f.bits & m[1], s = f.bits & m[2], w = f.bits & m[3];
  uint64_t inside = (n >> 8) | (s << 8) | ((e & ~kCol7) << 1) | ((w & ~kCol0) >> 1);
  uint64_t up = n << 56, down = s >> 56, right = (e & kCol7) >> 7, left = (w & kCol0) << 7;
  if (dirs == 8) {
    const uint64_t ne = f.bits & m[4], se = f.bits & m[5], sw = f.bits & m[6], nw = f.bits & m[7];
    inside |= ((ne & ~kCol7 & ~kRow0) >> 7) | ((se & ~kCol7 & ~kRow7) << 9) |
              ((sw & ~kCol0 & ~kRow7) << 7) | ((nw & ~kCol0 & ~kRow0) >> 9);
    up |= ((ne & kRow0 & ~kCol7) << 57) | ((nw & kRow0 & ~kCol0) << 55);
    down |= ((se & kRow7 & ~kCol7) >> 55) | ((sw & kRow7 & ~kCol0) >> 57);
    right |= ((ne & kCol7 & ~kRow0) >> 15) | ((se & kCol7 & ~kRow7) << 1);
    left |= ((sw & kCol0 & ~kRow7) << 15) | ((nw & kCol0 & ~kRow0) >> 1);
    add(t - tc + 1, (ne & (uint64_t{1} << 7)) << 49);
    add(t + tc + 1, se >> 63);
    add(t + tc - 1, (sw & (uint64_t{1} << 56)) >> 49);
    add(t - tc - 1, nw << 63);
  }
  add(t, inside);
  add(t - tc, up);
  add(t + tc, down);
  add(t + 1, right);
  add(t - 1, left);
}

// A slippery candidate joins once every successor is in from an earlier
// round: not open, in within, not among this round's (cand_).
void TiledSearch::joinSlippery(const TileBits& s) {
  for (uint64_t bits = s.bits; bits; bits &= bits - 1) {
    const unsigned b = unsigned(std::countr_zero(bits));
    const uint64_t bit = uint64_t{1} << b;
    bool all = true;
    g_.forEachSuccessor(tg_.cellOf(s.tile, b), [&](CellIndex q) {
      size_t qt;
      unsigned qb;
      tg_.locate(q, qt, qb);
      all = all && within_.test(q) && !((open_[qt] >> qb) & 1) && !((cand_[qt] >> qb) & 1);
    });
    if (!all) continue;
    open_[s.tile] &= ~bit;
    cand_[s.tile] |= bit;
    next_.push_back({s.tile, bit});
  }
}

Attractor TiledSearch::run() {
  for (uint32_t t : touched_) {
    open_[t] &= ~cand_[t];
    a_.layers.setTile(t, cand_[t], 0);
    cur_.push_back({t, cand_[t]});
    cand_[t] = 0;
  }
  touched_.clear();
  // Breadth first, one layer a round. A deterministic candidate joins at
  // once; a slippery one after the round's other cells are known.
  uint32_t layer = 0;
  size_t reached = 0, of = 0;
  if (control_ && control_->progress) {
    of = within_.count();
    for (const TileBits& f : cur_) reached += size_t(std::popcount(f.bits));
  }
  while (!cur_.empty()) {
    if (control_ && layer % 64 == 0) {
      if (control_->cancelled()) {
        a_.cancelled = true;
        break;
      }
      if (control_->progress) control_->progress(reached, of);
    }
    for (const TileBits& f : cur_) spread(f);
    next_.clear();
    slippery_.clear();
    for (uint32_t t : touched_) {
      uint64_t joined = cand_[t] & open_[t];
      const uint64_t sl = slip_.empty() ? 0 : joined & slip_[t];
      joined &= ~sl;
      open_[t] &= ~joined;
      cand_[t] = joined;
      if (sl) slippery_.push_back({t, sl});
      if (joined) next_.push_back({t, joined});
    }
    for (const TileBits& s : slippery_) joinSlippery(s);
    const uint32_t nextLayer = layer + 1;
    for (const TileBits& f : next_) a_.layers.setTile(f.tile, f.bits, nextLayer);
    if (of)
      for (const TileBits& f : next_) reached += size_t(std::popcount(f.bits));
    if (!next_.empty()) a_.depth = nextLayer;
    for (uint32_t t : touched_) cand_[t] = 0;
    touched_.clear();
    std::swap(cur_, next_);
    layer = nextLayer;
  }
  a_.layers.finish();
  // The attractor is within minus what stayed open; the scratch goes first.
  cand_ = {};
  slip_ = {};
  a_.cells = CellBits(g_.cellCount());
  auto& out = a_.cells.words();
  tg_.fromTiles(open_.data(), out.data());
  const auto& in = within_.words();
  for (size_t i = 0; i < out.size(); ++i) out[i] = in[i] & ~out[i];
  open_ = {};
  return std::move(a_);
}

}  // namespace

Attractor reachFixpoint(const Game& g, const CellBits& within, const CellBits& target) {
  TiledSearch search(g, within);
  // Layer 0: target ∩ within ∩ free, read a word at a time.
  const auto& tw = target.words();
  const auto& iw = within.words();
  const uint64_t* fw = g.world().freeWords();
  for (size_t i = 0; i < iw.size(); ++i)
    for (uint64_t w = tw[i] & iw[i] & fw[i]; w; w &= w - 1) search.seed(CellIndex(i * 64 + std::countr_zero(w)));
  return search.run();
}

Attractor reachFixpoint(const Game& g, const CellBits& within, const CellSet& target,
                        const SearchControl* control) {
  TiledSearch search(g, within, control);
  for (CellIndex c : target)
    if (within.test(c) && g.isFree(c)) search.seed(c);
  return search.run();
}

Attractor reachFixpointLimited(const Game& g, const CellBits& within, const CellSet& target,
                               const std::vector<ResponseDemand>& demands, const SearchControl* control) {
  CellBits limited(g.cellCount());
  for (const ResponseDemand& d : demands) limited |= d.trigger;
  const world::TileGrid& tg = g.world().tiles();
  Attractor a;
  a.cells = CellBits(g.cellCount());
  a.layers = LayerMap(tg);
  auto join = [&](CellIndex c, uint32_t layer) {
    a.cells.set(c);
    size_t t;
    unsigned b;
    tg.locate(c, t, b);
    a.layers.setTile(t, uint64_t(1) << b, layer);
  };
  std::vector<CellIndex> frontier;
  for (CellIndex c : target)
    if (within.test(c) && g.isFree(c) && !a.cells.test(c)) {
      join(c, 0);
      frontier.push_back(c);
    }
  // A cell may join once some (plain) or every (slippery) successor has;
  // `waiting` counts a slippery cell's successors not yet in.
  std::unordered_map<CellIndex, uint32_t> waiting;
  CellBits queued(g.cellCount());   // in `next` already
  auto count = [&](CellIndex c) {
    uint32_t k = 0;
    g.forEachSuccessor(c, [&](CellIndex) { ++k; });
    return k;
  };
  for (uint32_t layer = 1; !frontier.empty(); ++layer) {
    if (control && (layer & 63) == 0) {
      if (control->cancelled()) {
        a.cancelled = true;
        return a;
      }
      if (control->progress) control->progress(a.cells.count(), within.count());
    }
    std::vector<CellIndex> next;
    for (CellIndex x : frontier)
      g.forEachPredecessor(x, [&](CellIndex c) {
        if (a.cells.test(c) || queued.test(c) || !within.test(c) || !g.isFree(c)) return;
        auto add = [&] {
          queued.set(c);
          next.push_back(c);
        };
        if (!g.isSlippery(c)) {
          // Every set of responses that may be due at c has a move into its
          // answer and the attractor so far (layers below this one).
          bool ok = true;
          if (limited.test(c))
            for (const ResponseDemand& d : demands) {
              if (!ok) break;
              if (!d.trigger.test(c)) continue;
              bool some = false;
              g.forEachSuccessor(c, [&](CellIndex o) { some = some || (a.cells.test(o) && d.answer.test(o)); });
              ok = some;
            }
          if (ok) add();
          return;
        }
        auto it = waiting.try_emplace(c, count(c)).first;
        if (--it->second > 0) return;
        bool ok = true;
        if (limited.test(c))
          for (const ResponseDemand& d : demands)
            if (d.trigger.test(c)) g.forEachSuccessor(c, [&](CellIndex o) { ok = ok && d.answer.test(o); });
        if (ok) add();
      });
    std::sort(next.begin(), next.end());
    for (CellIndex c : next) join(c, layer);
    if (!next.empty()) a.depth = layer;
    frontier = std::move(next);
  }
  a.layers.finish();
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

CellSet legEnds(const Game& g, const Attractor& a, const CellSet& starts, CellBits* visited, bool anyLower) {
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
    else if (anyLower) {
      const uint32_t own = a.layerOf(c);
      g.forEachSuccessor(c, [&](CellIndex n) { if (a.layerOf(n) < own) visit(n); });
    } else visit(g.step(c, strategyMove(g, a, c)));
  }
  if (visited) {
    if (big) *visited |= many;
    else for (CellIndex c : few) visited->set(c);
  }
  return CellSet(std::move(ends));
}

}  // namespace btsynth::interp
