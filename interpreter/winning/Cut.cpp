// SPDX-License-Identifier: GPL-3.0-or-later
#include "interpreter/winning/Cut.h"

#include <algorithm>
#include <cassert>
#include <optional>

namespace btsynth::interp {

CutResult cutOf(const CutRequest& r) {
  const Game& g = *r.game;
  const CellBits& within = *r.within;
  const Attractor& a = *r.attractor;
  const auto& w = g.world();
  CutResult out;
  CellBits seen(g.cellCount());
  std::vector<CellIndex> walled, cut, sliding;
  std::vector<Slide> slides, heldBack;
  // Moves are symmetric, so the regions are components: each start's is
  // searched once, and a start inside an earlier one shares its verdict.
  struct Region {
    std::vector<CellIndex> cells;   // sorted
    bool meets = false;
  };
  std::vector<Region> regions;
  for (CellIndex s : r.from) {
    assert(!a.cells.test(s));
    if (seen.test(s)) {
      for (const Region& reg : regions)
        if (std::binary_search(reg.cells.begin(), reg.cells.end(), s))
          (reg.meets ? sliding : walled).push_back(s);
      continue;
    }
    // The region the robot walks to from s inside `within`, slides ignored.
    Region reg;
    reg.cells = {s};
    std::vector<CellIndex> work{s};
    seen.set(s);
    while (!work.empty()) {
      const CellIndex c = work.back();
      work.pop_back();
      reg.meets = reg.meets || a.layerOf(c) == 0;
      g.forEachSuccessor(c, [&](CellIndex n) {
        if (!within.test(n) || seen.test(n)) return;
        seen.set(n);
        reg.cells.push_back(n);
        work.push_back(n);
      });
    }
    std::sort(reg.cells.begin(), reg.cells.end());
    (reg.meets ? sliding : walled).push_back(s);
    if (reg.meets) {
      // The region reaches the target but s is outside the attractor: the
      // region's cells next to the attractor are ice with a bad outcome (a
      // plain cell with a move into the attractor would be in it).
      for (CellIndex c : reg.cells) {
        if (!a.cells.test(c) && !g.isSlippery(c) && r.demands)
          g.forEachSuccessor(c, [&](CellIndex n) {
            bool held = false;
            for (const ResponseDemand& d : *r.demands) held = held || (d.trigger.test(c) && !d.answer.test(n));
            if (a.cells.test(n) && held) heldBack.push_back({c, n});
          });
        if (a.cells.test(c) || !g.isSlippery(c)) continue;
        bool towards = false;
        std::optional<CellIndex> bad;
        g.forEachSuccessor(c, [&](CellIndex n) {
          if (a.cells.test(n)) towards = true;
          else if (!bad) bad = n;
        });
        if (towards && bad) slides.push_back({c, *bad});
      }
    }
    regions.push_back(std::move(reg));
  }
  // The cut: what borders the walled regions (already searched above).
  for (const Region& reg : regions) {
    if (reg.meets) continue;
    for (CellIndex c : reg.cells) {
      const uint8_t mask = g.moveMask(c);
      for (int d = 0; d < g.directions(); ++d) {
        const auto n = w.neighbour(c, world::Dir(d));
        if (!n) continue;
        if (!(mask & (1u << d)) || !g.isFree(*n)) out.obstacles = true;
        else if (!within.test(*n)) cut.push_back(*n);
      }
    }
  }
  assert(sliding.empty() || !slides.empty() || !heldBack.empty());
  const auto bySlide = [](const Slide& x, const Slide& y) {
    return x.from != y.from ? x.from < y.from : x.to < y.to;
  };
  std::sort(heldBack.begin(), heldBack.end(), bySlide);
  std::sort(slides.begin(), slides.end(), bySlide);
  out.heldBack = std::move(heldBack);
  out.walled = CellSet(std::move(walled));
  out.cut = CellSet(std::move(cut));
  out.sliding = CellSet(std::move(sliding));
  out.slides = std::move(slides);
  return out;
}

}  // namespace btsynth::interp
