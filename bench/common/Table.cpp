// SPDX-License-Identifier: GPL-3.0-or-later
#include "bench/common/Table.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

namespace btsynth::bench {

namespace {

bool envOn(const char* name) {
  const char* v = std::getenv(name);
  return v && *v && std::strcmp(v, "0") != 0;
}

bool failed = false;

class Collector : public benchmark::ConsoleReporter {
 public:
  Medians medians;
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const Run& r : runs) {
      // With one repetition there are no aggregates: the run is the median.
      if (!(r.aggregate_name == "median" || (r.aggregate_name.empty() && r.repetitions <= 1))) continue;
      if (r.error_occurred) continue;
      Median m;
      m.seconds = r.GetAdjustedRealTime() / benchmark::GetTimeUnitMultiplier(r.time_unit);
      m.cpuSeconds = r.GetAdjustedCPUTime() / benchmark::GetTimeUnitMultiplier(r.time_unit);
      for (const auto& [k, c] : r.counters) m.counters[k] = c.value;
      medians[r.run_name.function_name + (r.run_name.args.empty() ? "" : "/" + r.run_name.args)] = m;
    }
  }
};

}  // namespace

bool smokeRun() { return envOn("BTSYNTH_BENCH_SMOKE"); }
bool hugeRun() { return envOn("BTSYNTH_BENCH_HUGE"); }

benchmark::internal::Benchmark* medianOf5(benchmark::internal::Benchmark* b) {
  if (smokeRun()) return b->Iterations(1);
  return b->Repetitions(5)->ReportAggregatesOnly(true);
}

void checkFailed(const std::string& what) {
  std::fprintf(stderr, "CHECK FAILED: %s\n", what.c_str());
  failed = true;
}

std::string timeText(double s) {
  char buf[64];
  auto fmt = [&](double v, const char* unit) {
    int digits = v >= 100 ? 0 : v >= 10 ? 1 : 2;
    std::snprintf(buf, sizeof buf, "%.*f %s", digits, v, unit);
  };
  if (s >= 1) fmt(s, "s");
  else if (s >= 1e-3) fmt(s * 1e3, "ms");
  else if (s >= 1e-6) fmt(s * 1e6, "µs");
  else fmt(s * 1e9, "ns");
  return buf;
}

std::string cpuWallText(const Median& m) {
  return timeText(m.cpuSeconds) + " (wall " + timeText(m.seconds) + ")";
}

int runWithSummary(int argc, char** argv, const std::function<void(const Medians&)>& summary) {
  std::vector<char*> args(argv, argv + argc);
  std::string minTime = "--benchmark_min_time=0.001";
  if (smokeRun()) args.push_back(minTime.data());
  int n = int(args.size());
  benchmark::Initialize(&n, args.data());
  if (benchmark::ReportUnrecognizedArguments(n, args.data())) return 2;
  Collector c;
  benchmark::RunSpecifiedBenchmarks(&c);
  benchmark::Shutdown();
  std::fflush(stdout);
  summary(c.medians);
  std::fflush(stdout);
  if (failed) std::fprintf(stderr, "some checks failed\n");
  return failed ? 1 : 0;
}

}  // namespace btsynth::bench
