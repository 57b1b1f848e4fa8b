// SPDX-License-Identifier: GPL-3.0-or-later
// The cost of a tick per visited node (target: at most 20 ns), on the trees
// synthesized for Scenario 1's φ1 and φ2 and on a synthetic 300-node tree
// of back-chained sub-trees. The host answers at once: every condition is
// false (each goal still to do) and an action runs for three ticks, then
// succeeds, so the ticks walk the tree the way a mission does; the root
// starts over when it finishes. bt::Engine::visited() counts the nodes.
#include <benchmark/benchmark.h>

#include <vector>

#include "bench/common/Scenario.h"
#include "bench/common/Table.h"
#include "interpreter/bt/Engine.h"
#include "interpreter/session/Allocator.h"

namespace btsynth::bench {
namespace {

using namespace btsynth::interp;

class ScriptedHost final : public bt::Host {
 public:
  explicit ScriptedHost(size_t actions) : runs_(actions, 0) {}
  bool condition(uint32_t) override { return false; }
  bt::Status action(uint32_t id, bool fresh) override {
    if (fresh) runs_[id] = 0;
    return ++runs_[id] > 3 ? bt::Status::Success : bt::Status::Running;
  }
  void halt(uint32_t id) override { runs_[id] = 0; }

 private:
  std::vector<uint32_t> runs_;
};

void tickLoop(benchmark::State& state, const bt::Tree& tree, size_t actions, size_t flags, size_t reactions) {
  ScriptedHost host(actions + 1);
  bt::Engine engine(tree, host, flags, reactions);
  const uint64_t before = engine.visited();
  uint64_t ticks = 0;
  for (auto _ : state) {
    bt::Status s = engine.tick();
    if (s != bt::Status::Running) engine.resetCursors();
    ++ticks;
  }
  const double visited = double(engine.visited() - before);
  state.counters["nodes"] = double(tree.size());
  state.counters["visited_per_tick"] = visited / double(ticks);
  // Seconds per visited node, shown as ns by the summary.
  state.counters["per_node"] = benchmark::Counter(visited, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void BM_Scenario1(benchmark::State& state) {
  auto s = scenario1();
  auto m = s->mission(state.range(0) == 1 ? kPhi1 : kPhi2);
  if (!m.error.empty()) { state.SkipWithError(m.error.c_str()); return; }
  tickLoop(state, m.synth.tree, m.synth.plan.actions.size(), m.synth.oneTimeFlags, m.synth.reactions.size());
}

// A back-chained sub-tree of `depth` levels: ReactiveFallback(goal,
// ReactiveSequence(sub-trees for two preconditions..., action)).
bt::NodeId backChained(bt::Tree& t, int depth, uint32_t& cond, uint32_t& act) {
  bt::NodeId goal = t.addLeaf(bt::NodeKind::Condition, cond++, "goal");
  std::vector<bt::NodeId> seq;
  if (depth > 0) {
    seq.push_back(backChained(t, depth - 1, cond, act));
    seq.push_back(backChained(t, depth - 1, cond, act));
  }
  seq.push_back(t.addLeaf(bt::NodeKind::Action, act++, "act"));
  if (depth == 0) return t.addControl(bt::NodeKind::ReactiveFallback, {goal, seq.back()});
  bt::NodeId rs = t.addControl(bt::NodeKind::ReactiveSequence, seq);
  return t.addControl(bt::NodeKind::ReactiveFallback, {goal, rs});
}

void BM_Synthetic300(benchmark::State& state) {
  // Sub-trees of depth 0, 1 and 2 have 3, 10 and 24 nodes: under a root
  // sequence with memory, 11 + 2 + 5 of them make 1 + 264 + 20 + 15 = 300.
  bt::Tree t;
  uint32_t cond = 0, act = 0;
  std::vector<bt::NodeId> kids;
  for (int i = 0; i < 11; ++i) kids.push_back(backChained(t, 2, cond, act));
  for (int i = 0; i < 2; ++i) kids.push_back(backChained(t, 1, cond, act));
  for (int i = 0; i < 5; ++i) kids.push_back(backChained(t, 0, cond, act));
  t.setRoot(t.addControl(bt::NodeKind::SequenceWithMemory, kids));
  if (t.size() != 300 || t.reachableCount() != 300) {
    state.SkipWithError("the synthetic tree is not 300 nodes");
    return;
  }
  tickLoop(state, t, act, 0, 0);
}

void registerAll() {
  medianOf5(benchmark::RegisterBenchmark("TickScenario1", BM_Scenario1)->Arg(1)->Arg(2));
  medianOf5(benchmark::RegisterBenchmark("TickSynthetic300", BM_Synthetic300));
}

void summary(const Medians& m) {
  // per_node is CPU time (a rate counter); the wall time is shown beside it.
  std::printf("\n| tree | nodes | visited a tick | per tick (wall) | per visited node (CPU) | per visited node (wall) |\n"
              "| --- | --- | --- | --- | --- | --- |\n");
  for (const auto& [name, v] : m)
    std::printf("| %s | %.0f | %.1f | %s | %s | %s |\n", name.c_str(), v.counters.at("nodes"),
                v.counters.at("visited_per_tick"), timeText(v.seconds).c_str(),
                timeText(v.counters.at("per_node")).c_str(),
                timeText(v.seconds / v.counters.at("visited_per_tick")).c_str());
}

}  // namespace
}  // namespace btsynth::bench

int main(int argc, char** argv) {
  btsynth::interp::configureAllocator();   // as btsynth does
  btsynth::bench::registerAll();
  return btsynth::bench::runWithSummary(argc, argv, btsynth::bench::summary);
}
