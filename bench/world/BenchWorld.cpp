// SPDX-License-Identifier: GPL-3.0-or-later
// The world abstraction's cost: building a large grid over FCL geometry, the
// incremental update for one obstacle, and the per-tick footprint query.
// Obstacles are boxes (any yaw) and cylinders scattered by a fixed seed.
#include <benchmark/benchmark.h>

#include <unistd.h>

#include <cstdio>
#include <random>
#include <vector>

#include "world/GridWorld.h"

namespace btsynth::world {
namespace {

constexpr double kRobotRadius = 0.3;

std::vector<Obstacle> scatter(int32_t rows, int32_t cols, int count, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> x(0, cols), y(0, rows), side(0.5, 3.0), yaw(0, 180), radius(0.25, 1.5);
  std::vector<Obstacle> out;
  for (int i = 0; i < count; ++i) {
    Obstacle o;
    o.x = x(rng);
    o.y = y(rng);
    if (i % 2 == 0) {
      o.kind = Obstacle::Kind::Box;
      o.width = side(rng);
      o.height = side(rng);
      o.yawDeg = yaw(rng);
    } else {
      o.kind = Obstacle::Kind::Cylinder;
      o.radius = radius(rng);
    }
    out.push_back(o);
  }
  return out;
}

// Resident memory now (not the peak, which earlier benchmarks would set).
double residentMB() {
  long pages = 0, resident = 0;
  if (FILE* f = std::fopen("/proc/self/statm", "r")) {
    if (std::fscanf(f, "%ld %ld", &pages, &resident) != 2) resident = 0;
    std::fclose(f);
  }
  return double(resident) * double(sysconf(_SC_PAGESIZE)) / 1e6;
}

void setCounters(benchmark::State& state, const GridWorld& w) {
  state.counters["narrow_phase"] = double(w.narrowPhaseQueries());
  state.counters["bytes_per_cell"] = double(w.abstractionBytes()) / double(w.cellCount());
  state.counters["abstraction_MB"] = double(w.abstractionBytes()) / 1e6;
  state.counters["resident_MB"] = residentMB();
}

// Args: side of the square grid, moves (4 or 8), obstacle count.
void BM_Build(benchmark::State& state) {
  const auto n = int32_t(state.range(0));
  const int moves = int(state.range(1));
  const std::vector<Obstacle> obstacles = scatter(n, n, int(state.range(2)), 42);
  for (auto _ : state) {
    GridWorld w({n, n, 1.0, moves}, kRobotRadius);
    w.addObstacles(obstacles);
    benchmark::DoNotOptimize(w.moveMask(0));
    state.PauseTiming();
    setCounters(state, w);
    state.ResumeTiming();   // the world's destructor is timed too, and is tiny
  }
}
BENCHMARK(BM_Build)
    ->Args({1000, 4, 1000})->Args({1000, 8, 1000})
    ->Iterations(3)->Repetitions(5)->ReportAggregatesOnly(true)->Unit(benchmark::kMillisecond);
// 10^8 cells: the fill of the arrays dominates (0 obstacles shows it alone).
BENCHMARK(BM_Build)
    ->Args({10000, 4, 0})->Args({10000, 4, 1000})->Args({10000, 8, 1000})
    ->Iterations(1)->Repetitions(5)->ReportAggregatesOnly(true)->Unit(benchmark::kMillisecond);
// Dense, last because FCL's many small objects stay in malloc's arena after:
// a tenth of the cells lie under some obstacle.
BENCHMARK(BM_Build)
    ->Args({1000, 8, 100000})
    ->Iterations(1)->Repetitions(5)->ReportAggregatesOnly(true)->Unit(benchmark::kMillisecond);

// One obstacle added to (timed) and removed from (untimed) a 1000x1000 world
// of 1000 obstacles, or the other way round.
void BM_Incremental(benchmark::State& state) {
  const bool timeAdd = state.range(0) == 0;
  GridWorld w({1000, 1000, 1.0, 8}, kRobotRadius);
  w.addObstacles(scatter(1000, 1000, 1000, 42));
  const std::vector<Obstacle> extra = scatter(1000, 1000, 256, 7);
  const uint64_t before = w.narrowPhaseQueries();
  size_t i = 0;
  for (auto _ : state) {
    const Obstacle& o = extra[i++ % extra.size()];
    if (timeAdd) {
      const ObstacleId id = w.addObstacle(o);
      state.PauseTiming();
      w.removeObstacle(id);
      state.ResumeTiming();
    } else {
      state.PauseTiming();
      const ObstacleId id = w.addObstacle(o);
      state.ResumeTiming();
      w.removeObstacle(id);
    }
  }
  state.counters["narrow_phase_per_pair"] = double(w.narrowPhaseQueries() - before) / double(state.iterations());
}
BENCHMARK(BM_Incremental)->Arg(0)->Name("BM_AddOneObstacle")
    ->Iterations(2000)->Repetitions(5)->ReportAggregatesOnly(true)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Incremental)->Arg(1)->Name("BM_RemoveOneObstacle")
    ->Iterations(2000)->Repetitions(5)->ReportAggregatesOnly(true)->Unit(benchmark::kMicrosecond);

// The per-tick query: the lowest-id obstacle under the footprint at a point.
void BM_FootprintCollision(benchmark::State& state) {
  GridWorld w({1000, 1000, 1.0, 8}, kRobotRadius);
  w.addObstacles(scatter(1000, 1000, 1000, 42));
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> coord(0, 1000);
  std::vector<Eigen::Vector2d> points(4096);
  for (auto& p : points) p = {coord(rng), coord(rng)};
  size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(w.footprintCollision(points[i++ % points.size()]));
}
BENCHMARK(BM_FootprintCollision)
    ->Iterations(100000)->Repetitions(5)->ReportAggregatesOnly(true)->Unit(benchmark::kNanosecond);

}  // namespace
}  // namespace btsynth::world

BENCHMARK_MAIN();
