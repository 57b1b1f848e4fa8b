// SPDX-License-Identifier: GPL-3.0-or-later
// GetWinningRegion (the paper's Algorithm 9) with Reachable (Algorithm 7):
// the safe set of the G conjuncts, pruned by the next-step responses, then
// one attractor per motion action of the synthesized tree, checked leg by
// leg in execution order from where the robot will be, including the
// return to the first G F target. The result says whether the mission is
// realizable and, if not, why — in cells and names.
#pragma once

#include <atomic>
#include <functional>
#include <map>
#include <optional>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "interpreter/model/Model.h"
#include "interpreter/synthesis/MissionSynthesis.h"
#include "interpreter/winning/CellBits.h"
#include "interpreter/winning/Fixpoints.h"
#include "interpreter/winning/Game.h"

namespace btsynth::interp {

class AgentPlan;   // AgentGame.h: the mission over the product with an agent

struct WinningRequest {
  const Game* game = nullptr;
  const Model* model = nullptr;
  const MissionSpec* spec = nullptr;
  const SynthesizedMission* mission = nullptr;
  CellSet startCells;          // where the robot will be when the mission starts
  PlanState startState;
  // The exact game of the legs (docs/semantics.md). false: the paper's
  // legs in order only, sound but incomplete: bench/winning's baseline.
  bool exact = true;
  // Optional: stops the computation (the result says `cancelled`), and
  // hears how far it got: attractor `index` of `count`, its share of its
  // safe set reached so far.
  const std::atomic<bool>* cancel = nullptr;
  std::function<void(const std::string& label, size_t index, size_t count, double share)> progress;
};

// The environment's answer to a refused mission (issue 15; docs/semantics.md,
// "Counter-strategies"): a run in which the robot does its best and the
// environment, choosing every slide, defeats it — a move that ends where a
// G conjunct fails, or a part that repeats for ever without ending its leg.
// Where next-step responses read inputs, the environment also sets the
// inputs at each decision point, before the robot decides.
struct CounterMove {
  CellIndex from = 0, to = 0, intended = 0;   // to != intended: a slide the environment chose
  bool stay = false;                            // the robot has no way on and stays a tick
  uint32_t action = 0;                          // the move it is trying, or the action it does
  std::optional<size_t> step;                   // another action than a move: its plan step (from = to)
  std::vector<bool> inputs;                     // the inputs the environment set first (CounterPlay::inputs)
};
struct CounterPlay {
  CellIndex start = 0;
  std::vector<CounterMove> moves;
  std::optional<size_t> loopFrom;   // moves[loopFrom..] repeat for ever
  bool breaksSafety = false;        // the run ends where a G conjunct fails (the start, with no moves)
  bool breaksResponse = false;      // ... or where a due next-step response is not answered
  std::vector<uint32_t> inputs;     // the inputs the environment sets (ids), all false at the start
  std::vector<bool> finalInputs;    // ... and sets once more where the run ends (empty: none)
};

struct WinningResult {
  bool cancelled = false;                     // by request.cancel: nothing else holds
  bool undecided = false;                     // an input search too large: nothing but the reason holds
  bool realizable = false;
  std::string reason;                         // when not realizable
  // A refusal that follows several legs: one line per step, from the one
  // that fails at the start to the one that causes it (`show winning`).
  std::vector<std::string> why;
  std::optional<CounterPlay> counter;         // when not realizable, if one was made
  std::string counterNote;                    // ... else why not
  // When not realizable because a move cannot be forced: the first such
  // move whyUnreachable explained, and the cells its reason blames (the cut's
  // zone cells, the ice that slides it off), for `snapshot ... with winning`.
  std::optional<uint32_t> failingMove;
  CellSet blocking;
  CellBits winning;                           // W: the union of the attractors (or the safe set)
  CellBits safe;                              // the safe set at the mission's start
  std::vector<Attractor> attractors;          // one per motion action used
  std::map<uint32_t, size_t> attractorOf;     // motion action number -> attractors index
  std::vector<std::string> attractorLabels;   // "MoveTo(T)"
  // The cells from which the mission's legs can be won for ever (the exact
  // game; docs/semantics.md): those of its G F cycle, or without one, of
  // the whole pass. A leg the plan skipped because the prediction says it
  // holds there (the robot starts on a target) is not in the game.
  CellBits region;
  // Moves whose attractor ends only at part of their target: the target
  // cells from which the rest of the mission cannot be won are left out
  // (and avoided on the way).
  std::set<uint32_t> restricted;
  std::map<uint32_t, Attractor> unrestricted;   // their attractors towards the whole target (`show winning`)
  CellSet endCells;                           // where the robot may be when the mission gives way
  // Next-step responses, for the executor's shield: where each answer may
  // put the robot (s ∩ the safe set).
  std::vector<CellBits> responseAnswers;
  // ... and each set of them that may be due together, with where and the
  // intersection of their answers (Fixpoints.h: the push at a cycle's end).
  std::vector<ResponseDemand> responseLimits;
  double safetyMs = 0, reachMs = 0;           // for --timing
  // In a world with an environment agent (AgentGame.h): the product game
  // and the legs' strategy, which the executor follows instead of
  // `attractors` (empty then). Set when realizable.
  std::shared_ptr<AgentPlan> agentPlan;
  std::optional<CellIndex> agentStart;        // where the agent stood for this verdict (W is for it)
  // G (q -> G s) solved exactly (docs/semantics.md, "G (q -> G s),
  // exactly"): the conjuncts whose q has not held yet (spec items; bit k of
  // a phase's mask is persistItems[k]), this result's phase (the bits whose
  // s is not kept yet), and, in the result the mission starts with, every
  // later phase by its mask. Once q of some of them has held, the executor
  // follows the phase of the rest (laterPhases; an empty map: one phase).
  std::vector<size_t> persistItems;
  uint32_t phaseMask = 0;
  std::map<uint32_t, std::shared_ptr<const WinningResult>> laterPhases;
  // The phase for the conjuncts whose q has held (`held`, a mask as above).
  const WinningResult& phaseAfter(uint32_t held) const {
    const uint32_t left = phaseMask & ~held;
    if (left == phaseMask || laterPhases.empty()) return *this;
    return *laterPhases.at(left);
  }
  // A phase in which some q may rise by an input while the robot is on its
  // way: per move, the cells where that may happen and where the move must
  // then end (where the later phase wins; one demand per set of later
  // phases the inputs may lead to). The executor's shield keeps them
  // (Executor::shieldAllows).
  std::map<uint32_t, std::vector<ResponseDemand>> firstPhaseLimits;
  // Of a later phase: per move, the round of the exact game in which each
  // cell left its attractor (the environment's ranks, for the first
  // phase's counter-run once q has held).
  std::shared_ptr<const std::map<uint32_t, std::vector<uint32_t>>> counterRanks;
};

WinningResult getWinningRegion(const WinningRequest& request);

// Where an environment agent is (issue 12), for the atoms that read it.
struct AgentCells {
  CellIndex cell = 0;
  int32_t cols = 1;
};
// Whether `f` holds with the robot in `robot` and the agent in `agent`, in
// the prediction `st`, for every value of its inputs (universal) or some;
// nullopt when the input search passes its budget (as cellsWhere's).
std::optional<bool> holdsWhatever(const StateFormula& f, CellIndex robot, const AgentCells& agent,
                                  const PlanState& st, bool universal);

// The cells where `f` holds in the prediction `st` for every value of the
// inputs it reads (universal = true) or for some (universal = false).
CellBits cellsWhere(const Game& g, const StateFormula& f, const PlanState& st, bool universal,
                    const std::vector<uint32_t>& eventsNow = {});

}  // namespace btsynth::interp
