// SPDX-License-Identifier: GPL-3.0-or-later
// The robot's strategy in the product game with an environment agent
// (issue 12), read off the generalized Büchi game's solution: the goals
// are visited in order, and towards goal i the robot takes a move whose
// every answer of the agent lands in a lower layer of goal i's attractor
// (inside the winning region); at goal i it turns to goal i + 1. Each
// goal's layers are solved the first time a leg needs them and kept
// (2 bytes a state a goal).
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "interpreter/winning/ProductGame.h"

namespace btsynth::interp {

class ProductStrategy {
 public:
  // `winning`: the game's buchi(goals) (the strategy is defined inside it).
  ProductStrategy(const ProductGame& game, std::vector<std::vector<uint8_t>> goals, ProductSet winning);

  struct State {
    uint32_t robot = 0, agent = 0, phase = 0;
  };
  bool wins(const State& s) const { return game_.test(winning_, s.robot, s.agent, s.phase); }
  // The robot's next cell from s towards goal `*goal`, advancing `*goal`
  // past every goal whose target s is in (the robot is there and can stay
  // in the winning region). nullopt outside the winning region.
  std::optional<uint32_t> move(const State& s, size_t* goal);
  // The layer of s in goal i's attractor (kNoLayer: outside it).
  static constexpr uint16_t kNoLayer = 0xFFFF;
  uint16_t layer(size_t goal, const State& s);

 private:
  const std::vector<uint16_t>& layersOf(size_t goal);
  size_t index(const State& s) const { return (size_t(s.phase) * game_.cells() + s.agent) * game_.cells() + s.robot; }

  const ProductGame& game_;
  std::vector<std::vector<uint8_t>> goals_;
  ProductSet winning_;
  std::vector<std::vector<uint16_t>> layers_;   // per goal, empty until needed
};

}  // namespace btsynth::interp
