// SPDX-License-Identifier: GPL-3.0-or-later
// Issue 12: missions in a world with an environment agent against a plain
// explicit-state solver of the product game, on many random small worlds —
// 4 and 8 moves, cell obstacles, a zone, one or two F goals and G F
// cycles; a free or chasing agent with 4 or 8 moves, moving every 1 to 3
// steps, sometimes kept to a box. The plain solver is written from
// docs/semantics.md ("Environment agents"): its own agent rule, its own
// footprint test (sampled, not solved), the robot's moves read off the
// world (BruteForce.h), every fixpoint iterated from its definition. The
// verdict must be equal in every world, and W (the robot's cells that win
// with the agent where it starts) too; every mission called realizable is
// run against an agent that answers to hurt (--slides worst) and a seeded
// one, and the trace checker must pass it (no meeting, no touch, the
// mission kept).
//
// BTSYNTH_AGENT_WORLDS=N runs N worlds (default 300: the suite's short
// mode; docs/semantics.md reports the long runs).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <map>
#include <random>
#include <sstream>

#include "BruteForce.h"
#include "CoreTestUtil.h"
#include "interpreter/session/SessionState.h"

namespace btsynth::interp::test {
namespace {

uint32_t worldCount() { return caseCount("BTSYNTH_AGENT_WORLDS", 300); }

struct Scene {
  int32_t rows = 0, cols = 0;
  std::string script;                       // up to and with the mission
  std::vector<uint32_t> zone;
  bool farFromAgent = false;                // G !near(R, B)
  std::vector<uint32_t> shared;             // G (at(B, K) -> !K): K's cells
  std::vector<std::vector<uint32_t>> reach, recur;   // F goals in written order; G F goals
  uint32_t start = 0, agent = 0;
  bool agentMoves8 = false, chase = false;
  uint32_t every = 1;
  std::vector<uint8_t> box;                 // the agent's region (empty: anywhere)
  double robotRadius = 0.3, agentRadius = 0.3;   // metres, in cells of 1 m
  double touch = 0.6;                       // their sum
};

Scene randomScene(uint32_t seed) {
  std::mt19937 rng(seed);
  for (;;) {
    Scene s;
    s.rows = int32_t(2 + rng() % 4);
    s.cols = int32_t(2 + rng() % 5);
    const uint32_t n = uint32_t(s.rows * s.cols);
    const bool eight = rng() % 2;
    std::vector<uint8_t> blocked(n, 0);
    const unsigned density = rng() % 15;
    for (uint32_t c = 0; c < n; ++c) blocked[c] = rng() % 100 < density;
    auto someCells = [&](unsigned most) {
      std::vector<uint32_t> cells;
      for (unsigned k = 1 + rng() % most; k-- > 0;) cells.push_back(uint32_t(rng() % n));
      std::sort(cells.begin(), cells.end());
      cells.erase(std::unique(cells.begin(), cells.end()), cells.end());
      return cells;
    };
    const unsigned form = rng() % 6;
    std::string mission;
    const bool zone = form == 1 || form == 2 || form == 3 || rng() % 3 == 0;
    if (zone) {
      s.zone = someCells(2);
      mission = "G !Z & ";
    }
    // G conjuncts that read where the agent is.
    if (rng() % 5 == 0) {
      s.farFromAgent = true;
      mission += "G !near(R, B) & ";
    }
    if (rng() % 5 == 0) {
      s.shared = someCells(3);
      mission += "G (at(B, K) -> !K) & ";
    }
    auto goal = [&](std::vector<std::vector<uint32_t>>& into, const std::string& name, const char* op) {
      into.push_back(someCells(2));
      mission += (mission.empty() || mission.ends_with("& ") ? "" : " & ") + std::string(op) + name;
    };
    switch (form) {
      case 0: case 1: goal(s.reach, "T", "F "); break;
      case 2: goal(s.reach, "P", "F "); goal(s.reach, "T", "F "); break;
      case 3: goal(s.recur, "P", "G F "); goal(s.recur, "Q", "G F "); break;
      case 4: goal(s.reach, "T", "F "); goal(s.recur, "P", "G F "); break;
      default: goal(s.recur, "P", "G F "); break;
    }
    // Starts: free, outside the zone and every goal, apart.
    std::vector<uint8_t> taken(n, 0);
    for (uint32_t c : s.zone) taken[c] = 1;
    for (const auto& g : s.reach) for (uint32_t c : g) taken[c] = 1;
    for (const auto& g : s.recur) for (uint32_t c : g) taken[c] = 1;
    std::vector<uint32_t> open, agentOpen;
    for (uint32_t c = 0; c < n; ++c) {
      if (blocked[c]) continue;
      agentOpen.push_back(c);
      if (!taken[c]) open.push_back(c);
    }
    if (open.empty() || agentOpen.size() < 2) continue;
    s.start = open[rng() % open.size()];
    std::erase(agentOpen, s.start);
    s.agent = agentOpen[rng() % agentOpen.size()];
    s.agentMoves8 = rng() % 2;
    s.chase = rng() % 2;
    s.every = 1 + rng() % 3;
    // Footprints: 0.6, 0.75 or 0.9 m together (each away from every
    // distance a step can make, so that sampling decides as exactly).
    s.robotRadius = rng() % 2 ? 0.45 : 0.3;
    s.agentRadius = rng() % 2 ? 0.45 : 0.3;
    s.touch = s.robotRadius + s.agentRadius;
    std::ostringstream t;
    t << "world " << s.rows << " by " << s.cols << (eight ? " moves 8" : "") << "\n";
    std::string obstacles;
    for (uint32_t c = 0; c < n; ++c)
      if (blocked[c]) obstacles += " " + cellText(s.cols, c);
    if (!obstacles.empty()) t << "obstacle" << obstacles << "\n";
    auto region = [&](const std::string& name, const std::vector<uint32_t>& cells) {
      t << "region " << name << " =";
      for (uint32_t c : cells) t << " " << cellText(s.cols, c);
      t << "\n";
    };
    if (zone) region("Z", s.zone);
    if (!s.shared.empty()) region("K", s.shared);
    const char* reachNames[] = {"T", "P"};
    if (s.reach.size() == 2) { region("P", s.reach[0]); region("T", s.reach[1]); }
    else if (s.reach.size() == 1) region(reachNames[0], s.reach[0]);
    if (s.recur.size() == 2) { region("P", s.recur[0]); region("Q", s.recur[1]); }
    else if (s.recur.size() == 1) region("P", s.recur[0]);
    std::string in;
    if (rng() % 4 == 0) {
      // A box of rows and columns around the agent's start.
      const int32_t ar = int32_t(s.agent) / s.cols, ac = int32_t(s.agent) % s.cols;
      const int32_t r0 = std::max(0, ar - int32_t(rng() % 2)), r1 = std::min(s.rows - 1, ar + int32_t(rng() % 2));
      const int32_t c0 = std::max(0, ac - int32_t(rng() % 3)), c1 = std::min(s.cols - 1, ac + int32_t(rng() % 3));
      s.box.assign(n, 0);
      std::vector<uint32_t> cells;
      for (int32_t r = r0; r <= r1; ++r)
        for (int32_t c = c0; c <= c1; ++c) {
          s.box[uint32_t(r * s.cols + c)] = 1;
          cells.push_back(uint32_t(r * s.cols + c));
        }
      region("yard", cells);
      in = " in yard";
    }
    t << "robot R at " << cellText(s.cols, s.start) << " radius " << s.robotRadius << "\n";
    t << "agent B at " << cellText(s.cols, s.agent) << " radius " << s.agentRadius << " moves " << (s.agentMoves8 ? 8 : 4) << " every "
      << s.every << " steps" << in << (s.chase ? " chases R" : "") << "\n";
    t << "action MoveTo(p)  pre -  eff at(R, p)\n";
    t << "mission m: " << mission << "\n";
    s.script = t.str();
    return s;
  }
}

// The product game, explicit: a state is (robot r, agent a, phase φ),
// index (φ·n + a)·n + r.
struct PlainProduct {
  const Scene& s;
  const BruteGame& g;
  uint32_t n;
  Cells robotOk, agentOk;
  mutable std::map<std::array<int, 4>, bool> memo;

  PlainProduct(const Scene& scene, const BruteGame& game) : s(scene), g(game), n(uint32_t(game.size())) {
    robotOk.assign(n, false);
    agentOk.assign(n, false);
    for (uint32_t c = 0; c < n; ++c) {
      robotOk[c] = g.isFree(c) && std::find(s.zone.begin(), s.zone.end(), c) == s.zone.end();
      agentOk[c] = g.isFree(c) && (s.box.empty() || s.box[c]);
    }
  }
  size_t states() const { return size_t(n) * n * s.every; }
  size_t id(uint32_t r, uint32_t a, uint32_t ph) const { return (size_t(ph) * n + a) * n + r; }
  int row(uint32_t c) const { return int(c) / s.cols; }
  int col(uint32_t c) const { return int(c) % s.cols; }

  // docs/semantics.md: in its move phase the agent takes a move of its set
  // (or stays) inside its cells; chasing, it must step towards the robot
  // (after the robot's move) in every coordinate 2 or more away; if no
  // move keeps that, the moves that keep it in one such coordinate, else
  // it stays.
  std::vector<uint32_t> answers(uint32_t a, uint32_t ph, uint32_t r2) const {
    if (ph != 0) return {a};
    struct M { int dr, dc; uint32_t c; };
    std::vector<M> valid;
    for (int dr = -1; dr <= 1; ++dr)
      for (int dc = -1; dc <= 1; ++dc) {
        if (!s.agentMoves8 && dr && dc) continue;
        const int r = row(a) + dr, c = col(a) + dc;
        if (r < 0 || c < 0 || r >= s.rows || c >= s.cols || !agentOk[uint32_t(r * s.cols + c)]) continue;
        valid.push_back({dr, dc, uint32_t(r * s.cols + c)});
      }
    int fr = 0, fc = 0;
    if (s.chase) {
      const int dr = row(r2) - row(a), dc = col(r2) - col(a);
      fr = dr >= 2 ? 1 : dr <= -2 ? -1 : 0;
      fc = dc >= 2 ? 1 : dc <= -2 ? -1 : 0;
    }
    std::vector<uint32_t> out;
    for (const M& m : valid)
      if ((!fr || m.dr == fr) && (!fc || m.dc == fc)) out.push_back(m.c);
    if (out.empty())
      for (const M& m : valid)
        if ((fr && m.dr == fr) || (fc && m.dc == fc)) out.push_back(m.c);
    if (out.empty()) out.push_back(a);
    return out;
  }
  // The footprints come within `touch` during the step, both moving at
  // constant speed from centre to centre: sampled at 2 001 instants.
  bool touches(uint32_t r, uint32_t r2, uint32_t a, uint32_t a2) const {
    const std::array<int, 4> key{row(a) - row(r), col(a) - col(r), (row(a2) - row(a)) - (row(r2) - row(r)),
                                 (col(a2) - col(a)) - (col(r2) - col(r))};
    if (auto it = memo.find(key); it != memo.end()) return it->second;
    bool hit = false;
    for (int k = 0; k <= 2000 && !hit; ++k) {
      const double t = k / 2000.0;
      const double dy = key[0] + t * key[2], dx = key[1] + t * key[3];
      hit = std::hypot(dy, dx) <= s.touch;
    }
    memo.emplace(key, hit);
    return hit;
  }
  bool safe(size_t st) const {
    const uint32_t r = uint32_t(st % n), a = uint32_t((st / n) % n);
    if (!robotOk[r] || !agentOk[a] || r == a) return false;
    if (s.farFromAgent && std::abs(row(r) - row(a)) <= 1 && std::abs(col(r) - col(a)) <= 1) return false;
    auto inK = [&](uint32_t c) { return std::find(s.shared.begin(), s.shared.end(), c) != s.shared.end(); };
    return !(inK(a) && inK(r));
  }
  Cells safeStates() const {
    Cells out(states());
    for (size_t st = 0; st < states(); ++st) out[st] = safe(st);
    return out;
  }
  Cells cpre(const Cells& x) const {
    Cells out(states(), false);
    for (uint32_t ph = 0; ph < s.every; ++ph)
      for (uint32_t a = 0; a < n; ++a)
        for (uint32_t r = 0; r < n; ++r) {
          if (!safe(id(r, a, ph))) continue;
          for (const auto& delta : g.actions(r)) {
            const uint32_t r2 = delta.front();   // no ice: one successor
            if (!robotOk[r2] || r2 == a) continue;
            bool all = true;
            for (uint32_t a2 : answers(a, ph, r2))
              all = all && a2 != r2 && !touches(r, r2, a, a2) && x[id(r2, a2, (ph + 1) % s.every)];
            if (all) {
              out[id(r, a, ph)] = true;
              break;
            }
          }
        }
    return out;
  }
  Cells attractor(const Cells& target, const Cells& within) const {
    Cells y(states(), false);
    for (;;) {
      const Cells c = cpre(y);
      Cells next(states());
      for (size_t st = 0; st < states(); ++st) next[st] = within[st] && (target[st] || c[st]);
      if (next == y) return y;
      y = std::move(next);
    }
  }
  Cells robotIn(const std::vector<uint32_t>& cells) const {
    Cells out(states(), false);
    for (size_t st = 0; st < states(); ++st)
      out[st] = std::find(cells.begin(), cells.end(), uint32_t(st % n)) != cells.end();
    return out;
  }
  // The mission in one order of its F goals: the goals' legs backwards
  // from the G F cycle's region (or the safe states); each leg ends where
  // the rest wins and keeps out of its goal's other cells on the way.
  Cells first(const std::vector<std::vector<uint32_t>>& reach) const {
    const Cells safe = safeStates();
    Cells next = safe;
    if (!s.recur.empty()) {
      std::vector<Cells> goals;
      for (const auto& g : s.recur) goals.push_back(robotIn(g));
      next = generalizedBuchi(safe, goals, [&](const Cells& x) { return cpre(x); }, safe);
    }
    for (size_t k = reach.size(); k-- > 0;) {
      const Cells in = robotIn(reach[k]);
      Cells target(states()), within(states());
      for (size_t st = 0; st < states(); ++st) {
        target[st] = in[st] && next[st];
        within[st] = safe[st] && (!in[st] || next[st]);
      }
      next = attractor(target, within);
    }
    return next;
  }
};

TEST(AgentGame, MissionsMatchThePlainProductGame) {
  size_t realizable = 0, unrealizable = 0, undecided = 0, reordered = 0, compared = 0, chase = 0, boxed = 0, heldCycles = 0,
         readsAgent = 0;
  const uint32_t count = worldCount();
  for (uint32_t seed = 1; seed <= count; ++seed) {
    const Scene s = randomScene(seed);
    SCOPED_TRACE("seed " + std::to_string(seed) + "\n" + s.script);
    std::ostringstream out, err;
    SessionState state{SessionOptions{}, out, err};
    state.runSource(lang::SourceBuffer("t.bts", s.script));
    const MissionRecord* m = state.mission("m");
    ASSERT_NE(m, nullptr) << err.str() << out.str();
    BruteGame g(*state.world());
    PlainProduct p(s, g);
    const size_t startState = p.id(s.start, s.agent, 0);
    // Written order first, then the other (two F goals), as the session tries them.
    std::vector<std::vector<std::vector<uint32_t>>> orders{s.reach};
    if (s.reach.size() == 2) orders.push_back({s.reach[1], s.reach[0]});
    std::optional<size_t> wins;
    Cells firstOrder;
    for (size_t k = 0; k < orders.size() && !wins; ++k) {
      const Cells f = p.first(orders[k]);
      if (k == 0) firstOrder = f;
      if (f[startState]) wins = k;
    }
    chase += s.chase;
    boxed += !s.box.empty();
    readsAgent += s.farFromAgent || !s.shared.empty();
    // A cycle the plan takes as held after the F goals (each G F goal's
    // cells hold the last F goal's) has no move to come back with: UNDECIDED.
    bool held = !s.recur.empty();
    for (uint32_t c : s.reach.empty() ? std::vector<uint32_t>{} : s.reach.back())
      for (const auto& g : s.recur) held = held && std::find(g.begin(), g.end(), c) != g.end();
    held = held && !s.reach.empty();
    if (held && m->winning.undecided) {
      ++heldCycles;
      continue;
    }
    if (!wins) {
      // No order wins: refused, or, with two F goals, UNDECIDED (a goal
      // chosen as the run goes might win; not solved with an agent).
      if (s.reach.size() == 2) {
        ASSERT_TRUE(m->winning.undecided) << out.str();
        ++undecided;
      } else {
        ASSERT_FALSE(m->winning.realizable || m->winning.undecided) << out.str();
        ++unrealizable;
      }
    } else {
      ASSERT_TRUE(m->winning.realizable) << out.str() << err.str();
      ++realizable;
      reordered += *wins > 0;
    }
    if (!wins || *wins == 0) {
      // W: the robot's cells that win with the agent at its start.
      Cells got(p.n, false), want(p.n, false);
      for (uint32_t c = 0; c < p.n; ++c) {
        got[c] = m->winning.winning.size() == p.n && m->winning.winning.test(c);
        want[c] = firstOrder[p.id(c, s.agent, 0)];
      }
      if (!m->winning.undecided) {
        ASSERT_EQ(got, want) << out.str();
        ++compared;
      }
    }
    if (!wins) continue;
    const bool cycles = !s.recur.empty();
    std::string runOut;
    SessionOptions worst;
    worst.worstSlides = true;
    ASSERT_TRUE(runsSatisfy(s.script, worst, runOut, cycles)) << runOut;
    SessionOptions seeded;
    seeded.seed = seed;
    ASSERT_TRUE(runsSatisfy(s.script, seeded, runOut, cycles)) << runOut;
  }
  EXPECT_GE(realizable, count / 10);
  EXPECT_GE(unrealizable, count / 10);
  EXPECT_GE(compared, count / 2);
  std::printf("agent game: %u worlds (%zu chasing, %zu kept to a box, %zu with G conjuncts that read the agent): %zu realizable (%zu in the other order), "
              "%zu unrealizable, %zu undecided, %zu undecided for a cycle the plan takes as held; W compared in %zu\n",
              count, chase, boxed, readsAgent, realizable, reordered, unrealizable, undecided, heldCycles, compared);
}

}  // namespace
}  // namespace btsynth::interp::test
