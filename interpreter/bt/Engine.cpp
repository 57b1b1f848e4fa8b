// SPDX-License-Identifier: GPL-3.0-or-later
#include "interpreter/bt/Engine.h"

#include <algorithm>

namespace btsynth::interp::bt {

Engine::Engine(const Tree& tree, Host& host, size_t oneTimeFlags, size_t reactions)
    : tree_(tree), host_(host), cursor_(tree.size(), 0), last_tick_(tree.size(), 0),
      running_(tree.size(), 0), status_(tree.size(), Status::Failure), parent_(tree.size()),
      one_time_(oneTimeFlags, 0), pending_(reactions, 0) {
  for (NodeId n = 0; n < tree.size(); ++n) {
    parent_[n] = n;
    for (uint32_t i = 0; i < tree.node(n).count; ++i) parent_[tree.child(n, i)] = n;
  }
}

Status Engine::tick() {
  ++epoch_;
  Status s = tickNode(tree_.root());
  // An action that was running and that this tick did not reach has been
  // pre-empted by a reactive parent: halt it, as BT.CPP's halt() would.
  size_t keep = 0;
  for (NodeId a : running_list_) {
    if (last_tick_[a] == epoch_ && running_[a]) {
      running_list_[keep++] = a;
    } else if (last_tick_[a] != epoch_) {
      running_[a] = 0;
      halting_ = a;
      host_.halt(tree_.node(a).payload);
      halting_.reset();
    }
  }
  running_list_.resize(keep);
  return s;
}

std::optional<NodeId> Engine::decidingBranch(NodeId action) const {
  for (NodeId x = action; parent_[x] != x; x = parent_[x]) {
    const NodeId y = parent_[x];
    if (!reached(y) || reached(x)) continue;
    std::optional<NodeId> c;
    for (uint32_t i = 0; i < tree_.node(y).count && tree_.child(y, i) != x; ++i)
      if (reached(tree_.child(y, i))) c = tree_.child(y, i);
    return c;
  }
  return std::nullopt;
}

NodeId Engine::lastLeaf(NodeId branch) const {
  NodeId leaf = branch;
  for (bool deeper = true; deeper && tree_.node(leaf).count > 0;) {
    deeper = false;
    for (uint32_t i = tree_.node(leaf).count; i-- > 0;)
      if (reached(tree_.child(leaf, i))) {
        leaf = tree_.child(leaf, i);
        deeper = true;
        break;
      }
  }
  return leaf;
}

void Engine::resetCursors() {
  std::fill(cursor_.begin(), cursor_.end(), 0);
}

Status Engine::tickNode(NodeId n) {
  ++visited_;
  // A node the previous tick did not reach starts afresh (its parent moved
  // on, or halted it); memory nodes ignore this on purpose.
  const bool fresh = last_tick_[n] + 1 != epoch_;
  last_tick_[n] = epoch_;
  const Status s = tickKind(n, fresh);
  status_[n] = s;
  return s;
}

NodeState Engine::state(NodeId n) const {
  if (last_tick_[n] != epoch_) return NodeState::Idle;
  switch (status_[n]) {
    case Status::Success: return NodeState::Success;
    case Status::Failure: return NodeState::Failure;
    case Status::Running: return NodeState::Running;
  }
  return NodeState::Idle;
}

Status Engine::tickKind(NodeId n, bool fresh) {
  switch (tree_.node(n).kind) {
    case NodeKind::Sequence: return tickSequence(n, fresh);
    case NodeKind::ReactiveSequence: return tickReactiveSequence(n);
    case NodeKind::SequenceWithMemory: return tickSequenceWithMemory(n);
    case NodeKind::Fallback: return tickFallback(n, fresh);
    case NodeKind::ReactiveFallback: return tickReactiveFallback(n);
    case NodeKind::Condition: return tickCondition(n);
    case NodeKind::Action: {
      const bool wasRunning = running_[n] != 0;
      Status s = tickAction(n, !wasRunning);
      if (s == Status::Running && !wasRunning) {
        running_[n] = 1;
        running_list_.push_back(n);
      } else if (s != Status::Running) {
        running_[n] = 0;   // dropped from running_list_ by the sweep
      }
      return s;
    }
    case NodeKind::OneTime: return tickOneTime(n);
    case NodeKind::DisableOneTime: return tickDisableOneTime(n);
    case NodeKind::NotTriggered: return tickNotTriggered(n);
    case NodeKind::Acknowledge: return tickAcknowledge(n);
  }
  return Status::Failure;
}

}  // namespace btsynth::interp::bt
