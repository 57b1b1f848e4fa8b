// SPDX-License-Identifier: GPL-3.0-or-later
#include "interpreter/bt/Engine.h"

namespace btsynth::interp::bt {

Status Engine::tickCondition(NodeId n) {
  return host_.condition(tree_.node(n).payload) ? Status::Success : Status::Failure;
}

}  // namespace btsynth::interp::bt
