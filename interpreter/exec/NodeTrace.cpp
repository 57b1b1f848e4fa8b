// SPDX-License-Identifier: GPL-3.0-or-later
#include "interpreter/exec/NodeTrace.h"

#include <map>

namespace btsynth::interp {

check::TreeEvent NodeTrace::treeEvent(const std::string& mission, const bt::Tree& tree) {
  check::TreeEvent e{mission, {}};
  const std::vector<bt::NodeId> order = tree.preorder();
  std::map<bt::NodeId, int64_t> number;
  for (size_t i = 0; i < order.size(); ++i) number[order[i]] = int64_t(i);
  std::vector<int64_t> parent(order.size(), -1);
  for (size_t i = 0; i < order.size(); ++i)
    for (uint32_t k = 0; k < tree.node(order[i]).count; ++k) parent[number.at(tree.child(order[i], k))] = int64_t(i);
  for (size_t i = 0; i < order.size(); ++i)
    e.nodes.push_back({int64_t(i), bt::nodeKindName(tree.node(order[i]).kind), tree.label(order[i]), parent[i]});
  return e;
}

check::TreeEvent NodeTrace::begin(const std::string& mission, const bt::Tree& tree) {
  mission_ = mission;
  order_ = tree.preorder();
  last_.assign(order_.size(), bt::NodeState::Idle);
  return treeEvent(mission, tree);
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
