// SPDX-License-Identifier: GPL-3.0-or-later
#include "interpreter/synthesis/BackChain.h"

#include <algorithm>
#include <cassert>

namespace btsynth::interp {

size_t PlanNode::size() const {
  size_t n = 1;
  for (const auto& k : kids) n += k.size();
  return n;
}

// By structure, not by text: two formulas with one label would otherwise
// share the first one's condition. Every alternative of a disjunction was
// once labelled "alternative", so the BT of F ((a & b) | (c & d)) & F ((e &
// f) | (g & h)) checked a & b where it named e & f's alternative.
void Plan::dropStepsFrom(size_t n) {
  if (steps.size() > n) steps.resize(n);
  std::erase_if(guards, [&](const Guard& g) { return g.last >= n; });
  std::erase_if(stops, [&](const Stop& s) { return s.step >= n; });
}

uint32_t Plan::condition(StateFormula f) {
  auto [it, added] = conditionKeys.try_emplace(f.key(), static_cast<uint32_t>(conditions.size()));
  if (added) conditions.push_back(std::move(f));
  return it->second;
}

uint32_t Plan::condition(const Literal& l) {
  StateFormula f;
  uint32_t a = f.addAtom(l.atom);
  f.setRoot(l.negated ? f.addNot(a) : a);
  f.text = l.text();
  return condition(std::move(f));
}

PlanNode BackChainer::conditionNode(const Literal& l) {
  return PlanNode{bt::NodeKind::Condition, l.text(), plan_.condition(l), {}};
}

void BackChainer::restore(const Snapshot& s, PlanState& st) {
  st = s.state;
  plan_.dropStepsFrom(s.steps);
  protected_.resize(s.protectedCount);
}

namespace {

// Unifies a schema atom with a ground (predicate, args), extending `binding`.
bool unify(const SchemaAtom& sa, const std::string& predicate, const std::vector<Term>& args, Binding& binding) {
  if (sa.predicate != predicate || sa.args.size() != args.size()) return false;
  for (size_t i = 0; i < args.size(); ++i) {
    if (const Term* constant = groundOf(sa.args[i])) {
      if (*constant != args[i]) return false;
    } else if (auto& slot = binding[paramOf(sa.args[i])->index]) {
      if (*slot != args[i]) return false;
    } else {
      slot = args[i];
    }
  }
  return true;
}

}  // namespace

std::vector<std::pair<size_t, Binding>> BackChainer::achievers(
    const Literal& goal) const {
  std::vector<std::pair<size_t, Binding>> out;
  const AtomRef& g = goal.atom;
  for (size_t s = 0; s < model_.actions.size(); ++s) {
    const ActionSchema& a = model_.actions[s];
    auto tryAtom = [&](const SchemaAtom& sa) {
      Binding b(a.params.size());
      if (unify(sa, g.predicate, g.args, b)) out.emplace_back(s, std::move(b));
    };
    if (g.kind == AtomRef::Kind::Event) {
      if (!goal.negated)
        for (const auto& e : a.emits) tryAtom(e);
      continue;
    }
    for (const auto& e : a.eff)
      if (e.negated == goal.negated) tryAtom(e.atom);
  }
  return out;
}

std::optional<uint32_t> BackChainer::groundAction(size_t schemaIndex,
                                                  Binding b,
                                                  const PlanState& st, std::string& why) {
  const ActionSchema& schema = model_.actions[schemaIndex];
  const std::string robot = model_.robot ? model_.robot->name : std::string();
  // Parameters the goal did not bind come from the current facts: Pick's p
  // is where o is, a parameter of at(ROBOT, p) is where the robot is.
  // Where the robot is binds last: a parameter that an object's place or a
  // fact can determine must not be taken from wherever the robot happens to be.
  bool useRobot = false;
  for (bool progress = true; progress || !useRobot;) {
    if (!progress) useRobot = true;
    progress = false;
    for (const auto& lit : schema.pre) {
      if (lit.negated) continue;
      const SchemaAtom& sa = lit.atom;
      auto value = [&](const SchemaTerm& t) -> std::optional<Term> {
        if (const Param* p = paramOf(t)) return b[p->index];
        return *groundOf(t);
      };
      bool unbound = false;
      for (const auto& t : sa.args) unbound = unbound || (paramOf(t) && !b[paramOf(t)->index]);
      if (!unbound) continue;
      if (sa.predicate == "at" && sa.args.size() == 2 && paramOf(sa.args[1]) && value(sa.args[0])) {
        const std::optional<Term> who = value(sa.args[0]);
        const Entity* name = entityOf(*who);
        std::optional<Term>& where = b[paramOf(sa.args[1])->index];
        if (name && name->name == robot && useRobot && st.robotTerm) {
          where = st.robotTerm;
          progress = true;
        } else if (uint32_t oid = name ? resolver_.objectId(name->name) : UINT32_MAX;
                   oid != UINT32_MAX && st.objects[oid].present && st.objects[oid].term) {
          where = st.objects[oid].term;
          progress = true;
        }
        continue;
      }
      // Any other precondition binds against a fact that holds now; facts
      // are tried in their text order, so the choice is deterministic.
      std::vector<std::pair<std::string, const AtomRef*>> candidates;
      for (uint32_t f : st.facts) {
        auto it = plan_.factAtoms.find(f);
        if (it != plan_.factAtoms.end()) candidates.emplace_back(it->second.text, &it->second);
      }
      std::sort(candidates.begin(), candidates.end(),
                [](const auto& x, const auto& y) { return x.first < y.first; });
      for (const auto& [text, atom] : candidates) {
        auto trial = b;
        if (unify(sa, atom->predicate, atom->args, trial)) {
          b = std::move(trial);
          progress = true;
          break;
        }
      }
    }
  }
  for (size_t i = 0; i < b.size(); ++i) {
    if (!b[i]) {
      why = "cannot bind parameter '" + schema.params[i] + "' of " + schema.name +
            ": no goal or current fact determines it";
      return std::nullopt;
    }
  }
  GroundAction g;
  g.schema = schemaIndex;
  g.durationTicks = schema.durationTicks;
  for (const auto& v : b) g.args.push_back(*v);
  g.label = schema.name + "(";
  for (size_t i = 0; i < g.args.size(); ++i) g.label += (i ? ", " : "") + termText(g.args[i]);
  g.label += ")";
  for (const auto& a : plan_.actions)
    if (a.label == g.label) return static_cast<uint32_t>(&a - plan_.actions.data());

  auto subst = [&](const SchemaAtom& sa) {
    std::vector<Term> args;
    for (const auto& t : sa.args) args.push_back(paramOf(t) ? *b[paramOf(t)->index] : *groundOf(t));
    return args;
  };
  auto resolve = [&](const SchemaAtom& sa, AtomRef& out) -> bool {
    auto r = resolver_.ground(sa.predicate, subst(sa), sa.bare);
    if (auto* msg = std::get_if<std::string>(&r)) {
      why = g.label + ": " + *msg;
      return false;
    }
    out = std::get<AtomRef>(std::move(r));
    if (out.kind == AtomRef::Kind::Fact) plan_.factAtoms.emplace(out.id, out);
    return true;
  };
  for (const auto& lit : schema.pre) {
    Literal l;
    l.negated = lit.negated;
    if (!resolve(lit.atom, l.atom)) return std::nullopt;
    g.pre.push_back(std::move(l));
  }
  for (const auto& lit : schema.eff) {
    AtomRef a;
    if (!resolve(lit.atom, a)) return std::nullopt;
    switch (a.kind) {
      case AtomRef::Kind::RobotIn:
        if (lit.negated) {
          why = g.label + ": an effect cannot take the robot out of a place; move it somewhere instead";
          return std::nullopt;
        }
        g.motionTarget = a.cells;
        g.motionTerm = a.args[1];
        break;
      case AtomRef::Kind::ObjectIn:
        g.objectEffects.push_back({a.id, !lit.negated, a.cells, a.args[1]});
        break;
      case AtomRef::Kind::Fact: g.factEffects.emplace_back(a.id, !lit.negated); break;
      default:
        why = g.label + ": '" + a.text + "' cannot be an effect (only facts and places change)";
        return std::nullopt;
    }
  }
  for (const auto& e : schema.emits) {
    AtomRef a;
    if (!resolve(e, a)) return std::nullopt;
    g.emits.push_back(a.id);
  }
  plan_.actions.push_back(std::move(g));
  return static_cast<uint32_t>(plan_.actions.size() - 1);
}

// Whether `l` may hold in `st`: a place where the robot may be in some of
// its cells (holdsIn asks for all of them); unknown (no cells) counts as
// not holding, as holdsIn has it.
static bool mayHold(const Literal& l, const PlanState& st) {
  if (l.atom.kind != AtomRef::Kind::RobotIn || st.robot.empty()) return holdsIn(l, st);
  return l.negated ? !st.robot.subsetOf(l.atom.cells) : !st.robot.disjointFrom(l.atom.cells);
}

// The cells of the robot's possible ones where `holds` holds with the
// robot there alone (the robot unknown or in one cell: none here).
template <class F>
static CellSet cellsHolding(const PlanState& st, F&& holds) {
  if (st.robot.size() < 2) return {};
  std::vector<CellIndex> out;
  PlanState one = st;
  for (CellIndex c : st.robot) {
    one.robot = CellSet::single(c);
    if (holds(one)) out.push_back(c);
  }
  return CellSet(std::move(out));
}

// Why a plan is not taken for a goal that may hold already (cellsHolding).
static const char* const kSkippedWhereHeld =
    " may hold already where the robot may be, and the tree would skip the plan there";

bool BackChainer::oneMoveWhereHeld(const CellSet& heldAt, size_t first, uint32_t condition, PlanState& st) {
  if (plan_.steps.size() != first + 1 || !plan_.actions[plan_.steps.back().action].isMotion()) return false;
  plan_.stops.push_back({condition, plan_.steps.size() - 1});
  st.robot = st.robot.unite(heldAt);
  st.robotTerm.reset();
  return true;
}

BackChainer::Status BackChainer::applyAction(uint32_t action, PlanState& st) {
  const GroundAction& a = plan_.actions[action];
  PlanStep step{action, st, {}};
  // A move whose start is not one cell of its target may pass out of a
  // protected place on its way, although it ends inside it: the reactive
  // sequence re-reads that place at every tick of the move (found in
  // review: F (S & P), P one cell of S, went to S's nearest cell and then
  // left S for P, for ever). Such a move undoes the place.
  const bool travels = a.isMotion() && !(st.robot.size() == 1 && st.robot.subsetOf(*a.motionTarget));
  applyEffects(a, st);
  step.after = st;
  plan_.steps.push_back(std::move(step));
  // The innermost protected condition this action undoes decides where the
  // reordering happens.
  for (size_t i = protected_.size(); i-- > 0;) {
    const Protected& p = protected_[i];
    if (!holdsIn(p.lit, st) || (travels && p.lit.atom.kind == AtomRef::Kind::RobotIn))
      return {Outcome::Conflict, a.label + " undoes " + p.lit.text(), p.level, p.index};
  }
  return {};
}

BackChainer::Status BackChainer::expandLiteral(const Literal& goal, PlanState& st, int depth,
                                               PlanNode& out) {
  if (holdsIn(goal, st)) {
    if (keep_places_ && !goal.negated && goal.atom.kind == AtomRef::Kind::RobotIn) {
      for (auto& [schema, binding] : achievers(goal)) {
        std::string why;
        auto action = groundAction(schema, binding, st, why);
        if (!action || !plan_.actions[*action].isMotion()) continue;
        if (std::find(plan_.standby.begin(), plan_.standby.end(), *action) == plan_.standby.end())
          plan_.standby.push_back(*action);
        out = PlanNode{bt::NodeKind::ReactiveFallback, "", 0, {}};
        out.kids.push_back(conditionNode(goal));
        out.kids.push_back({bt::NodeKind::Action, plan_.actions[*action].label, *action, {}});
        return {};
      }
    }
    out = conditionNode(goal);
    return {};
  }
  const std::string text = goal.text();
  // The goal may hold where the robot may already be (it may be in several
  // cells): the tree skips the plan there, so only a plan of one move is
  // taken (skipped, it leaves the robot where the goal holds), and the
  // robot may end there too (found in review: F (!a & !A | a) from (1,2)
  // or (3,2) planned SetA2(), whose b a later goal relied on; at (1,2) the
  // tree skipped it).
  const CellSet heldAt = goal.atom.kind != AtomRef::Kind::RobotIn
                             ? CellSet()
                             : cellsHolding(st, [&](const PlanState& one) { return holdsIn(goal, one); });
  if (goal.atom.kind == AtomRef::Kind::Input)
    return {Outcome::Failed, "'" + goal.atom.text + "' is an input: only the environment sets it, and it may keep it " +
                                 (goal.negated ? "true" : "false") + " for ever"};
  if (goal.atom.kind == AtomRef::Kind::False) return {Outcome::Failed, "'false' can never hold"};
  // A negated event read at the instant the event happens: the tree reads
  // it false now, and nothing the robot does makes it hold sooner.
  if (goal.atom.kind == AtomRef::Kind::Event && goal.negated)
    return {Outcome::Failed, text + " is read at the instant " + goal.atom.text +
                                 " happens, where it does not hold (it holds a tick later)"};
  if (depth > kMaxDepth)
    return {Outcome::Failed, "planning " + text + " needs a chain of more than " +
                                 std::to_string(kMaxDepth) + " actions"};
  if (std::find(goal_stack_.begin(), goal_stack_.end(), text) != goal_stack_.end())
    return {Outcome::Failed, text + " is needed to achieve itself"};

  auto candidates = achievers(goal);
  if (candidates.empty())
    return {Outcome::Failed, "no action makes " + text + (goal.negated ? "" : " true")};
  std::string reasons;
  // A place goal whose plan moves before its last step may be reached on
  // the way, where the tree's fallback stops the rest (found in review:
  // at(R, (1,2)) planned as MoveTo(T), ClrB(), Drive((1,2)) stopped on
  // (1,2), and ClrB()'s !b, needed later, never came). Such a plan is tried
  // after the others, and kept as a guard the winning region checks
  // against the cells the moves pass (Plan::guards).
  const bool place = goal.atom.kind == AtomRef::Kind::RobotIn;
  std::vector<bool> deferred(candidates.size(), false);
  for (int round = 0; round < 2; ++round)
  for (size_t ci = 0; ci < candidates.size(); ++ci) {
    if (round == 1 && !deferred[ci]) continue;
    auto& [schema, binding] = candidates[ci];
    std::string why;
    auto action = groundAction(schema, binding, st, why);
    if (!action) {
      reasons += (reasons.empty() ? "" : "; ") + why;
      continue;
    }
    // The reactive sequence re-reads an action's preconditions at every
    // tick it runs, and an event is over a tick after it happens: an
    // action that needs one would be halted before it ends, for ever
    // (found in review: Use() pre seen(A) alternated with Mark(A)).
    {
      const GroundAction& a = plan_.actions[*action];
      auto event = std::find_if(a.pre.begin(), a.pre.end(), [](const Literal& l) {
        return !l.negated && l.atom.kind == AtomRef::Kind::Event;
      });
      if (event != a.pre.end()) {
        reasons += (reasons.empty() ? "" : "; ") + a.label + ": its precondition " + event->text() +
                   " is an event, over a tick after it happens, and the tree re-reads it while " + a.label +
                   " runs";
        continue;
      }
    }
    Snapshot snap = snapshot(st);
    goal_stack_.push_back(text);
    std::vector<PlanNode> kids;
    const GroundAction pre = plan_.actions[*action];   // copy: plan_.actions may grow
    Status s = expandSequence(pre.pre, st, depth + 1, kids, pre.label);
    goal_stack_.pop_back();
    if (s.outcome == Outcome::Conflict) return s;      // resolved further up
    if (s.outcome == Outcome::Failed) {
      restore(snap, st);
      // A reason already prefixed by a long chain of actions says it all.
      const bool chained = std::count(s.error.begin(), s.error.end(), ':') >= 4;
      reasons += (reasons.empty() ? "" : "; ") + (chained ? s.error : pre.label + ": " + s.error);
      continue;
    }
    s = applyAction(*action, st);
    if (s.outcome != Outcome::Ok) return s;
    // The tree's fallback re-reads the goal at every tick: a plan that
    // makes it hold after a step before its last would be stopped there,
    // and the prediction would be wrong (found in review: B planned as
    // MoveTo(B), SetDoor(), Drive(B) held on arrival; the later Paint(B)
    // was skipped). Such a plan is not taken.
    bool early = false, movesFirst = false;
    for (size_t i = snap.steps; i + 1 < plan_.steps.size(); ++i) {
      early = early || mayHold(goal, plan_.steps[i].after);
      movesFirst = movesFirst || plan_.actions[plan_.steps[i].action].isMotion();
    }
    if (early) {
      restore(snap, st);
      reasons += (reasons.empty() ? "" : "; ") + pre.label + ": its plan makes " + text + " hold before it ends";
      continue;
    }
    if (!heldAt.empty() && !oneMoveWhereHeld(heldAt, snap.steps, plan_.condition(goal), st)) {
      restore(snap, st);
      reasons += (reasons.empty() ? "" : "; ") + pre.label + ": " + text + kSkippedWhereHeld;
      continue;
    }
    if (place && movesFirst) {
      if (round == 0) {
        restore(snap, st);
        deferred[ci] = true;
        continue;
      }
      plan_.guards.push_back({plan_.condition(goal), snap.steps, plan_.steps.size() - 1});
    }
    PlanNode act{bt::NodeKind::Action, pre.label, *action, {}};
    PlanNode body;
    if (kids.empty()) {
      body = std::move(act);
    } else {
      kids.push_back(std::move(act));
      body = PlanNode{bt::NodeKind::ReactiveSequence, "", 0, std::move(kids)};
    }
    out = PlanNode{bt::NodeKind::ReactiveFallback, "", 0, {}};
    out.kids.push_back(conditionNode(goal));
    out.kids.push_back(std::move(body));
    return {};
  }
  return {Outcome::Failed, reasons};
}

BackChainer::Status BackChainer::expandSequence(const std::vector<Literal>& pres, PlanState& st,
                                                int depth, std::vector<PlanNode>& kids,
                                                const std::string& owner) {
  const int level = next_level_++;
  std::vector<size_t> order(pres.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  // A place that holds now goes after what must be planned: a reactive
  // sequence re-checks each condition before the running child, and a
  // later child's move may pass out of the place on its way (found in
  // review: F (!A & T) halted MoveTo(T) as it crossed A; F (Q & A) with A
  // inside Q halted MoveTo(A) as it left Q). Checked last, it is read on
  // arrival, where the prediction reads it too (and plans its move if the
  // others' moves left it).
  std::stable_partition(order.begin(), order.end(), [&](size_t i) {
    return !(pres[i].atom.kind == AtomRef::Kind::RobotIn && holdsIn(pres[i], st));
  });
  // Where held places keep their move (keepPlaces), a held negated place,
  // which has none, goes after them: read at the tick they succeed, where
  // they leave the robot (MissionSynthesis accepts it there; found in
  // review: F (!P & S) re-planned from S read !P first and was refused).
  if (keep_places_)
    std::stable_partition(order.begin(), order.end(), [&](size_t i) {
      return !(pres[i].atom.kind == AtomRef::Kind::RobotIn && pres[i].negated && holdsIn(pres[i], st));
    });
  // An event holds only at the instant it happens: it goes last, and no
  // step may follow the one that makes it (checked below; found in review:
  // F (image(A) & Q) planned Snap(A), MoveTo(Q), and the tree re-ran Snap(A)
  // for ever).
  std::stable_partition(order.begin(), order.end(),
                        [&](size_t i) { return pres[i].atom.kind != AtomRef::Kind::Event; });
  if (hints_) {
    if (auto it = hints_->find(owner); it != hints_->end()) {
      auto rank = [&](size_t i) {
        const std::string text = pres[i].text();
        return size_t(std::find(it->second.begin(), it->second.end(), text) - it->second.begin());
      };
      std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return rank(a) < rank(b); });
    }
  }
  const size_t maxAttempts = pres.size() * pres.size() + 1;
  std::string lastConflict, firstFailure;
  for (size_t attempt = 0;; ++attempt) {
    if (control_) {
      if (interrupted_ || (control_->cancel && control_->cancel->load(std::memory_order_relaxed))) {
        interrupted_ = true;
        return {Outcome::Failed, "interrupted"};
      }
      if (control_->progress && (++orders_tried_ & 255) == 0) control_->progress(orders_tried_);
    }
    Snapshot snap = snapshot(st);
    kids.clear();
    std::vector<std::pair<std::string, size_t>> eventAt;   // an event literal, the plan's length once it happened
    bool reordered = false;
    for (size_t pos = 0; pos < order.size(); ++pos) {
      PlanNode node;
      Status s = expandLiteral(pres[order[pos]], st, depth, node);
      if (s.outcome == Outcome::Conflict && s.level == level) {
        // The sub-tree at `pos` undoes the condition at `s.index`: run it
        // first (the paper's IncreasePriority), and plan the sequence again.
        restore(snap, st);
        if (attempt + 1 >= maxAttempts)
          return {Outcome::Failed, "no order of the preconditions of " + owner + " works: " + s.error};
        size_t moved = order[pos];
        order.erase(order.begin() + static_cast<long>(pos));
        order.insert(order.begin() + s.index, moved);
        lastConflict = s.error;
        reordered = true;
        break;
      }
      if (s.outcome == Outcome::Failed && pos > 0 && attempt + 1 < maxAttempts) {
        // An earlier sibling may have spoiled what this one needs (a
        // conflict between sub-trees): try it one place earlier.
        restore(snap, st);
        if (firstFailure.empty()) firstFailure = s.error;
        std::swap(order[pos], order[pos - 1]);
        reordered = true;
        break;
      }
      if (s.outcome != Outcome::Ok) {
        protected_.resize(snap.protectedCount);
        if (!firstFailure.empty()) s.error = firstFailure;
        return s;
      }
      kids.push_back(std::move(node));
      // Events hold for an instant only; nothing can keep them.
      if (pres[order[pos]].atom.kind != AtomRef::Kind::Event)
        protected_.push_back({pres[order[pos]], level, static_cast<int>(pos)});
      else if (eventAt.empty() || eventAt.back().second != plan_.steps.size())
        eventAt.emplace_back(pres[order[pos]].text(), plan_.steps.size());
    }
    if (reordered) continue;
    for (const auto& [text, at] : eventAt)
      if (at != plan_.steps.size()) {
        protected_.resize(snap.protectedCount);
        return {Outcome::Failed, text + " is an event: it holds only at the instant it happens, and " +
                                     plan_.actions[plan_.steps[at].action].label + " must come after it"};
      }
    protected_.resize(snap.protectedCount);
    return {};
  }
}

BackChainer::Result BackChainer::expand(const StateFormula& goal, PlanState& st) {
  Result r;
  if (auto lits = goal.asConjunctionOfLiterals()) {
    std::vector<Literal> goals;
    for (const auto& l : *lits) goals.push_back({*l.atom, l.negated});
    if (goals.size() == 1) {
      PlanNode n;
      Status s = expandLiteral(goals[0], st, 0, n);
      if (s.outcome != Outcome::Ok) { r.error = s.error; return r; }
      r.node = std::move(n);
      return r;
    }
    bool all = true, place = false;
    for (const auto& g : goals) {
      all = all && holdsIn(g, st);
      place = place || (!g.negated && g.atom.kind == AtomRef::Kind::RobotIn);
    }
    PlanNode cond{bt::NodeKind::Condition, goal.text, plan_.condition(goal), {}};
    // A held place is guarded by its move when the robot may be pushed off
    // (keepPlaces), as a single literal's is (found in review: GF (B & B)
    // with a reaction was a bare Condition, and the tree failed once the
    // answer had moved the robot away).
    if (all && !(keep_places_ && place)) { r.node = std::move(cond); return r; }
    const CellSet heldAt = all || !goal.mentions(AtomRef::Kind::RobotIn) ? CellSet() : cellsHolding(st, [&](const PlanState& one) {
      for (const auto& g : goals)
        if (!holdsIn(g, one)) return false;
      return true;
    });
    std::vector<PlanNode> kids;
    const size_t first = plan_.steps.size();
    Status s = expandSequence(goals, st, 0, kids, goal.text);
    if (s.outcome != Outcome::Ok) { r.error = s.error; return r; }
    // As for one literal: where it may already hold, one move only.
    if (!heldAt.empty() && !oneMoveWhereHeld(heldAt, first, plan_.condition(goal), st)) {
      r.error = goal.text + kSkippedWhereHeld;
      return r;
    }
    // As for one literal (expandLiteral): the conjunction's fallback stops
    // the plan where all of it holds before the last step.
    bool moves = false;
    for (size_t i = first; i + 1 < plan_.steps.size(); ++i) {
      bool every = true;
      for (const auto& g : goals) every = every && mayHold(g, plan_.steps[i].after);
      if (every) {
        r.error = "the plan for " + goal.text + " makes it hold after " +
                  plan_.actions[plan_.steps[i].action].label + ", before its last step, where the tree would stop";
        return r;
      }
      moves = moves || plan_.actions[plan_.steps[i].action].isMotion();
    }
    if (place && moves && plan_.steps.size() > first)
      plan_.guards.push_back({plan_.condition(goal), first, plan_.steps.size() - 1});
    PlanNode seq{bt::NodeKind::ReactiveSequence, "", 0, std::move(kids)};
    r.node = PlanNode{bt::NodeKind::ReactiveFallback, "", 0, {}};
    r.node->kids.push_back(std::move(cond));
    r.node->kids.push_back(std::move(seq));
    return r;
  }
  auto options = goal.disjuncts();
  if (options.size() > 1) {
    // The tree skips the whole fallback when the goal already holds, so a
    // prediction must not plan for an alternative then (found in review:
    // F (b | !b) & ... & GF b planned Setb() for the b alternative, the tree
    // skipped it, and the G F leg's Condition b failed). An alternative that
    // holds goes first; planning it adds no step.
    auto holdsAll = [](const StateFormula& d, const PlanState& at) {
      auto lits = d.asConjunctionOfLiterals();
      if (!lits) return false;
      for (const auto& l : *lits)
        if (!holdsIn(Literal{*l.atom, l.negated}, at)) return false;
      return true;
    };
    std::stable_partition(options.begin(), options.end(), [&](const StateFormula& d) { return holdsAll(d, st); });
    // Where the robot may be in several cells, the goal holds at those where
    // some alternative does: everywhere, nothing is planned (found in
    // review: F (!P | P) was planned as MoveTo(P), which the tree skipped);
    // somewhere, only a plan of one move is taken, as for a literal.
    auto anyHolds = [&](const PlanState& one) {
      for (const auto& d : options)
        if (holdsAll(d, one)) return true;
      return false;
    };
    const CellSet heldAt = holdsAll(options.front(), st) || !goal.mentions(AtomRef::Kind::RobotIn)
                               ? CellSet()
                               : cellsHolding(st, anyHolds);
    if (!heldAt.empty() && heldAt == st.robot) {
      r.node = PlanNode{bt::NodeKind::Condition, goal.text, plan_.condition(goal), {}};
      return r;
    }
    std::string reasons;
    for (auto& d : options) {
      Snapshot snap = snapshot(st);
      Result sub = expand(d, st);
      // The tree's fallback succeeds as soon as any alternative holds: a
      // plan for this one that passes a state where the goal holds before
      // its last step would be cut short there, and its prediction would
      // be wrong (found in review: GF (a | b) & GF (a & b) planned Setb(),
      // Seta(); Seta() was halted as b made a | b hold). Such a plan is
      // not taken.
      // A move with steps after it may pass a place another alternative
      // names, where the fallback stops too (found in review: F (b | B) &
      // F (B & a) planned MoveTo(P), SetB(), the way to P crossed B, SetB()
      // never ran, and Seta()'s b failed).
      bool otherPlace = false;
      for (const auto& alt : options) otherPlace = otherPlace || (&alt != &d && alt.mentions(AtomRef::Kind::RobotIn));
      bool cut = false, moves = false;
      // A tick after an event the goal may hold by itself (an alternative
      // reading its negation): a plan with a step would be stopped there
      // (found in review: F (!image(A) | B) right after Snap(A) planned
      // MoveTo(B), which was halted a tick later, half-way).
      if (sub.node && !snap.state.events.empty() && plan_.steps.size() > snap.steps) {
        PlanState later = snap.state;
        later.events.clear();
        for (const auto& alt : options) cut = cut || holdsAll(alt, later);
      }
      for (size_t i = snap.steps; sub.node && i < plan_.steps.size(); ++i) {
        const bool motion = plan_.actions[plan_.steps[i].action].isMotion();
        moves = moves || motion;
        if (i + 1 == plan_.steps.size()) break;
        cut = cut || (motion && otherPlace);
        for (const auto& alt : options) cut = cut || holdsAll(alt, plan_.steps[i].after);
      }
      if (sub.node && cut) {
        restore(snap, st);
        reasons += (reasons.empty() ? "" : "; ") + d.text + ": its plan makes another alternative hold before it ends";
        continue;
      }
      if (sub.node && !heldAt.empty() && !oneMoveWhereHeld(heldAt, snap.steps, plan_.condition(goal), st)) {
        restore(snap, st);
        reasons += (reasons.empty() ? "" : "; ") + d.text + ": " + goal.text + kSkippedWhereHeld;
        continue;
      }
      if (sub.node) {
        // A move of this plan may pass a place another alternative names,
        // and the fallback ends there: where the robot then is, the
        // prediction no longer knows (found in review: F (A | P) & F A
        // stopped in P, and F A was a bare Condition A).
        // (Where it may hold already, oneMoveWhereHeld made the stop.)
        if (moves && otherPlace && heldAt.empty() && plan_.actions[plan_.steps.back().action].isMotion())
          plan_.stops.push_back({plan_.condition(goal), plan_.steps.size() - 1});
        // An alternative that reads a place under a negation holds as soon
        // as the move leaves it, wherever that is: the robot's place is
        // then unknown (found in review: F (!Q | S) from Q stopped at the
        // first cell out of Q, and F (S | Q) had been planned as held).
        bool leaves = false;
        if (moves)
          for (const auto& alt : options) {
            if (&alt == &d) continue;
            leaves = leaves || alt.mentionsNegated(AtomRef::Kind::RobotIn);
            for (const auto& atom : alt.atoms())
              if (atom.kind == AtomRef::Kind::RobotIn) {
                st.robot = st.robot.unite(atom.cells);
                st.robotTerm.reset();
              }
          }
        if (leaves) st.robot = CellSet();
        PlanNode cond{bt::NodeKind::Condition, goal.text, plan_.condition(goal), {}};
        r.node = PlanNode{bt::NodeKind::ReactiveFallback, "", 0, {}};
        r.node->kids.push_back(std::move(cond));
        r.node->kids.push_back(std::move(*sub.node));
        return r;
      }
      restore(snap, st);
      reasons += (reasons.empty() ? "" : "; ") + sub.error;
    }
    r.error = "no alternative of " + goal.text + " can be planned: " + reasons;
    return r;
  }
  r.error = "cannot plan for '" + goal.text +
            "': write the goal as atoms and negated atoms joined by & or |";
  return r;
}

}  // namespace btsynth::interp
