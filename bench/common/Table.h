// SPDX-License-Identifier: GPL-3.0-or-later
// A benchmark main that keeps each benchmark's median and hands them to a
// summary printed after the run (the paper's table beside ours, ratios
// measured in the same run). BTSYNTH_BENCH_SMOKE=1 asks for a quick run:
// tiny sizes, short minimum time, one repetition; the checks stay on.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <string>

#include <benchmark/benchmark.h>

namespace btsynth::bench {

struct Median {
  double seconds = 0;                        // real (wall) time per iteration
  double cpuSeconds = 0;                     // CPU time of this thread per iteration
  std::map<std::string, double> counters;
};
using Medians = std::map<std::string, Median>;   // by name and arguments, e.g. "GetWinningRegion/1000/0"

bool smokeRun();                             // BTSYNTH_BENCH_SMOKE=1
bool hugeRun();                              // BTSYNTH_BENCH_HUGE=1
// Repetitions(5) and aggregates only, or one short run when smoking.
benchmark::internal::Benchmark* medianOf5(benchmark::internal::Benchmark* b);

// Runs the registered benchmarks and then `summary` with their medians.
int runWithSummary(int argc, char** argv, const std::function<void(const Medians&)>& summary);

// A failed check: printed, and the process exits 1 after the run.
void checkFailed(const std::string& what);

// "12.3 ms", "4.56 s", "789 µs" with three significant digits.
std::string timeText(double seconds);
// "12.3 ms (wall 45.6 ms)": CPU first, since the shared machine's load
// stretches wall time by a factor that changes from run to run.
std::string cpuWallText(const Median& m);

}  // namespace btsynth::bench
