// SPDX-License-Identifier: GPL-3.0-or-later
#include "interpreter/bt/Tree.h"

#include <cassert>

namespace btsynth::interp::bt {

const char* nodeKindName(NodeKind k) {
  switch (k) {
    case NodeKind::Sequence: return "Sequence";
    case NodeKind::ReactiveSequence: return "ReactiveSequence";
    case NodeKind::SequenceWithMemory: return "SequenceWithMemory";
    case NodeKind::Fallback: return "Fallback";
    case NodeKind::ReactiveFallback: return "ReactiveFallback";
    case NodeKind::Condition: return "Condition";
    case NodeKind::Action: return "Action";
    case NodeKind::OneTime: return "OneTime";
    case NodeKind::DisableOneTime: return "DisableOneTime";
    case NodeKind::NotTriggered: return "NotTriggered";
    case NodeKind::Acknowledge: return "Acknowledge";
  }
  return "?";
}

bool isControl(NodeKind k) {
  return k == NodeKind::Sequence || k == NodeKind::ReactiveSequence ||
         k == NodeKind::SequenceWithMemory || k == NodeKind::Fallback ||
         k == NodeKind::ReactiveFallback;
}

NodeId Tree::addLeaf(NodeKind kind, uint32_t payload, std::string label) {
  assert(!isControl(kind));
  nodes_.push_back({kind, 0, 0, payload});
  labels_.push_back(std::move(label));
  return static_cast<NodeId>(nodes_.size() - 1);
}

NodeId Tree::addControl(NodeKind kind, const std::vector<NodeId>& children, std::string label) {
  assert(isControl(kind) && !children.empty());
  Node n{kind, static_cast<uint32_t>(children_.size()), static_cast<uint32_t>(children.size()), 0};
  children_.insert(children_.end(), children.begin(), children.end());
  nodes_.push_back(n);
  labels_.push_back(std::move(label));
  return static_cast<NodeId>(nodes_.size() - 1);
}

size_t Tree::reachableCount() const { return preorder().size(); }

std::vector<NodeId> Tree::preorder() const {
  std::vector<NodeId> order;
  if (nodes_.empty()) return order;
  std::vector<NodeId> work{root_};
  while (!work.empty()) {
    NodeId n = work.back();
    work.pop_back();
    order.push_back(n);
    for (uint32_t i = nodes_[n].count; i-- > 0;) work.push_back(child(n, i));   // first child on top
  }
  return order;
}

}  // namespace btsynth::interp::bt
