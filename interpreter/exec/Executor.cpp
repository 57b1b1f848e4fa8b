// SPDX-License-Identifier: GPL-3.0-or-later
#include "interpreter/exec/Executor.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <map>
#include <utility>

#include "interpreter/model/SimTime.h"
#include "interpreter/winning/Fixpoints.h"
#include "world/CollisionScene.h"

namespace btsynth::interp {

namespace {

// "[   12.3 s] ", the console's time column.
std::string timeText(uint64_t ticks) {
  const std::string s = SimTime::ofTicks(ticks).number();
  return "[" + std::string(s.size() < 7 ? 7 - s.size() : 0, ' ') + s + " s] ";
}

}  // namespace

const char* missionStatusName(MissionRecord::Status s) {
  switch (s) {
    case MissionRecord::Status::Unrealizable: return "unrealizable";
    case MissionRecord::Status::Queued: return "queued";
    case MissionRecord::Status::Running: return "running";
    case MissionRecord::Status::Done: return "done";
    case MissionRecord::Status::Failed: return "failed";
    case MissionRecord::Status::Cancelled: return "cancelled";
  }
  return "?";
}

const char* runEndReason(const RunOutcome& r, const RunLimit& limit) {
  if (r.cancelled) return "interrupted";
  if (r.capped) return "cap";
  return limit.kind == RunLimit::Kind::UntilDone ? "done" : "amount";
}

Executor::Executor(const Model& model, Symbols& symbols, TraceWriter& trace, std::ostream& out,
                   uint64_t seed)
    : model_(model), symbols_(symbols), trace_(trace), out_(out), rng_(seed) {}

Executor::~Executor() = default;

void Executor::setWorld(const world::GridWorld* world, const Game* game) {
  world_ = world;
  game_ = game;
}

std::string Executor::robotName() const { return model_.robot ? model_.robot->name : "?"; }
std::string Executor::cellText(CellIndex c) const { return cellName(model_.grid, c); }

void Executor::say(const std::string& line) { out_ << timeText(now_) << line << '\n'; }

void Executor::traceObjectAt(uint32_t object, CellIndex cell, bool value) {
  trace_.fact(time(), {"at(" + symbols_.objects.name(object) + ", " + cellText(cell) + ")", value});
}

void Executor::traceAction(const GroundAction& a, const char* status, bool halted, const Failure* why) {
  trace_.action(time(), {robotName(), a.label, status, halted, why ? failureCodeName(why->code) : "",
                         why ? why->reason : ""});
}

check::GridCell Executor::gridCell(CellIndex c) const { return TraceWriter::gridCell(model_.grid.cell(c)); }

void Executor::placeRobot(CellIndex cell) {
  robot_cell_ = cell;
  robot_placed_ = true;
  moving_ = false;
  if (world_) pose_ = world_->cellCentre(cell);
  trajectory_.assign(1, cell);
  trace_.cell(time(), {robotName(), gridCell(cell)});
}

void Executor::placeAgent(size_t agent, CellIndex cell) {
  if (agents_.size() <= agent) agents_.resize(agent + 1);
  AgentRun& a = agents_[agent];
  a.placed = true;
  a.cell = a.next = cell;
  a.phase = 0;
  if (world_) a.pose = a.from = a.to = world_->cellCentre(cell);
  a.trajectory.assign(1, cell);
  trace_.cell(time(), {"", gridCell(cell), model_.agents.at(agent).name});
}

AgentState Executor::agentState() const {
  if (agents_.empty() || !agents_.front().placed) return {};
  return {uint32_t(agents_.front().cell), agents_.front().phase};
}

void Executor::startAgentStep(AgentPlan& plan, CellIndex to, std::optional<size_t> leg) {
  const CellIndex from = robot_cell_;
  if (to == from) {
    // A wait: the step lasts as long as a move to a side neighbour.
    waiting_ = true;
    moving_ = true;
    move_to_ = from;
    move_from_ = move_target_ = world_->cellCentre(from);
    move_length_ = model_.grid.cellSize;
    move_done_ = 0;
  } else {
    int dir = -1;
    const uint8_t mask = game_->moveMask(from);
    for (int d = 0; d < game_->directions() && dir < 0; ++d)
      if ((mask & (1u << d)) && game_->step(from, d) == to) dir = d;
    assert(dir >= 0 && "the product game's moves are the world's");
    waiting_ = false;
    startMove(dir);
  }
  agent_step_ = true;
  AgentRun& a = agents_.front();
  const AgentState before = agentState();
  const std::vector<uint32_t> answers = plan.answers(before, uint32_t(to));
  a.next = answers.size() == 1 ? answers.front() : answers[rng_() % answers.size()];
  if (worst_slides_ && leg) {
    std::optional<uint32_t> worst;
    for (uint32_t c : answers) {
      const uint32_t r = plan.rank(*leg, uint32_t(to), {c, plan.nextPhase(before.phase)});
      if (!worst || r > *worst) {
        worst = r;
        a.next = c;
      }
    }
  }
  a.from = world_->cellCentre(a.cell);
  a.to = world_->cellCentre(a.next);
}

void Executor::placeObject(uint32_t object, CellIndex cell) {
  if (objects_.size() <= object) objects_.resize(object + 1);
  objects_[object] = cell;
  traceObjectAt(object, cell, true);
}

namespace {
// The state the step in progress ends in (Executor::holdsOnArrival).
struct Arrival final : WorldView {
  const Executor& now;
  explicit Arrival(const Executor& n) : now(n) {}
  CellIndex robotCell() const override { return now.restCell(); }
  std::optional<CellIndex> objectCell(uint32_t o) const override { return now.objectCell(o); }
  bool fact(uint32_t id) const override { return now.fact(id); }
  bool event(uint32_t id) const override { return now.event(id); }
  bool input(uint32_t id) const override { return now.input(id); }
  std::optional<CellIndex> agentCell(uint32_t agent) const override {
    if (!now.agentCell(agent)) return std::nullopt;
    return now.agentNext(agent);
  }
  int32_t gridColumns() const override { return now.gridColumns(); }
};
}  // namespace

bool Executor::holdsOnArrival(const StateFormula& f) const { return f.eval(Arrival(*this)); }
bool Executor::mayHoldOnArrival(const StateFormula& f) const { return f.mayHoldForSomeInputs(Arrival(*this)); }

void Executor::unplaceObject(uint32_t object) {
  if (object >= objects_.size() || !objects_[object]) return;
  traceObjectAt(object, *objects_[object], false);
  objects_[object].reset();
}

void Executor::moveObject(uint32_t object, CellIndex cell) {
  unplaceObject(object);
  placeObject(object, cell);
}

void Executor::setFact(uint32_t id, bool value) {
  if (facts_.size() <= id) facts_.resize(symbols_.facts.size() > id ? symbols_.facts.size() : id + 1, 0);
  if (bool(facts_[id]) == value) return;
  facts_[id] = value;
  trace_.fact(time(), {symbols_.facts.name(id), value});
}

void Executor::setInput(uint32_t id, bool value) {
  if (inputs_.size() <= id) inputs_.resize(id + 1, 0);
  if (bool(inputs_[id]) == value) return;
  inputs_[id] = value;
  noteStateChange();
  trace_.input(time(), {symbols_.inputs.name(id), value});
}

void Executor::scheduleInput(uint64_t tick, uint32_t input, bool value) {
  auto it = std::upper_bound(scheduled_.begin(), scheduled_.end(), tick,
                             [](uint64_t t, const auto& e) { return t < std::get<0>(e); });
  scheduled_.insert(it, {tick, input, value});
}

std::optional<CellIndex> Executor::objectCell(uint32_t object) const {
  return object < objects_.size() ? objects_[object] : std::nullopt;
}

bool Executor::event(uint32_t id) const {
  return std::find(events_now_.begin(), events_now_.end(), id) != events_now_.end();
}

PlanState Executor::currentPrediction(size_t objectCount) const {
  PlanState s;
  s.robot = CellSet::single(restCell());
  s.robotTerm = model_.grid.cell(restCell());
  s.objects.resize(objectCount);
  for (size_t i = 0; i < objectCount && i < objects_.size(); ++i) {
    if (!objects_[i]) continue;
    s.objects[i] = {true, CellSet::single(*objects_[i]), Term(model_.grid.cell(*objects_[i]))};
  }
  for (size_t i = 0; i < facts_.size(); ++i)
    if (facts_[i]) s.facts.insert(static_cast<uint32_t>(i));
  return s;
}

void Executor::enqueue(MissionRecord* m) { queue_.push_back(m); }

void Executor::dequeue(MissionRecord* m) {
  queue_.erase(std::remove(queue_.begin(), queue_.end(), m), queue_.end());
}

// ---- Missions ---------------------------------------------------------------

void Executor::startNextMission() {
  MissionRecord* next = queue_.front();
  if (beforeStart) {
    const StartCheck c = beforeStart(*next);
    if (c == StartCheck::NotNow) return;   // Ctrl-C: it stays first in the queue
    if (c == StartCheck::Failed) {
      queue_.pop_front();
      say(next->name + " FAILED before it started: " + next->failure);
      return;
    }
  }
  active_ = queue_.front();
  queue_.pop_front();
  active_->status = MissionRecord::Status::Running;
  active_->startTick = now_;
  trace_.start(time(), {active_->name});
  say(active_->name + " starts");
  active_->witnessed.assign(active_->classified.conjuncts.size(), 0);
  active_->triggered.assign(active_->classified.conjuncts.size(), 0);
  active_->due.assign(active_->classified.conjuncts.size(), 0);
  // The window's first observation is the state after this tick's lines,
  // but the tree reads the state before them: an action's effects wait for
  // the next tick, so what the tree saw at the start is observed (found in
  // review: `F !a & F c` ended VIOLATED, Seta() hid !a from the start).
  effects_tick_ = now_;
  latches_.assign(active_->synth.reactions.size(), {});
  buildEngine();
}

void Executor::buildEngine() {
  runs_.assign(active_->synth.plan.actions.size(), {});
  current_motion_ = -1;
  engine_.reset();
  if (active_->synth.tree.size() == 0) {
    // Only G conjuncts: nothing to do but stay, which the winning set allows.
    emitDone(*active_, "done");
    return;
  }
  main_node_.reset();
  for (bt::NodeId n = 0; n < active_->synth.tree.size(); ++n)
    if (active_->synth.tree.node(n).kind == bt::NodeKind::SequenceWithMemory) { main_node_ = n; break; }
  engine_ = std::make_unique<bt::Engine>(active_->synth.tree, static_cast<bt::Host&>(*this), active_->synth.oneTimeFlags,
                                         active_->synth.reactions.size());
  if (trace_nodes_) trace_.tree(time(), node_trace_.begin(active_->name, active_->synth.tree));
}

void Executor::haltAll() {
  if (!active_) return;
  for (size_t id = 0; id < runs_.size(); ++id)
    if (runs_[id].started) halt(static_cast<uint32_t>(id));
}

void Executor::stopActive(MissionRecord::Status status, const Failure& why, bool afterChange) {
  MissionRecord& m = *active_;
  const bool cancelled = status == MissionRecord::Status::Cancelled;
  halt_cause_ = Failure{FailureCode::MissionStopped, m.name + (cancelled ? " is cancelled" : " failed")};
  haltAll();
  halt_cause_.reset();
  const std::string& reason = why.reason;
  m.status = status;
  m.failure = reason;
  m.failureCode = why.code;
  m.endTick = now_;
  m.pending.reset();
  trace_.stop(time(), {m.name, reason, cancelled, afterChange, failureCodeName(why.code)});
  say(m.name + (cancelled ? std::string(" is cancelled") : " FAILED: " + reason) + "; " + robotName() +
      " stops at " + cellText(robot_cell_));
  active_ = nullptr;
  give_way_ = false;
  engine_.reset();
}

void Executor::settle() {
  if (!active_ || moving_) return;
  MissionRecord& m = *active_;
  if (m.status == MissionRecord::Status::Cancelled) {
    stopActive(MissionRecord::Status::Cancelled, {FailureCode::Cancelled, "cancelled"}, true);
    return;
  }
  if (!m.pending) return;
  std::unique_ptr<PendingPlan> p = std::move(m.pending);
  if (!p->realizable) {
    stopActive(MissionRecord::Status::Failed,
               {FailureCode::UnrealizableAfterChange, "unrealizable after " + p->cause + ": " + p->reason}, true);
    return;
  }
  // With an agent the plan was checked from where the agent stood when the
  // change was made; it has moved since (the robot was between cells): the
  // plan is taken only if it wins from here, with the agent where it is now.
  if (p->winning.agentPlan && !p->winning.agentPlan->wins(uint32_t(robot_cell_), agentState())) {
    stopActive(MissionRecord::Status::Failed,
               {FailureCode::UnrealizableAfterChange,
                "unrealizable after " + p->cause + ": from " + cellText(robot_cell_) + " with " +
                    model_.agents.front().name + " at " + cellText(CellIndex(agentState().cell)) +
                    ", where the change took effect, the agent can keep the robot from its goals"},
               true);
    return;
  }
  halt_cause_ = Failure{FailureCode::Replanned, "re-planned after " + p->cause};
  haltAll();
  halt_cause_.reset();
  // Reactions keep what they owe across the swap (matched by conjunct):
  // a trigger seen before the change is still answered after it.
  struct Carried {
    ReactionLatch latch;
    bool pending = false;
  };
  std::map<size_t, Carried> carried;
  for (size_t r = 0; r < m.synth.reactions.size() && r < latches_.size(); ++r)
    carried[m.spec.items[m.synth.reactions[r].item].conjunct] =
        Carried{latches_[r], engine_ && engine_->pending(uint32_t(r))};
  m.adopt(std::move(*p));
  ++m.replans;
  latches_.assign(m.synth.reactions.size(), {});
  buildEngine();
  if (!engine_) return;
  for (size_t r = 0; r < m.synth.reactions.size(); ++r) {
    auto it = carried.find(m.spec.items[m.synth.reactions[r].item].conjunct);
    if (it == carried.end()) continue;
    latches_[r] = it->second.latch;
    if (it->second.pending) {
      engine_->trigger(uint32_t(r));
      latches_[r].wasPending = true;
    }
  }
}

const WinningResult& Executor::phase() const {
  const WinningResult& w = active_->winning;
  if (w.laterPhases.empty()) return w;
  uint32_t held = 0;
  for (size_t k = 0; k < w.persistItems.size(); ++k) {
    const size_t conjunct = active_->spec.items[w.persistItems[k]].conjunct;
    if (conjunct < active_->triggered.size() && active_->triggered[conjunct]) held |= uint32_t(1) << k;
  }
  return w.phaseAfter(held);
}

const Attractor* Executor::strategyFor(uint32_t action) const {
  const WinningResult& w = phase();
  auto it = w.attractorOf.find(action);
  return it == w.attractorOf.end() ? nullptr : &w.attractors[it->second];
}

void Executor::notePersist() {
  if (active_) notePersist(active_->pending ? active_->pending->spec : active_->spec);
}

void Executor::notePersist(const MissionSpec& spec) {
  if (!active_) return;
  MissionRecord& m = *active_;
  for (const auto& item : spec.items)
    if (item.kind == lang::ConjunctKind::PersistResponse && item.conjunct < m.triggered.size() &&
        !m.triggered[item.conjunct] && item.trigger.eval(*this))
      m.triggered[item.conjunct] = 1;
}

void Executor::noteDue() {
  MissionRecord& m = *active_;
  std::fill(m.due.begin(), m.due.end(), 0);
  for (const auto& item : m.spec.items)
    if (item.kind == lang::ConjunctKind::NextResponse && item.conjunct < m.due.size() && item.trigger.eval(*this))
      m.due[item.conjunct] = 1;
}

void Executor::noteWitnessed() {
  if (!active_) return;
  notePersist();
  MissionRecord& m = *active_;
  for (const auto& item : m.spec.items)
    if (item.kind == lang::ConjunctKind::Reach && item.conjunct < m.witnessed.size() &&
        !m.witnessed[item.conjunct] && item.body.eval(*this))
      m.witnessed[item.conjunct] = 1;
}

void Executor::emitDone(MissionRecord& m, const char* why) {
  m.status = MissionRecord::Status::Done;
  m.endTick = now_;
  trace_.done(time(), {m.name, int64_t(m.cycles)});
  say(m.name + " " + why + (m.recurring() ? " after " + std::to_string(m.cycles) +
                                                 (m.cycles == 1 ? " cycle" : " cycles")
                                           : std::string()));
  if (active_ == &m) {
    active_ = nullptr;
    engine_.reset();
  }
  give_way_ = false;
}

void Executor::finishPass(bt::Status s) {
  MissionRecord& m = *active_;
  if (s == bt::Status::Failure) {
    // Never for a mission that the winning set called realizable: the
    // session property test looks for `failed` lines with no change behind.
    trace_.error(time(), {m.name + " failed: its tree returned failure"});
    stopActive(MissionRecord::Status::Failed, {FailureCode::TreeFailed, "its tree returned failure"}, false);
    return;
  }
  if (!m.hasGoals()) {
    // Only reactions: it runs until another mission needs the robot.
    if (!queue_.empty() && !reactionUnanswered()) emitDone(m, "gives way");
    return;
  }
  if (!m.recurring()) {
    emitDone(m, "done");
    return;
  }
  ++m.cycles;
  ++cycles_this_run_;
  say(m.name + " completes cycle " + std::to_string(m.cycles));
  // Not while a trigger waits for its answer (found in review: a patrol
  // gave way with `G (Q -> F g3)` just triggered at the cycle's end): then
  // at the first tick at rest where every trigger is answered (a cycle that
  // ends in Q would trigger again at each end).
  if (queue_.empty()) return;
  if (!reactionUnanswered()) emitDone(m, "gives way");
  else give_way_ = true;   // at the first tick at rest with every trigger answered (tickOnce)
}

// A trigger comes at this observation (q holds, and did not at the last
// tick): the patrol must not give way before it is noted (found in review:
// it gave way on arriving in Q).
bool Executor::reactionRisingNow() const {
  for (size_t r = 0; r < latches_.size() && r < active_->synth.reactions.size(); ++r)
    if (!latches_[r].previous && reactionTrigger(r).eval(*this)) return true;
  return false;
}

// As reactionUnanswered, with a trigger whose answer holds at this
// observation counted as answered: the answer's last move may have ended
// at this tick, before the tree (found in review: a patrol whose every
// cycle end raises the trigger, `GF B & G (B -> F A)`, never gave way, as
// its tree started the next leg at the very tick the answer ended).
bool Executor::reactionOwedNow() const {
  for (size_t r = 0; r < latches_.size() && r < active_->synth.reactions.size(); ++r)
    if (latches_[r].unanswered && !reactionAnswer(r).eval(*this)) return true;
  return false;
}

bool Executor::reactionUnanswered() const {
  for (const ReactionLatch& l : latches_)
    if (l.unanswered) return true;
  return false;
}

// The reaction's q and s as the world is now: while a re-plan waits for
// the robot's arrival, the re-plan's (a redefined region's new cells).
const MissionSpec::Item& Executor::reactionItem(size_t r) const {
  const MissionSpec::Item& item = active_->spec.items[active_->synth.reactions[r].item];
  if (active_->pending)
    for (const auto& p : active_->pending->spec.items)
      if (p.conjunct == item.conjunct) return p;
  return item;
}

const StateFormula& Executor::reactionTrigger(size_t r) const {
  if (active_->pending) return reactionItem(r).trigger;
  return active_->synth.plan.conditions[active_->synth.reactions[r].trigger];
}

const StateFormula& Executor::reactionAnswer(size_t r) const { return reactionItem(r).body; }

// ---- The tick ---------------------------------------------------------------

void Executor::tickOnce() {
  events_now_.clear();
  while (!scheduled_.empty() && std::get<0>(scheduled_.front()) <= now_) {
    auto [t, input, value] = scheduled_.front();
    scheduled_.erase(scheduled_.begin());
    setInput(input, value);
  }
  settle();
  // A queued mission starts with the robot at rest: the one before may end
  // while a move it started is in flight (a next-step response's push at
  // its last tick), and a tree ticked mid-move took the departed cell for
  // where the robot is (found by the session property test: a goal
  // "witnessed" in transit, the next action's precondition gone on arrival,
  // the tree failed).
  // A mission of reactions only gives way the same way whenever another
  // is queued: its tree may never return success, as a q that stays true
  // triggers its answer again at every rest (found in review: `G (Q -> F
  // B) & G (!A -> F Q)` shuttled between Q and B for ever, F A queued).
  if (active_ && !active_->hasGoals() && !queue_.empty() && engine_) give_way_ = true;
  if (active_ && give_way_ && !moving_ && !reactionOwedNow() && !reactionRisingNow()) emitDone(*active_, "gives way");
  if (!active_ && !queue_.empty() && !moving_) startNextMission();
  // The mission deciding at this tick (the robot at rest: a decision point).
  const MissionRecord* deciding = active_ && engine_ && !moving_ ? active_ : nullptr;
  if (active_ && engine_) {
    // Reactions G (q -> F s). A rising q triggers at once, unless this
    // reaction has answered since the main tree last made progress (a goal
    // succeeded): then, as while q stays true after an answer, the next
    // answer is owed and waits for that progress. Every q is answered
    // eventually, and the patrol is not starved: a trigger that comes back
    // before the interrupted leg ends (an alarm pulsed every 2 s, a region
    // trigger on the resumed leg's own way) kept it from ever ending (found
    // in review: `G (alarm -> F B) & GF P` on a 1 by 3 line, P never
    // reached again). The trigger is then answered from where the leg
    // ends, a cell the solver's walk covers (reactionsFixpoint). A mission
    // of F goals waits the same way (an alarm pulsed faster than its leg
    // left F P open for ever); a trigger still unanswered when its last
    // goal succeeds keeps it running until answered (below).
    const size_t nr = active_->synth.reactions.size();
    const uint32_t mainBefore = main_node_ ? engine_->cursor(*main_node_) : 0;
    std::vector<uint8_t> q(nr, 0), rose(nr, 0);
    for (size_t r = 0; r < nr; ++r) {
      q[r] = reactionTrigger(r).eval(*this);
      ReactionLatch& l = latches_[r];
      // An event raised by the last tick's action is over now, but it was
      // a trigger (found in review: GF ring & G (ring -> F P) never
      // answered the ring that Ring() made at each cycle's end).
      const bool late = std::exchange(l.lateRise, false);
      const bool qr = q[r] || late;
      rose[r] = late || (q[r] && !l.previous);
      // Without goals (reactions only) there is no leg to wait for, and a
      // q that merely stays true owes nothing more (a rise is answered
      // once: docs/semantics.md): answering it again at every tick made
      // two reactions halt each other for ever (found in review:
      // G (!A -> F S) & G (S -> F (P | A)) never reached P).
      if (qr && rose[r] && !l.hold) engine_->trigger(uint32_t(r));
      else if (qr && (rose[r] || main_node_)) l.owed = true;
      l.previous = q[r];
    }
    // A change has been made and its plan waits for the robot's arrival at
    // a cell centre (settle): until then the tree in force was planned for
    // the world before the change (a redefined region's old cells) and
    // decides nothing — no condition completes a goal or answers a
    // reaction, nothing is noted as witnessed. Triggers are latched above
    // and carried into the new plan. (Found by the session property test:
    // a reaction "answered" in a region's old cells, the checker judging
    // the new ones.) The robot only finishes its move.
    // A hold step in progress (below) is the cycle's wait: the tree decides
    // again when it ends, not at every tick of it (each would count a cycle).
    const bool stale = (active_->pending && moving_) || (hold_step_ && moving_);
    // A trigger (q rising) is noted at every tick, stale or not (found in
    // review: a region change moved q onto the cell the robot was leaving,
    // the trigger came during the stale move and the last goal's success
    // at arrival ended the mission with it unanswered).
    // (The answer is read after the tree's tick, below: its effects are
    // part of this observation; a stale tick has none.)
    for (size_t r = 0; r < nr; ++r) {
      if (rose[r]) latches_[r].unanswered = true;
      if (stale && reactionAnswer(r).eval(*this)) latches_[r].unanswered = false;
    }
    const bool atRest = !moving_;
    // q now: the strategy of the right phase decides this tick. Also while
    // the tree is stale: q held at this observation whatever the tree does
    // (found in review: a q raised during a move with a re-plan waiting was
    // never noted, and the re-plan let s go).
    notePersist();
    bt::Status s = stale ? bt::Status::Running : engine_->tick();
    if (trace_nodes_ && !stale)
      if (check::NodesEvent e = node_trace_.changes(*engine_); !e.set.empty()) trace_.nodes(time(), e);
    if (active_ && engine_ && !stale) {
      const bool mainProgressed =
          main_node_ && (engine_->cursor(*main_node_) != mainBefore || s == bt::Status::Success);
      for (size_t r = 0; r < nr; ++r) {
        ReactionLatch& l = latches_[r];
        if (!engine_->pending(uint32_t(r)) && l.wasPending) {   // answered now
          l.owed = false;
          l.hold = true;
        }
        // Without goals, what a reaction that has answered waits for is
        // the other answers under way: its next rise is answered once none
        // is pending (found in review: G (!A -> F A) & G (!B -> F B) on a
        // line halted MoveTo(B) each time it left A, for ever; now the
        // answers take turns).
        bool progressed = mainProgressed;
        if (!main_node_) {
          progressed = true;
          for (size_t o = 0; o < nr; ++o) progressed = progressed && (o == r || !engine_->pending(uint32_t(o)));
        }
        if (progressed) l.hold = false;
        if (l.owed && progressed) {
          engine_->trigger(uint32_t(r));
          l.owed = false;
        }
        l.wasPending = engine_->pending(uint32_t(r));
      }
      // A mission of F goals whose last goal succeeded now, with a trigger
      // unanswered (raised while its answer waited for this progress), is
      // not done: the next ticks answer it (the reaction comes first in the
      // root), and the goals, remembered by their OneTime flags, succeed
      // again at once (found by review's fuzz without this: `G (alarm ->
      // F B1) & F T1` VIOLATED, an alarm raised on the last leg never
      // answered). Only a trigger the checker counts, q rising with s not
      // holding since: a q that merely stays true is answered already, and
      // waiting for it made missions with two reactions to a held alarm
      // shuttle between their answers for ever (found in review).
      // A q raised by this tick's own effects (an action's fact) is a
      // trigger of this time's observation: noted now, for the mission may
      // end at this very tick (found in review: `G (door -> F g2) & F door`
      // ended as Open() succeeded, door never answered); the next tick
      // triggers the reaction as usual.
      for (size_t r = 0; r < nr; ++r) {
        ReactionLatch& l = latches_[r];
        // `previous` is q as this observation has it, after the tick's
        // effects: a q they make false rises again at the next tick
        // (found in review: G (!ring -> F P) beside Ring(), whose event
        // made !ring fall for one observation, was never answered).
        const bool now = reactionTrigger(r).eval(*this);
        if (!q[r] && now) l.unanswered = l.lateRise = true;
        l.previous = now;
        if (reactionAnswer(r).eval(*this)) l.unanswered = false;
      }
      if (s == bt::Status::Success && !active_->recurring())
        for (size_t r = 0; r < nr; ++r)
          if (latches_[r].unanswered) {
            if (!engine_->pending(uint32_t(r))) engine_->trigger(uint32_t(r));
            s = bt::Status::Running;
          }
    }
    if (active_ && atRest) {
      // A pass that ends now starts again (a G F cycle) at the next tick with
      // the cycle's first move: a push the shield makes now must follow that
      // move's strategy, not the finished leg's (found by ExactGame's long
      // mode: the push left the next leg's attractor).
      std::vector<const Attractor*> next;
      const bool cycleEnd = s == bt::Status::Success && active_->recurring();
      if (cycleEnd) {
        if (auto first = active_->synth.firstCycleMove()) next.push_back(strategyFor(*first));
        else
          for (uint32_t guard : active_->synth.plan.standby) next.push_back(strategyFor(guard));
        std::erase(next, nullptr);
      }
      enforceResponses(moving_, cycleEnd, next);
    }
    if (!stale) noteWitnessed();
    if (s != bt::Status::Running && active_) finishPass(s);
    // With an agent the world does not wait: a tick at rest on which the
    // tree started no step (a G F cycle just ended) is a step in which the
    // robot keeps to the cycle's region while the agent moves.
    if (active_ && !moving_ && active_->recurring())
      if (AgentPlan* plan = phase().agentPlan.get())
        if (auto to = plan->holdCell(uint32_t(robot_cell_), agentState())) {
          startAgentStep(*plan, CellIndex(*to), plan->cycleLeg());
          hold_step_ = true;
        }
  }
  // The lines of this time are written (the changes made at it came before
  // this tick): at a decision point the next-step responses whose q holds
  // are owed at the next one.
  if (deciding && deciding == active_) noteDue();
  // The physics of this tick: the robot moves from now to now + 0.1 s.
  ++now_;
  if (moving_) {
    advanceMotion();
    // Arrived at a cell centre: a decision point, where a stop or a new
    // plan asked for by a change takes effect (before any statement that
    // may follow at this time). The tree reads the arrival at this time's
    // tick: an action's effects then wait a tick, or this instant's
    // observation would never show the state it read (found in review:
    // `F (T & !a) & F a`, Seta() at the arrival in T, F (T & !a) VIOLATED).
    if (!moving_) {
      noteStateChange();
      settle();
    }
  }
}

RunOutcome Executor::run(const RunLimit& limit, const std::atomic<bool>& cancel, uint64_t tickCap) {
  RunOutcome r;
  cycles_this_run_ = 0;
  const MissionRecord* first = active_ ? active_ : (queue_.empty() ? nullptr : queue_.front());
  const uint64_t firstCycles = first ? first->cycles : 0;
  for (;;) {
    if (limit.kind == RunLimit::Kind::Ticks && r.ticks >= limit.amount) break;
    if (limit.kind == RunLimit::Kind::Cycles && cycles_this_run_ >= limit.amount) break;
    if (limit.kind == RunLimit::Kind::Cycles && !active_ && queue_.empty()) break;   // nothing left to cycle
    if (limit.kind == RunLimit::Kind::UntilDone) {
      // Done when nothing is queued and the running mission (if any) has
      // finished a full cycle since this run began, or only waits for
      // triggers that nothing scheduled will raise.
      if (queue_.empty()) {
        if (!active_) break;
        // A G F mission that started during this run has cycles counted from 0.
        if (active_->recurring() && active_->cycles > (active_ == first ? firstCycles : 0)) break;
        if (!active_->hasGoals() && scheduled_.empty() && !moving_) {
          bool pending = false;
          for (size_t i = 0; i < active_->synth.reactions.size(); ++i) pending |= engine_ && engine_->pending(uint32_t(i));
          if (!pending && r.ticks > 0) break;
        }
      }
    }
    if (r.ticks >= tickCap) { r.capped = true; break; }
    if (cancel.load(std::memory_order_relaxed)) { r.cancelled = true; break; }
    tickOnce();
    ++r.ticks;
    if (afterTick) afterTick();
    if (onProgress && (r.ticks & 4095) == 0) onProgress(r.ticks);
  }
  // A cancelled or bounded run may stop mid-move; the robot finishes the
  // move at the next run, never teleports.
  trace_.end(time(), {runEndReason(r, limit), int64_t(r.ticks)});
  return r;
}

// ---- Leaves -------------------------------------------------------------------

bool Executor::condition(uint32_t id) { return active_->synth.plan.conditions[id].eval(*this); }

bt::Status Executor::action(uint32_t id, bool fresh) {
  const GroundAction& a = active_->synth.plan.actions[id];
  ActionRun& run = runs_[id];
  if (collided_) {
    collided_ = false;
    run.started = false;
    const Failure why{FailureCode::Collision, "the robot touched " + collided_with_};
    traceAction(a, "failure", false, &why);
    say(a.label + " fails: " + why.reason);
    return bt::Status::Failure;
  }
  if (moving_) return bt::Status::Running;   // an action starts only at a cell centre
  if (!run.started) {
    // One robot does one action at a time: whatever it was doing has been
    // pre-empted (the engine's own sweep would notice only after this tick).
    // The cause is the new action's branch: a reaction's answer (an action
    // of its steps, and not of the halted one's reaction) comes first.
    const std::optional<size_t> r = reactionRunning(id);
    for (size_t other = 0; other < runs_.size(); ++other) {
      if (other == id || !runs_[other].started) continue;
      halt_cause_ = r && r != reactionRunning(uint32_t(other)) ? reactionFirst(*r)
                                                                : Failure{FailureCode::Preempted, a.label + " runs instead"};
      halt(static_cast<uint32_t>(other));
    }
    halt_cause_.reset();
    run.started = true;
    run.since = now_;
    traceAction(a, "start");
    say(a.label + " starts");
  }
  if (a.isMotion()) {
    if (a.motionTarget->contains(robot_cell_)) {
      run.started = false;
      traceAction(a, "success");
      say(a.label + " succeeds at " + cellText(robot_cell_));
      return bt::Status::Success;
    }
    if (AgentPlan* plan = phase().agentPlan.get()) {
      // With an agent: the leg's rank in the product game decides.
      const std::optional<size_t> leg = plan->legOf(id);
      const std::optional<uint32_t> to = leg ? plan->nextCell(*leg, uint32_t(robot_cell_), agentState()) : std::nullopt;
      if (to) {
        current_motion_ = static_cast<int>(id);
        startAgentStep(*plan, CellIndex(*to), leg);
        return bt::Status::Running;
      }
    }
    const Attractor* attr = phase().agentPlan ? nullptr : strategyFor(id);
    int dir = attr ? strategyMove(*game_, *attr, robot_cell_) : -1;
    if (dir < 0) {
      run.started = false;
      trace_.error(time(), {robotName() + " is outside the winning set of " + a.label});
      const Failure why{FailureCode::LeftWinningSet, "the robot is outside its winning set"};
      traceAction(a, "failure", false, &why);
      say(a.label + " fails: " + why.reason);
      return bt::Status::Failure;
    }
    current_motion_ = static_cast<int>(id);
    startMove(dir);
    return bt::Status::Running;
  }
  // One change of state a tick: the state after a tick's lines is what the
  // checker observes, so a second action's effects in the same tick would
  // hide the first's (found in review: Open() then Close() at one instant,
  // `F door` never observed). The second completes at the next tick; so
  // does one at a tick where the robot arrived or an input or statement
  // changed the state (noteStateChange). An event counts: it holds at its
  // instant's observation only (found in review: Clra() at the instant of
  // Snap()'s image(Q) hid image(Q) & a).
  const bool changesState = !a.factEffects.empty() || !a.objectEffects.empty() || !a.emits.empty();
  if (now_ - run.since < a.durationTicks || (changesState && effects_tick_ == now_)) return bt::Status::Running;
  run.started = false;
  if (changesState) effects_tick_ = now_;
  applyEffects(a);
  traceAction(a, "success");
  say(a.label + " succeeds");
  return bt::Status::Success;
}

void Executor::halt(uint32_t id) {
  ActionRun& run = runs_[id];
  if (!run.started || !active_) return;
  run.started = false;
  const GroundAction& a = active_->synth.plan.actions[id];
  // A move whose goal now holds (the robot arrived) ends in success even
  // though the fallback's condition, not the action, noticed it first.
  if (a.isMotion() && !moving_ && a.motionTarget->contains(robot_cell_)) {
    traceAction(a, "success");
    say(a.label + " succeeds at " + cellText(robot_cell_));
    return;
  }
  const Failure why = haltCause();
  traceAction(a, "failure", /*halted=*/true, &why);
  say(a.label + " is halted: " + why.reason);
}

std::optional<size_t> Executor::reactionRunning(uint32_t action) const {
  const SynthesizedMission& synth = active_->synth;
  for (size_t r = 0; r < synth.reactions.size(); ++r) {
    if (!engine_ || !engine_->pending(uint32_t(r))) continue;
    for (size_t k = synth.reactions[r].steps.begin; k < synth.reactions[r].steps.end; ++k)
      if (synth.plan.steps[k].action == action) return r;
  }
  return std::nullopt;
}

Failure Executor::reactionFirst(size_t r) const {
  return {FailureCode::HaltedByReaction,
          "the reaction " + active_->spec.items[active_->synth.reactions[r].item].text + " comes first"};
}

Failure Executor::haltCause() const {
  if (halt_cause_) return *halt_cause_;
  const SynthesizedMission& synth = active_->synth;
  const Failure tookOver{FailureCode::Preempted, "a higher-priority branch of the tree took over"};
  if (!engine_ || !engine_->halting()) return tookOver;
  // The engine's sweep: what made the last tick pass the action by.
  const bt::Tree& tree = synth.tree;
  const std::optional<bt::NodeId> branch = engine_->decidingBranch(*engine_->halting());
  if (!branch) return tookOver;
  // A reaction's latch that failed in that branch: its answer runs first.
  std::vector<bt::NodeId> work{*branch};
  while (!work.empty()) {
    const bt::NodeId n = work.back();
    work.pop_back();
    if (!engine_->reached(n)) continue;
    if (tree.node(n).kind == bt::NodeKind::NotTriggered && engine_->state(n) == bt::NodeState::Failure)
      return reactionFirst(tree.node(n).payload);
    for (uint32_t i = 0; i < tree.node(n).count; ++i) work.push_back(tree.child(n, i));
  }
  const bt::NodeId leaf = engine_->lastLeaf(*branch);
  const bool holds = engine_->state(leaf) == bt::NodeState::Success;
  switch (tree.node(leaf).kind) {
    case bt::NodeKind::Condition:
      return {FailureCode::ConditionChanged, tree.label(leaf) + (holds ? " now holds" : " no longer holds")};
    case bt::NodeKind::OneTime:
      return {FailureCode::ConditionChanged, "its goal was reached before (" + tree.label(leaf) + ")"};
    case bt::NodeKind::Action:
      return {FailureCode::Preempted, tree.label(leaf) + " runs instead"};
    default: break;
  }
  return tookOver;
}

void Executor::applyEffects(const GroundAction& a) {
  for (const ObjectChange& c : applyObjectEffects(a, robot_cell_, objects_)) traceObjectAt(c.object, c.cell, c.there);
  for (auto [fact, value] : a.factEffects) setFact(fact, value);
  for (uint32_t e : a.emits) {
    events_now_.push_back(e);
    trace_.emit(time(), {symbols_.events.name(e)});
  }
  // The effects may raise a G (q -> G s)'s q: the next move this very tick
  // must come from the second phase.
  notePersist();
}

// ---- Motion -------------------------------------------------------------------

bool Executor::shieldAllows(CellIndex from, int dir, bool limits) const {
  if (!active_) return true;
  const auto& items = active_->spec.items;
  auto endsIn = [&](const CellBits& cells) {
    bool all = true;
    game_->forEachOutcome(from, dir, [&](CellIndex n) { all = all && cells.test(n); });
    return all;
  };
  // A phase of G (q -> G s) whose q reads an input: where q may rise on
  // the way, the move must end where the phase after it wins.
  if (current_motion_ >= 0 && limits) {
    const auto& phaseLimits = phase().firstPhaseLimits;
    if (auto it = phaseLimits.find(uint32_t(current_motion_)); it != phaseLimits.end())
      for (const ResponseDemand& d : it->second)
        if (d.trigger.test(from) && !endsIn(d.answer)) return false;
  }
  size_t k = 0;
  for (const auto& item : items) {
    if (item.kind != lang::ConjunctKind::NextResponse) continue;
    const CellBits& answer = phase().responseAnswers[k++];
    if (item.trigger.eval(*this) && !endsIn(answer)) return false;
  }
  return true;
}

void Executor::startMove(int dir, bool limits) {
  if (!shieldAllows(robot_cell_, dir, limits)) {
    // A next-step response is due: take the allowed move that the current
    // strategy likes best, or stay if staying answers it.
    int best = -1;
    uint32_t bestLayer = kNoLayer;
    const Attractor* attr = current_motion_ >= 0 ? strategyFor(uint32_t(current_motion_)) : nullptr;
    const uint8_t mask = game_->moveMask(robot_cell_);
    for (int d = 0; d < game_->directions(); ++d) {
      if (!(mask & (1u << d)) || !shieldAllows(robot_cell_, d, limits)) continue;
      uint32_t l = attr ? attr->layerOf(game_->step(robot_cell_, d)) : 0;
      if (best < 0 || l < bestLayer) { best = d; bestLayer = l; }
    }
    if (best < 0) {
      // Staying must answer every due response: the response fixpoint
      // keeps only cells where moving or staying does (Algorithm 6).
      const bool stayAnswers = stayingAnswersResponses();
      assert(stayAnswers && "the response fixpoint left a cell that can neither move nor stay");
      if (!stayAnswers)
        trace_.error(time(), {"no move of " + robotName() + " at " + cellText(robot_cell_) +
                              " answers a due next-step response (a bug)"});
      return;
    }
    dir = best;
  }
  const CellIndex from = robot_cell_;
  const CellIndex intended = game_->step(from, dir);
  CellIndex to = intended;
  if (game_->isSlippery(from)) {
    std::vector<CellIndex> outcomes;
    game_->forEachSuccessor(from, [&](CellIndex n) { outcomes.push_back(n); });
    to = outcomes[rng_() % outcomes.size()];
    if (worst_slides_) {
      const Attractor* attr = current_motion_ >= 0 ? strategyFor(uint32_t(current_motion_)) : nullptr;
      uint32_t worst = 0;
      for (CellIndex n : outcomes) {
        const uint32_t l = attr ? attr->layerOf(n) : 0;
        if (l > worst || (l == worst && n == outcomes.front())) {
          worst = l;
          to = n;
        }
      }
    }
  }
  trace_.move(time(), {robotName(), gridCell(from), gridCell(to), gridCell(intended)});
  moving_ = true;
  move_to_ = to;
  move_from_ = world_->cellCentre(from);
  move_target_ = world_->cellCentre(to);
  move_length_ = (move_target_ - move_from_).norm();
  move_done_ = 0;
}

bool Executor::stayingAnswersResponses() const {
  size_t k = 0;
  for (const auto& item : active_->spec.items) {
    if (item.kind != lang::ConjunctKind::NextResponse) continue;
    const CellBits& answer = phase().responseAnswers[k++];
    if (item.trigger.eval(*this) && !answer.test(robot_cell_)) return false;
  }
  return true;
}

void Executor::enforceResponses(bool movedThisTick, bool cycleEnd, const std::vector<const Attractor*>& next) {
  if (movedThisTick) return;
  // The robot stays this step: that answers a due response only if its
  // cell already satisfies it; otherwise it must move now, by the allowed
  // move of lowest layer of the strategies that go on (at a cycle's end
  // `next`, else the current move's).
  if (stayingAnswersResponses()) return;
  halt_cause_ = Failure{FailureCode::Preempted, "a next-step response makes the robot move now"};
  for (size_t id = 0; id < runs_.size(); ++id)
    if (runs_[id].started && !active_->synth.plan.actions[id].isMotion()) halt(static_cast<uint32_t>(id));
  halt_cause_.reset();
  std::vector<const Attractor*> goOn = next;
  if (!cycleEnd && current_motion_ >= 0)
    if (const Attractor* a = strategyFor(uint32_t(current_motion_))) goOn.push_back(a);
  const uint8_t mask = game_->moveMask(robot_cell_);
  int best = -1;
  uint32_t bestLayer = kNoLayer;
  const bool limits = !cycleEnd;
  for (int d = 0; d < game_->directions(); ++d) {
    if (!(mask & (1u << d)) || !shieldAllows(robot_cell_, d, limits)) continue;
    const uint32_t l = worstLayerOf(goOn, game_->step(robot_cell_, d));
    if (best < 0 || l < bestLayer) { best = d; bestLayer = l; }
  }
  if (best < 0) return;
  say("a next-step response moves " + robotName() + " now");
  startMove(best, limits);
}

void Executor::advanceMotion() {
  const double speed = model_.robot ? model_.robot->speed : 1.0;
  move_done_ += speed * SimTime::kTickSeconds;
  const bool arrived = move_done_ >= move_length_ - 1e-9;
  pose_ = arrived ? move_target_ : move_from_ + (move_target_ - move_from_) * (move_done_ / move_length_);
  if (auto hit = world_->footprintCollision(pose_)) {
    trace_.collision(time(), {robotName(), world_->obstacle(*hit).label});
    collided_ = true;
    collided_with_ = "an obstacle";
  }
  {
    // The agents move in step: the same share of their step as the robot
    // (outside a step of the product game they stand: a move that began
    // before the mission, or before an agent joined). Every tick, with FCL.
    const double share = arrived ? 1.0 : move_done_ / move_length_;
    const double radius = model_.robot ? model_.robot->radius : 0;
    for (size_t i = 0; i < agents_.size(); ++i) {
      AgentRun& a = agents_[i];
      if (!a.placed) continue;
      if (agent_step_) a.pose = a.from + (a.to - a.from) * share;
      if (world::footprintsTouch(pose_, radius, a.pose, model_.agents[i].radius)) {
        trace_.collision(time(), {robotName(), model_.agents[i].name});
        collided_ = true;
        collided_with_ = "the agent " + model_.agents[i].name;
      }
    }
  }
  if (!arrived) return;
  moving_ = false;
  hold_step_ = false;
  if (!waiting_) {
    robot_cell_ = move_to_;
    trajectory_.push_back(robot_cell_);
    trace_.cell(time(), {robotName(), gridCell(robot_cell_)});
  }
  waiting_ = false;
  if (agent_step_) {
    agent_step_ = false;
    for (size_t i = 0; i < agents_.size(); ++i) {
      AgentRun& a = agents_[i];
      if (!a.placed) continue;
      if (a.next != a.cell) {
        a.cell = a.next;
        a.trajectory.push_back(a.cell);
        trace_.cell(time(), {"", gridCell(a.cell), model_.agents[i].name});
      }
      a.phase = (a.phase + 1) % model_.agents[i].every;
    }
  }
  // A move that reaches its target succeeds on arrival, before the next
  // tick's conditions move on to the next action.
  if (active_ && current_motion_ >= 0) {
    ActionRun& run = runs_[size_t(current_motion_)];
    const GroundAction& a = active_->synth.plan.actions[size_t(current_motion_)];
    if (run.started && a.motionTarget->contains(robot_cell_)) {
      run.started = false;
      traceAction(a, "success");
      say(a.label + " succeeds at " + cellText(robot_cell_));
    }
  }
}

}  // namespace btsynth::interp
