// SPDX-License-Identifier: GPL-3.0-or-later
// A mission in a world with an environment agent (issue 12), solved as one
// game over the product of the robot's and the agent's cells
// (ProductGame.h; docs/semantics.md, "Environment agents"). The mission's
// G conjuncts are taken out of the robot's cells, its F goals are legs in
// the tree's order, each an attractor towards the goal's cells from which
// the rest can be won (and avoiding the others on the way), and its G F
// goals the generalized Büchi game the legs cycle in. The executor moves
// by the legs' ranks (AgentPlan::nextCell) and draws the agent's answers
// from the same game, so that what runs is what was solved.
#pragma once

#include <atomic>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "interpreter/winning/ProductGame.h"
#include "interpreter/winning/WinningRegion.h"

namespace btsynth::interp {

// Where the agent is: its cell and its wait phase (it moves when 0).
struct AgentState {
  uint32_t cell = 0, phase = 0;
};

class AgentPlan {
 public:
  struct Leg {
    uint32_t action = 0;          // the plan's motion action
    bool recurring = false;       // a G F leg
    ProductSet target, within;
  };
  AgentPlan(ProductGame game, std::vector<Leg> legs, ProductSet first);
  // The plan of a G F cycle alone: every goal (robot cells) visited for
  // ever, safely; one recurring leg per goal inside the Büchi region.
  static AgentPlan cycle(ProductGame game, const std::vector<std::vector<uint8_t>>& goals);

  const ProductGame& game() const { return game_; }
  const std::vector<Leg>& legs() const { return legs_; }
  std::optional<size_t> legOf(uint32_t action) const;
  // Where the mission wins at its start (the first leg's attractor, or the
  // cycle's region, or the safe states when it has no leg).
  const ProductSet& first() const { return first_; }
  bool wins(uint32_t robot, AgentState a) const { return game_.test(first_, robot, a.cell, a.phase); }
  // The robot's next cell (its own to wait) on leg `leg` from (robot, a):
  // every answer of the agent lands in a lower rank of the leg. nullopt
  // outside the leg's attractor or at its target.
  std::optional<uint32_t> nextCell(size_t leg, uint32_t robot, AgentState a);
  // A step for a tick on which the tree starts none (a G F cycle has just
  // ended): every answer stays in the cycle's region, the first G F leg
  // made as short as it can be. nullopt outside it or without a cycle.
  std::optional<uint32_t> holdCell(uint32_t robot, AgentState a);
  // The state's rank in leg `leg` (ProductGame::kNoRank: outside its attractor).
  uint32_t rank(size_t leg, uint32_t robot, AgentState a);
  // The first G F leg (holdCell's), if any.
  std::optional<size_t> cycleLeg() const;
  // The agent's possible answers once the robot moves robot -> to.
  std::vector<uint32_t> answers(AgentState a, uint32_t to) const;
  uint32_t nextPhase(uint32_t phase) const { return (phase + 1) % game_.spec().every; }

 private:
  const std::vector<uint32_t>& ranks(size_t leg);
  std::optional<uint32_t> bestMove(size_t leg, uint32_t robot, AgentState a, bool hold);

  ProductGame game_;
  std::vector<Leg> legs_;
  ProductSet first_;
  // Per leg, solved when first asked (one attractor); the most recent
  // kKeptLegs are kept: 4 bytes a state each (134 MB at 64×64, beast every
  // other step), and a cycle moves on to the next leg only at a goal.
  static constexpr size_t kKeptLegs = 3;
  std::map<size_t, std::vector<uint32_t>> ranks_;
  std::vector<size_t> recent_;
};

// The largest product solved: 6·10^8 states (128×128 with a beast that
// moves every other step: 5.4·10^8). A set takes 75 MB there, a leg's ranks
// 2.4 GB (3 kept: AgentPlan); beyond, the mission is UNDECIDED with the count.
inline constexpr uint64_t kMaxProductStates = 600'000'000;

struct AgentRequest {
  const WinningRequest* base = nullptr;   // the world, the mission, the robot's start cells
  AgentState agent;                       // where the agent is when it starts
};

// The winning region and strategy of the mission over the product, as a
// WinningResult (its `agentPlan` set when realizable, the robot's cells of
// W for the agent's start in `winning`), or a refusal with its reason.
// A mission form the product does not solve yet (responses, reactions,
// G (q -> G s), actions that are not moves, slippery cells) is refused as
// UNDECIDED with what is missing: never decided without the agent.
WinningResult getAgentWinningRegion(const AgentRequest& request);

}  // namespace btsynth::interp
