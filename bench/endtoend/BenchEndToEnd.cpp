// SPDX-License-Identifier: GPL-3.0-or-later
// The whole process: `btsynth` on each sample script (samples/*.bts), and
// start-up to the first prompt (target: at most 20 ms), measured twice:
// `btsynth -e quit` from exec to exit, and `btsynth` on a pseudo-terminal
// from fork to the prompt appearing on it. Wall time, as a user sees it,
// and the child's CPU time, which the shared machine's load does not stretch.
#include <benchmark/benchmark.h>
#include <fcntl.h>
#include <poll.h>
#include <pty.h>
#include <signal.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <string>
#include <vector>

#include "bench/common/Table.h"

extern char** environ;

namespace btsynth::bench {
namespace {

const std::string kBinary = BTSYNTH_BINARY;
const std::string kSamples = BTSYNTH_SAMPLES;

double cpuOf(const rusage& ru) {
  return double(ru.ru_utime.tv_sec + ru.ru_stime.tv_sec) + double(ru.ru_utime.tv_usec + ru.ru_stime.tv_usec) / 1e6;
}

// Runs btsynth with `args`, output to /dev/null; its exit status. `cpu`
// gets the child's CPU seconds (user + system).
int runProcess(const std::vector<std::string>& args, double& cpu) {
  std::vector<char*> argv;
  std::string bin = kBinary;
  argv.push_back(bin.data());
  std::vector<std::string> copy = args;
  for (auto& a : copy) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&fa, 2, "/dev/null", O_WRONLY, 0);
  pid_t pid = 0;
  int rc = posix_spawn(&pid, bin.c_str(), &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  if (rc != 0) return -1;
  int status = 0;
  rusage ru{};
  wait4(pid, &status, 0, &ru);
  cpu = cpuOf(ru);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

void BM_Sample(benchmark::State& state, std::string file) {
  // The samples' snapshots and traces go to a scratch folder.
  char dir[] = "/tmp/btsynth-bench-XXXXXX";
  if (!mkdtemp(dir)) { state.SkipWithError("mkdtemp"); return; }
  std::string cwd = std::string(dir);
  char old[4096];
  if (!getcwd(old, sizeof old) || chdir(cwd.c_str()) != 0) { state.SkipWithError("chdir"); return; }
  double cpu = 0, total = 0;
  for (auto _ : state) {
    int rc = runProcess({kSamples + "/" + file}, cpu);
    total += cpu;
    if (rc < 0 || rc > 1) { state.SkipWithError(("btsynth exited " + std::to_string(rc)).c_str()); break; }
  }
  state.counters["child_cpu_s"] = total / double(state.iterations());
  if (chdir(old) != 0) state.SkipWithError("chdir back");
  std::string rm = "rm -rf '" + cwd + "'";
  if (std::system(rm.c_str()) != 0) state.SkipWithError("cleanup");
}

void BM_QuitProcess(benchmark::State& state) {
  double cpu = 0, total = 0;
  for (auto _ : state) {
    if (runProcess({"-e", "quit"}, cpu) != 0) { state.SkipWithError("btsynth -e quit failed"); break; }
    total += cpu;
  }
  state.counters["child_cpu_s"] = total / double(state.iterations());
}

// Fork on a pseudo-terminal, exec btsynth, read until the prompt shows.
void BM_PromptOnPty(benchmark::State& state) {
  double total = 0;
  for (auto _ : state) {
    int master = -1;
    pid_t pid = forkpty(&master, nullptr, nullptr, nullptr);
    if (pid < 0) { state.SkipWithError("forkpty"); return; }
    if (pid == 0) {
      setenv("NO_COLOR", "1", 1);
      setenv("XDG_STATE_HOME", "/tmp", 1);
      execl(kBinary.c_str(), kBinary.c_str(), (char*)nullptr);
      _exit(127);
    }
    std::string seen;
    bool prompted = false;
    auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
    while (!prompted && std::chrono::steady_clock::now() < deadline) {
      pollfd p{master, POLLIN, 0};
      if (poll(&p, 1, 100) <= 0) continue;
      char buf[512];
      ssize_t k = read(master, buf, sizeof buf);
      if (k <= 0) break;
      seen.append(buf, size_t(k));
      prompted = seen.find("btsynth> ") != std::string::npos;
    }
    state.PauseTiming();
    kill(pid, SIGKILL);
    int status = 0;
    rusage ru{};
    wait4(pid, &status, 0, &ru);
    total += cpuOf(ru);
    close(master);
    state.ResumeTiming();
    if (!prompted) { state.SkipWithError("no prompt on the pseudo-terminal"); return; }
  }
  // Up to the kill, just after the prompt showed.
  state.counters["child_cpu_s"] = total / double(state.iterations());
}

void registerAll() {
  for (const char* f : {"paper_scenario1.bts", "paper_scenario2.bts", "unrealizable.bts"})
    medianOf5(benchmark::RegisterBenchmark(f, BM_Sample, std::string(f))->Unit(benchmark::kMillisecond)->UseRealTime());
  medianOf5(benchmark::RegisterBenchmark("quit", BM_QuitProcess)->Unit(benchmark::kMillisecond)->UseRealTime());
  medianOf5(benchmark::RegisterBenchmark("prompt_on_pty", BM_PromptOnPty)->Unit(benchmark::kMillisecond)->UseRealTime());
}

void summary(const Medians& m) {
  std::printf("\n| end to end | btsynth's CPU time (user + system) | wall time |\n| --- | --- | --- |\n");
  for (const auto& [name, v] : m)
    std::printf("| %s | %s | %s |\n", name.c_str(), timeText(v.counters.at("child_cpu_s")).c_str(),
                timeText(v.seconds).c_str());
}

}  // namespace
}  // namespace btsynth::bench

int main(int argc, char** argv) {
  btsynth::bench::registerAll();
  return btsynth::bench::runWithSummary(argc, argv, btsynth::bench::summary);
}
