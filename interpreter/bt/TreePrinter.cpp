// SPDX-License-Identifier: GPL-3.0-or-later
#include "interpreter/bt/TreePrinter.h"

#include <vector>

namespace btsynth::interp::bt {

namespace {

std::string nodeText(const Tree& t, NodeId n) {
  const Node& node = t.node(n);
  switch (node.kind) {
    case NodeKind::Condition: return "Condition " + t.label(n);
    case NodeKind::Action: return "Action " + t.label(n);
    case NodeKind::OneTime: return "OneTime " + t.label(n);
    case NodeKind::DisableOneTime: return "Action " + t.label(n);
    case NodeKind::NotTriggered: return "Condition " + t.label(n);
    case NodeKind::Acknowledge: return "Action " + t.label(n);
    default: return nodeKindName(node.kind);
  }
}

// Iterative so that a deep tree cannot overflow the stack.
void print(const Tree& t, std::string& out) {
  struct Item { NodeId n; std::string prefix; bool last; bool root; };
  std::vector<Item> work{{t.root(), "", true, true}};
  while (!work.empty()) {
    Item it = std::move(work.back());
    work.pop_back();
    if (it.root) out += nodeText(t, it.n) + "\n";
    else out += it.prefix + (it.last ? "└── " : "├── ") + nodeText(t, it.n) + "\n";
    const std::string childPrefix = it.root ? "" : it.prefix + (it.last ? "    " : "│   ");
    const Node& node = t.node(it.n);
    for (uint32_t i = node.count; i-- > 0;)
      work.push_back({t.child(it.n, i), childPrefix, i + 1 == node.count, false});
  }
}

}  // namespace

std::string printTree(const Tree& tree) {
  std::string out;
  if (tree.size() == 0) return "(empty: the mission has only G conjuncts)\n";
  print(tree, out);
  return out;
}

}  // namespace btsynth::interp::bt
