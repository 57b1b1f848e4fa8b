// SPDX-License-Identifier: GPL-3.0-or-later
#include "interpreter/exec/NodeTrace.h"

namespace btsynth::interp {

namespace {

// The `tree` line of `tree`, whose reachable nodes in preorder are `order`.
check::TreeEvent treeLine(const std::string& mission, const bt::Tree& tree, const std::vector<bt::NodeId>& order) {
  std::vector<int64_t> number(tree.size(), -1), parent(order.size(), -1);
  for (size_t i = 0; i < order.size(); ++i) number[order[i]] = int64_t(i);
  for (size_t i = 0; i < order.size(); ++i)
    for (uint32_t k = 0; k < tree.node(order[i]).count; ++k) parent[number[tree.child(order[i], k)]] = int64_t(i);
  check::TreeEvent e{mission, {}};
  for (size_t i = 0; i < order.size(); ++i)
    e.nodes.push_back({int64_t(i), bt::nodeKindName(tree.node(order[i]).kind), tree.label(order[i]), parent[i]});
  return e;
}

}  // namespace

check::TreeEvent NodeTrace::treeEvent(const std::string& mission, const bt::Tree& tree) {
  return treeLine(mission, tree, tree.preorder());
}

check::TreeEvent NodeTrace::begin(const std::string& mission, const bt::Tree& tree) {
  mission_ = mission;
  order_ = tree.preorder();
  last_.assign(order_.size(), bt::NodeState::Idle);
  return treeLine(mission, tree, order_);
}

check::NodesEvent NodeTrace::changes(const bt::Engine& engine) {
  check::NodesEvent e{mission_, {}};
  for (size_t i = 0; i < order_.size(); ++i) {
    const bt::NodeState s = engine.state(order_[i]);
    if (s == last_[i]) continue;
    last_[i] = s;
    e.set.emplace_back(int64_t(i), bt::nodeStateName(s));
  }
  return e;
}

}  // namespace btsynth::interp
