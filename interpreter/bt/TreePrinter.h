// SPDX-License-Identifier: GPL-3.0-or-later
// `show bt`: the tree as indented Unicode, one node a line, the way the
// paper's Figures 7, 8 and 10 draw it (control nodes by kind, conditions
// and actions by their bound atoms).
#pragma once

#include <string>

#include "interpreter/bt/Tree.h"

namespace btsynth::interp::bt {

std::string printTree(const Tree& tree);

}  // namespace btsynth::interp::bt
