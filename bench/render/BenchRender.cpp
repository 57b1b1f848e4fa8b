// SPDX-License-Identifier: GPL-3.0-or-later
// An 800x800 snapshot of the paper's Scenario 1 (7x9 grid, winning set of
// "F at(R, T)" as a heatmap, a planned path) on llvmpipe, PNG write included.
// Target: median <= 100 ms per snapshot. Each back end is measured on its own;
// one whose library is missing is reported as skipped.
//
//   bench_render [--keep DIR]   also leaves DIR/scenario1_<backend>.png to look at
#include <benchmark/benchmark.h>

#include <algorithm>
#include <array>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <string>
#include <sys/resource.h>
#include <unistd.h>

#include "render/Painter.h"
#include "render/Png.h"
#include "render/Renderer.h"

namespace {

using namespace btsynth::render;

std::string keepDir;

// Breadth-first distances to `goal` over free cells, 4-connected: the Γ layers
// of a reachability winning set.
std::vector<std::int32_t> layersTo(const Scene& s, Cell goal, const std::vector<bool>& bad) {
  std::vector<std::int32_t> layer(static_cast<std::size_t>(s.rows * s.cols), -1);
  std::deque<Cell> queue{goal};
  layer[s.cellIndex(goal)] = 0;
  while (!queue.empty()) {
    Cell c = queue.front();
    queue.pop_front();
    for (auto [dr, dc] : std::array<std::pair<int, int>, 4>{{{-1, 0}, {1, 0}, {0, -1}, {0, 1}}}) {
      Cell n{c.row + dr, c.col + dc};
      if (n.row < 1 || n.row > s.rows || n.col < 1 || n.col > s.cols) continue;
      std::size_t i = s.cellIndex(n);
      if (bad[i] || layer[i] >= 0) continue;
      layer[i] = layer[s.cellIndex(c)] + 1;
      queue.push_back(n);
    }
  }
  return layer;
}

Scene scenario1() {
  Scene s;
  s.rows = 7;
  s.cols = 9;
  s.cellSize = 1.0;
  s.width = 800;
  s.height = 800;
  s.title = "Scenario 1: phi1 = G !RZ1 & G !RZ2 & F at(O, T)";
  s.blocked.assign(63, false);
  for (Cell c : {Cell{2, 2},
                 {2, 3},
                 {2, 4},
                 {3, 2},
                 {3, 4},
                 {4, 2},
                 {4, 4},
                 {5, 4},
                 {5, 5},
                 {5, 6},
                 {7, 5}}) {
    s.obstacles.push_back(SceneObstacle::atCell(c));
    s.blocked[s.cellIndex(c)] = true;
  }
  s.regions = {{"RZ1", {{5, 2}}, RegionKind::Restricted}, {"RZ2", {{4, 9}}, RegionKind::Restricted},
               {"T", {{6, 9}}, RegionKind::Target},       {"p1", {{4, 3}}, RegionKind::Other},
               {"p2", {{1, 3}}, RegionKind::Other},       {"p3", {{3, 8}}, RegionKind::Other}};
  std::vector<bool> bad = s.blocked;
  bad[s.cellIndex({5, 2})] = bad[s.cellIndex({4, 9})] = true;
  s.winningLayer = layersTo(s, {6, 9}, bad);
  s.winningName = "phi1";
  s.objects = {{"O", false, "", {1, 1}}};
  SceneRobot robot{"R", s.cellCentre({7, 1}), 0.3, {}, {}};
  for (int r = 7; r >= 1; --r) robot.plannedPath.push_back(s.cellCentre({r, 1}));
  s.robots = {robot};
  return s;
}

void snapshot(benchmark::State& state, BackendChoice backend) {
  Scene scene = scenario1();
  std::string path = (keepDir.empty() ? std::string("/tmp") : keepDir) + "/scenario1_" +
                     backendChoiceName(backend) +
                     (keepDir.empty() ? "." + std::to_string(getpid()) : "") + ".png";
  RenderResult first = renderToPng({scene, path, backend});  // opens the context
  if (!first.ok) {
    state.SkipWithError(first.error.c_str());
    return;
  }
  for (auto _ : state) {
    RenderResult r = renderToPng({scene, path, backend});
    if (!r.ok) state.SkipWithError(r.error.c_str());
  }
  state.SetLabel(first.renderer);
  if (keepDir.empty()) std::remove(path.c_str());
}

void BM_Snapshot800_Osmesa(benchmark::State& state) { snapshot(state, BackendChoice::Osmesa); }
void BM_Snapshot800_Egl(benchmark::State& state) { snapshot(state, BackendChoice::Egl); }

// The parts, to see where a snapshot's time goes.
void BM_Paint800(benchmark::State& state) {
  Scene scene = scenario1();
  for (auto _ : state) benchmark::DoNotOptimize(paintScene(scene));
}

void BM_RenderNoPng800_Osmesa(benchmark::State& state) {
  Scene scene = scenario1();
  if (!renderToImage(scene, BackendChoice::Osmesa).status.ok) {
    state.SkipWithError("osmesa unavailable");
    return;
  }
  for (auto _ : state) benchmark::DoNotOptimize(renderToImage(scene, BackendChoice::Osmesa));
}

void BM_PngWrite800(benchmark::State& state) {
  ImageRenderResult r = renderToImage(scenario1());
  if (!r.status.ok) {
    state.SkipWithError(r.status.error.c_str());
    return;
  }
  std::string path = "/tmp/bench_render_png." + std::to_string(getpid()) + ".png";
  for (auto _ : state) benchmark::DoNotOptimize(writePng(path, r.image));
  std::remove(path.c_str());
}

// A big world (issue 14: 10^4 x 10^4 within 2 s and 500 MiB): N x N cells,
// two walls, a zone, a slippery square and a target, the robot with its
// path; drawn by level of detail (no grid lines under a few pixels a cell,
// cells aggregated to pixels). Reported: the snapshot's time (PNG
// included) and the process's peak resident memory after it (the scene's
// per-cell layers included; ru_maxrss).
Scene bigWorld(int n) {
  Scene s;
  s.rows = s.cols = n;
  s.width = 800;
  s.height = 600;
  s.title = "big world";
  const std::size_t cells = std::size_t(n) * std::size_t(n);
  s.blocked.assign(cells, false);
  s.slippery.assign(cells, false);
  for (int r = n / 10; r < n * 8 / 10; ++r)
    for (int c = n / 10; c < n / 10 + std::max(1, n / 100); ++c) s.blocked[s.cellIndex({r, c})] = true;
  for (int c = n / 20; c < n * 9 / 10; ++c)
    for (int r = n * 3 / 10; r < n * 3 / 10 + std::max(1, n / 100); ++r) s.blocked[s.cellIndex({r, c})] = true;
  for (int r = 1; r <= n / 20; ++r)
    for (int c = 1; c <= n / 20; ++c) s.slippery[s.cellIndex({r, c})] = true;
  SceneRegion zone{"Z", {}, RegionKind::Restricted};
  for (int r = n / 2; r < n / 2 + n / 10; ++r)
    for (int c = n / 2; c < n / 2 + n / 8; ++c) zone.cells.push_back({r, c});
  s.regions = {std::move(zone), {"T", {{n - 1, n - 1}}, RegionKind::Target}};
  SceneRobot robot{"R", s.cellCentre({1, 1}), 0.3, {}, {}};
  robot.plannedPath = {s.cellCentre({1, 1}), s.cellCentre({n, 1}), s.cellCentre({n - 1, n - 1})};
  s.robots = {robot};
  return s;
}

void BM_SnapshotBigWorld_Osmesa(benchmark::State& state) {
  const Scene scene = bigWorld(int(state.range(0)));
  const std::string path = "/tmp/bench_render_big." + std::to_string(getpid()) + ".png";
  for (auto _ : state) {
    RenderResult r = renderToPng({scene, path, BackendChoice::Osmesa});
    if (!r.ok) {
      state.SkipWithError(r.error.c_str());
      break;
    }
  }
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  state.counters["peak_rss_MiB"] = double(u.ru_maxrss) / 1024.0;
  state.counters["cells"] = double(scene.rows) * double(scene.cols);
  std::remove(path.c_str());
}

constexpr int kRepetitions = 9;

BENCHMARK(BM_Snapshot800_Osmesa)
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(kRepetitions)
    ->ReportAggregatesOnly(true)
    ->Iterations(5);
BENCHMARK(BM_Snapshot800_Egl)
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(kRepetitions)
    ->ReportAggregatesOnly(true)
    ->Iterations(5);
BENCHMARK(BM_Paint800)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SnapshotBigWorld_Osmesa)->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond)->Iterations(3)
    ->Repetitions(3)->ReportAggregatesOnly(true);
BENCHMARK(BM_RenderNoPng800_Osmesa)->Unit(benchmark::kMillisecond)->Iterations(20);
BENCHMARK(BM_PngWrite800)->Unit(benchmark::kMillisecond)->Iterations(20);

}  // namespace

int main(int argc, char** argv) {
  // Pin llvmpipe as the tests do, whatever the machine has.
  setenv("GALLIUM_DRIVER", "llvmpipe", 1);
  setenv("LIBGL_ALWAYS_SOFTWARE", "1", 1);
  for (int i = 1; i + 1 < argc; ++i) {
    if (std::strcmp(argv[i], "--keep") == 0) {
      keepDir = argv[i + 1];
      for (int j = i; j + 2 <= argc; ++j) argv[j] = argv[j + 2];
      argc -= 2;
      break;
    }
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
