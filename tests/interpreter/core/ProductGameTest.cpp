// SPDX-License-Identifier: GPL-3.0-or-later
// The product game of the robot and an environment agent (issue 12):
// unit cases of its CPre, and its fixpoints against a plain explicit-state
// solver written from the rules in ProductGame.h (states (r, a, φ), the
// robot first, the agent's answers by its behaviour) on random small games:
// 4 and 8 moves for either, waits, chase and free, holes, a region.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <cstdlib>
#include <random>

#include "CoreTestUtil.h"
#include "interpreter/winning/ProductGame.h"

namespace btsynth::interp::test {
namespace {

// ---- A plain explicit-state solver --------------------------------------------

struct Brute {
  ProductSpec s;
  uint32_t n() const { return uint32_t(s.rows * s.cols); }
  uint32_t states() const { return n() * n() * s.every; }
  uint32_t id(uint32_t r, uint32_t a, uint32_t ph) const { return (ph * n() + a) * n() + r; }
  std::vector<std::pair<int, int>> moves(bool eight) const {
    std::vector<std::pair<int, int>> out;
    for (int dr = -1; dr <= 1; ++dr)
      for (int dc = -1; dc <= 1; ++dc)
        if (eight || dr == 0 || dc == 0) out.push_back({dr, dc});
    return out;
  }
  int32_t rowOf(uint32_t c) const { return int32_t(c) / s.cols; }
  int32_t colOf(uint32_t c) const { return int32_t(c) % s.cols; }
  bool inside(int32_t r, int32_t c) const { return r >= 0 && c >= 0 && r < s.rows && c < s.cols; }
  // The agent's answers from a (phase ph) once the robot is at r.
  std::vector<uint32_t> answers(uint32_t a, uint32_t ph, uint32_t r) const {
    if (ph != 0) return {a};
    std::vector<std::pair<int, int>> valid;
    for (auto [dr, dc] : moves(s.agentMoves8))
      if (inside(rowOf(a) + dr, colOf(a) + dc) && s.agentFree[uint32_t((rowOf(a) + dr) * s.cols + colOf(a) + dc)])
        valid.push_back({dr, dc});
    int fr = 0, fc = 0;
    if (s.behaviour == ProductSpec::Behaviour::Chase) {
      const int dr = rowOf(r) - rowOf(a), dc = colOf(r) - colOf(a);
      fr = dr >= 2 ? 1 : dr <= -2 ? -1 : 0;
      fc = dc >= 2 ? 1 : dc <= -2 ? -1 : 0;
    }
    std::vector<uint32_t> out;
    auto cell = [&](std::pair<int, int> m) { return uint32_t((rowOf(a) + m.first) * s.cols + colOf(a) + m.second); };
    for (auto m : valid)
      if ((!fr || m.first == fr) && (!fc || m.second == fc)) out.push_back(cell(m));
    if (out.empty())
      for (auto m : valid)
        if ((fr && m.first == fr) || (fc && m.second == fc)) out.push_back(cell(m));
    if (out.empty()) out.push_back(a);
    return out;
  }
  // The footprints touch during the step: sampled at 2 001 instants (the
  // threshold s.touch is kept away from every distance a grid step can
  // make, so sampling decides as the exact minimum would).
  // (Sampled once per relative start and motion: the answer depends on no more.)
  bool sweptTouch(uint32_t r, uint32_t r2, uint32_t a, uint32_t a2) const {
    if (s.touch <= 0) return false;
    const std::array<int, 4> key{rowOf(a) - rowOf(r), colOf(a) - colOf(r),
                                 (rowOf(a2) - rowOf(a)) - (rowOf(r2) - rowOf(r)),
                                 (colOf(a2) - colOf(a)) - (colOf(r2) - colOf(r))};
    if (auto it = touchMemo.find(key); it != touchMemo.end()) return it->second;
    bool touched = false;
    for (int k = 0; k <= 2000 && !touched; ++k) {
      const double t = k / 2000.0;
      const double ry = rowOf(r) + t * (rowOf(r2) - rowOf(r)), rx = colOf(r) + t * (colOf(r2) - colOf(r));
      const double ay = rowOf(a) + t * (rowOf(a2) - rowOf(a)), ax = colOf(a) + t * (colOf(a2) - colOf(a));
      touched = std::hypot(ry - ay, rx - ax) <= s.touch;
    }
    touchMemo.emplace(key, touched);
    return touched;
  }
  mutable std::map<std::array<int, 4>, bool> touchMemo;
  bool safe(uint32_t st) const {
    const uint32_t r = st % n(), a = (st / n()) % n();
    return s.agentFree[a] && s.robotFree[r] && r != a;
  }
  std::vector<bool> cpre(const std::vector<bool>& x) const {
    std::vector<bool> out(states(), false);
    for (uint32_t ph = 0; ph < s.every; ++ph)
      for (uint32_t a = 0; a < n(); ++a) {
        if (!s.agentFree[a]) continue;
        for (uint32_t r = 0; r < n(); ++r)
          for (auto [dr, dc] : moves(s.robotMoves8)) {
            if (!s.robotFree[r] || !inside(rowOf(r) + dr, colOf(r) + dc)) continue;
            const uint32_t r2 = uint32_t((rowOf(r) + dr) * s.cols + colOf(r) + dc);
            if (!s.robotFree[r2] || r2 == a) continue;
            if (!s.robotMoves.empty() && r2 != r &&
                std::find(s.robotMoves[r].begin(), s.robotMoves[r].end(), r2) == s.robotMoves[r].end())
              continue;
            bool all = true;
            for (uint32_t a2 : answers(a, ph, r2))
              all = all && a2 != r2 && x[id(r2, a2, (ph + 1) % s.every)] && !sweptTouch(r, r2, a, a2);
            if (all) { out[id(r, a, ph)] = true; break; }
          }
      }
    return out;
  }
  std::vector<bool> attractor(const std::vector<bool>& target, const std::vector<bool>& within) const {
    std::vector<bool> y(states(), false);
    for (;;) {
      const auto c = cpre(y);
      std::vector<bool> next(states());
      for (uint32_t st = 0; st < states(); ++st) next[st] = within[st] && (target[st] || c[st]);
      if (next == y) return y;
      y = std::move(next);
    }
  }
  std::vector<bool> buchi(const std::vector<std::vector<uint8_t>>& goals) const {
    std::vector<bool> sf(states());
    for (uint32_t st = 0; st < states(); ++st) sf[st] = safe(st);
    std::vector<bool> z = sf;
    for (;;) {
      const auto cz = cpre(z);
      std::vector<bool> next(states(), true);
      for (const auto& g : goals) {
        std::vector<bool> t(states());
        for (uint32_t st = 0; st < states(); ++st) t[st] = sf[st] && cz[st] && g[st % n()];
        const auto y = attractor(t, sf);
        for (uint32_t st = 0; st < states(); ++st) next[st] = next[st] && y[st];
      }
      if (next == z) return z;
      z = std::move(next);
    }
  }
};

std::vector<bool> flags(const ProductGame& g, const ProductSet& set) {
  const uint32_t n = uint32_t(g.cells());
  std::vector<bool> out(n * n * g.spec().every);
  for (uint32_t ph = 0; ph < g.spec().every; ++ph)
    for (uint32_t a = 0; a < n; ++a)
      for (uint32_t r = 0; r < n; ++r) out[(ph * n + a) * n + r] = g.test(set, r, a, ph);
  return out;
}

ProductSpec open(int32_t rows, int32_t cols) {
  ProductSpec s;
  s.rows = rows;
  s.cols = cols;
  s.robotFree.assign(size_t(rows * cols), 1);
  s.agentFree.assign(size_t(rows * cols), 1);
  return s;
}

// ---- Unit cases -----------------------------------------------------------------

// Next to a free agent the robot cannot stay put for one step: the agent
// may step onto it. Two cells away it can (the agent closes one).
TEST(ProductGame, AFreeAgentNextToTheRobotCanMeetIt) {
  ProductSpec s = open(1, 5);
  s.robotMoves8 = s.agentMoves8 = false;
  ProductGame g(s);
  ProductSet all = g.safe();
  const ProductSet c = g.cpre(all);
  // Robot at 0, agent at 1: staying meets it if it steps left; moving right meets it where it is.
  EXPECT_FALSE(g.test(c, 0, 1, 0));
  // Robot at 0, agent at 2: stay; the agent reaches 1 at most.
  EXPECT_TRUE(g.test(c, 0, 2, 0));
  // Robot at 2, agent at 4 in a 1×5 corridor: it can stay or step left.
  EXPECT_TRUE(g.test(c, 2, 4, 0));
}

// A waiting agent stays: the robot may pass right next to it.
TEST(ProductGame, AWaitingAgentDoesNotMove) {
  ProductSpec s = open(1, 4);
  s.every = 2;
  ProductGame g(s);
  const ProductSet c = g.cpre(g.safe());
  EXPECT_TRUE(g.test(c, 0, 1, 1));    // phase 1: it waits, the robot stays beside it
  EXPECT_FALSE(g.test(c, 0, 1, 0));   // phase 0: it may step onto the robot
}

// A chasing agent two or more rows away must step towards the robot.
TEST(ProductGame, AChasingAgentStepsTowardsTheRobot) {
  ProductSpec s = open(5, 1);
  s.behaviour = ProductSpec::Behaviour::Chase;
  ProductGame g(s);
  std::vector<uint32_t> seen;
  g.forEachAnswer(4, 0, 0, [&](uint32_t a2) { seen.push_back(a2); });
  EXPECT_EQ(seen, std::vector<uint32_t>{3});
  seen.clear();
  g.forEachAnswer(4, 0, 3, [&](uint32_t a2) { seen.push_back(a2); });   // within 1: free
  EXPECT_EQ(seen.size(), 2u);
}

// An agent confined to the right half of a 4×6 field cannot stop a patrol
// of the left half's two corners; in a 1×5 corridor with goals at both
// ends, a free agent in the middle bars the way: lost everywhere.
TEST(ProductGame, ARegionConfinesTheAgentAndACorridorIsBarred) {
  ProductSpec s = open(4, 6);
  for (int32_t r = 0; r < 4; ++r)
    for (int32_t c = 0; c < 3; ++c) s.agentFree[size_t(r * 6 + c)] = 0;
  ProductGame g(s);
  std::vector<uint8_t> c1(24, 0), c2(24, 0);
  c1[0] = 1;        // (1,1)
  c2[3 * 6] = 1;    // (4,1)
  ProductStats st;
  const ProductSet w = g.buchi({c1, c2}, &st);
  EXPECT_TRUE(g.test(w, 6, 5, 0));     // robot (2,1), agent (1,6)
  EXPECT_TRUE(g.test(w, 2, 3, 0));     // robot (1,3), agent beside it at (1,4): the robot steps left, out of its reach
  EXPECT_FALSE(g.test(w, 3, 3, 0));    // on the agent's cell: unsafe
  EXPECT_GE(st.outerRounds, 1u);
  ProductSpec corridor = open(1, 5);
  ProductGame h(corridor);
  std::vector<uint8_t> left(5, 0), right(5, 0);
  left[0] = 1;
  right[4] = 1;
  EXPECT_EQ(h.buchi({left, right}).count(), 0u);
}

// ---- Against the explicit-state solver ----------------------------------------------

// Moves the world forbids (a diagonal cutting a corner): each free
// neighbour of each cell kept unless one draw in `oneIn` drops it.
void forbidSomeMoves(ProductSpec& s, std::mt19937& rng, uint32_t oneIn) {
  const size_t n = size_t(s.rows * s.cols);
  s.robotMoves.assign(n, {});
  for (uint32_t c = 0; c < n; ++c)
    for (int dr = -1; dr <= 1; ++dr)
      for (int dc = -1; dc <= 1; ++dc) {
        if ((dr == 0 && dc == 0) || (!s.robotMoves8 && dr != 0 && dc != 0)) continue;
        const int32_t nr = int32_t(c) / s.cols + dr, nc = int32_t(c) % s.cols + dc;
        if (nr < 0 || nc < 0 || nr >= s.rows || nc >= s.cols) continue;
        const uint32_t m = uint32_t(nr * s.cols + nc);
        if (s.robotFree[m] && rng() % oneIn != 0) s.robotMoves[c].push_back(m);
      }
}

uint32_t gameCount() { return caseCount("BTSYNTH_PRODUCT_GAMES", 300); }

TEST(ProductGame, MatchesThePlainSolverOnRandomGames) {
  size_t winning = 0, states = 0, chase = 0, waits = 0, shortcuts = 0;
  for (uint32_t seed = 1; seed <= gameCount(); ++seed) {
    std::mt19937 rng(seed);
    // One game in 25 spans two words a block (8×9: 72 cells).
    const bool wide = seed % 25 == 0;
    ProductSpec s = wide ? open(8, 9) : open(int32_t(1 + rng() % 5), int32_t(2 + rng() % 4));
    const size_t n = size_t(s.rows * s.cols);
    s.robotMoves8 = rng() % 2;
    s.agentMoves8 = rng() % 2;
    s.every = 1 + rng() % 3;
    s.behaviour = rng() % 2 ? ProductSpec::Behaviour::Chase : ProductSpec::Behaviour::Free;
    for (size_t c = 0; c < n; ++c) {
      s.robotFree[c] = rng() % 6 != 0;
      s.agentFree[c] = rng() % 8 != 0;
    }
    // Footprints (the robot's radius plus the agent's, in cells) and, in
    // one game in three, moves the world forbids (a diagonal cutting a
    // corner): each free neighbour kept with probability 3/4.
    const double touches[4] = {0, 0.3, 0.5, 0.75};
    s.touch = touches[rng() % 4];
    if (rng() % 3 == 0) forbidSomeMoves(s, rng, 4);
    // Up to five goals: buchi()'s shortcut (an attractor stopped once it
    // holds the target of a goal whose attractor fills z) needs two.
    std::vector<std::vector<uint8_t>> goals(1 + rng() % 5, std::vector<uint8_t>(n, 0));
    for (auto& g : goals) g[rng() % n] = 1;
    SCOPED_TRACE("seed " + std::to_string(seed));
    ProductGame game(s);
    Brute brute{s};
    // CPre of a random set, then the whole game.
    ProductSet x = game.none();
    std::vector<bool> xs(brute.states());
    for (uint32_t ph = 0; ph < s.every; ++ph)
      for (uint32_t a = 0; a < n; ++a)
        for (uint32_t r = 0; r < n; ++r)
          if (rng() % 3) {
            x.block(game.blockOf(a, ph))[r >> 6] |= uint64_t{1} << (r & 63);
            xs[brute.id(r, a, ph)] = true;
          }
    const ProductSet cx = game.cpre(x);
    const auto cxs = brute.cpre(xs);
    ASSERT_EQ(flags(game, cx), cxs);
    // No bit past the grid's end either (a review finding: count and == read them).
    ASSERT_EQ(cx.count(), size_t(std::count(cxs.begin(), cxs.end(), true)));
    {
      // νX. safe ∩ CPre(X).
      std::vector<bool> sx(brute.states());
      for (uint32_t st = 0; st < brute.states(); ++st) sx[st] = brute.safe(st);
      for (;;) {
        const auto c = brute.cpre(sx);
        std::vector<bool> next(brute.states());
        for (uint32_t st = 0; st < brute.states(); ++st) next[st] = sx[st] && c[st];
        if (next == sx) break;
        sx = std::move(next);
      }
      ASSERT_EQ(flags(game, game.safety(game.safe())), sx);
    }
    const auto expect = brute.buchi(goals);
    ProductStats stats;
    ASSERT_EQ(flags(game, game.buchi(goals, &stats)), expect);
    shortcuts += stats.shortcuts;
    ASSERT_EQ(flags(game, game.reach(goals[0])), brute.attractor([&] {
      std::vector<bool> t(brute.states());
      for (uint32_t st = 0; st < brute.states(); ++st) t[st] = brute.safe(st) && goals[0][st % n];
      return t;
    }(), [&] {
      std::vector<bool> sf(brute.states());
      for (uint32_t st = 0; st < brute.states(); ++st) sf[st] = brute.safe(st);
      return sf;
    }()));
    for (bool b : expect) winning += b;
    states += expect.size();
    chase += s.behaviour == ProductSpec::Behaviour::Chase;
    waits += s.every > 1;
  }
  std::printf("product games: %u compared (%zu chase, %zu with waits), %zu of %zu states winning, %zu goals' "
              "attractors cut short\n", gameCount(), chase, waits, winning, states, shortcuts);
  EXPECT_GT(winning, states / 20);
  EXPECT_GT(shortcuts, gameCount() / 10);
  EXPECT_LT(winning, states);
}

// ---- The worklist over word ranges against whole sweeps ----------------------------
//
// The fixpoints recompute a block only in the words near those that changed
// (ProductGame::untilStable). The plain solver above is too slow for blocks
// of many words, so on wider grids the worklist is compared with Kleene
// iteration of the whole-block CPre (itself checked against the plain
// solver above), and each rank with the progress it promises.

ProductSet kleeneAttractor(const ProductGame& game, const ProductSet& target, const ProductSet& within) {
  ProductSet y = game.none();
  for (size_t b = 0; b < y.blocks(); ++b)
    for (size_t i = 0; i < y.wordsPerBlock(); ++i) y.block(b)[i] = target.block(b)[i] & within.block(b)[i];
  for (;;) {
    const ProductSet c = game.cpre(y);
    ProductSet next = y;
    for (size_t b = 0; b < y.blocks(); ++b)
      for (size_t i = 0; i < y.wordsPerBlock(); ++i) next.block(b)[i] |= c.block(b)[i] & within.block(b)[i];
    if (next == y) return y;
    y = std::move(next);
  }
}

ProductSet kleeneSafety(const ProductGame& game, ProductSet x) {
  for (;;) {
    const ProductSet c = game.cpre(x);
    ProductSet next = x;
    for (size_t b = 0; b < x.blocks(); ++b)
      for (size_t i = 0; i < x.wordsPerBlock(); ++i) next.block(b)[i] &= c.block(b)[i];
    if (next == x) return x;
    x = std::move(next);
  }
}

ProductSet kleeneBuchi(const ProductGame& game, const std::vector<std::vector<uint8_t>>& goals) {
  ProductSet z = game.safe();
  for (;;) {
    const ProductSet cz = game.cpre(z);
    ProductSet next = z;
    for (const auto& g : goals) {
      ProductSet t = game.none();
      for (size_t b = 0; b < t.blocks(); ++b)
        for (size_t r = 0; r < game.cells(); ++r)
          if (g[r] && (cz.block(b)[r >> 6] >> (r & 63) & 1) && (z.block(b)[r >> 6] >> (r & 63) & 1))
            t.block(b)[r >> 6] |= uint64_t{1} << (r & 63);
      const ProductSet y = kleeneAttractor(game, t, z);
      for (size_t b = 0; b < z.blocks(); ++b)
        for (size_t i = 0; i < z.wordsPerBlock(); ++i) next.block(b)[i] &= y.block(b)[i];
    }
    if (next == z) return z;
    z = std::move(next);
  }
}

TEST(ProductGame, TheWorklistOverWordRangesMatchesWholeSweeps) {
  size_t games = 0, ranked = 0, widest = 0, shortcuts = 0;
  for (uint32_t seed = 1; seed <= gameCount() / 20 + 3; ++seed) {
    std::mt19937 rng(seed * 7717u);
    // Blocks of 6 to 24 words: long rows (the pull-back crosses a word per
    // row, and more with cols > 64) and short ones (many rows a word).
    const int32_t cols = seed % 3 == 0 ? int32_t(65 + rng() % 80) : seed % 3 == 1 ? int32_t(3 + rng() % 12) : int32_t(20 + rng() % 45);
    const int32_t rows = std::max<int32_t>(2, int32_t((384 + rng() % 512) / uint32_t(cols)));
    ProductSpec s = open(rows, cols);
    const size_t n = size_t(rows * cols);
    s.robotMoves8 = rng() % 2;
    s.agentMoves8 = rng() % 2;
    s.every = 1 + rng() % 2;
    s.behaviour = rng() % 2 ? ProductSpec::Behaviour::Chase : ProductSpec::Behaviour::Free;
    for (size_t c = 0; c < n; ++c) {
      s.robotFree[c] = rng() % 7 != 0;
      s.agentFree[c] = rng() % 9 != 0;
    }
    const double radii[3] = {0, 0.3, 0.6};
    s.touch = radii[rng() % 3];
    if (rng() % 3 == 0) forbidSomeMoves(s, rng, 5);
    std::vector<std::vector<uint8_t>> goals(1 + rng() % 4, std::vector<uint8_t>(n, 0));
    for (auto& g : goals)
      for (int k = 0; k < 3; ++k) g[rng() % n] = 1;
    SCOPED_TRACE("seed " + std::to_string(seed) + ", " + std::to_string(rows) + " by " + std::to_string(cols));
    const ProductGame game(s);
    widest = std::max(widest, (n + 63) / 64);
    const ProductSet safe = game.safe();
    ASSERT_EQ(game.safety(safe), kleeneSafety(game, safe));
    ProductSet target = game.none();
    for (size_t b = 0; b < target.blocks(); ++b)
      for (size_t r = 0; r < n; ++r)
        if (goals[0][r]) target.block(b)[r >> 6] |= uint64_t{1} << (r & 63);
    const ProductSet want = kleeneAttractor(game, target, safe);
    std::vector<uint32_t> rank;
    ASSERT_EQ(game.rankedAttractor(target, safe, rank), want);
    ASSERT_EQ(game.reach(goals[0]), want);
    ProductStats stats;
    ASSERT_EQ(game.buchi(goals, &stats), kleeneBuchi(game, goals));
    shortcuts += stats.shortcuts;
    // Every ranked state has a move whose every answer ranks lower (checked
    // with the public move and answer lists and touches(), not the CPre).
    for (uint32_t ph = 0; ph < s.every; ++ph)
      for (uint32_t a = 0; a < n; ++a)
        for (uint32_t r = 0; r < n; ++r) {
          const uint32_t k = rank[game.blockOf(a, ph) * n + r];
          ASSERT_EQ(k != ProductGame::kNoRank, game.test(want, r, a, ph));
          if (k == 0 || k == ProductGame::kNoRank) continue;
          bool progress = false;
          game.forEachRobotMove(r, [&](uint32_t r2) {
            if (progress || r2 == a) return;
            bool all = true;
            game.forEachAnswer(a, ph, r2, [&](uint32_t a2) {
              const uint32_t k2 = rank[game.blockOf(a2, (ph + 1) % s.every) * n + r2];
              all = all && a2 != r2 && k2 < k && !(s.touch > 0 && touches(r, r2, a, a2, s.cols, s.touch));
            });
            progress = all;
          });
          ASSERT_TRUE(progress) << "state (" << r << ", " << a << ", " << ph << ") of rank " << k;
          ++ranked;
        }
    ++games;
  }
  std::printf("word ranges: %zu games (blocks up to %zu words), %zu ranks checked, %zu goals' attractors cut "
              "short\n", games, widest, ranked, shortcuts);
  EXPECT_GE(widest, 10u);
  EXPECT_GT(shortcuts, 0u);
}

}  // namespace
}  // namespace btsynth::interp::test
