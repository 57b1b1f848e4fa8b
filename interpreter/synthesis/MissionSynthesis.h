// SPDX-License-Identifier: GPL-3.0-or-later
// HighLevelBTSynthesis (the paper's Algorithm 2): one sub-tree per F and
// G F conjunct, composed under a SequenceWithMemory root, F sub-trees under
// OneTime flags; reactions G (q -> F s) as guarded sub-trees of higher
// priority in front of it. Sub-trees whose goals conflict are reordered.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "interpreter/bt/Tree.h"
#include "interpreter/model/Model.h"
#include "interpreter/model/Resolver.h"
#include "interpreter/synthesis/BackChain.h"
#include "lang/Classifier.h"

namespace btsynth::interp {

// A mission's conjuncts with their state formulas resolved.
struct MissionSpec {
  struct Item {
    lang::ConjunctKind kind = lang::ConjunctKind::Safety;
    StateFormula trigger;      // q, for the response forms
    StateFormula body;         // s
    std::string text;          // the conjunct in Spot form
    size_t conjunct = 0;       // its index among the classified mission's conjuncts
    bool triggered = false;    // G (q -> G s) whose q has held in this run: G s from now on
  };
  std::vector<Item> items;
  // Item i as `G true`: the mission without that conjunct, indices kept
  // (a refusal checked on the mission without some conjuncts).
  void drop(size_t i) {
    items[i].kind = lang::ConjunctKind::Safety;
    items[i].trigger = StateFormula{};
    items[i].body = StateFormula{};
  }
};

struct StepRange {
  size_t begin = 0, end = 0;   // into Plan::steps
};

struct SynthesizedMission {
  Plan plan;
  bt::Tree tree;               // empty (size 0) when the mission has nothing to do
  size_t oneTimeFlags = 0;
  struct Goal {                // an F or G F sub-tree, in execution order
    size_t item = 0;           // into MissionSpec::items
    bool recurring = false;
    StepRange steps;           // its actions in the first pass
  };
  std::vector<Goal> goals;
  StepRange cycleSteps;        // the G F goals planned again from the end of a pass
  struct Reaction {
    size_t item = 0;
    uint32_t trigger = 0;      // condition number of q
    StepRange steps;           // its actions, planned from the mission's start
  };
  std::vector<Reaction> reactions;
  PlanState endState;          // the prediction once every sub-tree has succeeded once
  // With an agent, a patrol's place condition that held when planned and
  // has no move to make it hold again (the steps between cycles may leave
  // it): the reason the agent's game refuses the mission, or empty.
  std::string heldPlaceBetweenCycles;
  std::string error;           // non-empty: synthesis failed, with the reason
  bool cancelled = false;      // by the control's cancel flag (error says "interrupted")
  bool ok() const { return error.empty(); }
  // The first move of the G F cycle (a plan action), which runs when a
  // cycle starts again; none when the cycle has no move.
  std::optional<uint32_t> firstCycleMove() const {
    for (size_t i = cycleSteps.begin; i < cycleSteps.end; ++i)
      if (plan.actions[plan.steps[i].action].isMotion()) return plan.steps[i].action;
    return std::nullopt;
  }
};

SynthesizedMission synthesizeMission(const MissionSpec& spec, const Model& model,
                                     const Resolver& resolver, const PlanState& start,
                                     const std::map<uint32_t, AtomRef>& factAtoms,
                                     const SynthesisControl* control = nullptr);

}  // namespace btsynth::interp
