// SPDX-License-Identifier: GPL-3.0-or-later
// OneTime / DisableOneTime: the paper's flag pair (Algorithms 2 and 3) that
// lets an F sub-tree run once: Fallback(OneTime, Sequence(sub-tree, DisableOneTime)).
#include "interpreter/bt/Engine.h"

namespace btsynth::interp::bt {

Status Engine::tickOneTime(NodeId n) {
  return one_time_[tree_.node(n).payload] ? Status::Success : Status::Failure;
}

Status Engine::tickDisableOneTime(NodeId n) {
  one_time_[tree_.node(n).payload] = 1;
  return Status::Success;
}

}  // namespace btsynth::interp::bt
