// SPDX-License-Identifier: GPL-3.0-or-later
// A declared mission: its formula, what synthesis and the winning set made
// of it, and where it is in its life (queued, running, done).
#pragma once

#include <memory>
#include <string>

#include "interpreter/synthesis/MissionSynthesis.h"
#include "interpreter/winning/WinningRegion.h"
#include "lang/Classifier.h"

namespace btsynth::interp {

struct MissionRecord {
  std::string name;
  std::string formulaText;       // as written
  std::string spotText;          // printed back in Spot's form
  lang::ClassifiedMission classified;
  MissionSpec spec;
  SynthesizedMission synth;
  WinningResult winning;
  CellSet startCells;            // where it was checked to start from
  PlanState startState;
  enum class Status { Unrealizable, Queued, Running, Done, Failed } status = Status::Queued;
  uint64_t cycles = 0;           // completed G F cycles
  uint64_t startTick = 0, endTick = 0;
  bool recurring() const {
    for (const auto& g : synth.goals) if (g.recurring) return true;
    return false;
  }
  bool hasGoals() const { return !synth.goals.empty(); }
};

const char* missionStatusName(MissionRecord::Status s);

}  // namespace btsynth::interp
