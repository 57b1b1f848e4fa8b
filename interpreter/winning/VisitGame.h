// SPDX-License-Identifier: GPL-3.0-or-later
// The game of the goals visited (issue 15): F g_1 & ... & F g_k under G
// conjuncts, where the robot may choose which goal to go for next as the
// run goes (where the slides have put it). btsynth's tree visits its F
// goals in one order; this game says whether any strategy wins, so that a
// mission refused in every order is called unrealizable only when it is
// (docs/semantics.md, "The order of F goals").
//
// A state is (cell, the goals visited): 2^k masks of the grid, each a
// plain attractor (reachFixpoint), solved from the full mask down.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "interpreter/model/CellSet.h"
#include "interpreter/winning/CellBits.h"
#include "interpreter/winning/Game.h"

namespace btsynth::interp {

// Past this many goals the game is not solved (2^k attractors).
constexpr size_t kMaxVisitGoals = 6;

struct VisitGameRequest {
  const Game* game = nullptr;
  CellBits good;                  // where every G conjunct holds (the mission ends once all goals are visited)
  std::vector<CellBits> goals;    // where each F goal holds
  CellSet start;                  // where the robot may start
};

struct VisitGameResult {
  bool wins = false;
  std::optional<CellIndex> lostFrom;   // !wins: a start cell from which no strategy visits every goal
};

VisitGameResult solveVisitGame(const VisitGameRequest& request);

}  // namespace btsynth::interp
