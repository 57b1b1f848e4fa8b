// SPDX-License-Identifier: GPL-3.0-or-later
// ReactiveFallback: the goal condition is re-checked every tick, so an action
// stops as soon as its post-condition holds (e.g. a slip lands on the target).
#include "interpreter/bt/Engine.h"

namespace btsynth::interp::bt {

Status Engine::tickReactiveFallback(NodeId n) {
  const Node& node = tree_.node(n);
  for (uint32_t i = 0; i < node.count; ++i) {
    Status s = tickNode(tree_.child(n, i));
    if (s != Status::Failure) return s;
  }
  return Status::Failure;
}

}  // namespace btsynth::interp::bt
