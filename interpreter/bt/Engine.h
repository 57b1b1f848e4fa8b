// SPDX-License-Identifier: GPL-3.0-or-later
// Ticks a Tree. Leaves call out to a Host (the executor) for conditions and
// actions; the engine keeps each control node's running child and halts
// actions that a tick no longer reaches (a reactive parent moved on).
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "interpreter/bt/Status.h"
#include "interpreter/bt/Tree.h"

namespace btsynth::interp::bt {

class Host {
 public:
  virtual ~Host() = default;
  virtual bool condition(uint32_t id) = 0;
  // `fresh`: the action was not running at the end of the previous tick.
  virtual Status action(uint32_t id, bool fresh) = 0;
  virtual void halt(uint32_t id) = 0;
};

class Engine {
 public:
  Engine(const Tree& tree, Host& host, size_t oneTimeFlags, size_t reactions);

  Status tick();
  // Forgets all progress (memory; OneTime flags kept). The executor never
  // needs it (a mission's cycle restarts through SequenceWithMemory's own
  // rewind); bench_tick uses it to tick a tree pass after pass.
  void resetCursors();

  bool oneTime(uint32_t i) const { return one_time_[i]; }
  bool pending(uint32_t i) const { return pending_[i]; }
  void trigger(uint32_t i) { pending_[i] = 1; }
  uint64_t visited() const { return visited_; }   // nodes ticked so far, for benchmarks
  // What node `n` returned at the last tick, or Idle if that tick did not
  // reach it (the trace's `nodes` lines, --trace-nodes).
  NodeState state(NodeId n) const;
  // While the engine halts an action that the last tick did not reach
  // (halting()), the branch that decided it: walking up from the action,
  // the first ancestor that the tick reached and, of its children before
  // the action's branch, the one ticked last (it failed or ran in a
  // sequence, succeeded or ran in a fallback). None when no such child.
  std::optional<NodeId> decidingBranch(NodeId action) const;
  // Within a branch, the leaf ticked last (whose result became the
  // branch's result at the last tick).
  NodeId lastLeaf(NodeId branch) const;
  bool reached(NodeId n) const { return last_tick_[n] == epoch_; }   // by the last tick
  std::optional<NodeId> halting() const { return halting_; }

  // The per-kind tick rules (one file each in bt/).
  Status tickNode(NodeId n);
  Status tickSequence(NodeId n, bool fresh);
  Status tickReactiveSequence(NodeId n);
  Status tickSequenceWithMemory(NodeId n);
  Status tickFallback(NodeId n, bool fresh);
  Status tickReactiveFallback(NodeId n);
  Status tickCondition(NodeId n);
  Status tickAction(NodeId n, bool fresh);
  Status tickOneTime(NodeId n);
  Status tickDisableOneTime(NodeId n);
  Status tickNotTriggered(NodeId n);
  Status tickAcknowledge(NodeId n);

  const Tree& tree() const { return tree_; }
  Host& host() { return host_; }
  uint32_t& cursor(NodeId n) { return cursor_[n]; }

 private:
  Status tickKind(NodeId n, bool fresh);

  const Tree& tree_;
  Host& host_;
  std::vector<uint32_t> cursor_;       // running / next child of control nodes
  std::vector<uint32_t> last_tick_;    // epoch of the last tick that reached the node
  std::vector<uint8_t> running_;       // action nodes RUNNING at the end of their last tick
  std::vector<NodeId> running_list_;
  std::vector<Status> status_;         // what each node returned when last ticked
  std::vector<NodeId> parent_;         // the root's is itself
  std::optional<NodeId> halting_;
  std::vector<uint8_t> one_time_;
  std::vector<uint8_t> pending_;
  uint32_t epoch_ = 1;
  uint64_t visited_ = 0;
};

}  // namespace btsynth::interp::bt
