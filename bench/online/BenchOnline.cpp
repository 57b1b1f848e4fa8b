// SPDX-License-Identifier: GPL-3.0-or-later
// Re-plan and swap of a running mission after an obstacle appears on its
// way (and is removed again), against solving the mission from scratch, on
// an N×N grid (bench/online/README.md). Everything goes through the real
// session: the statements are parsed and applied as the prompt applies them.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <sstream>
#include <string>

#include "interpreter/session/Allocator.h"
#include "interpreter/session/Session.h"
#include "lang/Source.h"

namespace btsynth::interp {
namespace {

bool smoke() { return std::getenv("BTSYNTH_BENCH_SMOKE") != nullptr; }

std::string cellText(int r, int c) { return "(" + std::to_string(r) + "," + std::to_string(c) + ")"; }

// Scenario 2 scaled to n×n: zones and targets at the paper's relative places.
std::string world(int n) {
  auto at = [n](double fr, double fc) {
    return cellText(std::max(1, int(fr * n)), std::max(1, int(fc * n)));
  };
  return "world " + std::to_string(n) + " by " + std::to_string(n) + "\n" + "region RZ1 = " + at(0.4, 0.6) + "\n" +
         "region RZ2 = " + at(0.7, 0.3) + "\n" + "region p1 = " + at(0.2, 0.9) + "\n" + "region p2 = " + at(0.9, 0.2) +
         "\n" + "robot R at (1,1)\n" + "action MoveTo(p) pre - eff at(R, p)\n" +
         "action TakeImage(p) pre at(R, p) emits image(p) takes 1\n";
}

const char* kMission = "G !RZ1 & G !RZ2 & F image(p1) & GF image(p2)";

struct Fixture {
  std::ostringstream out, err;
  Session session{SessionOptions{}, out, err};
  bool run(const std::string& text) {
    out.str("");
    err.str("");
    return session.runSource(lang::SourceBuffer("<bench>", text)) == RunStatus::Ok;
  }
};

// The obstacle lies on the robot's way: it has just left (1,1) along row 1
// or column 1; a wall across the first two cells of the other line forces a
// different way round.
void BM_ReplanAfterObstacle(benchmark::State& state) {
  const int n = smoke() ? 50 : int(state.range(0));
  Fixture f;
  if (!f.run(world(n)) || !f.run(std::string("mission m: ") + kMission) || !f.run("run 1.0 s")) {
    state.SkipWithError(("setup failed: " + f.err.str()).c_str());
    return;
  }
  const std::string add = "obstacle block = (3,3)..(3,5)";
  const std::string remove = "remove obstacle block";
  for (auto _ : state) {
    if (!f.run(add)) state.SkipWithError(("obstacle refused: " + f.err.str()).c_str());
    if (f.out.str().find("re-planned") == std::string::npos) state.SkipWithError("no re-plan");
    state.PauseTiming();
    const bool removed = f.run(remove);
    state.ResumeTiming();
    if (!removed) state.SkipWithError("remove refused");
  }
  state.counters["cells"] = double(n) * n;
}

void BM_RemoveObstacleReplan(benchmark::State& state) {
  const int n = smoke() ? 50 : int(state.range(0));
  Fixture f;
  if (!f.run(world(n)) || !f.run(std::string("mission m: ") + kMission) || !f.run("run 1.0 s")) {
    state.SkipWithError(("setup failed: " + f.err.str()).c_str());
    return;
  }
  for (auto _ : state) {
    state.PauseTiming();
    const bool added = f.run("obstacle block = (3,3)..(3,5)");
    state.ResumeTiming();
    if (!added || !f.run("remove obstacle block")) state.SkipWithError("change refused");
  }
  state.counters["cells"] = double(n) * n;
}

// The baseline: the same mission declared from scratch on the same world.
void BM_SolveFromScratch(benchmark::State& state) {
  const int n = smoke() ? 50 : int(state.range(0));
  Fixture f;
  if (!f.run(world(n))) {
    state.SkipWithError("setup failed");
    return;
  }
  int k = 0;
  for (auto _ : state) {
    if (!f.run("mission m" + std::to_string(++k) + ": " + kMission)) state.SkipWithError("mission refused");
    state.PauseTiming();
    f.run("cancel m" + std::to_string(k));
    state.ResumeTiming();
  }
  state.counters["cells"] = double(n) * n;
}

BENCHMARK(BM_ReplanAfterObstacle)->Arg(1000)->Arg(4000)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_RemoveObstacleReplan)->Arg(1000)->Arg(4000)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_SolveFromScratch)->Arg(1000)->Arg(4000)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace btsynth::interp

int main(int argc, char** argv) {
  btsynth::interp::configureAllocator();   // as btsynth does
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
