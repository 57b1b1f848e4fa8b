// SPDX-License-Identifier: GPL-3.0-or-later
// `mission NAME: FORMULA`: classify (lang/Classifier.h), resolve, synthesize
// the tree (Algorithm 2), compute the winning set (Algorithm 9), report, and
// queue it if it is realizable (Algorithm 1). The resolve and plan steps are
// shared with the re-plans after a change (Changes.cpp).
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>

#include "interpreter/session/MissionReport.h"
#include "interpreter/session/Progress.h"
#include "interpreter/session/SessionState.h"
#include "interpreter/synthesis/MissionSynthesis.h"
#include "interpreter/winning/AgentGame.h"
#include "interpreter/winning/VisitGame.h"
#include "interpreter/winning/WinningRegion.h"
#include "lang/Classifier.h"
#include "lang/Parser.h"

namespace btsynth::interp {

using lang::Diagnostic;

namespace {

std::string ms(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f ms", v);
  return buf;
}

bool live(const MissionRecord& m) {
  return m.status == MissionRecord::Status::Queued || m.status == MissionRecord::Status::Running;
}

}  // namespace

PlanState SessionState::predictionAfter(const MissionRecord& m) const {
  const bool replanned = m.pending && m.pending->realizable;
  if (m.pending && !m.pending->realizable) {
    // It stops at its next cell centre.
    return exec_->currentPrediction(symbols_.objects.size());
  }
  const SynthesizedMission& synth = replanned ? m.pending->synth : m.synth;
  PlanState s = synth.endState;
  s.robot = replanned ? m.pending->winning.endCells : m.winning.endCells;
  s.objects.resize(std::max(s.objects.size(), symbols_.objects.size()));
  if (&m != exec_->active()) return s;   // a queued plan is made again at every change
  // The running mission's plan was made from the state when it started (or
  // was last re-planned); statements have changed facts and objects since.
  // What its actions never change holds at its end as it holds now.
  std::vector<uint8_t> factTouched(symbols_.facts.size(), 0), objectTouched(s.objects.size(), 0);
  for (const auto& a : synth.plan.actions) {
    for (const auto& [fact, value] : a.factEffects)
      if (fact < factTouched.size()) factTouched[fact] = 1;
    for (const auto& e : a.objectEffects)
      if (e.object < objectTouched.size()) objectTouched[e.object] = 1;
  }
  for (uint32_t f = 0; f < factTouched.size(); ++f) {
    if (factTouched[f]) continue;
    if (exec_->fact(f)) s.facts.insert(f);
    else s.facts.erase(f);
  }
  for (uint32_t o = 0; o < objectTouched.size(); ++o) {
    if (objectTouched[o]) continue;
    PlanState::ObjectPlace place;
    if (auto c = exec_->objectCell(o)) place = {true, CellSet::single(*c), Term(model_.grid.cell(*c))};
    s.objects[o] = std::move(place);
  }
  return s;
}

void SessionState::addAnswerEffects(const MissionRecord& m, AnswerEffects& into) const {
  const bool replanned = m.pending && m.pending->realizable;
  if (replanned) addAnswerEffects(*m.pending, m.name, into);
  else addAnswerEffects(m, m.name, into);
}

void SessionState::addAnswerEffects(const MissionPlan& p, const std::string& name, AnswerEffects& into) const {
  for (const auto& r : p.synth.reactions) {
    const std::string who = name + "'s " + p.spec.items[r.item].text;
    for (size_t i = r.steps.begin; i < r.steps.end; ++i) {
      const GroundAction& a = p.synth.plan.actions[p.synth.plan.steps[i].action];
      for (const auto& [fact, value] : a.factEffects) into.facts.try_emplace(fact, who);
      if (!a.objectEffects.empty() && into.objects.empty()) into.objects = who;
    }
  }
  for (const auto& [fact, who] : p.uncertainEndFacts) into.facts.try_emplace(fact, who);
}

SessionState::Planned SessionState::planAfterAnswers(const std::string& name, const MissionSpec& spec,
                                                     const PlanState& start, const CellSet& startCells,
                                                     const AnswerEffects& ahead) {
  Planned p = planMission(name, spec, start, startCells);
  if (p.cancelled || !p.synth.ok() || !p.winning.realizable) return p;
  if (ahead.facts.empty() && ahead.objects.empty()) return p;
  // What the mission reads: its conjuncts and its actions' preconditions.
  std::set<uint32_t> reads;
  bool readsObjects = false;
  auto note = [&](const AtomRef& atom) {
    if (atom.kind == AtomRef::Kind::Fact) reads.insert(atom.id);
    readsObjects = readsObjects || atom.kind == AtomRef::Kind::ObjectIn;
  };
  for (const auto& item : spec.items)
    for (const auto* f : {&item.body, &item.trigger})
      for (const auto& atom : f->atoms()) note(atom);
  for (const auto& a : p.synth.plan.actions) {
    for (const auto& l : a.pre) note(l.atom);
    readsObjects = readsObjects || !a.objectEffects.empty();
  }
  auto undecided = [&](std::string why) {
    p.winning.realizable = false;
    p.winning.undecided = true;
    p.winning.counter.reset();
    p.winning.reason = std::move(why);
    return p;
  };
  if (readsObjects && !ahead.objects.empty())
    return undecided(ahead.objects + " may move an object, which this mission reads, and where it leaves it is "
                     "not predicted");
  std::vector<uint32_t> facts;
  for (const auto& [fact, who] : ahead.facts)
    if (reads.count(fact)) facts.push_back(fact);
  if (facts.empty()) return p;
  if (facts.size() > kMaxAnswerFacts)
    return undecided(std::to_string(facts.size()) + " facts it reads may be changed by the reactions of the missions "
                     "before it (" + ahead.facts.at(facts.front()) + ", ...), more than the " +
                     std::to_string(kMaxAnswerFacts) + " whose values are tried");
  for (uint32_t mask = 1; mask < (1u << facts.size()); ++mask) {
    PlanState v = start;
    std::string flipped, who;
    for (size_t k = 0; k < facts.size(); ++k) {
      if (!(mask & (1u << k))) continue;
      const uint32_t f = facts[k];
      const bool now = v.facts.count(f) == 0;
      if (now) v.facts.insert(f);
      else v.facts.erase(f);
      flipped += (flipped.empty() ? "" : ", ") + symbols_.facts.name(f) + (now ? " true" : " false");
      if (who.empty()) who = ahead.facts.at(f);
    }
    Planned q = planMission(name, spec, v, startCells);
    if (q.cancelled) return q;
    if (q.synth.ok() && q.winning.realizable) {
      // Its end may differ from the base plan's: the missions after it
      // are solved for either (found in review: the answer's a made the
      // next mission plan SetC2(), which set the b a third one forbids).
      const PlanState& e0 = p.synth.endState;
      const PlanState& e1 = q.synth.endState;
      std::set<uint32_t> all(e0.facts.begin(), e0.facts.end());
      all.insert(e1.facts.begin(), e1.facts.end());
      for (uint32_t f : all)
        if (e0.facts.count(f) != e1.facts.count(f)) p.uncertainEndFacts.try_emplace(f, who);
      for (uint32_t f : facts) p.uncertainEndFacts.try_emplace(f, ahead.facts.at(f));
      continue;
    }
    return undecided(who + " may leave " + flipped + " if its trigger comes, and then: " +
                     (q.synth.ok() ? q.winning.reason : "no tree can be made: " + q.synth.error));
  }
  return p;
}

PlanState SessionState::predictedStart() const {
  // A queued mission starts where the one before it gives way.
  for (auto it = missions_.rbegin(); it != missions_.rend(); ++it)
    if (live(**it)) return predictionAfter(**it);
  return exec_->currentPrediction(symbols_.objects.size());
}

std::variant<MissionSpec, Diagnostic> SessionState::resolveSpec(const lang::ClassifiedMission& classified) {
  MissionSpec spec;
  Resolver resolver(model_, symbols_);
  for (size_t i = 0; i < classified.conjuncts.size(); ++i) {
    const auto& c = classified.conjuncts[i];
    MissionSpec::Item item;
    item.kind = c.kind;
    item.text = lang::toSpotString(*c.source);
    item.conjunct = i;
    if (c.trigger) {
      auto q = resolver.stateFormula(*c.trigger);
      if (auto* d = std::get_if<Diagnostic>(&q)) return *d;
      item.trigger = std::get<StateFormula>(std::move(q));
    }
    auto body = resolver.stateFormula(*c.body);
    if (auto* d = std::get_if<Diagnostic>(&body)) return *d;
    item.body = std::get<StateFormula>(std::move(body));
    if ((c.kind == lang::ConjunctKind::Safety || c.kind == lang::ConjunctKind::PersistResponse ||
         c.kind == lang::ConjunctKind::NextResponse) &&
        item.body.mentions(AtomRef::Kind::Input))
      return Diagnostic::error(c.body->range, "'" + item.body.text + "' reads an input, which the environment "
                                              "controls: the robot cannot guarantee it");
    spec.items.push_back(std::move(item));
  }
  return spec;
}

namespace {
// Orders of the F goals tried for a refused mission, the written one
// included: every order of up to four goals (4! = 24).
constexpr size_t kMaxGoalOrders = 24;
// Whether f reads only where the robot is (places and constants): a set of
// cells that no action but a move changes.
bool readsOnlyPlaces(const StateFormula& f) {
  for (const auto& atom : f.atoms())
    if (atom.kind != AtomRef::Kind::RobotIn && atom.kind != AtomRef::Kind::True && atom.kind != AtomRef::Kind::False)
      return false;
  return true;
}
}  // namespace

SessionState::Planned SessionState::planMission(const std::string& name, const MissionSpec& spec,
                                                const PlanState& start, const CellSet& startCells) {
  // --timing reports what the verdict cost: every plan tried (other orders
  // of the F goals, the solves without some conjuncts), not the last only.
  cost_ = {};
  Planned p = planChecked(name, spec, start, startCells);
  p.synthMs = cost_.synthMs;
  p.winning.safetyMs = cost_.safetyMs;
  p.winning.reachMs = cost_.reachMs;
  return p;
}

SessionState::Planned SessionState::planChecked(const std::string& name, const MissionSpec& spec,
                                                const PlanState& start, const CellSet& startCells) {
  Planned p = planInOrders(name, spec, start, startCells);
  if (p.cancelled || !p.synth.ok() || p.winning.realizable || p.winning.undecided) return p;
  // A refusal with reactions is the tree's: its detour answers at once and
  // resumes what it interrupted (docs/semantics.md, "Reactions"). It is
  // compared with the game only for one reaction to an input, answered by
  // one move, among G and G F conjuncts with moves only
  // (ExactGame.ReactionsAreRefusedOnlyWhereTheirGameIsLost); any other
  // refusal stands only if the mission is refused without its reactions
  // too (a strategy for it would win that), else it reads UNDECIDED
  // (found in review: F P & F T & G (alarm -> F B) from a cell of P was
  // refused, the detour's tree going back to P).
  std::vector<size_t> reactions;
  bool others = false;
  for (size_t i = 0; i < spec.items.size(); ++i) {
    const auto kind = spec.items[i].kind;
    if (kind == lang::ConjunctKind::Reaction) reactions.push_back(i);
    others = others || (kind != lang::ConjunctKind::Reaction && kind != lang::ConjunctKind::Safety &&
                        kind != lang::ConjunctKind::Recur);
  }
  if (reactions.empty()) return p;
  bool compared = reactions.size() == 1 && !others;
  if (compared) {
    const auto& r = p.synth.reactions.front();
    compared = r.steps.end == r.steps.begin + 1;
    for (const auto& atom : spec.items[reactions.front()].trigger.atoms())
      compared = compared && atom.kind == AtomRef::Kind::Input;
    for (const auto& a : p.synth.plan.actions) compared = compared && a.isMotion();
  }
  if (compared) return p;
  // A refusal that holds whatever the strategy: a trigger that may hold
  // at the start, where its answer (a place) cannot be forced from inside
  // the G conjuncts' cells (of places). The environment raises it at once.
  const std::optional<CellBits> good = safePlaces(spec, start);
  for (size_t i : reactions) {
    const auto& item = spec.items[i];
    if (!good || !readsOnlyPlaces(item.body)) break;
    CellBits answer = cellsWhere(*game_, item.body, start, true);
    answer &= *good;
    const CellBits forced = reachFixpoint(*game_, *good, answer).cells;
    const CellBits may = cellsWhere(*game_, item.trigger, start, false);
    for (CellIndex c : startCells)
      if (may.test(c) && !forced.test(c)) {
        p.winning.reason = item.text + ": " + item.body.text + " cannot be forced from " + cellText(c) +
                           ", where " + item.trigger.text + " may hold at once (whatever the strategy)";
        return p;
      }
  }
  MissionSpec without = spec;
  std::string texts;
  for (size_t i : reactions) {
    texts += (texts.empty() ? "" : ", ") + spec.items[i].text;
    without.drop(i);
  }
  Planned q = planInOrders(name, without, start, startCells);
  if (q.cancelled) return q;
  if (q.synth.ok() && !q.winning.realizable && !q.winning.undecided) {
    p.winning.reason += " (refused even without " + texts + ")";
    return p;
  }
  p.winning.undecided = true;
  p.winning.counter.reset();
  p.winning.reason = "refused with " + texts + " answered as the tree does (at once, then resuming what it "
                     "interrupted; docs/semantics.md), and realizable without " +
                     (reactions.size() == 1 ? "it" : "them") + ": another way of answering may win. " +
                     "The refusal: " + p.winning.reason;
  return p;
}

SessionState::Planned SessionState::planInOrders(const std::string& name, const MissionSpec& spec,
                                                 const PlanState& start, const CellSet& startCells) {
  Planned p = planOnce(name, spec, start, startCells);
  if (p.cancelled || !p.synth.ok() || p.winning.realizable || p.winning.undecided) return p;
  std::vector<size_t> goals;   // the F conjuncts, by position in spec.items
  for (size_t i = 0; i < spec.items.size(); ++i)
    if (spec.items[i].kind == lang::ConjunctKind::Reach) goals.push_back(i);
  if (goals.size() < 2) return p;
  auto goalTexts = [&](const MissionSpec& s) {
    std::string out;
    for (size_t i : goals) out += (out.empty() ? "" : ", ") + s.items[i].text;
    return out;
  };
  // Every other order of the goals, in lexicographic order of positions
  // (the written one is the first), while they are at most kMaxGoalOrders.
  size_t orders = 1;
  for (size_t k = 2; k <= goals.size(); ++k) orders *= k;
  if (orders <= kMaxGoalOrders) {
    std::vector<size_t> perm(goals.size());
    for (size_t k = 0; k < perm.size(); ++k) perm[k] = k;
    while (std::next_permutation(perm.begin(), perm.end())) {
      MissionSpec other = spec;
      for (size_t k = 0; k < goals.size(); ++k) other.items[goals[k]] = spec.items[goals[perm[k]]];
      Planned q = planOnce(name, other, start, startCells);
      if (q.cancelled) return q;
      if (q.synth.ok() && q.winning.realizable) return q;
    }
  }
  // No order wins (or too many to try). A strategy may still choose the
  // next goal as the run goes. Against an agent that game is not solved
  // (the visit game below is the robot's alone): say so.
  if (!model_.agents.empty()) {
    p.winning.undecided = true;
    p.winning.reason = (orders <= kMaxGoalOrders ? "refused in each of the " + std::to_string(orders) +
                                                       " orders of its F goals (" + goalTexts(spec) + ")"
                                                 : "refused in the written order of its F goals (" +
                                                       goalTexts(spec) + "; more than " +
                                                       std::to_string(kMaxGoalOrders) + " orders: not tried)") +
                       " against the agent; a strategy that chooses the next goal as the run goes may win (not "
                       "solved with an agent yet). In the written order: " + p.winning.reason;
    return p;
  }
  // No order wins (or too many to try). A strategy may still choose the
  // next goal as the run goes. Where the mission is G conjuncts and F goals
  // of places, with moves only, the game of the goals visited decides it.
  if (auto visit = visitGame(spec, p.synth, start, startCells)) {
    if (visit->wins) {
      p.winning.undecided = true;
      p.winning.counter.reset();
      p.winning.reason = "a strategy that chooses the next F goal as the run goes wins (the game of the goals "
                         "visited), but no order of them does, and the tree visits its goals in one order " +
                         std::string(orders <= kMaxGoalOrders ? "(all " + std::to_string(orders) + " tried" : "(the written one tried") +
                         "; docs/semantics.md). In the written order: " + p.winning.reason;
    } else {
      p.winning.reason += "; no order of " + goalTexts(spec) + " wins, fixed or chosen as the run goes (from " +
                          cellText(*visit->lostFrom) + ")";
    }
    return p;
  }
  // Otherwise the refusal is true only if the mission is refused with one
  // F goal alone (the others as F true).
  for (size_t keep : goals) {
    MissionSpec alone = spec;
    for (size_t i : goals)
      if (i != keep) alone.items[i].body = StateFormula{};
    Planned q = planOnce(name, alone, start, startCells);
    if (q.cancelled) return q;
    if (q.synth.ok() && !q.winning.realizable && !q.winning.undecided) {
      // Its reason first: it holds whatever the order.
      p.winning.reason = "with " + spec.items[keep].text + " alone: " + q.winning.reason + " (in the written order: " +
                         p.winning.reason + ")";
      return p;
    }
  }
  p.winning.undecided = true;
  p.winning.counter.reset();
  p.winning.reason = (orders <= kMaxGoalOrders ? "refused in each of the " + std::to_string(orders) +
                                                     " orders of its F goals (" + goalTexts(spec) + ")"
                                               : "refused with its " + std::to_string(goals.size()) +
                                                     " F goals in the written order (more than " +
                                                     std::to_string(kMaxGoalOrders) + " orders: not tried)") +
                     ", and each goal alone is realizable: a strategy that chooses the next goal as the run goes "
                     "may win (not tried; docs/semantics.md). In the written order: " + p.winning.reason;
  return p;
}

std::optional<CellBits> SessionState::safePlaces(const MissionSpec& spec, const PlanState& start) const {
  CellBits good = freeCells(*game_);
  for (const auto& item : spec.items)
    if (item.kind == lang::ConjunctKind::Safety) {
      if (!readsOnlyPlaces(item.body)) return std::nullopt;
      good &= cellsWhere(*game_, item.body, start, true);
    }
  return good;
}

std::optional<VisitGameResult> SessionState::visitGame(const MissionSpec& spec, const SynthesizedMission& synth,
                                                      const PlanState& start, const CellSet& startCells) const {
  for (const auto& a : synth.plan.actions)
    if (!a.isMotion()) return std::nullopt;
  std::optional<CellBits> good = safePlaces(spec, start);
  if (!good) return std::nullopt;
  VisitGameRequest req;
  req.game = game_.get();
  req.good = std::move(*good);
  req.start = startCells;
  for (const auto& item : spec.items) {
    if (item.kind == lang::ConjunctKind::Safety) continue;
    if (item.kind != lang::ConjunctKind::Reach || !readsOnlyPlaces(item.body)) return std::nullopt;
    req.goals.push_back(cellsWhere(*game_, item.body, start, true));
  }
  if (req.goals.size() > kMaxVisitGoals) return std::nullopt;
  return solveVisitGame(req);
}

SessionState::Planned SessionState::planOnce(const std::string& name, const MissionSpec& spec,
                                             const PlanState& start, const CellSet& startCells) {
  Planned p;
  p.spec = spec;
  const auto t0 = std::chrono::steady_clock::now();
  // Ctrl-C at the prompt stops synthesis and the winning-set search; on a
  // terminal, either shows how far it got once it takes over half a second.
  ProgressLine progress(err_, watchedTerminal());
  SynthesisControl synthControl;
  synthControl.cancel = &cancel_;
  if (progress.watched())
    synthControl.progress = [&](uint64_t orders) {
      progress.show("synthesizing " + name + ": " + std::to_string(orders) + " orders of preconditions tried");
    };
  Resolver resolver(model_, symbols_);
  p.synth = synthesizeMission(spec, model_, resolver, start, fact_atoms_, &synthControl);
  progress.clear();
  p.synthMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  cost_.synthMs += p.synthMs;
  if (p.synth.cancelled) {
    p.cancelled = true;
    return p;
  }
  for (const auto& [id, atom] : p.synth.plan.factAtoms) fact_atoms_.emplace(id, atom);
  if (!p.synth.ok()) return p;

  WinningRequest req;
  req.game = game_.get();
  req.model = &model_;
  req.spec = &spec;
  req.mission = &p.synth;
  req.startCells = startCells;
  req.startState = start;
  req.cancel = &cancel_;
  if (progress.watched()) {
    req.progress = [&](const std::string& label, size_t index, size_t count, double share) {
      char buf[160];
      std::snprintf(buf, sizeof buf, "solving %s: %s (%zu of %zu), %.0f%% of its safe set", name.c_str(),
                    label.c_str(), index + 1, count, 100.0 * share);
      progress.show(buf);
    };
  }
  if (!model_.agents.empty()) {
    // With an agent: one game over the robot's and the agent's cells, from
    // where the agent is now (a queued mission is checked again when it
    // starts, from where the agent then is: beforeStart).
    AgentRequest agentReq{&req, exec_->agentState()};
    p.winning = getAgentWinningRegion(agentReq);
  } else {
    p.winning = getWinningRegion(req);
  }
  progress.clear();
  cost_.safetyMs += p.winning.safetyMs;
  cost_.reachMs += p.winning.reachMs;
  p.cancelled = p.winning.cancelled;
  p.startCells = startCells;
  p.startState = start;
  return p;
}

std::variant<MissionSpec, Diagnostic> SessionState::resolveFormula(const std::string& formula) {
  lang::SourceBuffer source("<formula>", formula);
  lang::FormulaParseResult parsed = lang::parseFormula(source);
  if (!parsed.formula) {
    if (!parsed.diagnostics.empty()) return parsed.diagnostics.front();
    return Diagnostic::error(lang::SourceRange{}, "not a formula: " + formula);
  }
  auto classified = lang::classifyMission(*parsed.formula);
  if (auto* d = std::get_if<Diagnostic>(&classified)) return *d;
  return resolveSpec(std::get<lang::ClassifiedMission>(classified));
}

StmtResult SessionState::doMission(const lang::Statement& s, const lang::MissionStmt& m) {
  if (auto e = needRobot(s)) return e;
  if (auto e = checkNewName(m.name)) return e;
  auto classified = lang::classifyMission(*m.formula);
  if (auto* d = std::get_if<Diagnostic>(&classified)) return *d;
  auto record = std::make_unique<MissionRecord>();
  record->name = m.name.text;
  record->formulaText = m.text;
  record->spotText = lang::toSpotString(*m.formula);
  record->classified = std::get<lang::ClassifiedMission>(std::move(classified));
  auto spec = resolveSpec(record->classified);
  if (auto* d = std::get_if<Diagnostic>(&spec)) return *d;
  record->spec = std::get<MissionSpec>(std::move(spec));

  const PlanState start = predictedStart();
  const CellSet startCells = start.robot;
  AnswerEffects ahead;
  for (const auto& other : missions_)
    if (live(*other)) addAnswerEffects(*other, ahead);
  Planned planned = planAfterAnswers(record->name, record->spec, start, startCells, ahead);
  if (planned.cancelled)
    return Diagnostic::error(s.keywordRange, std::string("interrupted while ") +
                                                 (planned.synth.cancelled ? "synthesizing the behavior tree of "
                                                                          : "solving the winning set of ") +
                                                 record->name + "; the mission is not added");
  if (!planned.synth.ok())
    return Diagnostic::error(m.formula->range, "cannot synthesize " + record->name + ": " + planned.synth.error);
  record->adopt(std::move(planned));

  // Report, then trace, then queue.
  traceWorldIfStale();
  const size_t nodes = record->synth.tree.size();
  trace_.mission(exec_->time(), {.name = record->name, .formula = record->formulaText, .status = "synthesized",
                                 .btNodes = int64_t(nodes)});
  trace_.winning(exec_->time(), {record->name, int64_t(record->winning.winning.count()), record->winning.realizable,
                                 record->winning.realizable ? std::string() : record->winning.reason});
  if (options_.traceNodes && nodes) trace_.tree(exec_->time(), NodeTrace::treeEvent(record->name, record->synth.tree));

  out_ << "mission " << record->name << ": " << record->spotText << '\n';
  out_ << "  " << report::kTree << ": " << nodes << " nodes";
  if (nodes) out_ << " (show bt " << record->name << ")";
  out_ << '\n';
  auto planText = [&](StepRange r) {
    std::string t;
    for (size_t i = r.begin; i < r.end; ++i)
      t += (t.empty() ? "" : ", ") + record->synth.plan.actions[record->synth.plan.steps[i].action].label;
    return t;
  };
  std::string first;
  for (const auto& g : record->synth.goals) {
    std::string t = planText(g.steps);
    if (!t.empty()) first += (first.empty() ? "" : ", ") + t;
  }
  if (!first.empty()) out_ << "  " << report::kPlan << ": " << first << '\n';
  if (record->synth.cycleSteps.end > record->synth.cycleSteps.begin)
    out_ << "  " << report::kCycle << ": " << planText(record->synth.cycleSteps) << '\n';
  for (const auto& r : record->synth.reactions)
    out_ << "  " << report::kOn << " " << record->spec.items[r.item].trigger.text << ": " << planText(r.steps) << '\n';
  {
    std::string order;
    size_t last = 0;
    bool written = true;
    for (const auto& item : record->spec.items)
      if (item.kind == lang::ConjunctKind::Reach) {
        written = written && (order.empty() || item.conjunct > last);
        last = item.conjunct;
        order += (order.empty() ? "" : ", ") + item.text;
      }
    if (!written) out_ << "  " << report::kGoalOrder << ": " << order << " (the written order is refused)\n";
  }
  if (record->winning.realizable) {
    std::string from;
    for (CellIndex c : record->startCells) from += (from.empty() ? "" : ", ") + cellText(c);
    // With an agent the verdict is for where it stands now (AgentGame.h).
    if (record->winning.agentStart && !model_.agents.empty())
      from += " with " + model_.agents.front().name + " at " + cellText(*record->winning.agentStart);
    out_ << "  " << report::kWinning << ": " << record->winning.winning.count() << " of " << world_->freeCellCount()
         << " free cells; realizable from " << from << '\n';
  } else {
    out_ << "  " << (record->winning.undecided ? report::kUndecided : report::kUnrealizable) << ": "
         << record->winning.reason << '\n';
  }
  if (options_.timing)
    out_ << "  " << report::kTook << ": synthesis " << ms(planned.synthMs) << ", safety " << ms(record->winning.safetyMs)
         << ", reachable " << ms(record->winning.reachMs) << '\n';
  if (record->winning.realizable) {
    size_t ahead = exec_->queue().size() + (exec_->active() ? 1 : 0);
    // Behind another mission, the agent will have moved when it starts: it
    // is decided again then (checkStart), and may not start.
    const std::string again = ahead && !model_.agents.empty()
                                  ? "; decided again when it starts, with " + model_.agents.front().name + " where it is then"
                                  : "";
    out_ << "  " << report::kQueued << (ahead ? " after " + std::to_string(ahead) + (ahead == 1 ? " mission" : " missions")
                                 : std::string(": runs next")) << again << '\n';
    record->status = MissionRecord::Status::Queued;
    exec_->enqueue(record.get());
  } else {
    out_ << "  " << report::kNotQueued << ": it will not run\n";
    record->status = MissionRecord::Status::Unrealizable;
    record->changesAtVerdict = changes_;
    verdict_failed_ = true;
  }
  missions_.push_back(std::move(record));
  return std::nullopt;
}

}  // namespace btsynth::interp
