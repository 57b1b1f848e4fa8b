// SPDX-License-Identifier: GPL-3.0-or-later
// A behavior tree stored flat: nodes in one array, children as index ranges
// into another, leaves pointing at conditions and actions by number. The
// tick (bt/Engine.h) walks it without allocating; one node kind per file in
// this folder implements its tick rule.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace btsynth::interp::bt {

using NodeId = uint32_t;

enum class NodeKind : uint8_t {
  Sequence,            // BT.CPP Sequence: resumes at the running child
  ReactiveSequence,    // re-ticks every child from the first, every tick
  SequenceWithMemory,  // skips children that already succeeded, even after a halt or a failure
  Fallback,            // BT.CPP Fallback: resumes at the running child
  ReactiveFallback,    // re-ticks every child from the first, every tick
  Condition,           // payload: condition number
  Action,              // payload: action number
  OneTime,             // condition: the OneTime flag `payload` is set (the paper's OneTime_jm)
  DisableOneTime,      // action: sets OneTime flag `payload`, succeeds at once
  NotTriggered,        // condition: reaction `payload` has no pending trigger
  Acknowledge,         // action: clears reaction `payload`'s pending trigger
};

const char* nodeKindName(NodeKind k);   // as BehaviorTree.CPP spells it where it has one
bool isControl(NodeKind k);

struct Node {
  NodeKind kind = NodeKind::Sequence;
  uint32_t first = 0;      // children: childIndex_[first, first + count)
  uint32_t count = 0;
  uint32_t payload = 0;
};

class Tree {
 public:
  // Builds bottom-up: children first, then their parent.
  NodeId addLeaf(NodeKind kind, uint32_t payload, std::string label);
  NodeId addControl(NodeKind kind, const std::vector<NodeId>& children, std::string label = {});
  void setRoot(NodeId r) { root_ = r; }

  NodeId root() const { return root_; }
  size_t size() const { return nodes_.size(); }
  const Node& node(NodeId n) const { return nodes_[n]; }
  NodeId child(NodeId n, uint32_t i) const { return children_[nodes_[n].first + i]; }
  const std::string& label(NodeId n) const { return labels_[n]; }
  // Nodes reachable from the root (a built tree has no orphans, but a
  // rebuilt sub-tree may leave some behind).
  size_t reachableCount() const;
  // The nodes reachable from the root, parents before children, children
  // in order (the trace's `tree` line numbers nodes by this order).
  std::vector<NodeId> preorder() const;

 private:
  std::vector<Node> nodes_;
  std::vector<NodeId> children_;
  std::vector<std::string> labels_;
  NodeId root_ = 0;
};

}  // namespace btsynth::interp::bt
