// SPDX-License-Identifier: GPL-3.0-or-later
#include "interpreter/winning/Game.h"

namespace btsynth::interp {

Game::Game(const world::GridWorld& w)
    : world_(w), cells_(w.cellCount()), dirs_(w.spec().moves == 8 ? 8 : 4) {
  const int64_t cols = w.spec().cols;
  // Dir order N, E, S, W, NE, SE, SW, NW; row 1 is north.
  const int64_t dr[8] = {-1, 0, 1, 0, -1, 1, 1, -1};
  const int64_t dc[8] = {0, 1, 0, -1, 1, 1, -1, -1};
  for (int d = 0; d < 8; ++d) delta_[d] = dr[d] * cols + dc[d];
}

}  // namespace btsynth::interp
