// SPDX-License-Identifier: GPL-3.0-or-later
// A declared mission: its formula, what synthesis and the winning set made
// of it, and where it is in its life (queued, running, done).
#pragma once

#include <map>
#include <memory>
#include <string>

#include "interpreter/exec/Failure.h"
#include "interpreter/synthesis/MissionSynthesis.h"
#include "interpreter/winning/WinningRegion.h"
#include "lang/Classifier.h"

namespace btsynth::interp {

// What a mission is planned as: the conjuncts, the tree, the strategy and
// where it starts. A mission has one; a change or a start check makes a new
// one, which MissionRecord::adopt takes over whole.
struct MissionPlan {
  // The conjuncts the plan is for: all of them at first; after a re-plan,
  // less the F conjuncts already witnessed (Item::conjunct says which
  // conjunct of `classified` each item is).
  MissionSpec spec;
  SynthesizedMission synth;
  WinningResult winning;
  CellSet startCells;            // where it was checked to start from
  PlanState startState;
  // Facts its end may have otherwise than synth.endState says: it was
  // solved from several values of facts that reactions before it may
  // change, and those plans end differently (by fact: who may change it).
  std::map<uint32_t, std::string> uncertainEndFacts;
};

// A plan made for a running mission after a change (interpreter/session/
// Changes.cpp): the executor swaps it in at the robot's next decision point
// (a cell centre), or, when the mission cannot be won from there, stops the
// robot at that centre and fails the mission with `reason`.
struct PendingPlan : MissionPlan {
  bool realizable = false;
  std::string reason;            // !realizable: why, in cells and names
  std::string cause;             // the change that asked for it, e.g. "obstacle (2,3)"
};

struct MissionRecord : MissionPlan {
  std::string name;
  std::string formulaText;       // as written
  std::string spotText;          // printed back in Spot's form
  lang::ClassifiedMission classified;
  enum class Status { Unrealizable, Queued, Running, Done, Failed, Cancelled } status = Status::Queued;
  std::string failure;           // Failed: why
  FailureCode failureCode = FailureCode::TreeFailed;   // Failed: why, as the trace's code
  uint64_t cycles = 0;           // completed G F cycles
  // Per conjunct of `classified`: an F conjunct whose body held at an
  // observation since the mission started (a re-plan drops it).
  std::vector<uint8_t> witnessed;
  // Per conjunct: a G (q -> G s) whose q has held at an observation since
  // the mission started: s is kept from then on (the second phase of its
  // strategy; a re-plan keeps it as G s).
  std::vector<uint8_t> triggered;
  // Per conjunct: a next-step response G (q -> X s) whose q held at the
  // robot's last decision point (an at-rest observation, docs/trace-check.md):
  // s is owed at the next one. Noted as the decision point's group of lines
  // closes (Executor::tickOnce), so it reads the state every line of that
  // time made, as the checker does.
  std::vector<uint8_t> due;
  // For an unrealizable mission: how many changes the session had made when
  // it was refused (its counter-strategy is for that world).
  uint64_t changesAtVerdict = 0;
  std::unique_ptr<PendingPlan> pending;   // a re-plan not yet swapped in
  uint64_t replans = 0;
  uint64_t startTick = 0, endTick = 0;
  bool recurring() const {
    for (const auto& g : synth.goals) if (g.recurring) return true;
    return false;
  }
  bool hasGoals() const { return !synth.goals.empty(); }
  // Takes a new plan's spec, tree, strategy and start as its own.
  void adopt(MissionPlan&& p) { static_cast<MissionPlan&>(*this) = std::move(p); }
};

const char* missionStatusName(MissionRecord::Status s);

}  // namespace btsynth::interp
