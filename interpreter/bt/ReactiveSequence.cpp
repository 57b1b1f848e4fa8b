// SPDX-License-Identifier: GPL-3.0-or-later
// ReactiveSequence: every tick re-checks the children from the first, so a
// precondition that stops holding halts the action after it.
#include "interpreter/bt/Engine.h"

namespace btsynth::interp::bt {

Status Engine::tickReactiveSequence(NodeId n) {
  const Node& node = tree_.node(n);
  for (uint32_t i = 0; i < node.count; ++i) {
    Status s = tickNode(tree_.child(n, i));
    if (s != Status::Success) return s;
  }
  return Status::Success;
}

}  // namespace btsynth::interp::bt
