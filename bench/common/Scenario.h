// SPDX-License-Identifier: GPL-3.0-or-later
// The benchmarks' worlds, built in code the way the session's declarations
// build them (interpreter/session/Declarations.cpp), so that a benchmark can
// time synthesis, the winning region and execution one by one: the paper's
// Scenario 1 (Fig. 6) and Scenario 2 on an n×n grid with restricted zones,
// robot and targets placed by a fixed seed, optionally with a share of
// random obstacles and of slippery cells.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "interpreter/model/Model.h"
#include "interpreter/model/Resolver.h"
#include "interpreter/model/Symbols.h"
#include "interpreter/synthesis/MissionSynthesis.h"
#include "interpreter/winning/Game.h"
#include "interpreter/winning/WinningRegion.h"
#include "world/GridWorld.h"

namespace btsynth::bench {

using interp::CellIndex;

// A model under construction plus everything a mission needs besides it.
struct Scenario {
  interp::Model model;
  interp::Symbols symbols;
  std::map<uint32_t, interp::AtomRef> factAtoms;
  interp::PlanState start;
  std::unique_ptr<world::GridWorld> world;
  std::unique_ptr<interp::Game> game;

  // A mission resolved and synthesized against the model.
  struct Mission {
    interp::MissionSpec spec;
    interp::SynthesizedMission synth;
    std::string error;   // non-empty: it did not resolve or synthesize
  };
  Mission mission(const std::string& formula);
  interp::MissionSpec resolve(const std::string& formula, std::string& error);
  interp::SynthesizedMission synthesize(const interp::MissionSpec& spec);
  interp::WinningRequest request(const Mission& m) const;

  // Declarations, as the language has them.
  void declareWorld(int32_t rows, int32_t cols, int moves = 4);
  void region(const std::string& name, std::vector<CellIndex> cells);
  void robot(const std::string& name, CellIndex at);
  void object(const std::string& name, CellIndex at);
  void fact(const std::string& predicate, const std::vector<std::string>& args);
  // pre/eff/emits as "pred(arg, ...)" or "!pred(...)"; `$k` is parameter k.
  void action(const std::string& name, std::vector<std::string> params, const std::vector<std::string>& pre,
              const std::vector<std::string>& eff, const std::vector<std::string>& emits, double takes = 0);
  // Builds the abstraction from the obstacles and slippery cells so far.
  void buildWorld(const std::vector<world::Obstacle>& obstacles, const std::vector<CellIndex>& slippery);
  CellIndex cell(int32_t row, int32_t col) const { return CellIndex(row - 1) * CellIndex(model.grid.cols) + CellIndex(col - 1); }
};

// The paper's Scenario 1 world (Fig. 6), as samples/paper_scenario1.bts.
std::unique_ptr<Scenario> scenario1();
inline const char* kPhi1 = "G !RZ1 & G !RZ2 & F at(O, T)";
inline const char* kPhi2 = "G !RZ1 & G !RZ2 & GF image(p1) & GF image(p2) & GF image(p3)";

// Scenario 2 on n×n: RZ1, RZ2, p1, p2 and the robot on distinct random cells
// (seed), 4 moves. `obstacleShare` of the cells blocked by random k×k cell
// blocks (k = max(1, n/1000), so at most ~10^5 FCL objects), and
// `slipperyShare` of the free cells slippery. Re-draws (seed + 1, ...) until
// the mission is realizable.
struct Scenario2Options {
  int32_t n = 10;
  uint64_t seed = 42;
  double obstacleShare = 0;
  double slipperyShare = 0;
};
inline const char* kPhi3 = "G !RZ1 & G !RZ2 & F image(p1) & GF image(p2)";
struct Scenario2 {
  std::unique_ptr<Scenario> scenario;
  Scenario::Mission mission;
  uint64_t seedUsed = 0;
  size_t blocked = 0, slippery = 0;
};
Scenario2 scenario2(const Scenario2Options& o);

// Resident and peak resident memory of this process, in bytes (Linux).
size_t residentBytes();
size_t peakResidentBytes();
// Resets the peak to the current resident size; false if the kernel cannot.
bool resetPeakResident();

}  // namespace btsynth::bench
