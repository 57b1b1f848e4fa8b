// SPDX-License-Identifier: GPL-3.0-or-later
// BT synthesis (Algorithms 2-4): Scenario 1's φ1 and φ2 (target: φ1 in at
// most 20 µs), and how the back-chainer scales with the number of actions a
// goal needs: Chain/N/kind with a goal action `Finish` that needs f1..fN,
//   kind 0: each fi by its own action A_i (independent),
//   kind 1: A_i also undoes f(i-1), so every sibling must move before its
//           left neighbour (the conflict handling, IncreasePriority; up to
//           300, as 1000 takes minutes),
//   kind 2: A_i needs f(i-1) (a precondition chain N deep; the planner's
//           depth limit, BackChainer::kMaxDepth, caps N).
#include <benchmark/benchmark.h>

#include <string>

#include "bench/common/Scenario.h"
#include "bench/common/Table.h"
#include "interpreter/session/Allocator.h"

namespace btsynth::bench {
namespace {

using namespace btsynth::interp;

void BM_Scenario1(benchmark::State& state) {
  auto s = scenario1();
  const char* formula = state.range(0) == 1 ? kPhi1 : kPhi2;
  std::string error;
  MissionSpec spec = s->resolve(formula, error);
  if (!error.empty()) { state.SkipWithError(error.c_str()); return; }
  size_t nodes = 0;
  for (auto _ : state) {
    SynthesizedMission m = s->synthesize(spec);
    if (!m.ok()) { state.SkipWithError(m.error.c_str()); return; }
    nodes = m.tree.size();
  }
  state.counters["bt_nodes"] = double(nodes);
}

// n actions A_i making f_i true, and Finish needing them: kind 0 independent,
// kind 1 each A_i undoing f_{i-1} (conflicts to reorder), kind 2 each A_i
// needing f_{i-1} (a chain).
std::unique_ptr<Scenario> chain(int n, int kind) {
  std::string script = "world 1 by 2\nrobot R at (1,1)\n";
  std::string finishPre;
  for (int i = 1; i <= n; ++i) {
    const std::string f = "f" + std::to_string(i), prev = "f" + std::to_string(i - 1);
    std::string pre = kind == 2 && i > 1 ? prev : "-";
    std::string eff = f + (kind == 1 && i > 1 ? ", !" + prev : "");
    script += "action A" + std::to_string(i) + "() pre " + pre + " eff " + eff + "\n";
    if (kind != 2 || i == n) finishPre += (finishPre.empty() ? "" : ", ") + f;
  }
  script += "action Finish() pre " + finishPre + " eff done\n";
  return std::make_unique<Scenario>(script);
}

void BM_Chain(benchmark::State& state) {
  const int n = int(state.range(0)), kind = int(state.range(1));
  auto s = chain(n, kind);
  std::string error;
  MissionSpec spec = s->resolve("F done", error);
  if (!error.empty()) { state.SkipWithError(error.c_str()); return; }
  size_t nodes = 0, steps = 0;
  for (auto _ : state) {
    SynthesizedMission m = s->synthesize(spec);
    if (!m.ok()) { state.SkipWithError(m.error.c_str()); return; }
    nodes = m.tree.size();
    steps = m.plan.steps.size();
  }
  state.counters["bt_nodes"] = double(nodes);
  state.counters["plan_steps"] = double(steps);
  if (steps != size_t(n) + 1) checkFailed("Chain/" + std::to_string(n) + "/" + std::to_string(kind) +
                                          ": " + std::to_string(steps) + " plan steps");
}

void registerAll() {
  medianOf5(benchmark::RegisterBenchmark("Scenario1", BM_Scenario1)->Arg(1)->Arg(2)->Unit(benchmark::kMicrosecond));
  // Conflicting chains grow faster than n^3 (docs/performance.md): 1000 of
  // them did not finish one synthesis in minutes, so they stop at 300.
  for (int kind : {0, 1})
    for (int n : smokeRun() ? std::vector<int>{10} : kind == 0 ? std::vector<int>{10, 100, 1000}
                                                                : std::vector<int>{10, 30, 100, 300})
      medianOf5(benchmark::RegisterBenchmark("Chain", BM_Chain)->Args({n, kind})->Unit(benchmark::kMillisecond));
  for (int n : smokeRun() ? std::vector<int>{10} : std::vector<int>{10, 32, 60})
    medianOf5(benchmark::RegisterBenchmark("Chain", BM_Chain)->Args({n, 2})->Unit(benchmark::kMillisecond));
}

void summary(const Medians& m) {
  std::printf("\n| synthesis | median | BT nodes |\n| --- | --- | --- |\n");
  for (const auto& [name, v] : m) {
    auto it = v.counters.find("bt_nodes");
    std::printf("| %s | %s | %.0f |\n", name.c_str(), cpuWallText(v).c_str(),
                it == v.counters.end() ? 0.0 : it->second);
  }
}

}  // namespace
}  // namespace btsynth::bench

int main(int argc, char** argv) {
  btsynth::interp::configureAllocator();   // as btsynth does
  btsynth::bench::registerAll();
  return btsynth::bench::runWithSummary(argc, argv, btsynth::bench::summary);
}
