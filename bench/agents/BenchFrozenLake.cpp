// SPDX-License-Identifier: GPL-3.0-or-later
// FrozenLake+ (issue 12; EffBT's benchmark, ICSE 2025): an N×N lake with
// holes, the robot (EffBT's agent) moving to any of its 8 neighbours or
// staying, a beast that chases it and moves every other step (not on the
// first), and every goal cell to be visited infinitely often. Solved as the
// product game of ProductGame.h (robot cell × beast cell × wait phase,
// word-parallel over the robot's cells): states, the generalized Büchi
// game's time, and whether the robot wins from its start.
//
// Instances: EffBT's 8×8 and 32×32 (frozenlake_8.txt, frozenlake_32.txt,
// copied from ../shared/bench/frozenlake/), and generated ones for any N
// with the same densities (11 % holes, 3.8 % goals; seeded). On 8×8 and a
// generated 12×12 the product's winning set is checked equal to a plain
// per-state solver's (a worklist of states with a counter per
// environment state, as explicit-state GR(1) tools do).
//
// Two rule sets: with footprints (the robot's and the beast's 0.3 m, which
// must not touch during a step: what btsynth's missions solve and run,
// docs/semantics.md) and cells only (EffBT's rules). The per-state check
// covers both (with footprints by plain sweeps of CPre, up to 8×8).
//
// BTSYNTH_BENCH_SMOKE=1: 8×8 and 12×12 only; BTSYNTH_BENCH_HUGE=1 adds
// 128×128.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <algorithm>
#include <deque>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

#include "bench/common/Table.h"
#include "interpreter/winning/ProductGame.h"

namespace btsynth::bench {
namespace {

using interp::ProductGame;
using interp::ProductSet;
using interp::ProductSpec;
using interp::ProductStats;

struct Lake {
  int32_t n = 0;
  uint32_t robot = 0, beast = 0;   // row-major cells
  std::vector<uint8_t> holes;
  std::vector<std::vector<uint8_t>> goals;
};

Lake readLake(const std::string& path) {
  std::ifstream in(path);
  if (!in) checkFailed("cannot read " + path);
  Lake l;
  std::string line;
  std::vector<std::pair<int, int>> goals, holes;
  int ar = 1, ac = 1, br = 1, bc = 1;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream s(line);
    std::string key;
    s >> key;
    int r = 0, c = 0;
    if (key == "size") s >> l.n;
    else if (key == "agent") s >> ar >> ac;
    else if (key == "beast") s >> br >> bc;
    else if (key == "goal" && (s >> r >> c)) goals.push_back({r, c});
    else if (key == "hole" && (s >> r >> c)) holes.push_back({r, c});
  }
  auto cell = [&](int r, int c) { return uint32_t((r - 1) * l.n + (c - 1)); };
  l.robot = cell(ar, ac);
  l.beast = cell(br, bc);
  l.holes.assign(size_t(l.n * l.n), 0);
  for (auto [r, c] : holes) l.holes[cell(r, c)] = 1;
  for (auto [r, c] : goals) {
    std::vector<uint8_t> g(size_t(l.n * l.n), 0);
    g[cell(r, c)] = 1;
    l.goals.push_back(std::move(g));
  }
  return l;
}

// Any N, EffBT's densities: the robot at (1,1), the beast at (N-1, N).
Lake generateLake(int32_t n, uint32_t seed) {
  Lake l;
  l.n = n;
  const size_t cells = size_t(n) * size_t(n);
  l.robot = 0;
  l.beast = uint32_t((n - 2) * n + (n - 1));
  l.holes.assign(cells, 0);
  std::mt19937 rng(seed);
  std::vector<uint32_t> order(cells);
  for (uint32_t c = 0; c < cells; ++c) order[c] = c;
  std::shuffle(order.begin(), order.end(), rng);
  const size_t holes = cells * 113 / 1024, goals = std::max<size_t>(1, cells * 39 / 1024);
  size_t k = 0;
  for (uint32_t c : order) {
    if (c == l.robot || c == l.beast) continue;
    if (k < holes) l.holes[c] = 1;
    else if (k < holes + goals) {
      std::vector<uint8_t> g(cells, 0);
      g[c] = 1;
      l.goals.push_back(std::move(g));
    } else break;
    ++k;
  }
  return l;
}

ProductSpec specOf(const Lake& l, bool footprints) {
  ProductSpec s;
  s.touch = footprints ? 0.6 : 0;   // 0.3 m + 0.3 m in 1 m cells
  s.rows = s.cols = l.n;
  s.robotMoves8 = s.agentMoves8 = true;
  s.robotFree.assign(l.holes.size(), 1);
  for (size_t c = 0; c < l.holes.size(); ++c) s.robotFree[c] = !l.holes[c];
  s.agentFree.assign(l.holes.size(), 1);   // the beast may cross holes
  s.every = 2;
  s.behaviour = ProductSpec::Behaviour::Chase;
  return s;
}

// ---- The per-state baseline ---------------------------------------------------

// States (r, a, φ) where the robot decides, and (r', a, φ) where the beast
// answers; an attractor is a backward worklist with a counter of answers
// per beast state.
struct PerState {
  const ProductGame& g;
  uint32_t n() const { return uint32_t(g.cells()); }
  size_t id(uint32_t r, uint32_t a, uint32_t ph) const { return (size_t(ph) * n() + a) * n() + r; }
  std::vector<uint8_t> attractor(const std::vector<uint8_t>& target, const std::vector<uint8_t>& within) const {
    const ProductSpec& s = g.spec();
    const size_t total = size_t(n()) * n() * s.every;
    std::vector<uint8_t> in(total, 0);
    std::vector<int32_t> left(total, -1);   // beast states: answers not yet in the attractor
    std::deque<size_t> work;
    for (size_t st = 0; st < total; ++st)
      if (target[st] && within[st]) { in[st] = 1; work.push_back(st); }
    auto robotMoves = [&](uint32_t r, auto&& f) {
      const int32_t rr = int32_t(r) / s.cols, rc = int32_t(r) % s.cols;
      for (int dr = -1; dr <= 1; ++dr)
        for (int dc = -1; dc <= 1; ++dc) {
          const int32_t nr = rr + dr, nc = rc + dc;
          if (nr >= 0 && nc >= 0 && nr < s.rows && nc < s.cols) f(uint32_t(nr * s.cols + nc));
        }
    };
    while (!work.empty()) {
      const size_t st = work.front();
      work.pop_front();
      const uint32_t r2 = uint32_t(st % n()), a2 = uint32_t(st / n() % n()), ph2 = uint32_t(st / (size_t(n()) * n()));
      const uint32_t ph = (ph2 + s.every - 1) % s.every;
      // The beast states (r2, a, ph) one of whose answers is a2.
      for (int dr = -1; dr <= 1; ++dr)
        for (int dc = -1; dc <= 1; ++dc) {
          const int32_t ar = int32_t(a2) / s.cols + dr, ac = int32_t(a2) % s.cols + dc;
          if (ar < 0 || ac < 0 || ar >= s.rows || ac >= s.cols) continue;
          const uint32_t a = uint32_t(ar * s.cols + ac);
          if (!s.agentFree[a] || a == r2 || !s.robotFree[r2]) continue;
          uint32_t count = 0;
          bool answers = false, meets = false;
          g.forEachAnswer(a, ph, r2, [&](uint32_t x) {
            ++count;
            answers = answers || x == a2;
            meets = meets || x == r2;
          });
          if (!answers || meets) continue;
          const size_t e = id(r2, a, ph);
          if (left[e] < 0) left[e] = int32_t(count);
          if (--left[e] != 0) continue;
          // Every answer is in: each robot state moving to r2 joins.
          robotMoves(r2, [&](uint32_t r) {
            const size_t p = id(r, a, ph);
            if (!in[p] && within[p]) { in[p] = 1; work.push_back(p); }
          });
        }
    }
    return in;
  }
  std::vector<uint8_t> buchi(const std::vector<std::vector<uint8_t>>& goals) const {
    const ProductSet safe = g.safe();
    const size_t total = size_t(n()) * n() * g.spec().every;
    std::vector<uint8_t> sf(total), z(total);
    for (uint32_t ph = 0; ph < g.spec().every; ++ph)
      for (uint32_t a = 0; a < n(); ++a)
        for (uint32_t r = 0; r < n(); ++r) sf[id(r, a, ph)] = g.test(safe, r, a, ph);
    z = sf;
    for (;;) {
      std::vector<uint8_t> next = z;
      for (const auto& goal : goals) {
        // goal ∩ CPre(z): states of the goal from which some move keeps z.
        std::vector<uint8_t> t(total, 0);
        for (size_t st = 0; st < total; ++st) t[st] = z[st] && goal[st % n()] && cpreOne(z, st);
        const auto y = attractor(t, z);
        for (size_t st = 0; st < total; ++st) next[st] = next[st] && y[st];
      }
      if (next == z) return z;
      z = std::move(next);
    }
  }
  bool cpreOne(const std::vector<uint8_t>& x, size_t st) const {
    const ProductSpec& s = g.spec();
    const uint32_t r = uint32_t(st % n()), a = uint32_t(st / n() % n()), ph = uint32_t(st / (size_t(n()) * n()));
    const int32_t rr = int32_t(r) / s.cols, rc = int32_t(r) % s.cols;
    for (int dr = -1; dr <= 1; ++dr)
      for (int dc = -1; dc <= 1; ++dc) {
        const int32_t nr = rr + dr, nc = rc + dc;
        if (nr < 0 || nc < 0 || nr >= s.rows || nc >= s.cols) continue;
        const uint32_t r2 = uint32_t(nr * s.cols + nc);
        if (!s.robotFree[r2] || r2 == a) continue;
        bool all = true;
        g.forEachAnswer(a, ph, r2, [&](uint32_t a2) {
          all = all && a2 != r2 && x[id(r2, a2, (ph + 1) % s.every)] &&
                (s.touch <= 0 || !interp::touches(r, r2, a, a2, s.cols, s.touch));
        });
        if (all) return true;
      }
    return false;
  }
  // With footprints the answer depends on where the robot came from, which
  // the worklist's beast states do not keep: plain sweeps of CPre instead.
  std::vector<uint8_t> buchiBySweeps(const std::vector<std::vector<uint8_t>>& goals) const {
    const ProductSet safe = g.safe();
    const size_t total = size_t(n()) * n() * g.spec().every;
    std::vector<uint8_t> sf(total), z(total);
    for (size_t st = 0; st < total; ++st)
      sf[st] = g.test(safe, uint32_t(st % n()), uint32_t(st / n() % n()), uint32_t(st / (size_t(n()) * n())));
    z = sf;
    for (;;) {
      std::vector<uint8_t> next = z;
      for (const auto& goal : goals) {
        std::vector<uint8_t> y(total, 0);
        for (bool grew = true; grew;) {
          grew = false;
          std::vector<uint8_t> y2 = y;
          for (size_t st = 0; st < total; ++st)
            if (!y[st] && z[st] && ((goal[st % n()] && cpreOne(z, st)) || cpreOne(y, st))) y2[st] = 1, grew = true;
          y = std::move(y2);
        }
        for (size_t st = 0; st < total; ++st) next[st] = next[st] && y[st];
      }
      if (next == z) return z;
      z = std::move(next);
    }
  }
};

// ---- Benchmarks -------------------------------------------------------------------

std::string lakePath(int32_t n) { return std::string(BTSYNTH_BENCH_AGENTS_DIR) + "/frozenlake_" + std::to_string(n) + ".txt"; }

// range(0): N; range(1): 1 for EffBT's instance, 0 for a generated one;
// range(2): 1 with footprints, 0 cells only.
void BM_FrozenLake(benchmark::State& state) {
  const int32_t n = int32_t(state.range(0));
  const Lake lake = state.range(1) ? readLake(lakePath(n)) : generateLake(n, uint32_t(n) * 7919u);
  const bool footprints = state.range(2) != 0;
  const ProductGame game(specOf(lake, footprints));
  ProductSet win;
  ProductStats stats;
  for (auto _ : state) {
    stats = ProductStats{};
    win = game.buchi(lake.goals, &stats);
    benchmark::DoNotOptimize(win.blocks());
  }
  const bool wins = game.test(win, lake.robot, lake.beast, 0);
  if (n <= (footprints ? 8 : 12)) {
    const PerState plain{game};
    const auto expect = footprints ? plain.buchiBySweeps(lake.goals) : plain.buchi(lake.goals);
    for (uint32_t ph = 0; ph < 2; ++ph)
      for (uint32_t a = 0; a < game.cells(); ++a)
        for (uint32_t r = 0; r < game.cells(); ++r)
          if (bool(expect[plain.id(r, a, ph)]) != game.test(win, r, a, ph))
            checkFailed("FrozenLake " + std::to_string(n) + ": the product and the per-state solver disagree");
  }
  state.counters["states"] = double(game.states());
  state.counters["goals"] = double(lake.goals.size());
  state.counters["winning"] = double(win.count());
  state.counters["start_wins"] = wins;
  state.counters["outer_rounds"] = double(stats.outerRounds);
  state.counters["block_updates"] = double(stats.blockUpdates);
}

// The per-state baseline on the same games, where it is quick enough.
void BM_FrozenLakePerState(benchmark::State& state) {
  const int32_t n = int32_t(state.range(0));
  const Lake lake = state.range(1) ? readLake(lakePath(n)) : generateLake(n, uint32_t(n) * 7919u);
  const ProductGame game(specOf(lake, false));
  const PerState plain{game};
  for (auto _ : state) {
    auto w = plain.buchi(lake.goals);
    benchmark::DoNotOptimize(w.data());
  }
  state.counters["states"] = double(game.states());
}

struct Size { int32_t n; bool effbt; bool footprints; };
std::vector<Size> sizes() {
  if (smokeRun()) return {{8, true, true}, {8, true, false}, {12, false, false}};
  std::vector<Size> s = {{8, true, true},   {8, true, false},   {12, false, true}, {12, false, false},
                         {16, false, true}, {16, false, false}, {32, true, true},  {32, true, false},
                         {32, false, true}, {64, false, true},  {64, false, false}};
  if (hugeRun()) s.push_back({128, false, true});
  return s;
}

void registerAll() {
  for (const Size& s : sizes()) {
    auto* b = benchmark::RegisterBenchmark("FrozenLake", BM_FrozenLake)
                  ->Args({s.n, s.effbt, s.footprints})->Unit(benchmark::kMillisecond)->UseRealTime();
    if (s.n >= 64) b->Iterations(1)->Repetitions(3)->ReportAggregatesOnly(true);
    else medianOf5(b);
    if (s.n <= 16 && !s.footprints)
      medianOf5(benchmark::RegisterBenchmark("FrozenLakePerState", BM_FrozenLakePerState)
                    ->Args({s.n, s.effbt})->Unit(benchmark::kMillisecond)->UseRealTime());
  }
}

// EffBT's published figures (realizability check + BT construction, s).
struct Peer { int32_t n; const char* effbt; };
constexpr Peer kEffBT[] = {{8, "0.05 + 0.01 s"}, {16, "2.04 + 2.78 s"}, {32, "136.5 + 575.9 s (BT: 3 871 nodes)"},
                           {64, "not solved in 2 h / 2 GB"}};

void summary(const Medians& m) {
  std::printf("\nFrozenLake+ (medians; CPU, wall in brackets; EffBT's figures from its paper, another machine)\n\n");
  std::printf("| N×N | instance | rules | product states | goals | btsynth: generalized Büchi game | start wins | per-state baseline | EffBT |\n");
  std::printf("| --- | --- | --- | --- | --- | --- | --- | --- | --- |\n");
  for (const Size& s : sizes()) {
    const std::string key = "/" + std::to_string(s.n) + "/" + std::to_string(int(s.effbt));
    auto it = m.find("FrozenLake" + key + "/" + std::to_string(int(s.footprints)));
    if (it == m.end()) continue;
    auto plain = s.footprints ? m.end() : m.find("FrozenLakePerState" + key);
    const char* peer = "-";
    for (const auto& p : kEffBT)
      if (p.n == s.n && (s.effbt || s.n == 16 || s.n == 64)) peer = p.effbt;
    std::printf("| %d×%d | %s | %s | %.3g | %.0f | %s | %s | %s | %s |\n", s.n, s.n, s.effbt ? "EffBT's" : "generated",
                s.footprints ? "footprints" : "cells", it->second.counters.at("states"), it->second.counters.at("goals"), cpuWallText(it->second).c_str(),
                it->second.counters.at("start_wins") ? "yes" : "no",
                plain != m.end() ? cpuWallText(plain->second).c_str() : "-", peer);
  }
}

}  // namespace
}  // namespace btsynth::bench

int main(int argc, char** argv) {
  btsynth::bench::registerAll();
  return btsynth::bench::runWithSummary(argc, argv, btsynth::bench::summary);
}
