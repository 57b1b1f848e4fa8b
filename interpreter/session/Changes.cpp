// SPDX-License-Identifier: GPL-3.0-or-later
// The one path for every change to a session (docs/semantics.md, "Online
// changes"): a statement validates and applies its change, then
// commitChange hands it to the core, applyChange, which re-plans the
// running mission from where the robot is and every queued mission from
// where the one before it gives way, and either commits all of it or takes
// the change back; reportChange formats what it returns, and the executor
// acts at the robot's cell centre. Also the statements that take
// things back: `remove obstacle`, `remove slippery`, `cancel`.
#include <algorithm>

#include "interpreter/exec/Failure.h"
#include "interpreter/session/SessionState.h"
#include "interpreter/winning/AgentGame.h"
#include "interpreter/winning/WinningRegion.h"

namespace btsynth::interp {

using lang::Diagnostic;

namespace {

// |W| as a re-plan reports it: also for an unrealizable plan, whatever of W
// was solved (0 when none was).
size_t winningCount(const WinningResult& w) { return w.winning.size() ? w.winning.count() : 0; }

bool formulaReadsFact(const StateFormula& f, const std::vector<uint32_t>& facts) {
  for (const auto& a : f.atoms())
    if (a.kind == AtomRef::Kind::Fact && std::find(facts.begin(), facts.end(), a.id) != facts.end()) return true;
  return false;
}

}  // namespace

MissionRecord* SessionState::runningMission() {
  for (auto& m : missions_)
    if (m.get() == exec_->active()) return m.get();
  return nullptr;
}

Executor::StartCheck SessionState::checkStart(MissionRecord& m) {
  const PlanState now = exec_->currentPrediction(symbols_.objects.size());
  bool same = m.startCells.contains(exec_->restCell()) && now.facts == m.startState.facts;
  for (size_t i = 0; same && i < now.objects.size(); ++i) {
    const bool predicted = i < m.startState.objects.size() && m.startState.objects[i].present;
    same = now.objects[i].present == predicted &&
           (!predicted || now.objects[i].cells.subsetOf(m.startState.objects[i].cells));
  }
  // With an agent: planned from where the agent was when the mission was
  // declared; it starts only from a state its game wins, with the agent
  // where it now is (found by the session property test with an agent:
  // a queued mission started outside its winning set).
  bool agentMoved = false;
  if (same && m.winning.agentPlan && !m.winning.agentPlan->wins(uint32_t(exec_->restCell()), exec_->agentState())) {
    same = false;
    agentMoved = true;
  }
  if (same) return Executor::StartCheck::Start;
  const std::string cause = agentMoved ? "where " + model_.agents.front().name + " is when it starts"
                                       : "the state it starts in (not the one predicted)";
  std::unique_ptr<PendingPlan> p = planFromNow(m, cause);
  if (!p) return Executor::StartCheck::NotNow;
  if (p->realizable) {
    m.adopt(std::move(*p));
    trace_.replan(exec_->time(), {m.name, cause, true, int64_t(m.winning.winning.count())});
    return Executor::StartCheck::Start;
  }
  m.status = MissionRecord::Status::Failed;
  m.failure = "unrealizable from " + cause + ": " + p->reason;
  m.failureCode = FailureCode::UnrealizableAtStart;
  trace_.replan(exec_->time(), {m.name, cause, false, int64_t(winningCount(p->winning)), p->reason});
  trace_.stop(exec_->time(), {m.name, m.failure, false, true, failureCodeName(FailureCode::UnrealizableAtStart)});
  return Executor::StartCheck::Failed;
}

bool SessionState::touches(const MissionRecord& m, const Change& change) const {
  if (change.world) return true;
  auto objectNamed = [&](uint32_t id) {
    return std::find(change.objects.begin(), change.objects.end(), id) != change.objects.end();
  };
  auto readsObject = [&](const StateFormula& f) {
    for (const auto& a : f.atoms())
      if (a.kind == AtomRef::Kind::ObjectIn && objectNamed(a.id)) return true;
    return false;
  };
  if (!change.objects.empty()) {
    for (const auto& item : m.spec.items)
      if (readsObject(item.body) || readsObject(item.trigger)) return true;
    for (const auto& c : m.synth.plan.conditions)
      if (readsObject(c)) return true;
    for (const auto& a : m.synth.plan.actions)
      for (const auto& e : a.objectEffects)
        if (objectNamed(e.object)) return true;
  }
  if (change.facts.empty()) return false;
  for (const auto& item : m.spec.items)
    if (formulaReadsFact(item.body, change.facts) || formulaReadsFact(item.trigger, change.facts)) return true;
  for (const auto& c : m.synth.plan.conditions)
    if (formulaReadsFact(c, change.facts)) return true;
  for (const auto& a : m.synth.plan.actions)
    for (const auto& [fact, value] : a.factEffects)
      if (std::find(change.facts.begin(), change.facts.end(), fact) != change.facts.end()) return true;
  return false;
}

std::optional<std::string> SessionState::objectInObstacle() const {
  for (const auto& [name, obj] : model_.objects)
    if (auto c = exec_->objectCell(symbols_.objects.find(name)); c && !world_->isFree(*c))
      return name + " at " + cellText(*c);
  return std::nullopt;
}

bool SessionState::robotClear() const {
  if (!model_.robot || !world_) return true;
  if (!exec_->moving()) return world_->isFree(exec_->robotCell()) && !world_->footprintCollision(exec_->robotPose());
  return world_->sweptFree(exec_->robotPose(), world_->cellCentre(exec_->restCell()));
}

std::unique_ptr<PendingPlan> SessionState::planFromNow(MissionRecord& m, const std::string& cause) {
  auto p = std::make_unique<PendingPlan>();
  p->cause = cause;
  auto spec = resolveSpec(m.classified);
  if (auto* d = std::get_if<Diagnostic>(&spec)) {
    p->reason = d->message;
    return p;
  }
  // What is already achieved stays achieved: an F conjunct witnessed since
  // the mission started is not planned again (a mission not yet started
  // has witnessed nothing). G F cycles restart from here
  // (the count is kept); reactions keep what they owe (Executor::settle).
  for (const auto& item : std::get<MissionSpec>(spec).items)
    if (!(item.kind == lang::ConjunctKind::Reach && item.conjunct < m.witnessed.size() && m.witnessed[item.conjunct])) {
      p->spec.items.push_back(item);
      // A G (q -> G s) whose q has held keeps s from here on.
      p->spec.items.back().triggered = item.kind == lang::ConjunctKind::PersistResponse &&
                                       item.conjunct < m.triggered.size() && m.triggered[item.conjunct];
    }
  const PlanState start = exec_->currentPrediction(symbols_.objects.size());
  Planned planned = planMission(m.name, p->spec, start, start.robot);
  if (planned.cancelled) return nullptr;
  if (!planned.synth.ok()) {
    p->reason = "cannot synthesize: " + planned.synth.error;
  } else if (!planned.winning.realizable) {
    p->reason = planned.winning.reason;
  } else {
    p->realizable = true;
  }
  static_cast<MissionPlan&>(*p) = std::move(planned);
  return p;
}

StmtResult SessionState::commitSlippery(const lang::Statement& s, std::vector<CellIndex> cells, bool on) {
  markSlippery(cells, on);
  Change change;
  change.cause = std::string(on ? "slippery " : "removing slippery ") + cellText(cells.front()) +
                 (cells.size() > 1 ? " and more" : "");
  change.world = true;
  change.undo = [this, cells, on] { markSlippery(cells, !on); };
  return commitChange(s, std::move(change));
}

StmtResult SessionState::commitChange(const lang::Statement& s, Change change) {
  auto applied = applyChange(s, std::move(change));
  if (auto* d = std::get_if<Diagnostic>(&applied)) return *d;
  ++changes_;
  reportChange(std::get<ChangeOutcome>(applied));
  // The executor acts on a re-plan or a stop at the robot's cell centre: at
  // once when it is at rest (and says so after the report above).
  exec_->settle();
  return std::nullopt;
}

void SessionState::reportChange(const ChangeOutcome& o) {
  if (!o.running) return;
  const auto& r = *o.running;
  if (r.realizable)
    out_ << "  " << r.mission << " re-planned from " << cellText(r.from) << " after " << o.cause << ": " << r.nodes
         << " nodes, winning set " << r.cells << " cells\n";
  else   // the executor says FAILED and why when the robot stops
    out_ << "  " << r.mission << " cannot go on after " << o.cause << "\n";
}

std::variant<SessionState::ChangeOutcome, Diagnostic> SessionState::applyChange(const lang::Statement& s,
                                                                                Change change) {
  // 1. The running mission, from where the robot is (or is arriving).
  MissionRecord* running = runningMission();
  // A G (q -> G s) whose q the change makes hold now is planned as held:
  // the re-plan keeps s (found in review: it was planned as if q had not
  // held, and let the robot into s's cells).
  const std::vector<uint8_t> triggeredBefore = running ? running->triggered : std::vector<uint8_t>{};
  auto refuse = [&](Diagnostic d) -> std::variant<ChangeOutcome, Diagnostic> {
    change.undo();
    if (running) running->triggered = triggeredBefore;
    return d;
  };
  auto interrupted = [&](const std::string& name) {
    return refuse(Diagnostic::error(s.keywordRange, "interrupted while re-planning " + name + "; nothing is changed"));
  };
  // A change must leave the robot's body clear: an obstacle cannot appear
  // on it, at rest or along the move it is making.
  if (!robotClear())
    return refuse(Diagnostic::error(s.range, "this would touch the robot " + model_.robot->name +
                                                 (exec_->moving() ? " on its way to " : "'s footprint at ") +
                                                 cellText(exec_->restCell())));
  // Objects lie in cells the robot can stand in, whatever the obstacle's
  // shape (a saved session declares obstacles before objects: found by
  // review, for a box on an object).
  if (auto object = objectInObstacle())
    return refuse(Diagnostic::error(s.range, "this would leave the object " + *object + " in an obstacle"));
  // An agent stands on free cells too (where it is, and where its step in
  // progress ends): the game has no state for it elsewhere.
  for (size_t i = 0; i < model_.agents.size(); ++i)
    for (CellIndex c : {*exec_->agentCell(uint32_t(i)), exec_->agentNext(i)}) {
      if (!world_->isFree(c))
        return refuse(Diagnostic::error(s.range, "this would cover the agent " + model_.agents[i].name + " at " +
                                                     cellText(c)));
      // ... and in its region (a redefinition may leave it out: found in review).
      if (const auto& r = model_.agents[i].region; r && !model_.regions.at(*r).cells.contains(c))
        return refuse(Diagnostic::error(s.range, "this would leave the agent " + model_.agents[i].name + " at " +
                                                     cellText(c) + " outside its region " + *r));
    }

  std::unique_ptr<PendingPlan> runPlan;
  // A change that breaks a safety conjunct of the running mission in the
  // state now (a fact it forbids) is the statement's own violation, not
  // something a re-plan could avoid: refused. This holds until the robot
  // has stopped for a cancel or a failure too (the mission's run lasts
  // until then).
  const bool touched = running && touches(*running, change);
  std::vector<uint8_t> heldNow = running ? running->triggered : std::vector<uint8_t>{};
  if (touched) {
    // Mid-move the robot is committed to the cell it is arriving at (and an
    // agent to the end of its step): the conjunct must hold there too. A
    // G (q -> G s) binds where q has held or may hold now or there: an
    // input in q may rise at any observation (found by the session
    // property test: Z2 moved onto the cell the robot was leaving, then
    // `set i1 true` violated G (i1 -> G !Z2) at once). A
    // next-step response owed now (its q held at the last decision point,
    // read then: MissionRecord::due) is answered where the robot is at
    // rest now, or mid-move where it arrives.
    auto spec = resolveSpec(running->classified);   // with the change: a region may have moved
    const CellIndex arriving = exec_->restCell();
    if (auto* now = std::get_if<MissionSpec>(&spec)) {
      for (const auto& item : now->items) {
        auto owed = [&](const std::vector<uint8_t>& flags) { return item.conjunct < flags.size() && flags[item.conjunct]; };
        // q of a G (q -> G s) holding now: held, for the re-plan below (the
        // executor notes it at the next tick, when this time's changes are
        // all made: a later one may take it back).
        if (item.kind == lang::ConjunctKind::PersistResponse && exec_->holdsNow(item.trigger) &&
            item.conjunct < heldNow.size())
          heldNow[item.conjunct] = 1;
        bool now = false, onArrival = false;   // broken in the state now, where the step ends
        const bool persist = item.kind == lang::ConjunctKind::PersistResponse;
        if (item.kind == lang::ConjunctKind::Safety ||
            (persist && (owed(running->triggered) || exec_->mayHoldNow(item.trigger)))) {
          now = !exec_->holdsNow(item.body);
          onArrival = !exec_->holdsOnArrival(item.body);
        } else if (persist && exec_->mayHoldOnArrival(item.trigger)) {
          onArrival = !exec_->holdsOnArrival(item.body);   // from the arrival on (found in review: s was asked now)
        }
        if (item.kind == lang::ConjunctKind::NextResponse && owed(running->due)) onArrival = !exec_->holdsOnArrival(item.body);
        if (now || onArrival)
          return refuse(Diagnostic::error(s.range, "this would violate " + item.text + " of the running mission " +
                                                       running->name +
                                                       (now || !exec_->moving() ? std::string(" now")
                                                                                : " when " + model_.robot->name +
                                                                                      " arrives in " + cellText(arriving))));
      }
    }
  }
  if (touched && running->status == MissionRecord::Status::Running) {
    running->triggered = heldNow;   // planned with the q that hold now as held
    runPlan = planFromNow(*running, change.cause);
    running->triggered = triggeredBefore;
    if (!runPlan) return interrupted(running->name);
  }
  PlanState next;
  if (runPlan && runPlan->realizable) {
    next = runPlan->synth.endState;
    next.robot = runPlan->winning.endCells;
  } else if (running && !runPlan && running->status == MissionRecord::Status::Running) {
    next = predictionAfter(*running);   // with the facts and objects of now
  } else {
    next = exec_->currentPrediction(symbols_.objects.size());
  }

  // 2. Every queued mission, in order, from where the one before gives way.
  struct Solved {
    MissionRecord* m;
    Planned planned;
  };
  std::vector<Solved> solved;
  AnswerEffects ahead;
  // The running mission's answers as it will run them: its re-plan's when
  // the change made one (found in review: `remove fact c` made the answer
  // SetA2(), which clears b, and the queued G b was not checked again).
  if (runPlan && runPlan->realizable) addAnswerEffects(*runPlan, running->name, ahead);
  else if (running && running->status == MissionRecord::Status::Running) addAnswerEffects(*running, ahead);
  for (MissionRecord* m : exec_->queue()) {
    // Planned from this very state, and the change is nothing it reads (a
    // new name, an action it does not need): its plan and proof stand.
    if (!touches(*m, change) && next == m->startState && next.robot == m->startCells) {
      next = m->synth.endState;
      next.robot = m->winning.endCells;
      addAnswerEffects(*m, ahead);
      continue;
    }
    auto spec = resolveSpec(m->classified);
    if (auto* d = std::get_if<Diagnostic>(&spec))
      return refuse(Diagnostic::error(s.range, "the queued mission " + m->name + " would no longer resolve: " +
                                                   d->message));
    Planned p = planAfterAnswers(m->name, std::get<MissionSpec>(spec), next, next.robot, ahead);
    if (p.cancelled) return interrupted(m->name);
    if (!p.synth.ok())
      return refuse(Diagnostic::error(s.range, "this would leave the queued mission " + m->name +
                                                   " without a behavior tree: " + p.synth.error +
                                                   "; cancel it first"));
    if (!p.winning.realizable)
      return refuse(Diagnostic::error(s.range, "this would make the queued mission " + m->name +
                                                   (p.winning.undecided ? " undecided: " : " unrealizable: ") +
                                                   p.winning.reason + "; cancel it first"));
    next = p.synth.endState;
    next.robot = p.winning.endCells;
    addAnswerEffects(p, m->name, ahead);
    solved.push_back({m, std::move(p)});
  }

  // 3. Commit: nothing below can fail.
  // The new world line goes out before the first event that reads it (a
  // re-plan here, a run's moves later), not on every change: a script of
  // 10^5 obstacle statements would otherwise write 10^5 world lines.
  if (change.world) world_trace_stale_ = true;
  for (auto& [m, p] : solved) {
    // Traced when the plan or its winning set is not what it was.
    const bool same = m->synth.tree.size() == p.synth.tree.size() && m->winning.winning == p.winning.winning &&
                      m->startCells == p.startCells;
    m->adopt(std::move(p));
    if (same) continue;
    traceWorldIfStale();
    trace_.replan(exec_->time(), {.mission = m->name, .cause = change.cause, .realizable = true,
                                  .cells = int64_t(m->winning.winning.count()), .queued = true});
  }
  // What the tree reads at this instant is the changed state: no action's
  // effects may hide it from this instant's observation.
  exec_->noteStateChange();
  ChangeOutcome outcome;
  outcome.cause = change.cause;
  if (runPlan) {
    ChangeOutcome::Replan r;
    r.mission = running->name;
    r.realizable = runPlan->realizable;
    r.from = exec_->restCell();
    r.nodes = runPlan->synth.tree.size();
    r.cells = winningCount(runPlan->winning);
    r.reason = runPlan->reason;
    traceWorldIfStale();
    trace_.replan(exec_->time(), {r.mission, change.cause, r.realizable, int64_t(r.cells),
                                  r.realizable ? std::string() : r.reason});
    running->pending = std::move(runPlan);
    outcome.running = std::move(r);
  }
  return outcome;
}

// ---- Taking things back --------------------------------------------------------

StmtResult SessionState::removeObject(const lang::Statement& s, const lang::Name& name) {
  if (!model_.objects.count(name.text)) return notA(name, "object", "an object");
  const uint32_t id = symbols_.objects.find(name.text);
  const auto at = exec_->objectCell(id);
  if (!at)
    return Diagnostic::error(name.range, "the object " + name.text + " lies nowhere now (it is held or was used up)");
  // An action that names it as a constant would name nothing (found by review).
  for (const auto& a : model_.actions) {
    auto names = [&](const SchemaAtom& at) {
      for (const auto& t : at.args)
        if (const Term* g = groundOf(t); g && isEntity(*g, name.text)) return true;
      return false;
    };
    bool uses = false;
    for (const auto& l : a.pre) uses = uses || names(l.atom);
    for (const auto& l : a.eff) uses = uses || names(l.atom);
    for (const auto& e : a.emits) uses = uses || names(e);
    if (uses)
      return Diagnostic::error(name.range, "the action " + a.name + " names the object " + name.text +
                                               ": it cannot be removed");
  }
  const Object before = model_.objects.at(name.text);
  traceWorldIfStale();
  exec_->unplaceObject(id);
  model_.objects.erase(name.text);
  Change change;
  change.cause = "removing object " + name.text;
  change.objects = {id};
  change.undo = [this, id, before, cell = *at] {
    model_.objects.emplace(before.name, before);
    exec_->placeObject(id, cell);
  };
  return commitChange(s, std::move(change));
}

StmtResult SessionState::removeFact(const lang::Statement& s, const lang::Atom& atom) {
  if (atom.predicate.text == "at")
    return Diagnostic::error(atom.range, "places are not facts: 'remove object NAME' takes an object away");
  Model probe = model_;
  probe.initialFacts.insert(atom.predicate.text);
  Resolver res(probe, symbols_);
  auto r = res.atom(atom);
  if (auto* d = std::get_if<Diagnostic>(&r)) return *d;
  const AtomRef& a = std::get<AtomRef>(r);
  if (a.kind != AtomRef::Kind::Fact || !exec_->fact(a.id))
    return Diagnostic::error(atom.range, "'" + a.text + "' is not a fact now");
  const bool wasInitial = model_.initialFacts.erase(a.text) > 0;
  traceWorldIfStale();
  exec_->setFact(a.id, false);
  Change change;
  change.cause = "removing fact " + a.text;
  change.facts = {a.id};
  change.undo = [this, wasInitial, id = a.id, text = a.text] {
    if (wasInitial) model_.initialFacts.insert(text);
    exec_->setFact(id, true);
  };
  return commitChange(s, std::move(change));
}

StmtResult SessionState::doRemove(const lang::Statement& s, const lang::RemoveStmt& r) {
  if (auto e = needWorld(s)) return e;
  if (r.what == lang::RemoveStmt::What::Object) return removeObject(s, *r.name);
  if (r.what == lang::RemoveStmt::What::Fact) return removeFact(s, r.atom);
  if (r.what == lang::RemoveStmt::What::Slippery) {
    auto cells = cellsOf(r.cells, limits_.maxRegionCells, "slippery cells");
    if (auto* d = std::get_if<Diagnostic>(&cells)) return *d;
    std::vector<CellIndex> taken;
    for (CellIndex c : std::get<std::vector<CellIndex>>(cells))
      if (model_.slippery.count(c)) taken.push_back(c);
    if (taken.empty()) return Diagnostic::error(s.range, "none of these cells is slippery");
    return commitSlippery(s, std::move(taken), false);
  }
  // Obstacles: by name (every part of it), or the whole-cell obstacles on cells.
  std::vector<size_t> which;
  std::string what;
  if (r.name) {
    for (size_t i = 0; i < model_.obstacles.size(); ++i)
      if (model_.obstacleNames.count(r.name->text) && model_.obstacles[i].label == r.name->text) which.push_back(i);
    if (which.empty()) return notA(*r.name, "obstacle", "an obstacle");
    what = "obstacle " + r.name->text;
  } else {
    auto cells = cellsOf(r.cells, limits_.maxObstacleCells, "obstacles");
    if (auto* d = std::get_if<Diagnostic>(&cells)) return *d;
    const auto& list = std::get<std::vector<CellIndex>>(cells);
    for (size_t i = 0; i < model_.obstacles.size(); ++i) {
      const auto& o = model_.obstacles[i];
      if (o.kind != world::Obstacle::Kind::Cell) continue;
      const CellIndex c = model_.grid.index(world::Cell{o.row, o.col});
      if (std::binary_search(list.begin(), list.end(), c)) which.push_back(i);
    }
    if (which.empty())
      return Diagnostic::error(s.range, "no obstacle was declared on " + std::string(list.size() == 1 ? "this cell" : "these cells") +
                                            " ('remove obstacle NAME' takes back a box or cylinder by its name)");
    what = "removing obstacle " + cellText(model_.grid.index(world::Cell{model_.obstacles[which.front()].row,
                                                                         model_.obstacles[which.front()].col})) +
           (which.size() > 1 ? " and more" : "");
  }
  if (r.name) what = "removing " + what;
  // Take them out of the world and the model, keeping what the undo needs.
  struct Taken {
    size_t index;
    world::Obstacle obstacle;
  };
  std::vector<Taken> taken;
  for (size_t i : which) {
    world_->removeObstacle(obstacle_ids_[i]);
    taken.push_back({i, model_.obstacles[i]});
  }
  for (auto it = which.rbegin(); it != which.rend(); ++it) {
    model_.obstacles.erase(model_.obstacles.begin() + ptrdiff_t(*it));
    obstacle_ids_.erase(obstacle_ids_.begin() + ptrdiff_t(*it));
  }
  // A name goes when its last part does (by name, or cell by cell).
  std::vector<std::string> namesGone;
  for (const auto& t : taken) {
    const std::string& label = t.obstacle.label;
    if (!model_.obstacleNames.count(label)) continue;
    bool left = false;
    for (const auto& o : model_.obstacles) left = left || o.label == label;
    if (!left && std::find(namesGone.begin(), namesGone.end(), label) == namesGone.end()) namesGone.push_back(label);
  }
  for (const auto& n : namesGone) model_.obstacleNames.erase(n);
  Change change;
  change.cause = what;
  change.world = true;
  change.undo = [this, taken, namesGone] {
    for (const auto& t : taken) {
      model_.obstacles.insert(model_.obstacles.begin() + ptrdiff_t(t.index), t.obstacle);
      obstacle_ids_.insert(obstacle_ids_.begin() + ptrdiff_t(t.index), world_->addObstacle(t.obstacle));
    }
    for (const auto& n : namesGone) model_.obstacleNames.insert(n);
  };
  return commitChange(s, std::move(change));
}

StmtResult SessionState::doCancel(const lang::Statement& s, const lang::CancelStmt& c) {
  auto named = missionNamed(c.name);
  if (auto* d = std::get_if<Diagnostic>(&named)) return *d;
  MissionRecord* m = std::get<MissionRecord*>(named);
  if (m->status != MissionRecord::Status::Queued && m->status != MissionRecord::Status::Running)
    return Diagnostic::error(c.name.range, "the mission " + m->name + " is " + missionStatusName(m->status) +
                                               "; only a queued or running mission can be cancelled");
  if (m->status == MissionRecord::Status::Queued) {
    // The missions after it now start from where the one before it gives
    // way: re-planned, or the cancel is refused.
    const auto queue = exec_->queue();
    exec_->dequeue(m);
    m->status = MissionRecord::Status::Cancelled;
    Change change;
    change.cause = "cancelling " + m->name;
    change.undo = [this, m, queue] {
      m->status = MissionRecord::Status::Queued;
      for (MissionRecord* q : queue) exec_->dequeue(q);
      for (MissionRecord* q : queue) exec_->enqueue(q);
    };
    if (auto e = commitChange(s, std::move(change))) return e;
    trace_.stop(exec_->time(), {m->name, "cancelled while queued", true, true,
                                failureCodeName(FailureCode::CancelledWhileQueued)});
    out_ << m->name << " is cancelled (it was queued)\n";
    return std::nullopt;
  }
  // Running: the robot halts at its next cell centre; the queue goes on
  // from there, so it is re-planned first.
  // A refused cancel gives back the re-plan a change made before it (found
  // by review: the robot went on with the old strategy in the new world).
  auto pending = std::make_shared<std::unique_ptr<PendingPlan>>(std::move(m->pending));
  m->status = MissionRecord::Status::Cancelled;
  Change change;
  change.cause = "cancelling " + m->name;
  change.undo = [m, pending] {
    m->status = MissionRecord::Status::Running;
    m->pending = std::move(*pending);
  };
  // commitChange's settle stops the robot now at rest, else on arrival.
  return commitChange(s, std::move(change));
}

}  // namespace btsynth::interp
