// SPDX-License-Identifier: GPL-3.0-or-later
// SequenceWithMemory: the paper's mission root (Algorithm 10): each sub-tree
// runs until it succeeds once, then the next; a child that already
// succeeded is not ticked again until the whole sequence completes — which
// is what makes an instantaneous event such as image(p1) count once.
#include "interpreter/bt/Engine.h"

namespace btsynth::interp::bt {

Status Engine::tickSequenceWithMemory(NodeId n) {
  const Node& node = tree_.node(n);
  uint32_t& i = cursor_[n];
  for (; i < node.count; ++i) {
    Status s = tickNode(tree_.child(n, i));
    if (s != Status::Success) return s;   // failure keeps the index, as BT.CPP does
  }
  i = 0;
  return Status::Success;
}

}  // namespace btsynth::interp::bt
