// SPDX-License-Identifier: GPL-3.0-or-later
#include "interpreter/synthesis/MissionSynthesis.h"

#include <algorithm>

namespace btsynth::interp {

namespace {

using lang::ConjunctKind;

// Two plans of the same sub-tree from different predictions differ where a
// condition held in one (a leaf) and was planned for in the other (a
// fallback on that very condition). The fallback covers both; any other
// difference means the goals do not return to the same state.
std::optional<PlanNode> merge(const PlanNode& a, const PlanNode& b) {
  if (a.kind == bt::NodeKind::Condition && b.kind == bt::NodeKind::ReactiveFallback &&
      !b.kids.empty() && b.kids[0].kind == bt::NodeKind::Condition && b.kids[0].label == a.label &&
      b.kids[0].payload == a.payload)
    return b;
  if (b.kind == bt::NodeKind::Condition && a.kind == bt::NodeKind::ReactiveFallback)
    return merge(b, a);
  if (a.kind != b.kind || a.label != b.label || a.payload != b.payload || a.kids.size() != b.kids.size())
    return std::nullopt;
  PlanNode out{a.kind, a.label, a.payload, {}};
  for (size_t i = 0; i < a.kids.size(); ++i) {
    auto k = merge(a.kids[i], b.kids[i]);
    if (!k) return std::nullopt;
    out.kids.push_back(std::move(*k));
  }
  return out;
}

bt::NodeId layOut(const PlanNode& n, bt::Tree& t) {
  if (!bt::isControl(n.kind)) return t.addLeaf(n.kind, n.payload, n.label);
  std::vector<bt::NodeId> kids;
  for (const auto& k : n.kids) kids.push_back(layOut(k, t));
  return t.addControl(n.kind, kids, n.label);
}

// The order of each sequence's preconditions in a planned sub-tree, by its
// owner (BackChainer::preferOrders): a sequence ending in an action is
// that action's preconditions; one under a goal's fallback without an
// action is the goal's literals.
std::string literalOf(const PlanNode& n) {
  if (n.kind == bt::NodeKind::Condition) return n.label;
  if (n.kind == bt::NodeKind::ReactiveFallback && !n.kids.empty() && n.kids[0].kind == bt::NodeKind::Condition)
    return n.kids[0].label;
  return "";
}

void collectOrders(const PlanNode& n, BackChainer::OrderHints& out, const std::string& goal = "") {
  if (n.kind == bt::NodeKind::ReactiveSequence && !n.kids.empty()) {
    const bool action = n.kids.back().kind == bt::NodeKind::Action;
    const std::string owner = action ? n.kids.back().label : goal;
    std::vector<std::string> lits;
    for (size_t i = 0; i + (action ? 1 : 0) < n.kids.size(); ++i) lits.push_back(literalOf(n.kids[i]));
    if (!owner.empty() && lits.size() > 1) out[owner] = std::move(lits);
  }
  const std::string here = n.kind == bt::NodeKind::ReactiveFallback ? literalOf(n) : "";
  for (const auto& k : n.kids) collectOrders(k, out, here);
}

// The cells where a condition on the robot's place holds, when it is one
// place or a disjunction of places; else nothing known.
std::optional<CellSet> placeCells(const StateFormula& f) {
  if (const AtomRef* a = f.singleAtom()) return a->kind == AtomRef::Kind::RobotIn ? std::optional(a->cells) : std::nullopt;
  const auto ds = f.disjuncts();
  if (ds.size() < 2) return std::nullopt;
  CellSet cells;
  for (const auto& d : ds) {
    const AtomRef* a = d.singleAtom();
    if (!a || a->kind != AtomRef::Kind::RobotIn) return std::nullopt;
    cells = cells.unite(a->cells);
  }
  return cells;
}

// Where a sequence's child leaves the robot at the tick it succeeds: for a
// fallback of a place and a move into it (or a fallback of a smaller place
// and its move, as a disjunction's), the place's cells; else nothing known.
std::optional<CellSet> placeAfter(const PlanNode& n, const Plan& plan) {
  if (n.kind != bt::NodeKind::ReactiveFallback || n.kids.size() != 2 || n.kids[0].kind != bt::NodeKind::Condition)
    return std::nullopt;
  const auto cells = placeCells(plan.conditions[n.kids[0].payload]);
  if (!cells) return std::nullopt;
  const PlanNode& second = n.kids[1];
  if (second.kind == bt::NodeKind::Action) {
    const auto& move = plan.actions[second.payload].motionTarget;
    return move && move->subsetOf(*cells) ? cells : std::nullopt;
  }
  const auto inner = placeAfter(second, plan);
  return inner && inner->subsetOf(*cells) ? cells : std::nullopt;
}

// Whether a condition of place literals holds wherever the robot is in
// `cells`.
bool holdsThroughout(const StateFormula& f, const CellSet& cells) {
  if (const auto any = placeCells(f)) return cells.subsetOf(*any);   // a place, or places in a disjunction
  const auto lits = f.asConjunctionOfLiterals();
  if (!lits) return false;
  for (const auto& l : *lits) {
    if (l.atom->kind != AtomRef::Kind::RobotIn) return false;
    if (l.negated ? !cells.disjointFrom(l.atom->cells) : !cells.subsetOf(l.atom->cells)) return false;
  }
  return true;
}

// A condition on the robot's place with nothing to make it hold again
// (not the condition of a fallback): the label, or empty. A condition a
// sequence reads at the tick its siblings before it succeed, where they
// leave the robot where it holds, is made to hold by their moves (found in
// review: the !S of GF (A & !S) read after A's fallback, A and S apart;
// the second P | A of GF (A | P) & GF (P | A)). A ReactiveSequence ticks
// every child again at every tick, so all of them count; a sequence with
// memory goes on to the next child at the tick one succeeds, so only the
// one just before (and conditions read with it).
std::string barePlaceCondition(const PlanNode& n, const Plan& plan) {
  if (n.kind == bt::NodeKind::Condition)
    return plan.conditions[n.payload].mentions(AtomRef::Kind::RobotIn) ? n.label : "";
  const bool reactive = n.kind == bt::NodeKind::ReactiveSequence;
  const bool memory = n.kind == bt::NodeKind::Sequence || n.kind == bt::NodeKind::SequenceWithMemory;
  std::optional<CellSet> where;   // where the children read so far leave the robot
  for (size_t i = 0; i < n.kids.size(); ++i) {
    if (i == 0 && n.kind == bt::NodeKind::ReactiveFallback) continue;
    const PlanNode& k = n.kids[i];
    if ((reactive || memory) && where && k.kind == bt::NodeKind::Condition &&
        holdsThroughout(plan.conditions[k.payload], *where))
      continue;
    if (std::string l = barePlaceCondition(k, plan); !l.empty()) return l;
    if (reactive) {
      if (auto cells = placeAfter(k, plan)) where = where ? where->intersect(*cells) : *cells;
    } else if (memory) {
      where = placeAfter(k, plan);
    }
  }
  return "";
}

struct Pass {
  std::vector<PlanNode> nodes;
  std::vector<StepRange> ranges;
  std::string error;
  size_t failedAt = 0;
  bool interrupted = false;
};

Pass planPass(const std::vector<size_t>& order, const MissionSpec& spec, const Model& model,
              const Resolver& resolver, Plan& plan, PlanState& st, bool keepPlaces,
              const SynthesisControl* control, const BackChainer::OrderHints* hints) {
  Pass p;
  BackChainer chainer(model, resolver, plan);
  chainer.preferOrders(hints);
  chainer.keepPlaces(keepPlaces);
  chainer.setControl(control);
  for (size_t k = 0; k < order.size(); ++k) {
    const auto& item = spec.items[order[k]];
    size_t begin = plan.steps.size();
    auto r = chainer.expand(item.body, st);
    if (!r.node) {
      p.error = r.error;
      p.failedAt = k;
      p.interrupted = chainer.interrupted();
      return p;
    }
    p.nodes.push_back(std::move(*r.node));
    p.ranges.push_back({begin, plan.steps.size()});
  }
  return p;
}

}  // namespace

SynthesizedMission synthesizeMission(const MissionSpec& spec, const Model& model,
                                     const Resolver& resolver, const PlanState& start,
                                     const std::map<uint32_t, AtomRef>& factAtoms,
                                     const SynthesisControl* control) {
  SynthesizedMission m;
  auto interrupted = [&m] {
    m.cancelled = true;
    m.error = "interrupted";
    return std::move(m);
  };
  m.plan.factAtoms = factAtoms;
  std::vector<size_t> fs, gfs, rs;
  // A reaction's detour, or the shield of a next-step response, can take
  // the robot away from a place the prediction says it is in: every place
  // the plan needs is then guarded by its move (found by ExactGame's long
  // mode: a patrol whose targets all held at the start had no move, the
  // shield pushed the robot off, and its tree failed).
  bool keepPlaces = false, pushes = false;
  for (size_t i = 0; i < spec.items.size(); ++i) {
    switch (spec.items[i].kind) {
      case ConjunctKind::Reach: fs.push_back(i); break;
      case ConjunctKind::Recur: gfs.push_back(i); break;
      case ConjunctKind::Reaction: rs.push_back(i); keepPlaces = true; break;
      case ConjunctKind::NextResponse: keepPlaces = pushes = true; break;
      default: break;
    }
  }
  // An environment agent, too, in a patrol: between cycles the robot keeps
  // to the cycle's region while the agent moves, off the place it ended in
  // (found in review: GF A & GF P & GF A from A, Condition A failed at the
  // second cycle).
  const bool agentMoves = !model.agents.empty() && !gfs.empty();
  keepPlaces = keepPlaces || agentMoves;

  // The whole first pass and the cycles, planned again (at most
  // kMaxHintRounds times) when a cycle orders some preconditions otherwise.
  BackChainer::OrderHints hints;
  constexpr int kMaxHintRounds = 4;
  std::vector<size_t> order;
  Pass pass;
  PlanState st;
  std::vector<PlanNode> gfNodes;
  for (int hintRound = 0;; ++hintRound) {
    bool retry = false;
    m.plan = Plan();
    m.plan.factAtoms = factAtoms;
    m.cycleSteps = {};
    // First pass: F goals, then G F goals (Algorithm 2, lines 4-12). A goal
    // that cannot be planned after the ones before it moves one place
    // earlier within its group (IncreasePriority, lines 13-16) until an order
    // works or every order has been tried.
    order = fs;
    order.insert(order.end(), gfs.begin(), gfs.end());
    const size_t maxAttempts = order.size() * order.size() + 1;
    for (size_t attempt = 0;; ++attempt) {
      m.plan.dropStepsFrom(0);
      st = start;
      pass = planPass(order, spec, model, resolver, m.plan, st, keepPlaces, control, &hints);
      if (pass.error.empty()) break;
      if (pass.interrupted) return interrupted();
      size_t k = pass.failedAt;
      const bool recurring = spec.items[order[k]].kind == ConjunctKind::Recur;
      size_t groupBegin = recurring ? fs.size() : 0;
      if (k == groupBegin || attempt + 1 >= maxAttempts) {
        m.error = spec.items[order[k]].text + ": " + pass.error;
        return m;
      }
      std::swap(order[k], order[k - 1]);
    }
    // The tree ends the pass at a tick, and whatever comes next (the next
    // cycle, the next mission) ticks later: the last action's events are
    // over by then.
    st.events.clear();
    m.endState = st;

    // Second pass over the G F goals from where a cycle ends: the same tree
    // must serve every cycle.
    gfNodes.assign(pass.nodes.begin() + static_cast<long>(fs.size()), pass.nodes.end());
    if (!gfs.empty()) {
      std::vector<size_t> gfOrder(order.begin() + static_cast<long>(fs.size()), order.end());
      // Plan cycle after cycle until a cycle starts from a state already
      // planned from and merging changed nothing: from then on every cycle
      // repeats one already in the tree. Plan states are finite, so this
      // settles; kMaxCycleRounds only turns a pathological bank into a
      // refusal (never a tree that was not shown to serve every cycle).
      constexpr int kMaxCycleRounds = 1000;
      PlanState cyc = st;
      std::vector<PlanState> cycleStarts;
      for (int round = 0;; ++round) {
        if (round == kMaxCycleRounds) {
          m.error = spec.items[gfOrder.front()].text + ": the G F goals' cycles do not settle within " +
                    std::to_string(kMaxCycleRounds) + " passes";
          return m;
        }
        cyc.events.clear();   // as at the end of the first pass
        const bool seenStart = std::find(cycleStarts.begin(), cycleStarts.end(), cyc) != cycleStarts.end();
        cycleStarts.push_back(cyc);
        size_t begin = m.plan.steps.size();
        Pass again = planPass(gfOrder, spec, model, resolver, m.plan, cyc, keepPlaces, control, &hints);
        if (again.interrupted) return interrupted();
        if (!again.error.empty()) {
          m.error = spec.items[gfOrder[again.failedAt]].text + " cannot be repeated: " + again.error;
          return m;
        }
        m.cycleSteps = {begin, m.plan.steps.size()};
        bool same = true;
        for (size_t k = 0; k < gfNodes.size(); ++k) {
          auto merged = merge(gfNodes[k], again.nodes[k]);
          if (!merged) {
            // The cycle may have planned the preconditions in another order
            // (from the end of a cycle a condition the first pass found true
            // needs planning, and planning it undoes another): plan again
            // from the start preferring the cycle's orders, once per new order.
            BackChainer::OrderHints found = hints;
            for (const auto& node : again.nodes) collectOrders(node, found);
            if (found != hints && hintRound < kMaxHintRounds) {
              hints = std::move(found);
              retry = true;
              break;
            }
            m.error = spec.items[gfOrder[k]].text +
                      ": the G F goals do not bring the world back to the same state, so one tree "
                      "cannot serve every cycle";
            return m;
          }
          same = same && merged->size() == gfNodes[k].size();
          gfNodes[k] = std::move(*merged);
        }
        if (retry || (same && seenStart)) break;
      }
    }
    if (retry) continue;
    break;
  }

  // Reactions are planned from the mission's start: their trigger can come
  // at any time, and docs/semantics.md says what the winning set checks.
  // The robot may be anywhere by then, so its place is left unknown: a
  // goal on a place where it happens to start still gets its move. The
  // trigger may come after any of the plan's steps too, so the answer is
  // planned again from each predicted state, and the plans merged (found in
  // review: G (!P -> F !door) & F door & GF P planned nothing for !door,
  // which held at the start; after Open() the answer's Condition !door
  // failed). What the answers change themselves is refused by the winning
  // set where anything else reads it (Solver::walkAll).
  std::vector<PlanState> triggerStates;
  std::vector<std::string> triggerAfter;   // the step each state follows, for reasons
  auto addTriggerState = [&](PlanState s, std::string after) {
    s.robot = CellSet();
    s.robotTerm.reset();
    if (std::find(triggerStates.begin(), triggerStates.end(), s) != triggerStates.end()) return;
    triggerStates.push_back(std::move(s));
    triggerAfter.push_back(std::move(after));
  };
  addTriggerState(start, "");
  for (const auto& step : m.plan.steps) addTriggerState(step.after, m.plan.actions[step.action].label);
  constexpr size_t kMaxTriggerStates = 256;   // a refusal past it, never a cut
  std::vector<PlanNode> guards;
  for (size_t r = 0; r < rs.size(); ++r) {
    const auto& item = spec.items[rs[r]];
    // A trigger that an event's end can raise (an event under a negation)
    // rises a tick after the event, between two observations of the trace:
    // the executor and the checker would count it at different times
    // (found in review: G (!ring -> F P) beside Ring() was answered where
    // the checker saw no rise, and left a rise it saw unanswered).
    if (item.trigger.mentionsNegated(AtomRef::Kind::Event)) {
      m.error = item.text + ": its trigger may rise when an event is over, between two observations, and such a "
                            "trigger is not followed yet";
      return m;
    }
    size_t begin = m.plan.steps.size();
    std::optional<PlanNode> node;
    for (size_t k = 0; k < triggerStates.size(); ++k) {
      PlanState rst = triggerStates[k];
      const size_t before = m.plan.steps.size();
      BackChainer chainer(model, resolver, m.plan);
      chainer.setControl(control);
      auto res = chainer.expand(item.body, rst);
      if (chainer.interrupted()) return interrupted();
      if (!res.node) {
        m.error = item.text + ": " + (k > 0 ? "when its trigger comes after " + triggerAfter[k] + ": " : "") +
                  res.error;
        return m;
      }
      // The answer's own end is a state a trigger may come in too (found in
      // review: an answer that picks O up, triggered again with O held,
      // skipped the move its B relied on).
      addTriggerState(rst, "the answer of " + item.text);
      if (triggerStates.size() > kMaxTriggerStates) {
        m.error = item.text + ": its answer would be planned from more than " + std::to_string(kMaxTriggerStates) +
                  " predicted states";
        return m;
      }
      if (!node) {
        node = std::move(res.node);
        continue;
      }
      auto merged = merge(*node, *res.node);
      if (merged && merged->size() == node->size()) {
        m.plan.dropStepsFrom(before);   // this state's plan is already covered
        continue;
      }
      bool moves = false;
      for (size_t i = begin; i < m.plan.steps.size(); ++i)
        moves = moves || m.plan.actions[m.plan.steps[i].action].isMotion();
      if (!merged || moves) {
        m.error = item.text + ": its answer differs when the trigger comes after " + triggerAfter[k] +
                  ", and such an answer is not planned yet";
        return m;
      }
      node = std::move(merged);
    }
    auto res = BackChainer::Result{std::move(node), {}};
    SynthesizedMission::Reaction info{rs[r], m.plan.condition(item.trigger), {begin, m.plan.steps.size()}};
    m.reactions.push_back(info);
    PlanNode guard{bt::NodeKind::ReactiveFallback, "", 0, {}};
    guard.kids.push_back({bt::NodeKind::NotTriggered, "NotTriggered(" + item.trigger.text + ")",
                          static_cast<uint32_t>(r), {}});
    PlanNode answer{bt::NodeKind::ReactiveSequence, "", 0, {}};
    answer.kids.push_back(std::move(*res.node));
    answer.kids.push_back({bt::NodeKind::Acknowledge, "Acknowledge(" + item.trigger.text + ")",
                           static_cast<uint32_t>(r), {}});
    guard.kids.push_back(std::move(answer));
    guards.push_back(std::move(guard));
  }

  // A reaction comes first in the root, and its answer may move the robot
  // before a goal's condition is read: a place condition that held when
  // planned, with no move to make it hold again, would then fail (found in
  // review: F !B & G (!B -> F B) moved into B at once, and Condition !B
  // failed).
  // The shield of a next-step response moves the robot at decision points
  // after the tree's tick: a leg read at the first tick is read before any
  // push, every later one (and every cycle) after some (found in review:
  // G (b -> X A) & GF !A was called realizable; the shield kept the robot
  // in A, and the cycle's Condition !A failed).
  //
  // A goal that is a bare condition, read at the tick the goal before it
  // succeeds (the root's sequence goes on within the tick), where that goal
  // leaves the robot where it holds, is made to hold by that goal's move.
  // Not the first of the F goals or of the cycle: in a later pass the
  // cycle's first goal comes after the F goals' OneTime flags.
  auto goalNode = [&](size_t k) -> const PlanNode& { return k >= fs.size() ? gfNodes[k - fs.size()] : pass.nodes[k]; };
  auto heldByTheGoalBefore = [&](size_t k) {
    const PlanNode& node = goalNode(k);
    if (k == 0 || k == fs.size() || node.kind != bt::NodeKind::Condition) return false;
    const auto where = placeAfter(goalNode(k - 1), m.plan);
    return where && holdsThroughout(m.plan.conditions[node.payload], *where);
  };
  if (!rs.empty() || pushes)
    for (size_t k = 0; k < order.size(); ++k) {
      const bool readFirst = rs.empty() && k < fs.size() && pass.ranges[k].begin == 0 && pass.ranges[k].end == 0;
      if (readFirst || heldByTheGoalBefore(k)) continue;
      const PlanNode& node = goalNode(k);
      if (std::string l = barePlaceCondition(node, m.plan); !l.empty()) {
        m.error = spec.items[order[k]].text + ": " + l + " holds when planned, but " +
                  (rs.empty() ? "a next-step response's shield may move the robot before it is read"
                              : "a reaction may move the robot first") +
                  ", and it has no move of its own to make it hold again";
        return m;
      }
    }
  // With an agent, every cycle after the first is read after the steps
  // between cycles: the agent's game refuses such a patrol (UNDECIDED; the
  // first pass, F goals included, is read before any).
  if (agentMoves && rs.empty() && !pushes)
    for (size_t k = fs.size(); k < order.size() && m.heldPlaceBetweenCycles.empty(); ++k)
      if (std::string l = heldByTheGoalBefore(k) ? "" : barePlaceCondition(goalNode(k), m.plan); !l.empty())
        m.heldPlaceBetweenCycles = spec.items[order[k]].text + ": " + l +
                                   " holds when planned, but the steps between cycles (away from the agent " +
                                   model.agents.front().name + ") may end where it does not, and it has no "
                                   "move of its own to make it hold again";

  // Compose (Algorithm 3's Selector(OneTime, ...) and Algorithm 2's Sequence).
  std::vector<PlanNode> subs;
  for (size_t k = 0; k < order.size(); ++k) {
    const bool recurring = k >= fs.size();
    m.goals.push_back({order[k], recurring, pass.ranges[k]});
    if (recurring) {
      subs.push_back(std::move(gfNodes[k - fs.size()]));
      continue;
    }
    uint32_t flag = static_cast<uint32_t>(m.oneTimeFlags++);
    std::string name = "OneTime" + std::to_string(flag + 1);
    PlanNode once{bt::NodeKind::Fallback, "", 0, {}};
    once.kids.push_back({bt::NodeKind::OneTime, name, flag, {}});
    PlanNode run{bt::NodeKind::Sequence, "", 0, {}};
    run.kids.push_back(std::move(pass.nodes[k]));
    run.kids.push_back({bt::NodeKind::DisableOneTime, "DisableOneTime(" + name + ")", flag, {}});
    once.kids.push_back(std::move(run));
    subs.push_back(std::move(once));
  }
  std::optional<PlanNode> root;
  if (!subs.empty()) root = PlanNode{bt::NodeKind::SequenceWithMemory, "", 0, std::move(subs)};
  if (!guards.empty()) {
    PlanNode top{bt::NodeKind::ReactiveSequence, "", 0, std::move(guards)};
    if (root) top.kids.push_back(std::move(*root));
    root = std::move(top);
  }
  if (root) m.tree.setRoot(layOut(*root, m.tree));
  return m;
}

}  // namespace btsynth::interp
