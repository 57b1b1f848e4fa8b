// SPDX-License-Identifier: GPL-3.0-or-later
// The paper's Table 2: Scenario 2 (G !RZ1 & G !RZ2 & F image(p1) &
// GF image(p2)) on n×n grids, BT synthesis, Safety (Algorithm 6),
// Reachable (Algorithms 7 and 8), the whole GetWinningRegion (Algorithm 9)
// and execution (Algorithm 10) in simulated ticks per second; then the
// literal Algorithms 6 and 8 (bench/common/Literal.h) on the same sets,
// checked equal to the product's sets and layers, and the ratio measured in
// this run. Variant 0 is the paper's open grid; variant 1 adds 10 % of the
// cells as obstacles and 5 % of the free cells slippery.
//
// Sizes 5, 10, 100, 1000, 4000; 10 000 with BTSYNTH_BENCH_HUGE=1 (and the
// peak-memory probe there). BTSYNTH_BENCH_SMOKE=1: 5 and 10 only.
#include <benchmark/benchmark.h>
#include <malloc.h>

#include <atomic>
#include <cstdio>
#include <memory>
#include <optional>
#include <sstream>

#include "bench/common/Literal.h"
#include "bench/common/Scenario.h"
#include "bench/common/Table.h"
#include "interpreter/exec/Executor.h"
#include "interpreter/session/Allocator.h"
#include "interpreter/trace/TraceWriter.h"
#include "interpreter/winning/Fixpoints.h"

namespace btsynth::bench {
namespace {

using namespace btsynth::interp;

constexpr double kObstacleShare = 0.10;
constexpr double kSlipperyShare = 0.05;
// The literal iteration is quadratic: CPre over the grid once per layer.
constexpr int32_t kLiteralMaxN = 1000;

// One scenario at a time (a 10^4 grid holds 125 MB of abstraction), with
// the product's result kept for the checks.
struct Prepared {
  int32_t n = 0;
  int variant = -1;
  Scenario2 s;
  WinningResult product;
  std::vector<CellBits> goods;    // [[!RZ1]], [[!RZ2]] over the free cells
  CellBits freeBits;
  std::unique_ptr<ByteGame> baselineGame;   // what the baselines read
  // Scenario 2 with two next-step responses over two inputs that may come
  // together (three demands; docs/semantics.md): declared on first use.
  std::optional<Scenario::Mission> responses;
  std::optional<Scenario::Mission> persist;   // ... with two G (q -> G s) (kPersist)
};

constexpr const char* kResponses = " & G (alarm -> X !RZ1) & G (siren -> X !RZ2)";

const Scenario::Mission& responsesMission(Prepared& p) {
  if (!p.responses) {
    p.s.scenario->run("input alarm\ninput siren\n");
    p.responses = p.s.scenario->mission(std::string(kPhi3) + kResponses);
    if (!p.responses->error.empty()) checkFailed("the responses mission: " + p.responses->error);
  }
  return *p.responses;
}

// Scenario 2 with two G (q -> G s): once p2 has been imaged p1 is out of
// bounds (so G s from the start refuses: p1 must be visited first), and
// once p1 has, RZ2 (already out of bounds by G !RZ2: that conjunct only
// adds its phases). Four phases, each a whole solve (docs/semantics.md).
constexpr const char* kPersist = " & G (p2 -> G !p1) & G (p1 -> G !RZ2)";

const Scenario::Mission& persistMission(Prepared& p) {
  if (!p.persist) {
    p.persist = p.s.scenario->mission(std::string(kPhi3) + kPersist);
    if (!p.persist->error.empty()) checkFailed("the G (q -> G s) mission: " + p.persist->error);
  }
  return *p.persist;
}

Prepared& prepared(int32_t n, int variant) {
  static std::unique_ptr<Prepared> p;
  if (p && p->n == n && p->variant == variant) return *p;
  p.reset();
  p = std::make_unique<Prepared>();
  p->n = n;
  p->variant = variant;
  Scenario2Options o;
  o.n = n;
  if (variant == 1) {
    o.obstacleShare = kObstacleShare;
    o.slipperyShare = kSlipperyShare;
  }
  p->s = scenario2(o);
  Scenario& sc = *p->s.scenario;
  p->product = getWinningRegion(sc.request(p->s.mission));
  p->freeBits = freeCells(sc.game());
  p->baselineGame = std::make_unique<ByteGame>(sc.game());
  for (const char* rz : {"RZ1", "RZ2"}) {
    CellBits good = p->freeBits;
    for (CellIndex c : sc.model().regions.at(rz).cells) good.reset(c);
    p->goods.push_back(std::move(good));
  }
  return *p;
}

void setScenarioCounters(benchmark::State& state, const Prepared& p) {
  state.counters["cells"] = double(p.s.scenario->world().cellCount());
  state.counters["blocked"] = double(p.s.blocked);
  state.counters["slippery"] = double(p.s.slippery);
  state.counters["seed"] = double(p.s.seedUsed);
}

// The MoveTo targets of the product's attractors, in its order.
std::vector<CellBits> attractorTargets(const Prepared& p) {
  const Scenario& sc = *p.s.scenario;
  std::vector<CellBits> out(p.product.attractors.size());
  for (const auto& [action, idx] : p.product.attractorOf)
    out[idx] = CellBits::fromCellSet(sc.world().cellCount(), *p.s.mission.synth.plan.actions[action].motionTarget);
  return out;
}

// ---- The product ------------------------------------------------------------------

void BM_Synthesis(benchmark::State& state) {
  Prepared& p = prepared(int32_t(state.range(0)), int(state.range(1)));
  Scenario& sc = *p.s.scenario;
  for (auto _ : state) {
    auto m = sc.synthesize(p.s.mission.spec);
    benchmark::DoNotOptimize(m.tree.size());
  }
  state.counters["bt_nodes"] = double(p.s.mission.synth.tree.size());
}

void BM_GetWinningRegion(benchmark::State& state) {
  Prepared& p = prepared(int32_t(state.range(0)), int(state.range(1)));
  Scenario& sc = *p.s.scenario;
  const WinningRequest req = sc.request(p.s.mission);
  double safety = 0, reach = 0;
  for (auto _ : state) {
    WinningResult r = getWinningRegion(req);
    safety += r.safetyMs;
    reach += r.reachMs;
    benchmark::DoNotOptimize(r.realizable);
  }
  setScenarioCounters(state, p);
  state.counters["safety_ms"] = safety / double(state.iterations());
  state.counters["reach_ms"] = reach / double(state.iterations());
  state.counters["winning"] = double(p.product.winning.count());
  size_t layerBytes = 0, escapes = 0;
  for (const auto& a : p.product.attractors) {
    layerBytes += a.layers.bytes();
    escapes += a.layers.escapes();
  }
  state.counters["layer_bytes_per_cell"] = double(layerBytes) / double(sc.world().cellCount());
  state.counters["escapes"] = double(escapes);
}

// The paper's legs in order only (WinningRequest::exact = false): the
// baseline of the exact game's cost (docs/semantics.md, "Exact legs").
void BM_GetWinningRegionLegs(benchmark::State& state) {
  Prepared& p = prepared(int32_t(state.range(0)), int(state.range(1)));
  WinningRequest req = p.s.scenario->request(p.s.mission);
  req.exact = false;
  for (auto _ : state) {
    WinningResult r = getWinningRegion(req);
    benchmark::DoNotOptimize(r.realizable);
  }
  setScenarioCounters(state, p);
}

// With two next-step responses (kResponses): the responses' fixpoint over
// its demands and the attractors limited per demand, a cell at a time;
// GetWinningRegion of the plain mission, in the same run, is the baseline.
void BM_GetWinningRegionResponses(benchmark::State& state) {
  Prepared& p = prepared(int32_t(state.range(0)), int(state.range(1)));
  const Scenario::Mission& m = responsesMission(p);
  const WinningRequest req = p.s.scenario->request(m);
  bool realizable = false;
  for (auto _ : state) {
    WinningResult r = getWinningRegion(req);
    realizable = r.realizable;
    benchmark::DoNotOptimize(r.realizable);
  }
  if (!realizable) checkFailed("the responses mission is not realizable");
  setScenarioCounters(state, p);
}

// With two G (q -> G s) (kPersist), solved in four phases; GetWinningRegion
// of the plain mission, in the same run, is the baseline.
void BM_GetWinningRegionPersist(benchmark::State& state) {
  Prepared& p = prepared(int32_t(state.range(0)), int(state.range(1)));
  const Scenario::Mission& m = persistMission(p);
  const WinningRequest req = p.s.scenario->request(m);
  bool realizable = false, phased = false;
  for (auto _ : state) {
    WinningResult r = getWinningRegion(req);
    realizable = r.realizable;
    phased = !r.laterPhases.empty();
    benchmark::DoNotOptimize(r.realizable);
  }
  if (!realizable || !phased) checkFailed("the G (q -> G s) mission is not realizable in phases");
  setScenarioCounters(state, p);
}

// The same, as the first call in a process pays it: every freed page
// goes back to the kernel before each call (malloc_trim), so the call
// faults its memory in afresh (20–25 µs a page on the project's machine).
void BM_GetWinningRegionCold(benchmark::State& state) {
  Prepared& p = prepared(int32_t(state.range(0)), int(state.range(1)));
  const WinningRequest req = p.s.scenario->request(p.s.mission);
  for (auto _ : state) {
    state.PauseTiming();
    malloc_trim(0);
    state.ResumeTiming();
    WinningResult r = getWinningRegion(req);
    benchmark::DoNotOptimize(r.realizable);
  }
}

// Algorithm 10: the tree ticked every 0.1 s of simulated time until the
// robot has imaged p1 once and p2 once (the first G F cycle).
void BM_Execution(benchmark::State& state) {
  Prepared& p = prepared(int32_t(state.range(0)), int(state.range(1)));
  Scenario& sc = *p.s.scenario;
  uint64_t ticks = 0;
  for (auto _ : state) {
    state.PauseTiming();
    auto record = std::make_unique<MissionRecord>();
    record->name = "phi3";
    record->spec = p.s.mission.spec;
    record->synth = p.s.mission.synth;
    record->winning = p.product;
    TraceWriter trace;
    std::ostringstream out;
    Symbols symbols = sc.symbols();
    auto exec = std::make_unique<Executor>(sc.model(), symbols, trace, out, 1);
    exec->setWorld(&sc.world(), &sc.game());
    exec->placeRobot(sc.model().robot->start);
    exec->enqueue(record.get());
    std::atomic<bool> cancel{false};
    state.ResumeTiming();
    RunOutcome r = exec->run(RunLimit{RunLimit::Kind::UntilDone, 0}, cancel);
    ticks = r.ticks;
    if (r.capped) checkFailed("execution hit the tick cap at n = " + std::to_string(p.n));
  }
  state.counters["sim_s"] = double(ticks) / 10.0;
  state.counters["ticks_per_s"] = benchmark::Counter(double(ticks), benchmark::Counter::kIsIterationInvariantRate);
}

// ---- The baselines, checked against the product ------------------------------------

void BM_Literal(benchmark::State& state) {
  Prepared& p = prepared(int32_t(state.range(0)), int(state.range(1)));
  const ByteGame& g = *p.baselineGame;
  const auto targets = attractorTargets(p);
  double safetyS = 0, reachS = 0;
  uint32_t rounds = 0;
  for (auto _ : state) {
    auto t0 = std::chrono::steady_clock::now();
    CellBits wa = literalSafety(g, p.freeBits, p.goods);
    auto t1 = std::chrono::steady_clock::now();
    std::vector<LiteralReach> reach;
    for (const auto& t : targets) reach.push_back(literalReach(g, wa, t));
    auto t2 = std::chrono::steady_clock::now();
    safetyS += std::chrono::duration<double>(t1 - t0).count();
    reachS += std::chrono::duration<double>(t2 - t1).count();
    state.PauseTiming();
    if (!(wa == p.product.safe)) checkFailed("literal Safety differs from the product at n = " + std::to_string(p.n));
    rounds = 0;
    for (size_t i = 0; i < reach.size(); ++i) {
      std::string d = compareAttractor(p.product.attractors[i], reach[i].cells, reach[i].layer, reach[i].depth);
      if (!d.empty()) checkFailed("literal ReachablePath " + std::to_string(i) + " at n = " + std::to_string(p.n) + ": " + d);
      rounds += reach[i].rounds;
    }
    state.ResumeTiming();
  }
  state.counters["safety_ms"] = safetyS * 1e3 / double(state.iterations());
  state.counters["reach_ms"] = reachS * 1e3 / double(state.iterations());
  state.counters["cpre_rounds"] = double(rounds);
}

void BM_Worklist(benchmark::State& state) {
  Prepared& p = prepared(int32_t(state.range(0)), int(state.range(1)));
  const ByteGame& g = *p.baselineGame;
  const auto targets = attractorTargets(p);
  for (auto _ : state) {
    std::vector<WorklistReach> reach;
    for (const auto& t : targets) reach.push_back(worklistReach(g, p.product.safe, t));
    state.PauseTiming();
    for (size_t i = 0; i < reach.size(); ++i) {
      std::string d = compareAttractor(p.product.attractors[i], reach[i].cells, reach[i].layer, reach[i].depth);
      if (!d.empty()) checkFailed("worklist reach " + std::to_string(i) + " at n = " + std::to_string(p.n) + ": " + d);
    }
    state.ResumeTiming();
  }
}

// The product's attractors alone (what Worklist is compared with).
void BM_Reach(benchmark::State& state) {
  Prepared& p = prepared(int32_t(state.range(0)), int(state.range(1)));
  const Game& g = p.s.scenario->game();
  const auto targets = attractorTargets(p);
  for (auto _ : state)
    for (const auto& t : targets) {
      CellBits target = t;
      target &= p.product.safe;
      Attractor a = reachFixpoint(g, p.product.safe, target);
      benchmark::DoNotOptimize(a.depth);
    }
}

// Peak memory of one GetWinningRegion above what the process held before
// (the abstraction, the scenario): the target is at most 2 bytes a cell.
void BM_Memory(benchmark::State& state) {
  Prepared& p = prepared(int32_t(state.range(0)), int(state.range(1)));
  Scenario& sc = *p.s.scenario;
  const WinningRequest req = sc.request(p.s.mission);
  // Large blocks straight from mmap and back on free, so that resident
  // memory tracks what is live. Process-wide: the probes run last.
  mallopt(M_MMAP_THRESHOLD, 1 << 20);
  double above = 0, held = 0;
  for (auto _ : state) {
    malloc_trim(0);
    const size_t before = residentBytes();
    if (!resetPeakResident()) state.SkipWithError("cannot reset the peak resident size");
    {
      WinningResult r = getWinningRegion(req);
      held = double(residentBytes()) - double(before);
      benchmark::DoNotOptimize(r.realizable);
    }
    above = double(peakResidentBytes()) - double(before);
  }
  const double cells = double(sc.world().cellCount());
  state.counters["peak_bytes_per_cell"] = above / cells;
  state.counters["result_bytes_per_cell"] = held / cells;
  state.counters["abstraction_bytes_per_cell"] = double(sc.world().abstractionBytes()) / cells;
}

// ---- Registration and the table ----------------------------------------------------

std::vector<int32_t> sizes() {
  if (smokeRun()) return {5, 10};
  std::vector<int32_t> s = {5, 10, 100, 1000, 4000};
  if (hugeRun()) s.push_back(10000);
  return s;
}

void registerAll() {
  for (int32_t n : sizes())
    for (int v : {0, 1}) {
      auto reg = [&](const char* name, void (*fn)(benchmark::State&)) {
        return benchmark::RegisterBenchmark(name, fn)->Args({n, v})->Unit(benchmark::kMillisecond)->UseRealTime();
      };
      medianOf5(reg("Synthesis", BM_Synthesis)->Unit(benchmark::kMicrosecond));
      medianOf5(reg("GetWinningRegion", BM_GetWinningRegion));
      medianOf5(reg("GetWinningRegionCold", BM_GetWinningRegionCold));
      medianOf5(reg("GetWinningRegionLegs", BM_GetWinningRegionLegs));
      if (n <= 4000 || hugeRun()) medianOf5(reg("GetWinningRegionResponses", BM_GetWinningRegionResponses));
      if (n <= 4000 || hugeRun()) medianOf5(reg("GetWinningRegionPersist", BM_GetWinningRegionPersist));
      medianOf5(reg("Reach", BM_Reach));
      if (n <= 4000 || hugeRun()) medianOf5(reg("Worklist", BM_Worklist));
      if (n <= kLiteralMaxN) {
        auto* b = reg("Literal", BM_Literal);
        // Seconds a run at 1000×1000: three repetitions, one iteration each.
        if (n >= 1000 && !smokeRun()) b->Repetitions(3)->Iterations(1)->ReportAggregatesOnly(true);
        else medianOf5(b);
      }
      if (n <= 4000 || hugeRun()) medianOf5(reg("Execution", BM_Execution));
    }
  for (int32_t n : sizes())
    if (n >= 4000 || smokeRun())
      for (int v : {0, 1})
        benchmark::RegisterBenchmark("Memory", BM_Memory)->Args({n, v})->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);
}

// The paper's Table 2 (ms, ms, ms, simulated s).
struct PaperRow { int32_t n; double synth, safety, reach, exec; };
constexpr PaperRow kPaper[] = {{5, 0.73, 0.227, 0.518, 9}, {10, 0.73, 6.86, 16.9, 19},
                               {100, 0.73, 23.7, 55.9, 199}, {1000, 0.73, 2546, 8098, 1999}};

void summary(const Medians& m) {
  auto get = [&](const std::string& name, int32_t n, int v) -> const Median* {
    auto it = m.find(name + "/" + std::to_string(n) + "/" + std::to_string(v));
    return it == m.end() ? nullptr : &it->second;
  };
  auto ms = [](double v) { return timeText(v / 1e3); };
  for (int v : {0, 1}) {
    std::printf("\nTable 2, %s (medians; paper \\| ours; ours as CPU time, wall in brackets;\n"
                "Safety and Reachable are GetWinningRegion's own wall-clock split)\n\n",
                v == 0 ? "open grid as in the paper" : "10 % obstacles, 5 % slippery");
    std::printf("| n×n | BT synthesis | Safety (Alg. 6) | Reachable (Algs. 7, 8) | GetWinningRegion | "
                "first call in a process | Execution (Alg. 10) | literal Algs. 6+8 | ratio |\n");
    std::printf("| --- | --- | --- | --- | --- | --- | --- | --- | --- |\n");
    for (int32_t n : sizes()) {
      const PaperRow* paper = nullptr;
      for (const auto& r : kPaper) if (r.n == n && v == 0) paper = &r;
      const Median* syn = get("Synthesis", n, v);
      const Median* gwr = get("GetWinningRegion", n, v);
      const Median* cold = get("GetWinningRegionCold", n, v);
      const Median* ex = get("Execution", n, v);
      const Median* lit = get("Literal", n, v);
      auto cell = [&](double paperMs, const std::string& ours) {
        return (paper ? ms(paperMs) + " \\| " : std::string()) + ours;
      };
      std::string synT = syn ? cpuWallText(*syn) : "-";
      std::string safT = gwr ? ms(gwr->counters.at("safety_ms")) : "-";
      std::string reaT = gwr ? ms(gwr->counters.at("reach_ms")) : "-";
      std::string gwrT = gwr ? cpuWallText(*gwr) : "-";
      std::string coldT = cold ? cpuWallText(*cold) : "-";
      std::string exT = "-";
      if (ex) {
        char b[96];
        std::snprintf(b, sizeof b, "%.0f s simulated in %s CPU (%.3g ticks/s)", ex->counters.at("sim_s"),
                      timeText(ex->cpuSeconds).c_str(), ex->counters.at("sim_s") * 10 / ex->cpuSeconds);
        exT = (paper ? std::to_string(int(paper->exec)) + " s \\| " : std::string()) + b;
      }
      std::string litT = lit ? cpuWallText(*lit) : "-";
      std::string ratio = "-";
      if (lit && gwr) {
        char b[32];
        std::snprintf(b, sizeof b, "%.0f× (wall %.0f×)", lit->cpuSeconds / gwr->cpuSeconds, lit->seconds / gwr->seconds);
        ratio = b;
      }
      std::printf("| %d×%d | %s | %s | %s | %s | %s | %s | %s | %s |\n", n, n,
                  cell(paper ? paper->synth : 0, synT).c_str(), cell(paper ? paper->safety : 0, safT).c_str(),
                  cell(paper ? paper->reach : 0, reaT).c_str(), gwrT.c_str(), coldT.c_str(), exT.c_str(),
                  litT.c_str(), ratio.c_str());
    }
    // Two benchmarks side by side, `a`'s time over `b`'s.
    auto ratioTable = [&](const char* head, const char* a, const char* b, bool bOverA) {
      std::printf("\n%s\n| --- | --- | --- | --- |\n", head);
      for (int32_t n : sizes()) {
        const Median* x = get(a, n, v);
        const Median* y = get(b, n, v);
        char ratio[32] = "-";
        if (x && y)
          std::snprintf(ratio, sizeof ratio, "%.2f×", bOverA ? y->cpuSeconds / x->cpuSeconds : x->cpuSeconds / y->cpuSeconds);
        std::printf("| %d×%d | %s | %s | %s |\n", n, n, x ? cpuWallText(*x).c_str() : "-",
                    y ? cpuWallText(*y).c_str() : "-", ratio);
      }
    };
    ratioTable("| n×n | GetWinningRegion, exact game | the paper's legs only | exact / legs |", "GetWinningRegion",
               "GetWinningRegionLegs", false);
    ratioTable("| n×n | GetWinningRegion | with two next-step responses | ratio |", "GetWinningRegion",
               "GetWinningRegionResponses", true);
    ratioTable("| n×n | GetWinningRegion | with two G (q -> G s), four phases | ratio |", "GetWinningRegion",
               "GetWinningRegionPersist", true);
    std::printf("\n| n×n | product attractors | previous worklist | ratio | peak above abstraction |\n");
    std::printf("| --- | --- | --- | --- | --- |\n");
    for (int32_t n : sizes()) {
      const Median* r = get("Reach", n, v);
      const Median* w = get("Worklist", n, v);
      const Median* mem = get("Memory", n, v);
      char ratio[32] = "-", peak[64] = "-";
      if (r && w) std::snprintf(ratio, sizeof ratio, "%.1f×", w->cpuSeconds / r->cpuSeconds);
      if (mem) std::snprintf(peak, sizeof peak, "%.2f bytes/cell", mem->counters.at("peak_bytes_per_cell"));
      std::printf("| %d×%d | %s | %s | %s | %s |\n", n, n, r ? cpuWallText(*r).c_str() : "-",
                  w ? cpuWallText(*w).c_str() : "-", ratio, peak);
    }
  }
}

}  // namespace
}  // namespace btsynth::bench

int main(int argc, char** argv) {
  btsynth::interp::configureAllocator();   // as btsynth does
  btsynth::bench::registerAll();
  return btsynth::bench::runWithSummary(argc, argv, btsynth::bench::summary);
}
