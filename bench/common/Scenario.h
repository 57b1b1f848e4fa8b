// SPDX-License-Identifier: GPL-3.0-or-later
// The benchmarks' worlds, declared in the language and run through the real
// front end and session (the statements a user types), so that a benchmark
// can then time synthesis, the winning region and execution one by one: the
// paper's Scenario 1 (Fig. 6, read from samples/paper_scenario1.bts) and
// Scenario 2 on an n×n grid with restricted zones, robot and targets placed
// by a fixed seed, optionally with a share of random obstacles and of
// slippery cells.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "interpreter/model/Model.h"
#include "interpreter/model/Resolver.h"
#include "interpreter/model/Symbols.h"
#include "interpreter/session/SessionState.h"
#include "interpreter/synthesis/MissionSynthesis.h"
#include "interpreter/winning/Game.h"
#include "interpreter/winning/WinningRegion.h"
#include "world/GridWorld.h"

namespace btsynth::bench {

using interp::CellIndex;

// A session that has run a script's declarations, and what a mission needs
// from it. Missions are resolved as the `mission` statement resolves them,
// then synthesized or solved by the benchmark, never queued.
class Scenario {
 public:
  // Runs `declarations`; a diagnostic aborts the benchmark with its text.
  explicit Scenario(const std::string& declarations);
  // More statements on the same session (aborts likewise).
  void run(const std::string& statements);

  const interp::Model& model() const { return session_->model(); }
  interp::Symbols& symbols() { return session_->symbols(); }
  const world::GridWorld& world() const { return *session_->world(); }
  const interp::Game& game() const { return *session_->game(); }
  // Where a mission declared now would start.
  interp::PlanState start() const { return session_->predictedStart(); }
  CellIndex cell(int32_t row, int32_t col) const { return model().grid.index(world::Cell{row, col}); }

  // A mission resolved and synthesized against the session's model.
  struct Mission {
    interp::MissionSpec spec;
    interp::SynthesizedMission synth;
    std::string error;   // non-empty: it did not resolve or synthesize
  };
  Mission mission(const std::string& formula);
  interp::MissionSpec resolve(const std::string& formula, std::string& error);
  interp::SynthesizedMission synthesize(const interp::MissionSpec& spec);
  interp::WinningRequest request(const Mission& m) const;

 private:
  std::ostringstream out_, err_;
  std::unique_ptr<interp::SessionState> session_;
  std::map<uint32_t, interp::AtomRef> fact_atoms_;   // the session's, and what synthesis added
};

// The paper's Scenario 1 world (Fig. 6): the declarations of
// samples/paper_scenario1.bts, up to its first mission.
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
