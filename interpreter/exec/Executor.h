// SPDX-License-Identifier: GPL-3.0-or-later
// Executes missions (the paper's Algorithms 1 and 10): the queue of
// realizable missions, each one's tree ticked every 0.1 s of simulated time,
// the robot's continuous pose moved between cell centres and checked
// against the FCL world every tick, slips drawn from a seeded generator,
// and a shield that keeps next-step responses. Everything it does is
// written to the trace.
#pragma once

#include <atomic>
#include <deque>
#include <functional>
#include <memory>
#include <optional>
#include <ostream>
#include <random>
#include <vector>

#include <Eigen/Core>

#include "interpreter/bt/Engine.h"
#include "interpreter/exec/Failure.h"
#include "interpreter/exec/Mission.h"
#include "interpreter/exec/NodeTrace.h"
#include "interpreter/model/Model.h"
#include "interpreter/model/Symbols.h"
#include "interpreter/trace/TraceWriter.h"
#include "interpreter/winning/AgentGame.h"
#include "interpreter/winning/Game.h"

namespace btsynth::interp {

struct RunLimit {
  enum class Kind { UntilDone, Ticks, Cycles } kind = Kind::UntilDone;
  uint64_t amount = 0;
};

struct RunOutcome {
  uint64_t ticks = 0;
  bool capped = false;       // stopped by the tick cap
  bool cancelled = false;    // Ctrl-C
};

// Why a run stopped: the `end` trace event's `reason`.
const char* runEndReason(const RunOutcome& r, const RunLimit& limit);

class Executor final : private bt::Host, private WorldView {
 public:
  static constexpr uint64_t kDefaultTickCap = 1'000'000;   // 27.7 hours of simulated time

  Executor(const Model& model, Symbols& symbols, TraceWriter& trace, std::ostream& out, uint64_t seed);
  ~Executor() override;

  // Slides chosen by the environment to hurt: the outcome in the highest
  // Γ layer of the current move's attractor (outside it before any),
  // instead of drawn from the seed; and an agent's answer of highest rank
  // in the current leg. The property tests' adversary.
  void setWorstSlides(bool on) { worst_slides_ = on; }
  // --trace-nodes: a `tree` line whenever a tree is taken up, and after
  // each tick a `nodes` line with the nodes whose state changed.
  void setTraceNodes(bool on) { trace_nodes_ = on; }
  // The world changed (built, or an obstacle added): later moves use it.
  void setWorld(const world::GridWorld* world, const Game* game);
  // The robot was declared: it stands at the centre of its cell.
  void placeRobot(CellIndex cell);
  void placeObject(uint32_t object, CellIndex cell);
  // An environment agent was declared (Model::agents[agent]): it stands at
  // the centre of its cell, its wait phase 0.
  void placeAgent(size_t agent, CellIndex cell);
  // Where the first agent is and its wait phase (what the product game
  // starts from); the agents' poses and cells visited, for pictures.
  AgentState agentState() const;
  Eigen::Vector2d agentPose(size_t agent) const { return agents_.at(agent).pose; }
  // Where its step in progress ends (its cell at rest).
  CellIndex agentNext(size_t agent) const { return agents_.at(agent).next; }
  const std::vector<CellIndex>& agentTrajectory(size_t agent) const { return agents_.at(agent).trajectory; }
  // Takes a placed object away (a refused `object` statement, `remove object`).
  void unplaceObject(uint32_t object);
  void moveObject(uint32_t object, CellIndex cell);
  // Inputs now and the changes scheduled after now, for `save`.
  const std::vector<std::tuple<uint64_t, uint32_t, bool>>& scheduledInputs() const { return scheduled_; }
  const std::vector<uint8_t>& facts() const { return facts_; }
  // A state formula in the state now (for checks before a change commits).
  bool holdsNow(const StateFormula& f) const { return f.eval(*this); }
  // The same in the state the step in progress ends in: the robot in the
  // cell it is arriving at and each agent at the end of its step (at rest:
  // the state now).
  bool holdsOnArrival(const StateFormula& f) const;
  // Whether f may hold now, or where the step ends, for some values of the
  // inputs (StateFormula::mayHoldForSomeInputs).
  bool mayHoldNow(const StateFormula& f) const { return f.mayHoldForSomeInputs(*this); }
  bool mayHoldOnArrival(const StateFormula& f) const;
  void setFact(uint32_t fact, bool value);
  // The state changed at this instant other than by an action's effects
  // (an arrival, an input, a statement's change): an action completing in
  // this tick defers its effects to the next, so that this instant's
  // observation shows what the tree read (tickOnce).
  void noteStateChange() { effects_tick_ = now_; }
  void setInput(uint32_t input, bool value);
  void scheduleInput(uint64_t tick, uint32_t input, bool value);

  void enqueue(MissionRecord* m);
  // Takes a queued mission out of the queue (it never starts).
  void dequeue(MissionRecord* m);
  // A change left work for the running mission's next decision point (its
  // `pending` plan, or a cancel request): done now if the robot is at a
  // cell centre, else on its arrival.
  void settle();
  RunOutcome run(const RunLimit& limit, const std::atomic<bool>& cancel,
                 uint64_t tickCap = kDefaultTickCap);
  // Called after every tick of a run (animation frames).
  std::function<void()> afterTick;
  // Called when a queued mission is about to start, with the robot at rest:
  // the session checks it against the state it really starts from.
  enum class StartCheck { Start, Failed, NotNow };
  std::function<StartCheck(MissionRecord&)> beforeStart;
  // Called every few thousand ticks of a long run with the ticks done so far.
  std::function<void(uint64_t)> onProgress;
  // The motion action that chose the robot's last move, or -1.
  int currentMotion() const { return current_motion_; }

  // What the planner starts the next declared mission from.
  PlanState currentPrediction(size_t objectCount) const;
  bool busy() const { return active_ != nullptr || !queue_.empty(); }
  const MissionRecord* active() const { return active_; }
  const std::deque<MissionRecord*>& queue() const { return queue_; }

  uint64_t now() const { return now_; }
  SimTime time() const { return SimTime::ofTicks(now_); }
  CellIndex robotCell() const override { return robot_cell_; }
  bool moving() const { return moving_; }
  // Where the robot will next be at rest: the end of a move in progress.
  CellIndex restCell() const { return moving_ ? move_to_ : robot_cell_; }
  Eigen::Vector2d robotPose() const { return pose_; }
  std::optional<CellIndex> objectCell(uint32_t object) const override;
  bool fact(uint32_t id) const override { return id < facts_.size() && facts_[id]; }
  bool input(uint32_t id) const override { return id < inputs_.size() && inputs_[id]; }
  std::optional<CellIndex> agentCell(uint32_t agent) const override {
    if (agent >= agents_.size() || !agents_[agent].placed) return std::nullopt;
    return agents_[agent].cell;
  }
  int32_t gridColumns() const override { return model_.grid.cols; }
  bool event(uint32_t id) const override;
  const std::vector<CellIndex>& trajectory() const { return trajectory_; }

 private:
  struct ActionRun {
    bool started = false;
    uint64_t since = 0;
  };

  void tickOnce();
  void startNextMission();
  void finishPass(bt::Status s);
  void advanceMotion();
  // `limits`: whether the current move's phase limits apply (not at the
  // push that starts a G F cycle again: the solver checks that push in every
  // phase it may lead to, WinningRegion.cpp's run()).
  void startMove(int dir, bool limits = true);
  // In a world with agents: the robot's step to `to` (its own cell: it
  // waits one step) and, in step with it, each agent's answer, drawn from
  // the plan's game (the seed chooses uniformly among the answers its rule
  // allows).
  // With worst slides (setWorstSlides), the agent answers with the state
  // of highest rank in leg `leg` instead.
  void startAgentStep(AgentPlan& plan, CellIndex to, std::optional<size_t> leg);
  bool shieldAllows(CellIndex from, int dir, bool limits = true) const;
  // At a G F cycle's end (`cycleEnd`) the push follows what runs next: the
  // cycle's first move, or without one the guards of held places
  // (`next`, worstLayerOf), as the solver plays it.
  void enforceResponses(bool movedThisTick, bool cycleEnd = false, const std::vector<const Attractor*>& next = {});
  // Every next-step response due now is answered if the robot stays put.
  bool stayingAnswersResponses() const;
  void applyEffects(const GroundAction& a);
  void emitDone(MissionRecord& m, const char* why);
  // Ends the running mission without success: halts what it was doing,
  // writes `failed` (or `cancelled`) with the reason, frees the robot.
  void stopActive(MissionRecord::Status status, const Failure& why, bool afterChange);
  // Why the action being halted now fails: halt_cause_ when the executor
  // halts (a re-plan, a mission's stop, another action), else what made
  // the engine's last tick pass it by (a pending reaction, the condition
  // or action that decided, bt::Engine::decider).
  Failure haltCause() const;
  // Reaction r's answer took over: the halt's failure.
  Failure reactionFirst(size_t r) const;
  // The reaction whose answer runs `action` now: the first pending one (the
  // root ticks them in order) with the action among its steps, if any.
  std::optional<size_t> reactionRunning(uint32_t action) const;
  // Reaction r's q and s (with a re-plan waiting, the re-plan's cells),
  // and whether a trigger waits for its answer (ReactionLatch::unanswered).
  const MissionSpec::Item& reactionItem(size_t r) const;
  const StateFormula& reactionTrigger(size_t r) const;
  const StateFormula& reactionAnswer(size_t r) const;
  bool reactionUnanswered() const;
  bool reactionOwedNow() const;
  bool reactionRisingNow() const;
  // Builds the engine for the running mission's current tree.
  void buildEngine();
  void haltAll();
  void noteWitnessed();
  // G (q -> G s) solved in two phases: note a q that holds now
  // (MissionRecord::triggered), read with the plan the next decision takes
  // (a re-plan waiting for the robot's arrival has the world's new cells);
  // the phase the strategy comes from.
  void notePersist();
  void notePersist(const MissionSpec& spec);   // with these items' q
  // The decision point's group closes: note the next-step responses now
  // owed (MissionRecord::due).
  void noteDue();
  const WinningResult& phase() const;
  const Attractor* strategyFor(uint32_t action) const;
  void say(const std::string& line);
  std::string robotName() const;
  std::string cellText(CellIndex c) const;
  check::GridCell gridCell(CellIndex c) const;
  void traceObjectAt(uint32_t object, CellIndex cell, bool value);
  void traceAction(const GroundAction& a, const char* status, bool halted = false, const Failure* why = nullptr);

  // bt::Host
  bool condition(uint32_t id) override;
  bt::Status action(uint32_t id, bool fresh) override;
  void halt(uint32_t id) override;

  const Model& model_;
  Symbols& symbols_;
  TraceWriter& trace_;
  std::ostream& out_;
  std::mt19937_64 rng_;
  bool worst_slides_ = false;
  const world::GridWorld* world_ = nullptr;
  const Game* game_ = nullptr;

  uint64_t now_ = 0;
  CellIndex robot_cell_ = 0;
  bool robot_placed_ = false;
  bool moving_ = false;
  CellIndex move_to_ = 0;
  Eigen::Vector2d pose_{0, 0}, move_from_{0, 0}, move_target_{0, 0};
  double move_length_ = 0, move_done_ = 0;
  std::vector<CellIndex> trajectory_;
  std::vector<std::optional<CellIndex>> objects_;
  std::vector<uint8_t> facts_;
  std::vector<uint8_t> inputs_;
  std::vector<uint32_t> events_now_;
  std::vector<std::tuple<uint64_t, uint32_t, bool>> scheduled_;   // sorted by tick, then order given

  std::deque<MissionRecord*> queue_;
  MissionRecord* active_ = nullptr;
  std::unique_ptr<bt::Engine> engine_;
  std::vector<ActionRun> runs_;
  struct ReactionLatch {
    bool previous = false;     // q at the previous tick
    bool owed = false;         // q held since the last answer
    bool wasPending = false;
    bool hold = false;         // answered since the main tree last made progress
    // A trigger (q rising, as the checker counts them) that s has not
    // answered yet: a mission of F goals does not end while one is.
    bool unanswered = false;
    // q rose by the effects of the last tick itself (after the tree read
    // it): the next tick takes it as rising even if q is over by then (an
    // event lasts one observation).
    bool lateRise = false;
  };
  std::vector<ReactionLatch> latches_;
  std::optional<bt::NodeId> main_node_;   // the SequenceWithMemory of the F and G F goals
  int current_motion_ = -1;          // the motion action that chose the last move
  uint64_t cycles_this_run_ = 0;
  bool give_way_ = false;   // a G F mission owes the queue its place once its triggers are answered
  uint64_t effects_tick_ = UINT64_MAX;   // the last tick whose state changed: an action's effects, an arrival, an input, a statement
  bool collided_ = false;
  std::string collided_with_;   // what the robot touched
  // The environment's agents (Model::agents), moving in step with the robot.
  struct AgentRun {
    bool placed = false;
    CellIndex cell = 0, next = 0;
    uint32_t phase = 0;
    Eigen::Vector2d pose{0, 0}, from{0, 0}, to{0, 0};
    std::vector<CellIndex> trajectory;
  };
  std::vector<AgentRun> agents_;
  bool agent_step_ = false;     // the current move (or wait) is a step of the product game
  bool waiting_ = false;        // ... in which the robot stays
  bool hold_step_ = false;      // ... that holdCell chose (no action runs it)
  std::optional<Failure> halt_cause_;   // set around the executor's own halts
  bool trace_nodes_ = false;
  NodeTrace node_trace_;
};

}  // namespace btsynth::interp
