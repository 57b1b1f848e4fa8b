// SPDX-License-Identifier: GPL-3.0-or-later
// Back-chaining BT synthesis for one goal (the paper's Algorithms 3 and 4):
// a goal condition that does not hold in the predicted state becomes
//   ReactiveFallback(goal, ReactiveSequence(sub-tree(pre_1), ..., action))
// with an action whose effect achieves it, expanded until every leaf holds
// in the prediction or is achieved by an earlier sibling. A sibling whose
// actions undo an earlier sibling's precondition moves before it
// (IncreasePriority); when no order works the error says which action
// undoes which condition.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "interpreter/bt/Tree.h"
#include "interpreter/model/Model.h"
#include "interpreter/model/Resolver.h"
#include "interpreter/synthesis/Ground.h"

namespace btsynth::interp {

// A sub-tree before it is laid out flat (synthesis/MissionSynthesis.cpp).
struct PlanNode {
  bt::NodeKind kind = bt::NodeKind::Sequence;
  std::string label;
  uint32_t payload = 0;       // condition, action, OneTime flag or reaction number
  std::vector<PlanNode> kids;
  size_t size() const;
};

// One predicted action execution, in order.
struct PlanStep {
  uint32_t action = 0;
  PlanState before;
  PlanState after;
};

// Everything a mission's synthesis accumulates.
struct Plan {
  std::vector<GroundAction> actions;       // deduplicated by label
  std::vector<StateFormula> conditions;    // deduplicated by structure
  std::map<std::string, uint32_t> conditionKeys;   // StateFormula::key() -> its condition
  std::vector<PlanStep> steps;
  std::map<uint32_t, AtomRef> factAtoms;   // fact id -> its atom, for binding parameters
  // Moves kept in the tree although the prediction says the robot is
  // already there: a reaction may take it away (BackChainer::keepPlaces).
  std::vector<uint32_t> standby;
  // A place goal planned with moves before its last step (steps [first,
  // last] of `steps`, `last` the action that achieves it): none of those
  // moves may pass a cell where `condition` holds, or the tree's fallback
  // would stop the plan there. The winning region checks the cells.
  struct Guard {
    uint32_t condition = 0;
    size_t first = 0, last = 0;
  };
  std::vector<Guard> guards;
  // A move (step `step`) that may end wherever its goal (`condition`)
  // holds on its way or at its start: a disjunction's last move, or the
  // one move of a goal that may hold already. The winning region walks on
  // from those cells too.
  struct Stop {
    uint32_t condition = 0;
    size_t step = 0;
  };
  std::vector<Stop> stops;
  uint32_t condition(StateFormula f);
  uint32_t condition(const Literal& l);
  // Forgets steps [n, end) and the guards and stops over them.
  void dropStepsFrom(size_t n);
};

// How a long synthesis is watched and stopped (Ctrl-C at the prompt,
// progress on a terminal): both optional, looked at once per order of a
// sequence's preconditions tried.
struct SynthesisControl {
  const std::atomic<bool>* cancel = nullptr;
  std::function<void(uint64_t ordersTried)> progress;
};

// An action's parameters as far as they are bound, by index.
using Binding = std::vector<std::optional<Term>>;

class BackChainer {
 public:
  BackChainer(const Model& model, const Resolver& resolver, Plan& plan)
      : model_(model), resolver_(resolver), plan_(plan) {}

  // The sub-tree for `goal` (a literal, a conjunction of literals or a
  // disjunction of those), planned from `state`, which it advances.
  struct Result {
    std::optional<PlanNode> node;
    std::string error;
  };
  Result expand(const StateFormula& goal, PlanState& state);

  // When a reaction can move the robot at any time, a place the prediction
  // says already holds is still guarded by its move: Fallback(at(R, p),
  // MoveTo(p)) rather than a bare condition that a detour would falsify.
  void keepPlaces(bool on) { keep_places_ = on; }
  // Orders to try first: for the preconditions of an action (or the
  // literals of a conjunctive goal), by its label, the texts of its
  // literals in the order wanted. MissionSynthesis passes the order a later
  // G F cycle found, so that the first pass plans the same sequence.
  using OrderHints = std::map<std::string, std::vector<std::string>>;
  void preferOrders(const OrderHints* hints) { hints_ = hints; }
  // `control` outlives the chainer; after a cancel every expand fails.
  void setControl(const SynthesisControl* control) { control_ = control; }
  bool interrupted() const { return interrupted_; }

  static constexpr int kMaxDepth = 64;

 private:
  enum class Outcome { Ok, Failed, Conflict };
  struct Status {
    Outcome outcome = Outcome::Ok;
    std::string error;
    int level = -1;      // Conflict: the sequence whose sibling was undone
    int index = -1;      // ... and the undone sibling's position
  };
  struct Protected {
    Literal lit;
    int level;
    int index;
  };
  struct Snapshot {
    PlanState state;
    size_t steps;
    size_t protectedCount;
  };

  Status expandLiteral(const Literal& goal, PlanState& st, int depth, PlanNode& out);
  Status expandSequence(const std::vector<Literal>& pres, PlanState& st, int depth,
                        std::vector<PlanNode>& kids, const std::string& owner);
  Status applyAction(uint32_t action, PlanState& st);
  std::optional<uint32_t> groundAction(size_t schema, Binding binding,
                                       const PlanState& st, std::string& why);
  std::vector<std::pair<size_t, Binding>> achievers(const Literal& goal) const;
  // A goal that may hold already at `heldAt` (some of the robot's cells):
  // the plan made since step `first` must be one move, which the tree
  // skips there; then the robot may end at those cells too (a Plan::stops
  // entry). False, changing nothing, when the plan is longer.
  bool oneMoveWhereHeld(const CellSet& heldAt, size_t first, uint32_t condition, PlanState& st);
  Snapshot snapshot(const PlanState& st) const { return {st, plan_.steps.size(), protected_.size()}; }
  void restore(const Snapshot& s, PlanState& st);
  PlanNode conditionNode(const Literal& l);

  const Model& model_;
  const Resolver& resolver_;
  Plan& plan_;
  std::vector<Protected> protected_;
  std::vector<std::string> goal_stack_;
  int next_level_ = 0;
  bool keep_places_ = false;
  const OrderHints* hints_ = nullptr;
  const SynthesisControl* control_ = nullptr;
  bool interrupted_ = false;
  uint64_t orders_tried_ = 0;
};

}  // namespace btsynth::interp
