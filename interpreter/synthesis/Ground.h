// SPDX-License-Identifier: GPL-3.0-or-later
// Ground actions (a schema with every parameter bound) and the predicted
// state the back-chaining planner reasons about.
#pragma once

#include <cstdint>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "interpreter/model/CellSet.h"
#include "interpreter/model/StateFormula.h"

namespace btsynth::interp {

struct Literal {
  AtomRef atom;
  bool negated = false;
  std::string text() const { return (negated ? "!" : "") + atom.text; }
};

struct GroundAction {
  std::string label;                 // "Pick(O, (1,1))"
  size_t schema = 0;                 // index into Model::actions
  std::vector<Term> args;
  std::vector<Literal> pre;
  // Effects.
  std::optional<CellSet> motionTarget;   // at(ROBOT, p): move along the winning path
  Term motionTerm;                       // p: a region or a cell
  struct ObjectEffect {
    uint32_t object = 0;
    bool place = false;                  // at(o, t): o now lies in the robot's cell; !at(o, p): o is gone
    CellSet where;
    Term term;
  };
  std::vector<ObjectEffect> objectEffects;
  std::vector<std::pair<uint32_t, bool>> factEffects;   // fact id, new value
  std::vector<uint32_t> emits;                          // event ids
  uint32_t durationTicks = 0;
  bool isMotion() const { return motionTarget.has_value(); }
};

// What the planner predicts about the world at a point of the plan.
struct PlanState {
  CellSet robot;                     // the cells the robot may be in
  std::optional<Term> robotTerm;     // how the planner names that place (a cell, a region)
  struct ObjectPlace {
    bool present = false;            // false: held or gone
    CellSet cells;
    std::optional<Term> term;
    friend bool operator==(const ObjectPlace&, const ObjectPlace&) = default;
  };
  std::vector<ObjectPlace> objects;  // by object id
  std::set<uint32_t> facts;          // fact ids that hold
  // The events of the action just done: the tree reads them at the tick
  // it ends, and so does every later leg ticked then; the next action
  // clears them (found in review: F (P | seen(A)) was planned as MoveTo(P)
  // after Mark(A), and the tree, seeing seen(A), skipped it).
  std::vector<uint32_t> events;
  friend bool operator==(const PlanState&, const PlanState&) = default;
};

// Evaluates a literal against a prediction: a location atom holds only when
// every cell the robot (or object) may be in satisfies it.
bool holdsIn(const Literal& l, const PlanState& s);

// What an action's object effects do to where objects lie (by object id,
// nullopt: held or gone) when the robot is in `robot`: `where` is updated
// and each change is reported in order, for the trace's at(o, cell) facts.
// The executor and the counter-strategy's run (session/Counter.cpp) share it.
struct ObjectChange {
  uint32_t object = 0;
  CellIndex cell = 0;
  bool there = false;   // the object now lies in `cell` (false: it left it)
};
std::vector<ObjectChange> applyObjectEffects(const GroundAction& a, CellIndex robot,
                                             std::vector<std::optional<CellIndex>>& where);
void applyEffects(const GroundAction& a, PlanState& s);

}  // namespace btsynth::interp
