// SPDX-License-Identifier: GPL-3.0-or-later
#include "interpreter/winning/WinningRegion.h"

#include <algorithm>
#include <cassert>
#include <chrono>
#include <exception>
#include <functional>
#include <map>
#include <optional>
#include <thread>
#include <unordered_map>

#include "interpreter/winning/Cut.h"

namespace btsynth::interp {

namespace {

using lang::ConjunctKind;
using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

std::string cellListText(const world::GridSpec& g, const CellSet& s) {
  std::string out;
  size_t shown = 0;
  for (CellIndex c : s) {
    if (shown == 4) { out += ", ..."; break; }
    out += (shown++ ? ", " : "") + cellName(g, c);
  }
  return out;
}

// Who forbids a cell, for messages: the zone "RZ1" when the conjunct is
// G !RZ1, else the conjunct itself.
std::string ownerName(const MissionSpec::Item& item) {
  auto lits = item.body.asConjunctionOfLiterals();
  if (lits && lits->size() == 1 && (*lits)[0].negated) return (*lits)[0].atom->text;
  return item.text;
}

// Is there a valuation of the inputs under which `f` is `want`? `known`
// gives every other atom's value. Exact: a search over the inputs that
// stops as soon as the known part and the inputs chosen so far decide `f`
// (three-valued evaluation), so `i1 | ... | i13` is decided on its first
// branch, not over 2^13 valuations. A formula that stays undecided over
// more than kInputSearchBudget partial valuations is reported, never
// guessed (InputSearchTooLarge, caught by getWinningRegion).
constexpr uint64_t kInputSearchBudget = uint64_t(1) << 20;

// Whether action `a`'s effects may change `atom`: a fact it sets or
// clears, or (any object effect) an object's place.
bool changesAtom(const GroundAction& a, const AtomRef& atom) {
  if (atom.kind == AtomRef::Kind::ObjectIn) return !a.objectEffects.empty();
  if (atom.kind != AtomRef::Kind::Fact) return false;
  for (const auto& [fact, value] : a.factEffects)
    if (atom.id == fact) return true;
  return false;
}

struct InputSearchTooLarge {
  std::string formula;
  std::string reason;   // when set, the whole message (another search too costly to finish)
};

// Sets of next-step responses that may be due together, each its own
// demand on the response fixpoint: past this many, the mission is reported
// as too costly to decide, never decided on part of them.
constexpr size_t kMaxResponseDemands = 4096;

// G (q -> G s) conjuncts decided exactly in phases (2^k of them, each a
// whole solve): past this many, the mission is reported as too costly to
// decide, never decided as G s.
constexpr size_t kMaxPersistPhased = 4;

template <class Known>
bool someInputValuation(const StateFormula& f, const std::vector<uint32_t>& inputs, Known&& known, bool want,
                        uint64_t& budget) {
  using Tri = StateFormula::Tri;
  std::vector<Tri> value(inputs.size(), Tri::Unknown);
  auto eval = [&] {
    if (budget-- == 0) throw InputSearchTooLarge{f.text};
    return f.evalPartial([&](const AtomRef& a) -> Tri {
      if (a.kind != AtomRef::Kind::Input) return known(a) ? Tri::True : Tri::False;
      size_t k = size_t(std::find(inputs.begin(), inputs.end(), a.id) - inputs.begin());
      return value[k];
    });
  };
  // Depth-first over the inputs in order; `next` is the first unset one.
  auto search = [&](auto&& self, size_t next) -> bool {
    Tri r = eval();
    if (r != Tri::Unknown) return (r == Tri::True) == want;
    while (next < inputs.size() && value[next] != Tri::Unknown) ++next;
    if (next == inputs.size()) return false;   // cannot happen: every input set decides f
    for (Tri v : {Tri::True, Tri::False}) {
      value[next] = v;
      if (self(self, next + 1)) return true;
    }
    value[next] = Tri::Unknown;
    return false;
  };
  return search(search, 0);
}

// An atom's value with the robot in `cell` (null: in none of the named
// places), in prediction `st`, with `eventsNow` just emitted; an input is
// `input`.
bool atomHolds(const AtomRef& a, const CellIndex* cell, const PlanState& st, const std::vector<uint32_t>& eventsNow,
               bool input, const AgentCells* agent = nullptr) {
  switch (a.kind) {
    // Only the product game with an agent asks (holdsWhatever); elsewhere
    // a mission that reads an agent is never solved (AgentGame.cpp).
    case AtomRef::Kind::AgentIn: return agent && a.cells.contains(agent->cell);
    case AtomRef::Kind::AgentMeets: return agent && cell && *cell == agent->cell;
    case AtomRef::Kind::AgentNear: return agent && cell && cellsNear(*cell, agent->cell, agent->cols);
    case AtomRef::Kind::True: return true;
    case AtomRef::Kind::False: return false;
    case AtomRef::Kind::RobotIn: return cell && a.cells.contains(*cell);
    case AtomRef::Kind::ObjectIn: {
      const auto& o = st.objects[a.id];
      return o.present && !o.cells.empty() && o.cells.subsetOf(a.cells);
    }
    case AtomRef::Kind::Fact: return st.facts.count(a.id) > 0;
    case AtomRef::Kind::Event: return std::find(eventsNow.begin(), eventsNow.end(), a.id) != eventsNow.end();
    case AtomRef::Kind::Input: return input;
  }
  return false;
}

// cellsWhere with the free cells already at hand.
CellBits cellsWhereIn(const Game& g, const CellBits& free, const StateFormula& f, const PlanState& st,
                      bool universal, const std::vector<uint32_t>& eventsNow) {
  const size_t n = g.cellCount();
  std::vector<uint32_t> inputs;
  std::vector<const AtomRef*> places;   // the RobotIn atoms: all that a cell changes
  CellSet interesting;
  for (const auto& a : f.atoms()) {
    if (a.kind == AtomRef::Kind::Input &&
        std::find(inputs.begin(), inputs.end(), a.id) == inputs.end())
      inputs.push_back(a.id);
    if (a.kind == AtomRef::Kind::RobotIn) {
      interesting = interesting.unite(a.cells);
      places.push_back(&a);
    }
  }
  uint64_t budget = kInputSearchBudget;
  auto valueAt = [&](CellIndex cell, bool anyCell) {
    // Inputs are searched over, never asked.
    auto known = [&](const AtomRef& a) { return atomHolds(a, anyCell ? nullptr : &cell, st, eventsNow, false); };
    // Inputs are the environment's: for every valuation (universal) is
    // "no valuation makes it false"; for some, "one makes it true".
    return universal ? !someInputValuation(f, inputs, known, false, budget)
                     : someInputValuation(f, inputs, known, true, budget);
  };
  // Only cells named by a RobotIn atom can differ from the rest; blocked
  // cells are never in. Cells that agree on every RobotIn atom agree on f.
  CellBits out = valueAt(0, true) ? free : CellBits(n);
  std::map<std::vector<bool>, bool> byPlaces;
  for (CellIndex c : interesting) {
    std::vector<bool> key(places.size());
    for (size_t i = 0; i < places.size(); ++i) key[i] = places[i]->cells.contains(c);
    auto it = byPlaces.find(key);
    if (it == byPlaces.end()) it = byPlaces.emplace(std::move(key), valueAt(c, false)).first;
    if (it->second && free.test(c)) out.set(c);
    else out.reset(c);
  }
  return out;
}

}  // namespace

std::optional<bool> holdsWhatever(const StateFormula& f, CellIndex robot, const AgentCells& agent,
                                  const PlanState& st, bool universal) {
  std::vector<uint32_t> inputs;
  for (const auto& a : f.atoms())
    if (a.kind == AtomRef::Kind::Input && std::find(inputs.begin(), inputs.end(), a.id) == inputs.end())
      inputs.push_back(a.id);
  uint64_t budget = kInputSearchBudget;
  auto known = [&](const AtomRef& a) { return atomHolds(a, &robot, st, {}, false, &agent); };
  try {
    return universal ? !someInputValuation(f, inputs, known, false, budget)
                     : someInputValuation(f, inputs, known, true, budget);
  } catch (const InputSearchTooLarge&) {
    return std::nullopt;
  }
}

CellBits cellsWhere(const Game& g, const StateFormula& f, const PlanState& st, bool universal,
                    const std::vector<uint32_t>& eventsNow) {
  return cellsWhereIn(g, freeCells(g), f, st, universal, eventsNow);
}

namespace {

// The G (q -> G s) conjuncts solved in phases (docs/semantics.md, "G (q ->
// G s), exactly"): a phase is the set of them whose q has not held yet (a
// mask, bit k for items[k]), and each is solved once the phases it can
// lead to are (their masks are its subsets).
struct Phases {
  std::vector<size_t> items;                                        // spec items
  std::map<uint32_t, std::shared_ptr<const WinningResult>> solved;  // by mask
};

class Solver {
 public:
  // `phases` and `mask`: this solves phase `mask` of the exact game of
  // G (q -> G s) (docs/semantics.md): the s of the conjuncts in `mask` are
  // not kept until their q holds, and `phases` holds the solutions of the
  // phases that may come next (every subset of `mask`). Without: every
  // G (q -> G s) is G s (one phase).
  // `later`: this is a phase after the first: the environment's ranks are
  // kept for the first's counter-run, which plays all of them.
  explicit Solver(const WinningRequest& r, const Phases* phases = nullptr, uint32_t mask = 0, bool later = false)
      : req_(r), g_(*r.game), spec_(*r.spec), m_(*r.mission), grid_(r.model->grid), phases_(phases), mask_(mask),
        later_(later) {}

  WinningResult run();
  // After run() threw: whether the start had been refused, and why.
  bool refusedAtStart() const { return start_refused_; }
  const std::string& reason() const { return res_.reason; }

 private:
  // The safe set for one prediction in phase P: the G conjuncts and the
  // G (q -> G s) whose s is kept in P (those outside P), then the next-step
  // responses' fixpoint inside it.
  const CellBits& safeFor(const PlanState& st, const std::vector<uint32_t>& events = {}) {
    return cached(st, events, Set::Safe, mask_, 0);
  }
  const CellBits& safeIn(uint32_t P, const PlanState& st, const std::vector<uint32_t>& events = {}) {
    return cached(st, events, Set::Safe, P, 0);
  }
  // In phase P: the cells where, for some value of the inputs, exactly the
  // conjuncts J (a subset of P) have their q hold (J = 0: none of them).
  const CellBits& comboCells(uint32_t P, uint32_t J, const PlanState& st, const std::vector<uint32_t>& events = {}) {
    return cached(st, events, Set::Combo, P, J);
  }
  // Why a G (q -> G s) conjunct's s is kept now: its q has held (a later
  // phase), it held before a re-plan, or it is checked as G s from the
  // start (getWinningRegion's phasedItems).
  std::string persistNote(const MissionSpec::Item& item) const {
    if (bitOf(size_t(&item - spec_.items.data()))) return "its q has held";
    if (item.triggered) return "its q held before the re-plan";
    return "kept as G s from the start";
  }
  // f(P & ~J) for every set J of phase P's conjuncts (none included) whose
  // q may hold exactly, the others not, at c in `st`: the phases the robot
  // may be in there (P itself where none need hold).
  template <class F>
  void forEachPhaseAt(uint32_t P, CellIndex c, const PlanState& st, const std::vector<uint32_t>& events, F&& f) {
    if (!P) return f(0u);
    for (uint32_t J = P;; J = (J - 1) & P) {
      if (comboCells(P, J, st, events).test(c)) f(P & ~J);
      if (!J) break;
    }
  }
  // The bit of spec item i among the conjuncts solved in phases, or 0.
  uint32_t bitOf(size_t i) const {
    if (!phases_) return 0;
    for (size_t k = 0; k < phases_->items.size(); ++k)
      if (phases_->items[k] == i) return uint32_t(1) << k;
    return 0;
  }
  const MissionSpec::Item& phasedItem(size_t k) const { return spec_.items[phases_->items[k]]; }
  // The conjuncts of J as the language writes them: "G (a -> G b)", or
  // "G (a -> G b) and G (c -> G d)".
  std::string phasedText(uint32_t J) const {
    std::string out;
    for (size_t k = 0; phases_ && k < phases_->items.size(); ++k)
      if (J >> k & 1) out += (out.empty() ? "" : " and ") + phasedItem(k).text;
    return out;
  }
  // The solution of phase P (this one's, or a later one's).
  const WinningResult& resultOf(uint32_t P) const { return P == mask_ ? res_ : *phases_->solved.at(P); }
  enum class Set { Safe, Combo };
  const CellBits& cached(const PlanState& st, const std::vector<uint32_t>& events, Set what, uint32_t P, uint32_t J) {
    // The key holds only what the formulas read: predictions that differ
    // in facts, objects or events no G conjunct mentions share one set
    // (each costs passes over the whole grid).
    bool facts = false, objects = false, readsEvents = false;
    for (const auto& item : spec_.items) {
      if (item.kind != ConjunctKind::Safety && item.kind != ConjunctKind::PersistResponse &&
          item.kind != ConjunctKind::NextResponse)
        continue;
      for (const StateFormula* f : {&item.body, &item.trigger}) {
        facts = facts || f->mentions(AtomRef::Kind::Fact);
        objects = objects || f->mentions(AtomRef::Kind::ObjectIn);
        readsEvents = readsEvents || f->mentions(AtomRef::Kind::Event);
      }
    }
    SafeKey key;
    if (facts) key.facts.assign(st.facts.begin(), st.facts.end());
    if (objects)
      for (const auto& o : st.objects) key.objects.emplace_back(o.present, std::vector<CellIndex>(o.cells.begin(), o.cells.end()));
    if (readsEvents) key.events = events;
    key.what = int(what);
    key.phase = P;
    key.combo = J;
    auto it = safe_cache_.find(key);
    if (it != safe_cache_.end()) return it->second;
    auto t0 = Clock::now();
    const CellBits free = freeCells(g_);   // one copy, shared by every conjunct below
    if (what == Set::Combo) {
      StateFormula exactly;
      for (size_t k = 0; k < phases_->items.size(); ++k)
        if (P >> k & 1) {
          const StateFormula& q = phasedItem(k).trigger;
          exactly = StateFormula::both(exactly, (J >> k & 1) ? q : StateFormula::negation(q));
        }
      CellBits q = cellsWhereIn(g_, free, exactly, st, false, events);
      res_.safetyMs += msSince(t0);
      return safe_cache_.emplace(key, std::move(q)).first->second;
    }
    CellBits x = safetyFixpoint(g_, goodCells(free, st, events, P), &free);
    std::vector<ResponseDemand> demands = responseDemands(free, x, st, events);
    if (!demands.empty()) x = responseFixpoint(g_, x, demands, &free);
    res_.safetyMs += msSince(t0);
    return safe_cache_.emplace(key, std::move(x)).first->second;
  }

  // The free cells where the G conjuncts hold in `st` (and G (q -> G s),
  // checked as G s, but for those in `notKept`: in a phase, s not kept yet).
  CellBits goodCells(const CellBits& free, const PlanState& st, const std::vector<uint32_t>& events, uint32_t notKept) {
    CellBits good = free;
    for (size_t i = 0; i < spec_.items.size(); ++i) {
      const auto& item = spec_.items[i];
      if (bitOf(i) & notKept) continue;
      if (item.kind == ConjunctKind::Safety || item.kind == ConjunctKind::PersistResponse)
        good &= cellsWhereIn(g_, free, item.body, st, true, events);
    }
    return good;
  }

  // Every set of the next-step responses `rs` (in order) whose triggers may
  // hold together, as a demand (Fixpoints.h): `where(q)` gives the cells
  // where q, the conjunction of their triggers, may hold, and the answer is
  // the intersection of theirs (`answers`, by position in rs). Depth-first;
  // a set whose triggers never hold together has no superset that does, so
  // the search stops there. `who`, if given: the responses of each demand.
  using Items = std::vector<const MissionSpec::Item*>;
  std::vector<ResponseDemand> demandsOf(const Items& rs, const std::vector<CellBits>& answers,
                                        const std::function<CellBits(const StateFormula&)>& where,
                                        std::vector<Items>* who = nullptr) const {
    std::vector<ResponseDemand> out;
    Items members;
    auto add = [&](auto&& self, size_t from, const StateFormula& together, const CellBits* answer) -> void {
      for (size_t i = from; i < rs.size(); ++i) {
        StateFormula q = StateFormula::both(together, rs[i]->trigger);
        CellBits t = where(q);
        if (!t.any()) continue;
        CellBits a = answers[i];
        if (answer) a &= *answer;
        if (out.size() == kMaxResponseDemands)
          throw InputSearchTooLarge{q.text, "more than " + std::to_string(kMaxResponseDemands) +
                                                " sets of next-step responses may be due together: too costly to decide"};
        out.push_back({std::move(t), a});
        members.push_back(rs[i]);
        if (who) who->push_back(members);
        self(self, i + 1, q, &a);
        members.pop_back();
      }
    };
    add(add, 0, StateFormula{}, nullptr);
    return out;
  }
  // The demands in prediction `st`, where they may be due inside `x`.
  std::vector<ResponseDemand> responseDemands(const CellBits& free, const CellBits& x, const PlanState& st,
                                              const std::vector<uint32_t>& events, std::vector<Items>* who = nullptr) {
    Items rs;
    for (const auto& item : spec_.items)
      if (item.kind == ConjunctKind::NextResponse) rs.push_back(&item);
    std::vector<CellBits> bodies;
    for (const auto* r : rs) bodies.push_back(cellsWhereIn(g_, free, r->body, st, true, events));
    return demandsOf(rs, bodies, [&](const StateFormula& q) {
      CellBits t = cellsWhereIn(g_, free, q, st, false, events);
      t &= x;
      return t;
    }, who);
  }

  // Why `cells` are not all in the safe set of `st`.
  std::string whyUnsafe(CellIndex c, const PlanState& st, const std::vector<uint32_t>& events) {
    for (const auto& item : spec_.items) {
      if (item.kind != ConjunctKind::Safety && item.kind != ConjunctKind::PersistResponse) continue;
      if (bitOf(size_t(&item - spec_.items.data())) & mask_) continue;   // s not kept yet in this phase
      if (!cellsWhere(g_, item.body, st, true, events).test(c))
        return "outside the safe set of " + item.text +
               (item.kind != ConjunctKind::PersistResponse ? "" : " (" + persistNote(item) + ")");
    }
    // The smallest set of responses that may be due together at c and that
    // no move (or staying) answers inside the safe set.
    const CellBits free = freeCells(g_);
    const CellBits good = goodCells(free, st, events, mask_);
    const CellBits& x = safeFor(st, events);
    std::vector<Items> who;
    std::vector<ResponseDemand> demands = responseDemands(free, good, st, events, &who);
    // The smallest set of responses due together at `at` that no move (or
    // staying) answers inside `within`.
    auto failing = [&](CellIndex at, const CellBits& within) {
      size_t best = demands.size();
      for (size_t d = 0; d < demands.size(); ++d)
        if (demands[d].trigger.test(at) && !canAnswer(g_, at, demands[d].answer, within) &&
            (best == demands.size() || who[d].size() < who[best].size()))
          best = d;
      return best;
    };
    auto text = [&](size_t d) {
      if (who[d].size() == 1)
        return who[d][0]->text + " may be due and no move reaches its answer inside the safe set";
      std::string names;
      for (size_t i = 0; i < who[d].size(); ++i)
        names += (i == 0 ? "" : i + 1 == who[d].size() ? " and " : ", ") + who[d][i]->text;
      return names + " may be due together and no move answers " + (who[d].size() == 2 ? "both" : "all of them");
    };
    const size_t here = failing(c, x);
    if (here < demands.size()) {
      // Where the fixpoint began to remove cells (those that fail against
      // the plain safe set), when c is not one of them.
      CellBits plain = good;
      if (failing(c, plain) < demands.size()) return "where " + text(failing(c, plain));
      std::vector<CellIndex> roots;
      plain.forEach([&](CellIndex r) { if (roots.size() < 64 && failing(r, plain) < demands.size()) roots.push_back(r); });
      std::string out = "where " + text(here);
      if (!roots.empty())
        out += "; the responses' safe set shrinks from " + cellListText(grid_, CellSet(std::vector<CellIndex>(roots))) +
               ", where " + text(failing(roots.front(), plain));
      return out;
    }
    return "outside the safe set";
  }

  // Which conjunct keeps each of `cells` (free, outside a safe set of
  // `st`) out, grouped: "RZ1 at (2,2), (3,2) and RZ2 at (1,4)".
  std::string owners(const CellSet& cells, const PlanState& st, const std::vector<uint32_t>& events,
                     bool withCells = true) {
    std::vector<std::pair<std::string, std::vector<CellIndex>>> groups;
    std::vector<std::optional<CellBits>> good(spec_.items.size());
    bool responses = false;
    for (const auto& item : spec_.items) responses = responses || item.kind == ConjunctKind::NextResponse;
    for (CellIndex c : cells) {
      std::string who;
      for (size_t i = 0; i < spec_.items.size() && who.empty(); ++i) {
        const auto& item = spec_.items[i];
        if (item.kind != ConjunctKind::Safety && item.kind != ConjunctKind::PersistResponse) continue;
        if (bitOf(i) & mask_) continue;
        if (!good[i]) good[i] = cellsWhere(g_, item.body, st, true, events);
        if (!good[i]->test(c)) who = ownerName(item);
      }
      for (uint32_t J = mask_; J && who.empty(); J = (J - 1) & mask_)
        if (comboCells(mask_, J, st, events).test(c))
          who = "cells where " + phasedText(J) + " may be triggered and s then cannot be kept";
      if (who.empty()) {
        // Not a G conjunct: the next-step responses' fixpoint took it out
        // (or, for a move that runs under several predictions, another's).
        std::vector<const MissionSpec::Item*> rs;
        for (const auto& item : spec_.items)
          if (item.kind == ConjunctKind::NextResponse) rs.push_back(&item);
        who = rs.size() == 1 ? rs[0]->text : responses ? "the next-step responses" : "another step's safe set";
      }
      auto it = std::find_if(groups.begin(), groups.end(), [&](const auto& g) { return g.first == who; });
      if (it == groups.end()) groups.push_back({who, {c}});
      else it->second.push_back(c);
    }
    std::string out;
    for (size_t i = 0; i < groups.size(); ++i)
      out += (i ? (i + 1 == groups.size() ? " and " : ", ") : "") + groups[i].first +
             (withCells ? " at " + cellListText(grid_, CellSet(groups[i].second)) : "");
    return out;
  }

  // Why the move `a` cannot be forced from `starts` (all outside `u`, its
  // attractor towards its whole target inside `within`), in the cells that
  // cause it (Cut.h).
  std::string whyUnreachable(uint32_t action, const CellSet& starts, const CellBits& within, const Attractor& u,
                             const PlanState& st) {
    const GroundAction& a = m_.plan.actions[action];
    const std::string target = termText(a.motionTerm);
    CellBits freeTarget = CellBits::fromCellSet(g_.cellCount(), *a.motionTarget);
    freeTarget &= freeCells(g_);
    if (!freeTarget.any()) return target + " cannot be reached: every cell of it is blocked by an obstacle";
    CellBits safeTarget = freeTarget;
    safeTarget &= within;
    if (!safeTarget.any())
      return target + " cannot be reached: every cell of it is outside the safe set (" +
             owners(freeTarget.toCellSet(), st, {}) + ")";
    CutRequest request{&g_, &within, &u, starts};
    const std::vector<ResponseDemand> demands = demandsFor(action, within);
    if (!demands.empty()) request.demands = &demands;
    const CutResult cut = cutOf(request);
    if (!res_.failingMove) {
      res_.failingMove = action;
      std::vector<CellIndex> blamed(cut.cut.begin(), cut.cut.end());
      for (const Slide& sl : cut.slides) blamed.push_back(sl.from);
      res_.blocking = CellSet(std::move(blamed));
    }
    std::vector<std::string> parts;
    if (!cut.walled.empty()) {
      std::string by = cut.cut.empty() ? "" : owners(cut.cut, st, {});
      if (cut.obstacles) {
        const size_t lastAnd = by.rfind(" and ");
        if (lastAnd != std::string::npos) by.replace(lastAnd, 5, ", ");
        by += (by.empty() ? "" : " and ") + std::string("obstacles");
      }
      if (by.empty()) by = "the edge of the grid";
      parts.push_back(cellListText(grid_, cut.walled) + ": every way is cut by " + by);
    }
    if (!cut.sliding.empty()) {
      std::string list;
      for (size_t i = 0; i < cut.slides.size(); ++i) {
        if (i == 3) { list += ", ..."; break; }
        const CellIndex to = cut.slides[i].to;
        list += (i ? ", " : "") + cellName(grid_, cut.slides[i].from) + " may slide to " + cellName(grid_, to);
        if (!within.test(to)) list += " (" + owners(CellSet::single(to), st, {}, false) + ")";
      }
      if (!cut.slides.empty())
        parts.push_back(cellListText(grid_, cut.sliding) + ": the ice on the way may slide it off (" + list + ")");
      if (!cut.heldBack.empty()) {
        std::string held;
        for (size_t i = 0; i < cut.heldBack.size(); ++i) {
          if (i == 3) { held += ", ..."; break; }
          held += (i ? ", " : "") + cellName(grid_, cut.heldBack[i].from) + " to " + cellName(grid_, cut.heldBack[i].to);
        }
        std::string who;
        for (const Response& r : responses_) who += (who.empty() ? "" : " or ") + r.item->text;
        parts.push_back(cellListText(grid_, cut.sliding) + ": where " + who +
                        " may be due, the way on leaves its answer (" + held + ")");
      }
    }
    if (parts.size() == 1) return target + " cannot be reached from " + parts[0];
    std::string out = target + " cannot be reached: ";
    for (size_t i = 0; i < parts.size(); ++i) out += (i ? "; from " : "from ") + parts[i];
    return out;
  }

  // A step's name in a message: a move of a mission with several says
  // which leg it is ("MoveTo(Q) (cycle leg 2 of 2: P → Q)").
  std::string stepName(size_t pos) const {
    const GroundAction& a = m_.plan.actions[m_.plan.steps[chain_[pos]].action];
    if (!a.isMotion()) return a.label;
    const bool cycle = pos >= cycleAt_;
    const size_t begin = cycle ? cycleAt_ : 0, end = cycle ? chain_.size() : cycleAt_;
    std::vector<size_t> moves;
    for (size_t p = begin; p < end; ++p)
      if (m_.plan.actions[m_.plan.steps[chain_[p]].action].isMotion()) moves.push_back(p);
    if (moves.size() < 2) return a.label;
    const size_t k = size_t(std::find(moves.begin(), moves.end(), pos) - moves.begin());
    std::string from = "start";
    if (k > 0 || cycle) {
      const size_t prev = k > 0 ? moves[k - 1] : moves.back();
      from = termText(m_.plan.actions[m_.plan.steps[chain_[prev]].action].motionTerm);
    }
    return a.label + " (" + (cycle ? "cycle leg " : "leg ") + std::to_string(k + 1) + " of " +
           std::to_string(moves.size()) + ": " + from + " → " + termText(a.motionTerm) + ")";
  }

  // Why the mission cannot be won from `cells` at chain position `pos`
  // (some of them are outside winsFrom(pos)): one line per step, from the
  // one that fails there to the one that causes it. A leg that can reach
  // its target only at cells the mission cannot go on from is followed
  // into the next step from those cells, each step once.
  std::vector<std::string> whyStepFails(size_t pos, const CellSet& cells) {
    std::vector<std::string> lines;
    std::vector<size_t> seen;
    CellSet from = cells;
    for (;;) {
      std::string text;
      std::optional<CellSet> onFrom;   // a lost leg: the ends to follow
      for (size_t k = 0; k <= chain_.size(); ++k) {
        const PlanStep& step = m_.plan.steps[chain_[pos]];
        const GroundAction& a = m_.plan.actions[step.action];
        if (a.isMotion()) break;
        const CellBits& safe = safeFor(step.after, a.emits);
        for (CellIndex c : from)
          if (!safe.test(c) && text.empty())
            text = a.label + " at " + cellName(grid_, c) + " would leave the robot " + whyUnsafe(c, step.after, a.emits);
        if (!text.empty()) break;
        for (uint32_t J = mask_; J && text.empty(); J = (J - 1) & mask_)
          for (CellIndex c : from)
            if ((comboCells(mask_, J, step.before).test(c) || comboCells(mask_, J, step.after, a.emits).test(c)) &&
                !winsFrom(pos, c, mask_ & ~J) && text.empty())
              text = a.label + " at " + cellName(grid_, c) + ": " + phasedText(J) +
                     " may be triggered there, and from there s cannot be kept to the end";
        if (!text.empty()) break;
        auto next = nextInChain(pos);
        assert(next && "a chain of safe non-moving steps cannot fail");
        if (!next) { text = "the mission cannot be completed"; break; }
        pos = *next;
      }
      // Each move once: the steps between two moves (followed above) may
      // lead back to one already explained (a cycle; found hanging in
      // MissionProperty once reactions restricted the answer's ends).
      if (std::find(seen.begin(), seen.end(), pos) != seen.end()) return lines;
      // Ends followed into a cycle of safe non-moving steps (a G F cycle
      // with no move; found in review, where this looked up a move's
      // attractor for Snap(Q)): what fails there is not a step of the walk.
      if (text.empty() && !m_.plan.actions[m_.plan.steps[chain_[pos]].action].isMotion()) {
        if (lines.empty()) lines.push_back(stepName(pos) + ": the mission cannot go on from " + cellListText(grid_, from));
        return lines;
      }
      if (text.empty()) {
        const PlanStep& step = m_.plan.steps[chain_[pos]];
        const GroundAction& a = m_.plan.actions[step.action];
        const Attractor& attr = res_.attractors[res_.attractorOf.at(step.action)];
        const auto whole = res_.unrestricted.find(step.action);
        const Attractor& u = whole != res_.unrestricted.end() ? whole->second : attr;
        std::vector<CellIndex> unreachable, lost;
        for (CellIndex c : from)
          if (!attr.cells.test(c)) (u.cells.test(c) ? lost : unreachable).push_back(c);
        std::vector<std::string> parts;
        if (!unreachable.empty())
          parts.push_back(whyUnreachable(step.action, CellSet(unreachable), *within_.at(step.action).set, u, step.before));
        if (!lost.empty()) {
          // Reachable, but only towards ends the rest of the mission cannot go on from.
          std::vector<CellIndex> badEnds;
          for (CellIndex c : *a.motionTarget)
            if (u.layerOf(c) == 0 && attr.layerOf(c) != 0) badEnds.push_back(c);
          CellSet ends(std::move(badEnds));
          parts.push_back(termText(a.motionTerm) + " can be reached from " + cellListText(grid_, CellSet(lost)) +
                          ", but only where the mission cannot go on: not from " + cellListText(grid_, ends));
          if (unreachable.empty() && !ends.empty()) onFrom = std::move(ends);
        }
        text = stepName(pos) + ": ";
        for (size_t i = 0; i < parts.size(); ++i) text += (i ? "; " : "") + parts[i];
        if (parts.empty())
          text += "its ends are the ones another step of the same move leaves (one move keeps the ends both allow)";
      }
      lines.push_back(std::move(text));
      seen.push_back(pos);
      const auto next = nextInChain(pos);
      if (!onFrom || !next || std::find(seen.begin(), seen.end(), *next) != seen.end()) return lines;
      pos = *next;
      from = std::move(*onFrom);
    }
  }

  // A step's failure as the mission's reason: the cause first (the last
  // line), and when legs before it lead there, the step that fails from
  // the start; the whole chain is in WinningResult::why.
  bool failStep(size_t pos, const CellSet& current) {
    // The environment's answer is played from the start, whichever step the
    // walk found failing (all of them fail from there: the exact game).
    if (!res_.counter && res_.counterNote.empty()) counterPlay(req_.startCells);
    res_.why = whyStepFails(pos, current);
    std::string reason = res_.why.back();
    if (res_.why.size() > 1)
      reason += "; the legs before it cannot avoid ending there (" + std::to_string(res_.why.size()) +
                " steps: show winning)";
    return fail(std::move(reason));
  }

  // Parts of a mission the game does not model yet: true (with the reason,
  // undecided) when the mission has one, checked before anything is solved.
  bool beyondTheGame() {
    // Next-step responses are solved over the robot's cells with the facts
    // and objects as the start has them, and so is the s of G (q -> G s)
    // (its q may be raised by an action: the phases): an action of the plan
    // that changes what they read is not checked against them (found in
    // review: `F !a & G (a -> X a)` and `G (A -> G door) & F door` were
    // called realizable and VIOLATED). Refused as undecided: a sound verdict
    // about them needs the facts in the game.
    for (const auto& step : m_.plan.steps) {
      const GroundAction& a = m_.plan.actions[step.action];
      if (a.factEffects.empty() && a.objectEffects.empty()) continue;
      for (const auto& item : spec_.items) {
        if (item.kind != ConjunctKind::NextResponse && item.kind != ConjunctKind::PersistResponse) continue;
        bool reads = false;
        for (const auto& f : {&item.body, &item.trigger}) {
          if (f == &item.trigger && item.kind == ConjunctKind::PersistResponse) continue;
          for (const auto& atom : f->atoms()) reads = reads || changesAtom(a, atom);
        }
        if (reads) {
          res_.undecided = true;
          return !fail(item.text + ": " + a.label + " changes what it reads, and a response over facts or objects " +
                      "that the plan's actions change is not decided yet");
        }
      }
    }
    // An object placed where the robot may be one of several cells lies in
    // one of them, which the prediction does not know: an atom on a place
    // that holds some of them and not others is neither true nor false
    // there, and the game reads atoms as one or the other (found in review:
    // Place(O, A) with A two cells, `G !at(O, B)` with B one of them was
    // called realizable and VIOLATED).
    {
      auto unknownAt = [&](const PlanState& st) -> const AtomRef* {
        for (const auto& item : spec_.items)
          for (const auto& f : {&item.body, &item.trigger})
            for (const auto& atom : f->atoms()) {
              if (atom.kind != AtomRef::Kind::ObjectIn || atom.id >= st.objects.size()) continue;
              const auto& o = st.objects[atom.id];
              if (o.present && o.cells.size() > 1 && !o.cells.subsetOf(atom.cells) && !o.cells.disjointFrom(atom.cells))
                return &atom;
            }
        return nullptr;
      };
      const AtomRef* unknown = unknownAt(req_.startState);
      for (size_t i = 0; !unknown && i < m_.plan.steps.size(); ++i) unknown = unknownAt(m_.plan.steps[i].after);
      if (unknown) {
        res_.undecided = true;
        return !fail("'" + unknown->text + "' depends on which cell of its place the object was put down in, " +
                     "which the plan does not know");
      }
    }
    // What the executor does not run as the plan predicts (found in review):
    // a move's other effects and events are not applied; a move's
    // precondition on the robot's place is re-read at every tick of the
    // move, which leaves the place; an object put down in a place the
    // robot is not surely in lands where the robot is.
    for (const auto& step : m_.plan.steps) {
      const GroundAction& a = m_.plan.actions[step.action];
      std::string why;
      if (a.isMotion() && (!a.factEffects.empty() || !a.objectEffects.empty() || !a.emits.empty()))
        why = "a move with other effects or events";
      for (const auto& l : a.pre)
        if (a.isMotion() && why.empty() && l.atom.kind == AtomRef::Kind::RobotIn)
          why = "a move whose precondition reads the robot's place";
      for (const auto& e : a.objectEffects)
        if (why.empty() && e.place && !(!step.before.robot.empty() && step.before.robot.subsetOf(e.where)))
          why = "an object put down in a place the robot is not surely in (it lands where the robot is)";
      if (!why.empty()) {
        res_.undecided = true;
        return !fail(a.label + " is " + why + ", which the executor does not run as planned yet");
      }
    }
    // Every move the tree can run is walked: a G F cycle planned in several
    // rounds keeps the moves of every round in its tree, but only the last
    // round is walked (found in review: `GF a & GF !a` with Seta() needing
    // S, MoveTo(S) had no attractor and failed at the second cycle).
    {
      std::set<uint32_t> walked(m_.plan.standby.begin(), m_.plan.standby.end());
      for (size_t pos : chain_) walked.insert(m_.plan.steps[pos].action);
      for (const auto& r : m_.reactions)
        for (size_t i = r.steps.begin; i < r.steps.end; ++i) walked.insert(m_.plan.steps[i].action);
      for (bt::NodeId n = 0; n < m_.tree.size(); ++n) {
        const bt::Node& node = m_.tree.node(n);
        if (node.kind != bt::NodeKind::Action || node.payload >= m_.plan.actions.size()) continue;
        if (!m_.plan.actions[node.payload].isMotion() || walked.count(node.payload)) continue;
        res_.undecided = true;
        return !fail(m_.plan.actions[node.payload].label + " is needed by a later cycle of the G F goals only, " +
                    "and such a cycle is not walked yet");
      }
    }
    return false;
  }

  // The result, with the start's safe set moved out of the cache.
  WinningResult finish() {
    if (later_ && !rank_.empty())
      res_.counterRanks = std::make_shared<const std::map<uint32_t, std::vector<uint32_t>>>(std::move(rank_));
    // A mission refused before its attractors has an empty W, not none:
    // `show winning` and the snapshots read it (a fuzz regression).
    if (res_.winning.size() == 0) res_.winning = CellBits(g_.cellCount());
    if (safe0_) {
      for (auto& [key, set] : safe_cache_)
        if (&set == safe0_) res_.safe = std::move(set);
      safe0_ = nullptr;
    }
    return std::move(res_);
  }

  WinningResult cancelled() {
    res_ = WinningResult();
    res_.cancelled = true;
    res_.reason = "interrupted";
    res_.winning = CellBits(g_.cellCount());
    safe0_ = nullptr;
    return std::move(res_);
  }

  // fail, with the environment's answer played first (as failStep does).
  bool counterThenFail(std::string why) {
    if (!res_.counter && res_.counterNote.empty()) counterPlay(req_.startCells);
    return fail(std::move(why));
  }
  bool fail(std::string why) {
    res_.realizable = false;
    res_.reason = std::move(why);
    return false;
  }

  // One pass over chain positions [begin, end) from `current`; false (with
  // the reason) when a step cannot be won.
  bool walk(size_t begin, size_t end, CellSet& current, CellBits* visited) {
    for (size_t pos = begin; pos < end; ++pos) {
      const PlanStep& step = m_.plan.steps[chain_[pos]];
      const GroundAction& a = m_.plan.actions[step.action];
      if (a.isMotion()) {
        const Attractor& attr = res_.attractors[res_.attractorOf.at(step.action)];
        if (!attr.cells.containsAll(current)) return failStep(pos, current);
        // The shield may take any allowed move to a lower layer.
        const bool anyLower = !responses_.empty();
        if (!guarded(chain_[pos]) && !stopsOn(chain_[pos])) {
          current = legEnds(g_, attr, current, visited, anyLower);
          continue;
        }
        CellBits leg(g_.cellCount());
        current = legEnds(g_, attr, current, &leg, anyLower);
        if (!guardsKept(chain_[pos], leg)) return false;
        current = current.unite(stopCells(chain_[pos], leg, attr));
        if (visited) *visited |= leg;
      } else {
        const CellBits& safe = safeFor(step.after, a.emits);
        for (CellIndex c : current)
          if (!safe.test(c)) return failStep(pos, current);
        for (const Response& r : responses_)
          for (CellIndex c : current)
            if (cellsWhere(g_, r.item->trigger, step.before, false).test(c) && !r.answer.test(c))
              return fail(a.label + " at " + cellName(grid_, c) + ": " + r.item->text +
                          " may be due there, and staying does not answer it (the shield would move the robot "
                          "away; docs/semantics.md)");
        if (visited) for (CellIndex c : current) visited->set(c);
      }
    }
    return true;
  }

  // Plan::guards: a move planned inside a place goal's plan, before the
  // step that achieves it, must not pass a cell where the goal holds: the
  // tree's fallback would stop the plan there, and the rest of the
  // prediction would be wrong (found in review: MoveTo(T) crossed (1,2) on
  // its way to ClrB(), and Seta() ran early). Refused as undecided: the
  // plan, not the game, is at fault.
  bool guarded(size_t stepIndex) const {
    for (const auto& gd : m_.plan.guards)
      if (stepIndex >= gd.first && stepIndex < gd.last) return true;
    return false;
  }
  // Plan::stops: where a disjunction's last move may stop, its goal
  // holding on the way (found in review: F (Q | S) & F true ended in S,
  // and the next mission had been solved from Q only).
  bool stopsOn(size_t stepIndex) const {
    for (const auto& st : m_.plan.stops)
      if (st.step == stepIndex) return true;
    return false;
  }
  // (A cell of the move's target is one of its ends already.)
  CellSet stopCells(size_t stepIndex, const CellBits& leg, const Attractor& attr) {
    CellSet out;
    for (const auto& st : m_.plan.stops) {
      if (st.step != stepIndex) continue;
      CellBits at = cellsWhere(g_, m_.plan.conditions[st.condition], m_.plan.steps[stepIndex].before, false);
      at &= leg;
      std::vector<CellIndex> early;
      at.forEach([&](CellIndex c) { if (attr.layerOf(c) != 0) early.push_back(c); });
      out = out.unite(CellSet(std::move(early)));
    }
    return out;
  }
  bool guardsKept(size_t stepIndex, const CellBits& leg) {
    const PlanStep& step = m_.plan.steps[stepIndex];
    for (const auto& gd : m_.plan.guards) {
      if (stepIndex < gd.first || stepIndex >= gd.last) continue;
      const StateFormula& f = m_.plan.conditions[gd.condition];
      CellBits hit = cellsWhere(g_, f, step.before, false);
      hit &= leg;
      if (!hit.any()) continue;
      const CellIndex at = *hit.toCellSet().begin();
      res_.undecided = true;
      return fail(m_.plan.actions[step.action].label + " may pass " + cellName(grid_, at) + ", where " + f.text +
                  " holds, and the tree would stop the plan of " + m_.plan.actions[m_.plan.steps[gd.last].action].label +
                  " there; such a plan is not followed yet");
    }
    return true;
  }

  // Next-step responses: the shield (Executor::startMove) replaces a move
  // whose outcomes leave the answer where q holds; the attractors are
  // solved so that an allowed move always makes progress (limits_), and
  // an action done where q may come must be answered by staying.
  struct Response {
    const MissionSpec::Item* item = nullptr;
    CellBits answer;   // s within the safe sets, as the shield reads it
  };
  std::vector<Response> responses_;

  // The steps in the order they run: the first pass, then the cycle,
  // which repeats (cycleAt_ == chain_.size(): none).
  std::optional<size_t> nextInChain(size_t pos) const {
    if (pos + 1 < chain_.size()) return pos + 1;
    if (cycleAt_ < chain_.size()) return cycleAt_;
    return std::nullopt;
  }
  // Whether the rest of the mission, from chain position `pos` on, can be
  // won from c as far as the current attractors say: the non-moving steps
  // up to the next move must keep c safe, and c must be in that move's
  // attractor. In phase P of G (q -> G s) (default: this one), with P's
  // attractors; where some of P's q may hold before or after an action,
  // the later phase must win from there too.
  bool winsFrom(size_t pos, CellIndex c) { return winsFrom(pos, c, mask_); }
  bool winsFrom(size_t pos, CellIndex c, uint32_t P) {
    for (size_t k = 0; k < chain_.size(); ++k) {
      const PlanStep& step = m_.plan.steps[chain_[pos]];
      const GroundAction& a = m_.plan.actions[step.action];
      if (a.isMotion()) {
        const WinningResult& w = resultOf(P);
        return w.attractors[w.attractorOf.at(step.action)].cells.test(c);
      }
      if (P) {
        // Some q may come before or with this action: from here on their s
        // must be kept, which the later phase must win.
        for (uint32_t J = P; J; J = (J - 1) & P)
          if ((comboCells(P, J, step.before).test(c) || comboCells(P, J, step.after, a.emits).test(c)) &&
              !winsFrom(pos, c, P & ~J))
            return false;
        if (!comboCells(P, 0, step.after, a.emits).test(c)) return true;   // one surely comes: a later phase goes on
      }
      if (!safeIn(P, step.after, a.emits).test(c)) return false;
      auto next = nextInChain(pos);
      if (!next) return true;
      pos = *next;
    }
    return true;   // a cycle that never moves: its actions keep c safe
  }
  // The same for every cell at once: the cells of `within` from which the
  // mission can be won in phase P. Word-parallel in this phase (where it
  // reads the safe sets only: the region shown) and in the last (which has
  // no triggers); cell by cell in a later phase that still has some.
  CellBits regionAt(size_t pos, const CellBits& within) { return regionAt(pos, within, mask_); }
  CellBits regionAt(size_t pos, const CellBits& within, uint32_t P) {
    if (P != mask_ && P != 0) {
      CellBits out(g_.cellCount());
      within.forEach([&](CellIndex c) {
        if (winsFrom(pos, c, P)) out.set(c);
      });
      return out;
    }
    CellBits out = within;
    const WinningResult& w = resultOf(P);
    for (size_t k = 0; k < chain_.size(); ++k) {
      const PlanStep& step = m_.plan.steps[chain_[pos]];
      const GroundAction& a = m_.plan.actions[step.action];
      if (a.isMotion()) {
        out &= w.attractors[w.attractorOf.at(step.action)].cells;
        return out;
      }
      out &= safeIn(P, step.after, a.emits);
      auto next = nextInChain(pos);
      if (!next) break;
      pos = *next;
    }
    return out;
  }
  bool restrictEnds(const SearchControl& control);
  // The moves that end a reaction's answer (its last step) or guard a held
  // place, used by no leg and by nothing else, each with the moves that
  // need not resume from its ends (its reaction's own, or itself).
  std::map<uint32_t, std::set<uint32_t>> sideMoves() const {
    std::map<uint32_t, size_t> uses;
    for (size_t pos : chain_) uses[m_.plan.steps[pos].action] += 2;   // a leg's move: never a side move
    for (uint32_t guard : m_.plan.standby) uses[guard] += 1;
    for (const auto& r : m_.reactions)
      for (size_t i = r.steps.begin; i < r.steps.end; ++i) uses[m_.plan.steps[i].action] += 1;
    std::map<uint32_t, std::set<uint32_t>> out;
    for (const auto& r : m_.reactions) {
      if (r.steps.end == r.steps.begin) continue;
      const uint32_t last = m_.plan.steps[r.steps.end - 1].action;
      if (!m_.plan.actions[last].isMotion() || uses[last] != 1) continue;
      for (size_t i = r.steps.begin; i < r.steps.end; ++i) out[last].insert(m_.plan.steps[i].action);
    }
    for (uint32_t guard : m_.plan.standby)
      if (uses[guard] == 1) out[guard].insert(guard);
    return out;
  }

  // A move's attractor: the word-parallel search, or with next-step
  // responses the one whose moves at trigger cells stay in the answer
  // (reachFixpointLimited: the shield then never stalls the robot).
  const std::vector<ResponseDemand>* limits_ = nullptr;   // where sets of responses may be due, their answers (in res_)
  Attractor attractor(uint32_t action, const CellBits& within, const CellSet& seeds, const SearchControl* control) const {
    const std::vector<ResponseDemand> demands = demandsFor(action, within);
    if (!demands.empty()) return reachFixpointLimited(g_, within, seeds, demands, control);
    return reachFixpoint(g_, within, seeds, control);
  }
  // What limits the move's steps inside `within`: the next-step responses'
  // demands (the robot sees which are due before it moves: each may use
  // its own move) and a phase's limits where a q may rise on the way (the
  // robot does not know: every move must keep them; their triggers are
  // disjoint, addLimit). Where both may apply, a due demand's move must
  // keep the limit too: its answer is cut down there. A demand whose answer
  // holds all over `within` limits no move that stays inside it.
  std::vector<ResponseDemand> demandsFor(uint32_t action, const CellBits& within) const {
    std::vector<ResponseDemand> out;
    const auto lim = res_.firstPhaseLimits.find(action);
    const std::vector<ResponseDemand>* phase = lim != res_.firstPhaseLimits.end() ? &lim->second : nullptr;
    if (limits_)
      for (const ResponseDemand& d : *limits_) {
        if (within.subsetOf(d.answer)) continue;
        ResponseDemand rest = d;
        for (size_t i = 0; phase && i < phase->size(); ++i) {
          const ResponseDemand& l = (*phase)[i];
          CellBits both = d.trigger;
          both &= l.trigger;
          if (!both.any()) continue;
          CellBits answer = d.answer;
          answer &= l.answer;
          rest.trigger.subtract(l.trigger);
          out.push_back({std::move(both), std::move(answer)});
        }
        if (rest.trigger.any()) out.push_back(std::move(rest));
      }
    if (phase)
      for (const ResponseDemand& l : *phase)
        if (!within.subsetOf(l.answer)) out.push_back(l);
    return out;
  }
  // Adds a phase's limit to a move's, keeping their triggers disjoint: the
  // executor keeps every limit at once, so where two overlap (two steps of
  // one move) the move must end in both answers.
  static void addLimit(std::vector<ResponseDemand>& limits, ResponseDemand d) {
    std::vector<ResponseDemand> out;
    for (ResponseDemand& e : limits) {
      CellBits both = e.trigger;
      both &= d.trigger;
      if (both.any()) {
        CellBits answer = e.answer;
        answer &= d.answer;
        e.trigger.subtract(both);
        d.trigger.subtract(both);
        out.push_back({std::move(both), std::move(answer)});
      }
      if (e.trigger.any()) out.push_back(std::move(e));
    }
    if (d.trigger.any()) out.push_back(std::move(d));
    limits = std::move(out);
  }

  // A phase with conjuncts waiting for their q: a move may not enter a cell
  // where some of them may hold unless the phase that follows wins from
  // there, and where one surely holds it may stop (an exit: the later
  // phase takes over).
  void limitFirstPhase() {
    const CellBits free = freeCells(g_);
    for (size_t pos = 0; pos < chain_.size(); ++pos) {
      const PlanStep& step = m_.plan.steps[chain_[pos]];
      if (!m_.plan.actions[step.action].isMotion()) continue;
      limitMove(step, [&](uint32_t Q, const CellBits& need) { return regionAt(pos, need, Q); });
    }
    for (auto& [action, cells] : exits_) {
      std::vector<CellIndex> inside;
      for (CellIndex c : cells)
        if (within_.at(action).set->test(c)) inside.push_back(c);
      cells = CellSet(std::move(inside));
    }
  }
  template <class RegionOf>
  void limitMove(const PlanStep& step, RegionOf&& regionOf) {
    const CellBits free = freeCells(g_);
    {
      // Per set J of q that may hold together: the cells from which the
      // phase after J wins the rest from here.
      // The region is read only where J may hold and where a move from a
      // cell where some q may rise can end (a later phase's region is
      // solved a cell at a time: only there).
      CellBits rise(g_.cellCount());
      for (uint32_t J = mask_; J; J = (J - 1) & mask_) rise |= comboCells(mask_, J, step.before);
      rise &= comboCells(mask_, 0, step.before);
      CellBits ends(g_.cellCount());
      rise.forEach([&](CellIndex c) {
        const uint8_t dirs = g_.moveMask(c);
        for (int d = 0; d < g_.directions(); ++d)
          if (dirs & (1u << d)) g_.forEachOutcome(c, d, [&](CellIndex o) { ends.set(o); });
      });
      std::vector<std::pair<uint32_t, CellBits>> later;
      CellBits lost(g_.cellCount()), some(g_.cellCount());
      for (uint32_t J = mask_; J; J = (J - 1) & mask_) {
        const CellBits& here = comboCells(mask_, J, step.before);
        CellBits need = here;
        need |= ends;
        need &= free;
        CellBits region = regionOf(mask_ & ~J, need);
        CellBits bad = here;
        bad.subtract(region);
        lost |= bad;
        some |= here;
        later.emplace_back(J, std::move(region));
      }
      Within& w = within_.at(step.action);
      if (!w.own) {
        w.own = *w.set;
        w.set = &*w.own;
      }
      w.own->subtract(lost);
      const CellBits& none = comboCells(mask_, 0, step.before);
      // Where some q may rise but none need hold (an input): the move from
      // there must end where the phase after it wins, q having risen on
      // the way; one demand per set of later phases the cell may lead to.
      CellBits rising = some;
      rising &= none;
      if (rising.any()) {
        std::map<uint64_t, ResponseDemand> bySignature;
        rising.forEach([&](CellIndex c) {
          uint64_t sig = 0;
          for (size_t i = 0; i < later.size(); ++i)
            if (comboCells(mask_, later[i].first, step.before).test(c)) sig |= uint64_t(1) << i;
          auto [it, fresh] = bySignature.try_emplace(sig, ResponseDemand{CellBits(g_.cellCount()), free});
          if (fresh)
            for (size_t i = 0; i < later.size(); ++i)
              if (sig >> i & 1) it->second.answer &= later[i].second;
          it->second.trigger.set(c);
        });
        auto& limits = res_.firstPhaseLimits[step.action];
        for (auto& [sig, d] : bySignature) addLimit(limits, std::move(d));
      }
      CellBits sure = free;
      sure.subtract(none);
      sure.subtract(lost);
      const CellSet cells = sure.toCellSet();
      auto [it, added] = exits_.try_emplace(step.action, cells);
      if (!added) it->second = it->second.intersect(cells);
    }
  }
  // What a move's attractor is solved towards: its target (or the ends
  // left of it), and in phase one its exits.
  CellSet seedsOf(uint32_t action, const CellSet& ends) const {
    auto it = exits_.find(action);
    return it == exits_.end() ? ends : ends.unite(it->second);
  }
  bool isExit(uint32_t action, CellIndex c) const {
    auto it = exits_.find(action);
    return it != exits_.end() && it->second.contains(c);
  }
  // The legs in execution order, then the G F cycle to its fixpoint, then
  // the reactions (run()'s walk for a mission in one phase).
  bool walkAll(CellSet& current, CellBits& visited);
  using ByPhase = std::map<uint32_t, CellSet, std::greater<uint32_t>>;   // the larger masks first
  bool walkPhases(CellBits& visited, ByPhase& ends);
  bool walkPhasesFrom(size_t begin, ByPhase& cur, CellBits& visited, std::map<uint32_t, CellBits>& visitedIn);
  template <class Later>
  CellSet phaseMove(uint32_t P, uint32_t action, const PlanState& before, const Attractor& attr, const CellSet& cells,
                    CellBits& leg, Later&& later);
  // Reactions: from anywhere the robot may be (by phase), the answer must
  // be winnable, and from where it ends every leg must be resumable.
  bool reactionsFixpoint(ByPhase reachable, CellSet* ends);
  // `cells` and every cell the shield may push the robot to from them, and
  // from those (Executor::enforceResponses: a next-step response due where
  // the robot rests that staying does not answer moves it at once).
  CellSet withPushes(CellSet cells) const;

  // ---- The counter-strategy (docs/semantics.md, "Counter-strategies") ----
  static constexpr size_t kCounterCells = size_t(1) << 22;   // 4M cells: 16 MB of ranks a move
  static constexpr size_t kCounterMoves = size_t(1) << 20;
  // With next-step responses the environment also picks the inputs their
  // triggers read, among every valuation: at most 2^kCounterInputs of them.
  static constexpr size_t kCounterInputs = 10;
  static constexpr size_t kCounterResponseCells = size_t(1) << 16;
  // Missions of moves and other actions with G, G F, F and next-step
  // response conjuncts: no reactions or G (q -> G s), whose answers the
  // counter-run would have to time.
  bool counterPossible() const {
    if (g_.cellCount() > kCounterCells || chain_.empty()) return false;
    bool responses = false;
    for (size_t i = 0; i < spec_.items.size(); ++i) {
      const auto& item = spec_.items[i];
      // G (q -> G s) is played in phases (phases_); one whose q held before
      // a re-plan is G s, and the run would have to show q first.
      if (item.kind == ConjunctKind::PersistResponse && !bitOf(i)) return false;
      responses = responses || item.kind == ConjunctKind::NextResponse;
    }
    return (!responses && m_.reactions.empty()) ||
           (g_.cellCount() <= kCounterResponseCells && responseInputs().size() <= kCounterInputs);
  }
  // The inputs the environment sets in a counter-run: those the triggers of
  // next-step responses and reactions read.
  std::vector<uint32_t> responseInputs() const {
    std::vector<uint32_t> ids;
    for (const auto& item : spec_.items)
      if (item.kind == ConjunctKind::NextResponse || item.kind == ConjunctKind::Reaction ||
          (item.kind == ConjunctKind::PersistResponse && bitOf(size_t(&item - spec_.items.data()))))
        for (const auto& a : item.trigger.atoms())
          if (a.kind == AtomRef::Kind::Input && std::find(ids.begin(), ids.end(), a.id) == ids.end()) ids.push_back(a.id);
    std::sort(ids.begin(), ids.end());
    return ids;
  }
  void counterPlay(const CellSet& from);
  void counterPlayOnce(const CellSet& from, bool raisePersist);
  // The environment's side of the next-step responses for counterPlay.
  struct CounterEnv {
    std::vector<uint32_t> inputs;   // the inputs the triggers read (ids, sorted)
    std::vector<CellBits> bodies;   // each response's s at the start (outside it: broken)
    // Per cell: 0 where the responses can be kept; else the round (from 1:
    // a G conjunct fails there) in which the environment's attractor for
    // breaking a response took it in, the complement of their fixpoint.
    std::vector<uint32_t> rank;
  };
  CounterEnv env_;
  void counterResponses();
  // Whether f holds at c under the inputs `v` (bit k: env_.inputs[k]).
  bool holdsAt(const StateFormula& f, CellIndex c, const PlanState& st, uint32_t v) const {
    return f.evalWith([&](const AtomRef& a) {
      const size_t k = size_t(std::lower_bound(env_.inputs.begin(), env_.inputs.end(), a.id) - env_.inputs.begin());
      const bool input = a.kind == AtomRef::Kind::Input && k < env_.inputs.size() && (v >> k & 1);
      return atomHolds(a, &c, st, {}, input);
    });
  }
  // The responses due at c under the inputs `v`.
  uint32_t dueAt(CellIndex c, const PlanState& st, uint32_t v) const {
    uint32_t due = 0;
    for (size_t r = 0; r < responses_.size(); ++r)
      if (holdsAt(responses_[r].item->trigger, c, st, v)) due |= uint32_t(1) << r;
    return due;
  }

  const WinningRequest& req_;
  const Game& g_;
  const MissionSpec& spec_;
  const SynthesizedMission& m_;
  const world::GridSpec& grid_;
  WinningResult res_;
  // What a safe set depends on, as far as the safety formulas read it: a
  // part no formula reads stays empty, so predictions differing only there
  // share one set.
  struct SafeKey {
    std::vector<uint32_t> facts;
    std::vector<std::pair<bool, std::vector<CellIndex>>> objects;   // present, cells; by object id
    std::vector<uint32_t> events;
    int what = 0;   // Set
    uint32_t phase = 0, combo = 0;
    friend auto operator<=>(const SafeKey&, const SafeKey&) = default;
  };
  std::map<SafeKey, CellBits> safe_cache_;
  std::vector<size_t> chain_;   // into m_.plan.steps
  size_t cycleAt_ = 0;
  // Each move's safe set: the intersection of those of the predictions it
  // runs under, a copy only where they differ.
  struct Within {
    const CellBits* set = nullptr;
    std::optional<CellBits> own;
  };
  std::map<uint32_t, Within> within_;
  const Phases* phases_ = nullptr;         // G (q -> G s) solved in phases: the later ones
  uint32_t mask_ = 0;                      // this phase: the conjuncts whose s waits for q
  bool later_ = false;                     // a phase after the first (ranks kept)
  std::map<uint32_t, CellSet> exits_;      // per move, where some q surely holds and the later phase wins
  // Per move, its attractor's cells after each round of restrictEnds that
  // changed it (round 0: before any): the environment's ranks.
  // Per move and cell, the round of restrictEnds after which the cell was
  // no longer in the move's attractor (0: never in it; kInside: still in
  // the final one). 4 bytes a cell, whatever the number of rounds.
  static constexpr uint32_t kInside = std::numeric_limits<uint32_t>::max();
  std::map<uint32_t, std::vector<uint32_t>> rank_;
  std::map<uint32_t, Attractor> noSlip_;   // counterPlay's robot: each move with slides ignored
  std::map<std::pair<uint32_t, uint32_t>, Attractor> noSlipLater_;   // ... in a later phase (mask, move)
  const CellBits* safe0_ = nullptr;   // the start's safe set, in safe_cache_
  bool start_refused_ = false;        // W is solved, the legs are not walked
};

// The exact game for the mission's legs (docs/semantics.md, "Exact legs").
// A leg ends the first time the robot enters its target (the fallback's
// condition at(R, T) succeeds there), so it must end only at target cells
// from which the rest of the mission can still be won: each move's
// attractor is re-solved towards those cells, inside its safe set minus
// the other cells of its target, until no end is lost. The ends only
// shrink and are finitely many, so this stops; on the cycle it is the
// greatest fixpoint of the chained attractors, the generalized Büchi game
// with its targets visited in the tree's order, which is as strong as any
// order (a play that visits every target infinitely often visits them in
// any fixed order infinitely often). A move used by two steps keeps the
// ends both allow (sound; docs/semantics.md says where that is not complete).
bool Solver::restrictEnds(const SearchControl& control) {
  if (!req_.exact) return true;
  std::map<uint32_t, CellSet> ends;   // motion action -> the target cells it may end in
  for (const auto& [action, idx] : res_.attractorOf) {
    std::vector<CellIndex> layer0;
    for (CellIndex c : *m_.plan.actions[action].motionTarget)
      if (res_.attractors[idx].layerOf(c) == 0) layer0.push_back(c);
    ends.emplace(action, CellSet(std::move(layer0)));
  }
  // The rounds' attractors, for the counter-strategy (counterPlay): kept
  // as cell sets where the grid is small enough (kCounterCells).
  const bool keep = counterPossible();
  if (keep)
    for (const auto& [action, idx] : res_.attractorOf) {
      std::vector<uint32_t>& rank = rank_[action];
      rank.assign(g_.cellCount(), 0);
      res_.attractors[idx].cells.forEach([&](CellIndex c) { rank[c] = kInside; });
    }
  // Where each reaction whose answer is one move may be triggered (the
  // same in every round).
  std::vector<std::pair<uint32_t, CellBits>> triggers;   // answer move, trigger cells
  for (const auto& r : m_.reactions) {
    if (r.steps.end != r.steps.begin + 1) continue;
    const uint32_t answer = m_.plan.steps[r.steps.begin].action;
    if (!m_.plan.actions[answer].isMotion() || !res_.attractorOf.count(answer)) continue;
    triggers.emplace_back(answer, cellsWhere(g_, spec_.items[r.item].trigger, req_.startState, false));
  }
  for (size_t round = 1;; ++round) {
    std::vector<uint32_t> lost;
    // Keeps the ends of `action` where keep(c) holds; it is re-solved
    // below when some are dropped. `orNone`: dropping them all is left to
    // the walks (reactionsFixpoint), which say why.
    auto narrow = [&](uint32_t action, auto&& keep, bool orNone) {
      CellSet& mine = ends.at(action);
      std::vector<CellIndex> kept;
      for (CellIndex c : mine)
        if (keep(c)) kept.push_back(c);
      if (kept.size() == mine.size() || (kept.empty() && !orNone)) return;
      mine = CellSet(std::move(kept));
      if (std::find(lost.begin(), lost.end(), action) == lost.end()) lost.push_back(action);
    };
    for (size_t pos = 0; pos < chain_.size(); ++pos) {
      const uint32_t action = m_.plan.steps[chain_[pos]].action;
      if (!m_.plan.actions[action].isMotion()) continue;
      const auto next = nextInChain(pos);
      if (!next) continue;   // the mission's last move: any end will do
      narrow(action, [&](CellIndex c) { return isExit(action, c) || winsFrom(*next, c); }, true);
    }
    // A reaction's answer ends where its last move ends, and the guard of a
    // held place (plan.standby) where its move ends; from there every move
    // they may interrupt resumes (reactionsFixpoint), so they may end only
    // where all of those can be won (found by ExactGame's reaction game:
    // an answer to B ending at the first B cell it reached, or a guard at
    // an icy cell of its place, refused won games). Only for a move that
    // serves nothing else (sideMoves).
    for (const auto& side : sideMoves()) {
      const uint32_t action = side.first;
      const auto& own = side.second;   // named: clang cannot capture a binding
      if (!ends.count(action)) continue;
      narrow(action, [&](CellIndex c) {
        for (const auto& [other, idx] : res_.attractorOf)
          if (!own.count(other) && !res_.attractors[idx].cells.test(c)) return false;
        return true;
      }, false);
    }
    // Where a reaction's trigger may come, its answer must be winnable: the
    // other moves do not end in the trigger's cells outside the attractor
    // of an answer that is one move (found by ExactGame's reaction game: a
    // leg ending at an icy cell of its target, from which B cannot be
    // forced, when another cell of it would do). Their ways there are
    // walked by reactionsFixpoint, which says why where they fail.
    for (const auto& [answer, where] : triggers) {
      CellBits bad = where;
      bad.subtract(res_.attractors[res_.attractorOf.at(answer)].cells);
      if (!bad.any()) continue;
      for (const auto& [other, idx] : res_.attractorOf)
        if (other != answer) narrow(other, [&](CellIndex c) { return !bad.test(c); }, false);
    }
    if (lost.empty()) return true;
    for (uint32_t action : lost) {
      const CellSet& mine = ends.at(action);
      CellBits inside = *within_.at(action).set;
      for (CellIndex c : *m_.plan.actions[action].motionTarget)
        if (!mine.contains(c) && !isExit(action, c)) inside.reset(c);
      Attractor a = attractor(action, inside, seedsOf(action, mine), &control);
      if (a.cancelled) return false;
      Attractor& slot = res_.attractors[res_.attractorOf.at(action)];
      if (keep) {
        std::vector<uint32_t>& rank = rank_.at(action);
        slot.cells.forEach([&](CellIndex c) {
          if (!a.cells.test(c)) rank[c] = uint32_t(round);
        });
      }
      if (res_.restricted.insert(action).second) res_.unrestricted.emplace(action, std::move(slot));
      slot = std::move(a);
    }
  }
}

// One move of phase P from `cells` (all inside `attr`, the phase's
// attractor of the move): the cells it passes go into `leg`, the ends at
// which it is still in P are returned, and `later(Q, c)` gets the cells at
// which the phase after some q takes the move on or ends it: where a q may
// hold on the way or at the end, and where a q rising on the way (an
// input) lets it end (any outcome of a move the limits allow).
template <class Later>
CellSet Solver::phaseMove(uint32_t P, uint32_t action, const PlanState& before, const Attractor& attr,
                          const CellSet& cells, CellBits& leg, Later&& later) {
  // With next-step responses the shield may take any allowed move to a lower layer.
  const CellSet ends = legEnds(g_, attr, cells, &leg, /*anyLower=*/!responses_.empty());
  if (!P) return ends;
  auto split = [&](CellIndex c, auto&& to) { forEachPhaseAt(P, c, before, {}, to); };
  std::vector<CellIndex> stay;
  for (CellIndex c : ends) split(c, [&](uint32_t Q) { if (Q == P) stay.push_back(c); });
  leg.forEach([&](CellIndex c) { split(c, [&](uint32_t Q) { if (Q != P) later(Q, c); }); });
  const WinningResult& w = resultOf(P);
  auto lim = w.firstPhaseLimits.find(action);
  if (lim == w.firstPhaseLimits.end()) return CellSet(std::move(stay));
  leg.forEach([&](CellIndex c) {
    if (attr.layerOf(c) == 0) return;
    const ResponseDemand* d = nullptr;
    for (const ResponseDemand& x : lim->second)
      if (x.trigger.test(c)) d = &x;
    if (!d) return;
    const uint8_t mask = g_.moveMask(c);
    for (int dir = 0; dir < g_.directions(); ++dir) {
      if (!(mask & (1u << dir))) continue;
      std::vector<CellIndex> outs;
      g_.forEachOutcome(c, dir, [&](CellIndex o) { outs.push_back(o); });
      bool allowed = true;
      for (CellIndex o : outs) allowed = allowed && d->answer.test(o);
      if (!allowed) continue;
      split(c, [&](uint32_t Q) {
        if (Q != P)
          for (CellIndex o : outs) later(Q, o);
      });
    }
  });
  return CellSet(std::move(stay));
}

// The legs of a phase with conjuncts waiting for their q (docs/semantics.md,
// "G (q -> G s), exactly"): the robot is in this phase or, wherever some q
// may have held, in a later one (the solution of the conjuncts still
// waiting, resultOf). As walk() and the cycle loop after it, with the cells
// of every phase at once; a phase only leads to its subsets, so the larger
// masks go first and a step's cells that enter a later phase are taken on
// by that phase in the same step.
// The walk of every phase at once from chain position `begin` (the cells
// of each phase in `cur`): to the end of the pass, then the cycle to its
// fixpoint; `cur` ends as where the robot may be when the mission gives
// way. `visitedIn`: by phase, every cell passed.
bool Solver::walkPhasesFrom(size_t begin, ByPhase& cur, CellBits& visited, std::map<uint32_t, CellBits>& visitedIn) {
  const size_t n = g_.cellCount();
  auto seenIn = [&](uint32_t P) -> CellBits& { return visitedIn.try_emplace(P, CellBits(n)).first->second; };
  // A later phase entered where it cannot win: limitFirstPhase and
  // winsFrom keep the robot out of such cells.
  auto laterLost = [&](size_t pos, uint32_t P) {
    assert(false && "a later phase is entered only where it wins");
    return counterThenFail(stepName(pos) + ": the phase after " + phasedText(mask_ & ~P) + " cannot go on");
  };
  auto pass = [&](size_t begin, size_t end, ByPhase& phases) {
    for (size_t pos = begin; pos < end; ++pos) {
      const PlanStep& step = m_.plan.steps[chain_[pos]];
      const GroundAction& a = m_.plan.actions[step.action];
      std::map<uint32_t, std::vector<CellIndex>, std::greater<uint32_t>> in, out;
      for (auto& [P, cells] : phases) in[P].assign(cells.begin(), cells.end());
      // Inserting a smaller mask while iterating visits it later.
      for (auto it = in.begin(); it != in.end(); ++it) {
        const uint32_t P = it->first;
        const CellSet cells = CellSet(std::move(it->second));
        if (a.isMotion()) {
          const WinningResult& w = resultOf(P);
          const Attractor& attr = w.attractors[w.attractorOf.at(step.action)];
          if (!attr.cells.containsAll(cells)) return P == mask_ ? failStep(pos, cells) : laterLost(pos, P);
          CellBits leg(n);
          const CellSet ends = phaseMove(P, step.action, step.before, attr, cells, leg,
                                         [&](uint32_t Q, CellIndex c) { in[Q].push_back(c); });
          if (guarded(chain_[pos]) && !guardsKept(chain_[pos], leg)) return false;
          // Where its goal holds on the way the robot may stop (Plan::stops);
          // in P only where none of P's q may hold (elsewhere phaseMove's
          // `later` handed the cell to a later phase, as for the move's ends).
          if (stopsOn(chain_[pos]))
            for (CellIndex c : stopCells(chain_[pos], leg, attr)) {
              if (!P || comboCells(P, 0, step.before).test(c)) {
                out[P].push_back(c);
                continue;
              }
              // A later phase would take the move on from c, which the
              // tree ends there: not followed yet.
              res_.undecided = true;
              return fail(a.label + " may end early at " + cellName(grid_, c) + ", where its goal holds and " +
                          phasedText(P) + " may be triggered, and a later phase does not follow such a stop yet");
            }
          visited |= leg;
          // Still in P only where none of its q need hold (elsewhere a later
          // phase took the cell on, and saw it there).
          if (P) leg &= comboCells(P, 0, step.before);
          seenIn(P) |= leg;
          for (CellIndex c : ends) out[P].push_back(c);
        } else {
          const CellBits& safe = safeIn(P, step.after, a.emits);
          for (CellIndex c : cells) {
            visited.set(c);
            if (!P || comboCells(P, 0, step.before).test(c)) seenIn(P).set(c);
            bool stays = !P;
            if (P) {
              for (uint32_t J = P; J; J = (J - 1) & P)
                if (comboCells(P, J, step.before).test(c) || comboCells(P, J, step.after, a.emits).test(c)) {
                  if (!winsFrom(pos, c, P & ~J)) return P == mask_ ? failStep(pos, cells) : laterLost(pos, P);
                  in[P & ~J].push_back(c);
                }
              stays = comboCells(P, 0, step.after, a.emits).test(c);
            }
            if (!stays) continue;
            if (!safe.test(c))
              return P == mask_ ? failStep(pos, cells)
                                : counterThenFail(a.label + " at " + cellName(grid_, c) + " would leave the robot " +
                                                  whyUnsafe(c, step.after, a.emits));
            for (size_t r = 0; r < responses_.size(); ++r)
              if (cellsWhere(g_, responses_[r].item->trigger, step.before, false).test(c) &&
                  !resultOf(P).responseAnswers[r].test(c))
                return fail(a.label + " at " + cellName(grid_, c) + ": " + responses_[r].item->text +
                            " may be due there, and staying does not answer it (the shield would move the robot "
                            "away; docs/semantics.md)");
            out[P].push_back(c);
          }
        }
      }
      phases.clear();
      for (auto& [P, v] : out) phases[P] = CellSet(std::move(v));
    }
    return true;
  };
  if (!pass(begin, begin < cycleAt_ ? cycleAt_ : chain_.size(), cur)) return false;
  if (cycleAt_ < chain_.size()) {
    // `seen` only grows, inside finitely many (phase, cell) pairs: this stops.
    ByPhase seen = cur;
    for (;;) {
      ByPhase next = seen;
      if (!pass(cycleAt_, chain_.size(), next)) return false;
      bool grew = false;
      for (auto& [P, cells] : next) {
        CellSet& had = seen[P];
        CellSet all = had.unite(cells);
        grew = grew || !(all == had);
        had = std::move(all);
      }
      if (!grew) break;
    }
    cur = std::move(seen);
  }
  return true;
}

bool Solver::walkPhases(CellBits& visited, ByPhase& endsByPhase) {
  const size_t n = g_.cellCount();
  std::map<uint32_t, CellBits> visitedIn;   // by phase: where the trigger of a reaction may come
  auto seenIn = [&](uint32_t P) -> CellBits& { return visitedIn.try_emplace(P, CellBits(n)).first->second; };
  ByPhase cur;
  {
    std::map<uint32_t, std::vector<CellIndex>, std::greater<uint32_t>> in;
    for (CellIndex c : req_.startCells) forEachPhaseAt(mask_, c, req_.startState, {}, [&](uint32_t P) { in[P].push_back(c); });
    for (auto& [P, v] : in) cur[P] = CellSet(std::move(v));
  }
  for (const auto& [P, cells] : cur)
    for (CellIndex c : cells) seenIn(P).set(c);
  for (const auto& [P, cells] : cur) {
    if (P == mask_) continue;
    for (CellIndex c : cells)
      if (chain_.empty() ? !safeIn(P, req_.startState).test(c) : !winsFrom(0, c, P))
        return counterThenFail("the robot starts in " + cellName(grid_, c) + ", where " + phasedText(mask_ & ~P) +
                               " may be triggered, and from there s cannot be kept to the end");
  }
  if (!walkPhasesFrom(0, cur, visited, visitedIn)) return false;
  CellSet ends;
  for (const auto& [P, cells] : cur) ends = ends.unite(cells);
  res_.endCells = ends;
  endsByPhase = std::move(cur);
  assert(m_.reactions.empty() && "a mission solved in phases has no reactions (getWinningRegion)");
  return true;
}

// The environment's answer (docs/semantics.md, "Counter-strategies"). The
// robot does its best: the move's strategy where it has one, else the same
// move with slides ignored, else it stays. The environment picks every
// slide: one that breaks a G conjunct if it can; otherwise it keeps the
// robot outside the attractor of the round in which the robot's cell left
// it (its rank: the round after which restrictEnds no longer counted it).
// A leg can then end only at a target cell dropped in an earlier round, so
// the rank falls at each leg's end and the legs end finitely often: the
// run breaks a conjunct or repeats, from some point on, for ever without
// ending its leg. Both players depend only on (leg, cell): the run is a
// lasso.
// The environment's attractor for breaking a next-step response: round 1
// the cells where a G conjunct fails; a cell joins in round k when some
// valuation of the inputs makes responses due there such that every action
// (staying, each move) has an outcome outside their answers or in an
// earlier round. Its complement in the G conjuncts' cells is the
// responses' fixpoint; following the rounds down ends in a broken response.
void Solver::counterResponses() {
  env_.inputs = responseInputs();
  const size_t n = g_.cellCount();
  const CellBits free = freeCells(g_);
  for (const Response& r : responses_) env_.bodies.push_back(cellsWhereIn(g_, free, r.item->body, req_.startState, true, {}));
  const CellBits good = goodCells(free, req_.startState, {}, mask_);
  env_.rank.assign(n, 0);
  free.forEach([&](CellIndex c) {
    if (!good.test(c)) env_.rank[c] = 1;
  });
  auto forced = [&](CellIndex c, uint32_t round) {
    for (uint32_t v = 0; v < (uint32_t(1) << env_.inputs.size()); ++v) {
      const uint32_t due = dueAt(c, req_.startState, v);
      if (!due) continue;
      auto breaks = [&](CellIndex o) {
        if (env_.rank[o] && env_.rank[o] < round) return true;
        for (size_t r = 0; r < responses_.size(); ++r)
          if ((due >> r & 1) && !env_.bodies[r].test(o)) return true;
        return false;
      };
      bool every = breaks(c);   // staying
      const uint8_t mask = g_.moveMask(c);
      for (int d = 0; d < g_.directions() && every; ++d) {
        if (!(mask & (1u << d))) continue;
        bool some = false;
        g_.forEachOutcome(c, d, [&](CellIndex o) { some = some || breaks(o); });
        every = some;
      }
      if (every) return true;
    }
    return false;
  };
  // Round 2 looks at every cell (a response may fail far from any bad
  // cell); later rounds only at the neighbours of the round before.
  std::vector<CellIndex> candidates;
  good.forEach([&](CellIndex c) { candidates.push_back(c); });
  for (uint32_t round = 2; !candidates.empty(); ++round) {
    std::vector<CellIndex> joined;
    for (CellIndex c : candidates)
      if (!env_.rank[c] && forced(c, round)) joined.push_back(c);
    for (CellIndex c : joined) env_.rank[c] = round;
    CellBits seen(n);
    candidates.clear();
    for (CellIndex x : joined)
      g_.forEachPredecessor(x, [&](CellIndex p) {
        if (!env_.rank[p] && free.test(p) && !seen.test(p)) {
          seen.set(p);
          candidates.push_back(p);
        }
      });
    std::sort(candidates.begin(), candidates.end());
  }
}

void Solver::counterPlay(const CellSet& from) {
  counterPlayOnce(from, true);
  // An input in q of G (q -> G s): raising it is the environment's choice;
  // where raising it at once finds no losing run, never raising it may.
  bool inputs = false;
  for (size_t k = 0; phases_ && k < phases_->items.size(); ++k)
    inputs = inputs || ((mask_ >> k & 1) && phasedItem(k).trigger.mentions(AtomRef::Kind::Input));
  if (!res_.counter && inputs && res_.counterNote.find("found no losing run") != std::string::npos) {
    res_.counterNote.clear();
    counterPlayOnce(from, false);
  }
}

void Solver::counterPlayOnce(const CellSet& from, bool raisePersist) {
  if (later_) return;   // the first phase plays it, with this one's ranks
  // A mission with nothing to do, refused because q of G (q -> G s) may
  // hold where it starts and s fails there: the environment makes q hold.
  for (size_t k = 0; chain_.empty() && !from.empty() && k < 32 && (mask_ >> k); ++k) {
    if (!(mask_ >> k & 1)) continue;
    env_.inputs = responseInputs();
    const auto& item = phasedItem(k);
    for (CellIndex c : from)
      for (uint32_t v = 0; v < (uint32_t(1) << env_.inputs.size()); ++v)
        if (holdsAt(item.trigger, c, req_.startState, v) && !holdsAt(item.body, c, req_.startState, v)) {
          CounterPlay play{c, {}, std::nullopt, true};
          play.inputs = env_.inputs;
          play.finalInputs.resize(env_.inputs.size());
          for (size_t k = 0; k < env_.inputs.size(); ++k) play.finalInputs[k] = v >> k & 1;
          res_.counter = std::move(play);
          return;
        }
  }
  bool moves = false;
  for (size_t pos : chain_) moves = moves || m_.plan.actions[m_.plan.steps[pos].action].isMotion();
  if (!counterPossible() || (moves && rank_.empty())) {
    const MissionSpec::Item* asGs = nullptr;   // a G (q -> G s) kept as G s
    for (size_t i = 0; i < spec_.items.size(); ++i)
      if (spec_.items[i].kind == ConjunctKind::PersistResponse && !bitOf(i) && !asGs) asGs = &spec_.items[i];
    res_.counterNote = g_.cellCount() > kCounterCells
                           ? "the grid is too large for the counter-strategy (more than " + std::to_string(kCounterCells) + " cells)"
                       : !req_.exact ? "the counter-strategy needs the exact game (WinningRequest::exact)"
                       : chain_.empty() ? "the mission has no step to defeat"
                       : !responses_.empty() && g_.cellCount() > kCounterResponseCells
                           ? "the grid is too large for the counter-strategy with next-step responses (more than " +
                                 std::to_string(kCounterResponseCells) + " cells)"
                       : !responses_.empty() && responseInputs().size() > kCounterInputs
                           ? "the next-step responses read more than " + std::to_string(kCounterInputs) +
                                 " inputs: too many valuations for the counter-strategy"
                       : asGs ? "the counter-strategy is not made for " + asGs->text + ", " + persistNote(*asGs) +
                                    " (its refusal may be conservative, or the run would have to show q first)"
                       : !m_.reactions.empty() ? "the reactions read more than " + std::to_string(kCounterInputs) +
                                                     " inputs, or the grid has more than " +
                                                     std::to_string(kCounterResponseCells) + " cells"
                                               : "the counter-strategy cannot be made for this mission";
    return;
  }
  if (from.empty()) return;
  CellIndex start = *from.begin();
  for (CellIndex c : from)
    if (!winsFrom(0, c)) { start = c; break; }
  CounterPlay play;
  play.start = start;
  if (!responses_.empty()) counterResponses();
  else env_.inputs = responseInputs();
  play.inputs = env_.inputs;
  // Where the G conjuncts hold at a chain position: before a move, after
  // another action (its new facts and events). A cell outside breaks one.
  std::map<size_t, CellBits> goods;   // by plan step
  auto good = [&](size_t stepIndex) -> const CellBits& {
    auto it = goods.find(stepIndex);
    if (it != goods.end()) return it->second;
    const PlanStep& step = m_.plan.steps[stepIndex];
    const GroundAction& a = m_.plan.actions[step.action];
    const PlanState& st = a.isMotion() ? step.before : step.after;
    const std::vector<uint32_t> events = a.isMotion() ? std::vector<uint32_t>{} : a.emits;
    CellBits all = freeCells(g_);
    for (const auto& item : spec_.items)
      if (item.kind == ConjunctKind::Safety) all &= cellsWhere(g_, item.body, st, true, events);
    return goods.emplace(stepIndex, std::move(all)).first->second;
  };
  // ... and in a later phase `ph` of G (q -> G s), where the s of those
  // whose q has held hold too.
  std::map<std::pair<size_t, uint32_t>, CellBits> goodsS;   // by (plan step, phase)
  auto goodKeeping = [&](size_t stepIndex, uint32_t ph) -> const CellBits& {
    auto it = goodsS.find({stepIndex, ph});
    if (it != goodsS.end()) return it->second;
    CellBits all = good(stepIndex);
    for (size_t k = 0; k < 32 && (mask_ >> k); ++k)
      if ((mask_ & ~ph) >> k & 1) all &= cellsWhere(g_, phasedItem(k).body, m_.plan.steps[stepIndex].before, true);
    return goodsS.emplace(std::pair{stepIndex, ph}, std::move(all)).first->second;
  };
  // Outside the attractor of the round in which c left the move's one: a
  // cell whose rank is at most c's (c inside the final attractor: the
  // robot wins from it, which a lost start never is).
  auto outsideRank = [&](uint32_t action, CellIndex c, CellIndex o) {
    const std::vector<uint32_t>& rank = rank_.at(action);
    return rank[o] <= rank[c] && rank[c] != kInside;
  };
  const size_t n = g_.cellCount();
  // Where the robot is in the tree: chain position `pos`, or step k of
  // reaction `react` (which then resumes `pos`).
  struct Where {
    size_t pos = 0;
    int react = -1;
    size_t k = 0;
  };
  auto stepOf = [&](const Where& w) {
    return w.react < 0 ? chain_[w.pos] : m_.reactions[size_t(w.react)].steps.begin + w.k;
  };
  // To the next step; false when the mission is complete.
  auto advance = [&](Where& w) {
    if (w.react >= 0) {
      const StepRange& r = m_.reactions[size_t(w.react)].steps;
      if (r.begin + ++w.k < r.end) return true;
      w.react = -1;   // answered: the interrupted leg goes on
      w.k = 0;
      return true;
    }
    auto next = nextInChain(w.pos);
    if (!next) return false;
    w.pos = *next;
    return true;
  };
  // A leg ends as soon as the robot is in its target; false: complete.
  const size_t bound = m_.plan.steps.size() + chain_.size() + 1;
  auto settle = [&](Where& w, CellIndex c) {
    for (size_t k = 0; k < bound; ++k) {
      const GroundAction& a = m_.plan.actions[m_.plan.steps[stepOf(w)].action];
      if (!a.isMotion() || !a.motionTarget->contains(c)) return true;
      if (!advance(w)) return false;
    }
    return true;
  };
  // The robot's move for `action` from c: the strategy's, else the move
  // alone's, else slides ignored, else none (-1).
  // In a later phase of G (q -> G s) (some q held: ph, the conjuncts
  // still waiting) the robot follows that phase's attractors (resultOf).
  uint32_t ph = mask_;
  auto strategyDir = [&](uint32_t action, CellIndex c) {
    const GroundAction& a = m_.plan.actions[action];
    if (ph != mask_) {
      // The later phase's strategy, else its move alone, else (its best)
      // slides ignored, s forgotten.
      const WinningResult& later = resultOf(ph);
      const auto it = later.attractorOf.find(action);
      if (it != later.attractorOf.end()) {
        const Attractor& second = later.attractors[it->second];
        if (second.layerOf(c) != kNoLayer && second.layerOf(c) > 0) return strategyMove(g_, second, c);
      }
      const auto whole = later.unrestricted.find(action);
      if (whole != later.unrestricted.end() && whole->second.layerOf(c) != kNoLayer && whole->second.layerOf(c) > 0)
        return strategyMove(g_, whole->second, c);
      auto plain = noSlipLater_.find({ph, action});
      if (plain == noSlipLater_.end()) {
        CellBits within(g_.cellCount());
        for (size_t i = 0; i < chain_.size(); ++i)
          if (m_.plan.steps[chain_[i]].action == action) within |= goodKeeping(chain_[i], ph);
        plain = noSlipLater_.emplace(std::pair{ph, action}, reachFixpoint(g_.withoutSlips(), within, *a.motionTarget)).first;
      }
      if (plain->second.layerOf(c) != kNoLayer && plain->second.layerOf(c) > 0)
        return strategyMove(g_.withoutSlips(), plain->second, c);
      return -1;
    }
    const Attractor& attr = res_.attractors[res_.attractorOf.at(action)];
    const auto whole = res_.unrestricted.find(action);
    const Attractor& u = whole != res_.unrestricted.end() ? whole->second : attr;
    if (attr.layerOf(c) != kNoLayer && attr.layerOf(c) > 0) return strategyMove(g_, attr, c);
    if (u.layerOf(c) != kNoLayer && u.layerOf(c) > 0) return strategyMove(g_, u, c);
    auto it = noSlip_.find(action);
    if (it == noSlip_.end())
      it = noSlip_.emplace(action, reachFixpoint(g_.withoutSlips(), *within_.at(action).set, *a.motionTarget)).first;
    if (it->second.layerOf(c) != kNoLayer && it->second.layerOf(c) > 0) return strategyMove(g_.withoutSlips(), it->second, c);
    return -1;
  };
  auto outcomesFrom = [&](CellIndex c, int d) {   // d < 0: staying
    std::vector<CellIndex> out;
    if (d < 0) out.push_back(c);
    else g_.forEachOutcome(c, d, [&](CellIndex o) { out.push_back(o); });
    return out;
  };

  // Reactions: the environment raises a trigger once, at a cell where the
  // answer cannot be won from there (outside its first move's attractor),
  // or from which it can make the answer end where the interrupted leg
  // cannot be won; it steers the robot there by its slides (a search over
  // the closed loop), and inside the answer towards that end.
  bool recurring = false;
  for (const auto& item : spec_.items) recurring = recurring || item.kind == ConjunctKind::Recur;
  std::optional<std::pair<size_t, CellIndex>> raiseAt;   // (chain position, cell)
  int raiseReaction = -1;
  uint32_t raiseValuation = 0;
  std::map<std::pair<size_t, CellIndex>, CellIndex> steerMain;   // slide choices on the way
  std::map<CellIndex, CellIndex> steerAnswer;                    // ... and inside the answer
  if (!m_.reactions.empty()) {
    // Does raising reaction r at (pos, c) win? Sets steerAnswer for an
    // answer that can be made to end badly.
    auto raiseWins = [&](size_t pos, CellIndex c, int& r, uint32_t& v) {
      const PlanState& st = m_.plan.steps[chain_[pos]].before;
      for (size_t ri = 0; ri < m_.reactions.size(); ++ri) {
        const auto& re = m_.reactions[ri];
        const StateFormula& q = spec_.items[re.item].trigger;
        std::optional<uint32_t> val;
        for (uint32_t x = 0; x < (uint32_t(1) << env_.inputs.size()) && !val; ++x)
          if (holdsAt(q, c, st, x)) val = x;
        if (!val) continue;
        std::optional<uint32_t> move;
        size_t motions = 0;
        for (size_t i = re.steps.begin; i < re.steps.end; ++i)
          if (m_.plan.actions[m_.plan.steps[i].action].isMotion()) {
            if (!move) move = m_.plan.steps[i].action;
            ++motions;
          }
        if (!move) continue;
        const Attractor& ra = res_.attractors[res_.attractorOf.at(*move)];
        if (!ra.cells.test(c) && !m_.plan.actions[*move].motionTarget->contains(c)) {
          r = int(ri);
          v = *val;
          steerAnswer.clear();
          return true;
        }
        // The answer's ends the slides can reach from c, with the way there.
        if (motions != 1) continue;
        const uint32_t leg = m_.plan.steps[chain_[pos]].action;
        if (!m_.plan.actions[leg].isMotion()) continue;
        const Attractor& la = res_.attractors[res_.attractorOf.at(leg)];
        if (!la.cells.test(c)) continue;   // the leg is lost already: the slides do it
        std::map<CellIndex, CellIndex> parent{{c, c}};
        std::vector<CellIndex> work{c};
        for (size_t i = 0; i < work.size(); ++i) {
          const CellIndex x = work[i];
          if (m_.plan.actions[*move].motionTarget->contains(x)) {
            if (la.cells.test(x)) continue;
            // A bad end: the way back to c is the steering.
            steerAnswer.clear();
            for (CellIndex y = x; y != c; y = parent.at(y)) steerAnswer[parent.at(y)] = y;
            r = int(ri);
            v = *val;
            return true;
          }
          for (CellIndex o : outcomesFrom(x, strategyDir(*move, x)))
            if (parent.emplace(o, x).second) work.push_back(o);
        }
      }
      return false;
    };
    // Breadth-first over (position, cell) of the main tree, the slides
    // the environment's, to the first state where raising wins.
    std::map<std::pair<size_t, CellIndex>, std::optional<std::pair<std::pair<size_t, CellIndex>, CellIndex>>> parentOf;
    std::vector<std::pair<size_t, CellIndex>> work;
    Where w0;
    if (settle(w0, start) || recurring) {
      parentOf.emplace(std::pair{w0.pos, start}, std::nullopt);
      work.push_back({w0.pos, start});
    }
    for (size_t i = 0; i < work.size() && work.size() < (size_t(1) << 20); ++i) {
      const auto [pos, c] = work[i];
      int r = -1;
      uint32_t v = 0;
      if (raiseWins(pos, c, r, v)) {
        raiseAt = work[i];
        raiseReaction = r;
        raiseValuation = v;
        for (auto at = work[i]; parentOf.at(at); at = parentOf.at(at)->first) steerMain[parentOf.at(at)->first] = parentOf.at(at)->second;
        break;
      }
      const uint32_t action = m_.plan.steps[chain_[pos]].action;
      const GroundAction& a = m_.plan.actions[action];
      std::vector<std::pair<Where, CellIndex>> nexts;
      // A patrol whose places all hold waits where it is (its tree keeps
      // ticking); that state is kept for a raise too.
      if (!a.isMotion()) {
        Where w{pos};
        if (advance(w) && (settle(w, c) || recurring)) nexts.push_back({w, c});
      } else if (!a.motionTarget->contains(c)) {
        for (CellIndex o : outcomesFrom(c, strategyDir(action, c))) {
          if (!good(chain_[pos]).test(o)) continue;
          Where w{pos};
          if (settle(w, o) || recurring) nexts.push_back({w, o});
        }
      }
      for (const auto& [w, o] : nexts)
        if (parentOf.emplace(std::pair{w.pos, o}, std::pair{work[i], o}).second) work.push_back({w.pos, o});
    }
  }

  // (step, cell, raised, where the run's actions left objects) -> index of
  // the move made from there: a state seen again closes the lasso.
  std::map<std::vector<uint64_t>, size_t> seen;
  std::map<uint32_t, uint64_t> placed;   // object -> 1 + the cell a Place left it in, 0 once picked
  Where w;
  CellIndex c = start;
  bool raised = false;
  uint32_t heldValuation = 0;   // the inputs raised for G (q -> G s), kept
  auto done = [&] {
    res_.counterNote =
        "the environment's play found no losing run (the robot completed the mission in it; the play follows ranks, "
        "not a complete strategy: docs/semantics.md, \"Counter-strategies\")";
  };
  for (;;) {
    const bool going = settle(w, c);
    uint32_t valuationNow = 0;
    if (!raised && w.react < 0 && raiseAt && *raiseAt == std::pair{w.pos, c}) {
      raised = true;
      valuationNow = raiseValuation;
      w.react = raiseReaction;
      w.k = 0;
      if (!settle(w, c)) return done();
    } else if (!going) {
      return done();
    }
    // Some q of G (q -> G s) may hold here: the environment makes them hold
    // (an input they read is raised and stays so), and a later phase begins.
    const PlanState& here = m_.plan.steps[stepOf(w)].before;
    if (ph)
      for (uint32_t v = 0; v < (uint32_t(1) << env_.inputs.size()); ++v) {
        if ((v & heldValuation) != heldValuation || (!raisePersist && v != heldValuation)) continue;
        uint32_t J = 0;
        for (size_t k = 0; k < 32 && (ph >> k); ++k)
          if ((ph >> k & 1) && holdsAt(phasedItem(k).trigger, c, here, v)) J |= uint32_t(1) << k;
        if (!J) continue;
        ph &= ~J;
        heldValuation = v;
        break;
      }
    valuationNow |= heldValuation;
    // Once q has held, s at once: a cell where s fails ends the run (the
    // start, or where a move of the first phase ended).
    bool broken = false;
    for (size_t k = 0; k < 32 && (mask_ >> k); ++k)
      broken = broken || (((mask_ & ~ph) >> k & 1) && !holdsAt(phasedItem(k).body, c, here, heldValuation));
    if (broken) {
      play.finalInputs.resize(env_.inputs.size());
      for (size_t k = 0; k < env_.inputs.size(); ++k) play.finalInputs[k] = heldValuation >> k & 1;
      play.breaksSafety = true;
      break;
    }
    std::vector<uint64_t> key{uint64_t(stepOf(w)) * n + c, raised, valuationNow, ph};
    for (const auto& [object, where] : placed) {
      key.push_back(object);
      key.push_back(where);
    }
    if (auto it = seen.find(key); it != seen.end()) {
      play.loopFrom = it->second;
      break;
    }
    if (play.moves.size() >= kCounterMoves) {
      res_.counterNote = "the counter-strategy's run is longer than " + std::to_string(kCounterMoves) + " moves";
      return;
    }
    seen.emplace(key, play.moves.size());
    const size_t stepIndex = stepOf(w);
    const uint32_t action = m_.plan.steps[stepIndex].action;
    const GroundAction& a = m_.plan.actions[action];
    auto bits = [&](uint32_t v) {
      std::vector<bool> out(env_.inputs.size());
      for (size_t k = 0; k < env_.inputs.size(); ++k) out[k] = v >> k & 1;
      return out;
    };
    if (!a.isMotion()) {
      // Another action: done where the robot is; its effects may break a G conjunct.
      CounterMove act{c, c, c, false, action};
      act.step = stepIndex;
      act.inputs = bits(valuationNow);
      play.moves.push_back(act);
      for (const auto& e : a.objectEffects) placed[e.object] = e.place ? 1 + uint64_t(c) : 0;
      if (!good(stepIndex).test(c)) {
        play.breaksSafety = true;
        break;
      }
      if (!advance(w)) return done();
      continue;
    }
    const Attractor& attr = res_.attractors[res_.attractorOf.at(action)];
    const int dir = strategyDir(action, c);
    auto outcomesOf = [&](int d) { return outcomesFrom(c, d); };
    // The robot's move when the responses in `due` are due: the shield's
    // (Executor::startMove) — the strategy's move if it answers them, else
    // the answering move of lowest layer, else it stays.
    auto robotMove = [&](uint32_t due) {
      if (!due) return dir;
      auto answers = [&](int d) {
        for (CellIndex o : outcomesOf(d))
          for (size_t r = 0; r < responses_.size(); ++r)
            if ((due >> r & 1) && !resultOf(ph).responseAnswers[r].test(o)) return false;
        return true;
      };
      if (answers(dir)) return dir;
      int best = -1;
      uint32_t bestLayer = kNoLayer;
      const uint8_t mask = g_.moveMask(c);
      for (int d = 0; d < g_.directions(); ++d) {
        if (!(mask & (1u << d)) || !answers(d)) continue;
        const uint32_t l = attr.layerOf(g_.step(c, d));
        if (best < 0 || l < bestLayer) { best = d; bestLayer = l; }
      }
      return best;
    };
    // In the second phase s is kept too.
    const CellBits& safe = ph != mask_ ? goodKeeping(stepIndex, ph) : good(stepIndex);
    auto outsideNow = [&](CellIndex o) {
      if (ph == mask_) return outsideRank(action, c, o);
      const WinningResult& later = resultOf(ph);
      if (later.counterRanks) {
        const auto r = later.counterRanks->find(action);
        if (r != later.counterRanks->end()) return r->second[o] <= r->second[c] && r->second[c] != kInside;
      }
      const auto it = later.attractorOf.find(action);
      return it == later.attractorOf.end() || !later.attractors[it->second].cells.test(o);
    };
    // How much an outcome o of the robot's move from c hurts it: a broken G
    // conjunct, a due response not answered, deeper into where the
    // responses cannot be kept (env_.rank), then outside the rank's
    // attractor away from the target, then outside it.
    auto harm = [&](CellIndex o, uint32_t due) {
      if (!safe.test(o)) return 5;
      // Before some q has held: where it may hold and its s fails (the
      // environment makes q hold there).
      const PlanState& before = m_.plan.steps[stepIndex].before;
      for (size_t k = 0; k < 32 && (ph >> k); ++k) {
        if (!(ph >> k & 1) || holdsAt(phasedItem(k).body, o, before, heldValuation)) continue;
        for (uint32_t v = 0; v < (uint32_t(1) << env_.inputs.size()); ++v)
          if ((v & heldValuation) == heldValuation && (raisePersist || v == heldValuation) &&
              holdsAt(phasedItem(k).trigger, o, before, v))
            return 5;
      }
      for (size_t r = 0; r < responses_.size(); ++r)
        if ((due >> r & 1) && !env_.bodies[r].test(o)) return 4;
      if (!env_.rank.empty() && env_.rank[o] && (!env_.rank[c] || env_.rank[o] < env_.rank[c])) return 3;
      if (outsideNow(o) && !a.motionTarget->contains(o)) return 2;
      if (outsideNow(o)) return 1;
      return 0;
    };
    // The environment picks the inputs first (every valuation tried, the
    // first that hurts most), then the slide.
    const PlanState& st = m_.plan.steps[stepIndex].before;
    uint32_t bestValuation = valuationNow;
    int bestHarm = -1;
    // A valuation that would set off a reaction is the raise's alone (the
    // robot's tree would answer it): elsewhere such valuations are not tried.
    auto setsOffReaction = [&](uint32_t v) {
      for (const auto& re : m_.reactions)
        if (holdsAt(spec_.items[re.item].trigger, c, st, v)) return true;
      return false;
    };
    if (!responses_.empty())
      for (uint32_t v = 0; v < (uint32_t(1) << env_.inputs.size()); ++v) {
        if (valuationNow ? (v & valuationNow) != valuationNow : setsOffReaction(v)) continue;
        const uint32_t due = dueAt(c, st, v);
        int h = 0;
        for (CellIndex o : outcomesOf(robotMove(due))) h = std::max(h, harm(o, due));
        if (h > bestHarm) { bestHarm = h; bestValuation = v; }
      }
    const uint32_t due = responses_.empty() ? 0 : dueAt(c, st, bestValuation);
    const int d = robotMove(due);
    if (bestHarm < 0) {
      bestHarm = 0;
      for (CellIndex o : outcomesOf(d)) bestHarm = std::max(bestHarm, harm(o, due));
    }
    const CellIndex intended = d < 0 ? c : g_.step(c, d);
    const std::vector<CellIndex> outcomes = outcomesOf(d);
    std::optional<CellIndex> pick;
    // On the way to the raise, and inside the answer, the steering decides.
    if (!raised) {
      auto it = steerMain.find({w.pos, c});
      if (it != steerMain.end() && std::find(outcomes.begin(), outcomes.end(), it->second) != outcomes.end()) pick = it->second;
    } else if (w.react >= 0) {
      auto it = steerAnswer.find(c);
      if (it != steerAnswer.end() && std::find(outcomes.begin(), outcomes.end(), it->second) != outcomes.end()) pick = it->second;
    }
    for (CellIndex o : outcomes)
      if (!pick && harm(o, due) == bestHarm && bestHarm > 0) pick = o;
    const CellIndex to = pick ? *pick : (std::find(outcomes.begin(), outcomes.end(), intended) != outcomes.end() ? intended : outcomes.front());
    CounterMove mv{c, to, intended, d < 0, action};
    mv.inputs = bits(bestValuation);
    play.moves.push_back(std::move(mv));
    if (!safe.test(to)) {
      play.breaksSafety = true;
      break;
    }
    if (harm(to, due) == 4) {
      play.breaksResponse = true;
      break;
    }
    c = to;
  }
  res_.counter = std::move(play);
}

bool Solver::walkAll(CellSet& current, CellBits& visited) {
  if (!walk(0, cycleAt_, current, &visited)) return false;
  if (cycleAt_ < chain_.size()) {
    // A G F mission gives way at the end of any cycle: where a cycle can end.
    // `seen` only grows, inside the finitely many cells: this stops (no
    // cap that could stop it short of the fixpoint).
    CellSet seen = current;
    for (;;) {
      CellSet next = seen;
      if (!walk(cycleAt_, chain_.size(), next, &visited)) return false;
      CellSet grown = seen.unite(next);
      if (grown == seen) break;
      seen = std::move(grown);
    }
    current = std::move(seen);
  }
  res_.endCells = current;
  // A mission of F goals ends where its last goal first holds, which for a
  // disjunction may be a cell of another alternative that the way passes
  // (found in review: F (S | P) stopped in P on its way to S, and the next
  // mission had been solved from S only).
  if (!m_.goals.empty() && !m_.goals.back().recurring && spec_.items[m_.goals.back().item].body.disjuncts().size() > 1) {
    CellBits stop = cellsWhere(g_, spec_.items[m_.goals.back().item].body, req_.startState, false);
    stop &= visited;
    res_.endCells = res_.endCells.unite(stop.toCellSet());
  }

  if (m_.reactions.empty()) return true;
  // A reaction's actions other than moves can run at any time, and the
  // rest of the plan is not planned around them (found in review:
  // `G (A -> F lamp) & G !lamp` was called realizable, On() broke G !lamp;
  // a Close() answer undoing the door an F leg had opened would make that
  // leg open it again for ever, or fail where its prediction kept the
  // door as a bare condition). One whose effects touch what any other
  // conjunct reads, or a precondition of any other action of the plan, is
  // refused here (sound; the verdict then says UNDECIDED when the mission
  // without the reaction wins).
  for (const auto& r : m_.reactions)
    for (size_t i = r.steps.begin; i < r.steps.end; ++i) {
      const GroundAction& a = m_.plan.actions[m_.plan.steps[i].action];
      if (a.isMotion()) continue;
      for (size_t k = 0; k < spec_.items.size(); ++k) {
        const auto& item = spec_.items[k];
        if (k == r.item) continue;
        // An event the answer makes counts too: it is seen by the legs at
        // its instant (found in review: G (A -> F image(A)) & F !image(A),
        // Snap(A)'s image(A) failed the held Condition !image(A)).
        bool reads = false;
        for (const auto& f : {&item.body, &item.trigger})
          for (const auto& atom : f->atoms())
            reads = reads || changesAtom(a, atom) ||
                    (atom.kind == AtomRef::Kind::Event && std::find(a.emits.begin(), a.emits.end(), atom.id) != a.emits.end());
        if (reads)
          return fail(spec_.items[r.item].text + ": its answer " + a.label + " changes what " + item.text +
                      " reads, and a reaction's actions are not checked against it yet");
      }
      for (size_t j = 0; j < m_.plan.steps.size(); ++j) {
        if (j >= r.steps.begin && j < r.steps.end) continue;
        const GroundAction& other = m_.plan.actions[m_.plan.steps[j].action];
        for (const auto& l : other.pre)
          if (changesAtom(a, l.atom))
            return fail(spec_.items[r.item].text + ": its answer " + a.label + " changes what " + other.label +
                        " needs, and a reaction's actions are not checked against it yet");
      }
    }
  ByPhase reachable;
  // A trigger may come wherever the shield pushes the robot too (found in
  // review: `G (Q -> X !S) & G (Q -> F S)` from S was called realizable,
  // and the start's push left W at once).
  reachable[mask_] = withPushes(visited.toCellSet());
  CellSet answered;
  if (!reactionsFixpoint(std::move(reachable), &answered)) return false;
  // A mission of reactions only gives way whenever another is queued: the
  // robot may then be anywhere an answer can leave it.
  // One with goals may end where an answer ends too: a mission of F goals
  // whose last goal succeeded with a trigger unanswered answers it first,
  // and a patrol gives way at the first rest with every trigger answered
  // (Executor::tickOnce), which may be where an answer ended.
  if (m_.goals.empty()) res_.endCells = answered;
  else res_.endCells = res_.endCells.unite(answered);
  return true;
}

// Reactions: from anywhere the robot may be, the answer must be winnable,
// and from where it ends, every leg must be resumable. An answer's end is
// again somewhere a trigger may come, so `reachable` grows to a fixpoint
// (monotone over finitely many (phase, cell) pairs: it stops). In a phase
// of G (q -> G s), a q that may hold on the answer's way hands it to the
// later phase there, as in walkPhases. `ends`: every cell an answer may
// leave the robot in (and where it was).
CellSet Solver::withPushes(CellSet cells) const {
  if (responses_.empty()) return cells;
  // Where each response may be due: q under the facts at the start or at
  // the plan's end, for some inputs (a superset: more cells to win from).
  std::vector<CellBits> due;
  for (const Response& r : responses_) {
    due.push_back(cellsWhere(g_, r.item->trigger, req_.startState, false));
    due.back() |= cellsWhere(g_, r.item->trigger, m_.endState, false);
  }
  CellBits in(g_.cellCount());
  std::vector<CellIndex> work(cells.begin(), cells.end());
  for (CellIndex c : work) in.set(c);
  while (!work.empty()) {
    const CellIndex c = work.back();
    work.pop_back();
    for (size_t k = 0; k < responses_.size(); ++k) {
      if (!due[k].test(c) || responses_[k].answer.test(c)) continue;
      g_.forEachSuccessor(c, [&](CellIndex d) {
        if (responses_[k].answer.test(d) && !in.test(d)) {
          in.set(d);
          work.push_back(d);
        }
      });
    }
  }
  return in.toCellSet();
}

bool Solver::reactionsFixpoint(ByPhase reachable, CellSet* ends) {
  const size_t n = g_.cellCount();
  // A trigger that reads only the robot's cell comes only where it holds:
  // a reaction none of whose trigger cells the robot can reach (yet) is
  // never answered, so its answer is not walked (found in review: `G (!Q
  // -> X B) & G (Q -> F A)`, Q out of the pushes' reach, was UNDECIDED for
  // an answer walked from cells no trigger comes to). The loop below adds
  // it once the reachable cells grow into its trigger's.
  std::vector<std::optional<CellBits>> triggerCells;
  for (const auto& r : m_.reactions) {
    const StateFormula& q = spec_.items[r.item].trigger;
    bool cellOnly = true;
    for (const auto& atom : q.atoms())
      cellOnly = cellOnly && (atom.kind == AtomRef::Kind::RobotIn || atom.kind == AtomRef::Kind::True ||
                              atom.kind == AtomRef::Kind::False);
    triggerCells.push_back(cellOnly ? std::optional<CellBits>(cellsWhere(g_, q, req_.startState, false))
                                    : std::nullopt);
  }
  for (;;) {
    ByPhase grown = reachable;
    for (size_t ri = 0; ri < m_.reactions.size(); ++ri) {
      const auto& r = m_.reactions[ri];
      const auto& item = spec_.items[r.item];
      if (triggerCells[ri]) {
        bool comes = false;
        for (const auto& [P, cells] : reachable)
          for (CellIndex c : cells) comes = comes || triggerCells[ri]->test(c);
        if (!comes) continue;
      }
      ByPhase from = reachable;
      for (size_t i = r.steps.begin; i < r.steps.end; ++i) {
        const PlanStep& step = m_.plan.steps[i];
        const GroundAction& a = m_.plan.actions[step.action];
        if (!a.isMotion()) continue;
        std::map<uint32_t, std::vector<CellIndex>, std::greater<uint32_t>> in, out;
        for (auto& [P, cells] : from) in[P].assign(cells.begin(), cells.end());
        for (auto it = in.begin(); it != in.end(); ++it) {
          const uint32_t P = it->first;
          const CellSet cells = CellSet(std::move(it->second));
          const WinningResult& w = resultOf(P);
          const Attractor& attr = w.attractors[w.attractorOf.at(step.action)];
          for (CellIndex c : cells)
            if (!attr.cells.test(c)) {
              if (!res_.counter && res_.counterNote.empty()) counterPlay(req_.startCells);
              return fail(item.text + ": " + a.label + " cannot be guaranteed from " + cellName(grid_, c) +
                          ", where the robot may be when the trigger comes" +
                          (P == mask_ ? "" : " (after " + phasedText(mask_ & ~P) + ")"));
            }
          CellBits leg(n);
          const CellSet stay = phaseMove(P, step.action, step.before, attr, cells, leg,
                                         [&](uint32_t Q, CellIndex c) { in[Q].push_back(c); });
          if (guarded(i) && !guardsKept(i, leg)) return false;
          for (CellIndex c : stay) out[P].push_back(c);
          for (CellIndex c : stopCells(i, leg, attr)) out[P].push_back(c);
        }
        from.clear();
        for (auto& [P, v] : out) from[P] = CellSet(std::move(v));
      }
      for (const auto& [P, cells] : from) {
        const WinningResult& w = resultOf(P);
        for (const auto& [action, idx] : w.attractorOf) {
          bool inReaction = false;
          for (size_t i = r.steps.begin; i < r.steps.end; ++i) inReaction |= m_.plan.steps[i].action == action;
          if (inReaction) continue;
          const Attractor& attr = w.attractors[idx];
          for (CellIndex c : cells)
            if (!attr.cells.test(c)) {
              if (!res_.counter && res_.counterNote.empty()) counterPlay(req_.startCells);
              return fail(item.text + ": after answering at " + cellName(grid_, c) + ", " +
                          m_.plan.actions[action].label + " cannot resume from there" +
                          (P == mask_ ? "" : " (after " + phasedText(mask_ & ~P) + ")"));
            }
        }
        CellSet& g = grown[P];
        g = g.unite(cells);
        // From where the answer ends the interrupted leg resumes, and the
        // legs after it: the trigger may come again anywhere on their way
        // (those cells were not all walked before; a soundness fix, issue
        // 15). A mission in phases has no reactions (getWinningRegion).
        assert(!mask_ && "a mission solved in phases has no reactions");
        CellBits seen(n);
        // The tree ticks again from its root: a guard of a place the plan
        // found held (plan.standby) whose place no longer holds moves the
        // robot first, from where the answer ends, and the next guard from
        // there (their paths too are where the trigger may come again; a
        // review finding).
        CellSet starts = cells;
        for (bool more = true; more;) {
          more = false;
          for (uint32_t guard : m_.plan.standby) {
            const auto at = w.attractorOf.find(guard);
            if (at == w.attractorOf.end()) continue;
            const Attractor& attr = w.attractors[at->second];
            for (CellIndex c : starts)
              if (!attr.cells.test(c)) {
                if (!res_.counter && res_.counterNote.empty()) counterPlay(req_.startCells);
                return fail(item.text + ": after answering, " + m_.plan.actions[guard].label +
                            " (the guard of a place the answer may leave) cannot be won from " + cellName(grid_, c));
              }
            CellSet grown2 = starts.unite(legEnds(g_, attr, starts, &seen));
            if (!(grown2 == starts)) {
              starts = std::move(grown2);
              more = true;
            }
          }
        }
        for (size_t pos = 0; pos < chain_.size(); ++pos) {
          if (!m_.plan.actions[m_.plan.steps[chain_[pos]].action].isMotion()) continue;
          CellSet cur = starts;
          if (!walk(pos, chain_.size(), cur, &seen)) return false;
          if (cycleAt_ < chain_.size())
            for (CellSet loop = cur;;) {
              CellSet next = loop;
              if (!walk(cycleAt_, chain_.size(), next, &seen)) return false;
              CellSet more = loop.unite(next);
              if (more == loop) break;
              loop = std::move(more);
            }
        }
        g = g.unite(seen.toCellSet());
      }
    }
    for (auto& [P, cells] : grown) cells = withPushes(std::move(cells));
    bool changed = false;
    for (const auto& [P, cells] : grown) {
      auto it = reachable.find(P);
      changed = changed || it == reachable.end() || !(it->second == cells);
    }
    if (!changed) break;
    reachable = std::move(grown);
  }
  CellSet all;
  for (const auto& [P, cells] : reachable) all = all.unite(cells);
  *ends = std::move(all);
  return true;
}

WinningResult Solver::run() {
  res_.realizable = true;
  const size_t n = g_.cellCount();
  for (const auto& goal : m_.goals)
    for (size_t i = goal.steps.begin; i < goal.steps.end; ++i) chain_.push_back(i);
  cycleAt_ = chain_.size();
  for (size_t i = m_.cycleSteps.begin; i < m_.cycleSteps.end; ++i) chain_.push_back(i);
  if (beyondTheGame()) return finish();
  // The safe sets live in safe_cache_ and are shared by reference: on a
  // 10^8-cell grid each is 12.5 MB. The start's moves into res_.safe at the end.
  const CellBits& safe0 = safeFor(req_.startState);
  safe0_ = &safe0;
  // A start outside the safe set refuses the mission, but W (the union of
  // the attractors, docs/semantics.md) is still solved: it is the map of
  // where the robot could start instead (`show winning`, snapshots).
  for (CellIndex c : req_.startCells) {
    if (!safe0.test(c)) {
      fail("the robot starts in " + cellName(grid_, c) + ", " + whyUnsafe(c, req_.startState, {}));
      start_refused_ = true;
      // The environment's answer is the start itself, where a G conjunct fails.
      bool breaks = false;
      for (const auto& item : spec_.items)
        breaks = breaks || (item.kind == ConjunctKind::Safety && !cellsWhere(g_, item.body, req_.startState, true).test(c));
      if (breaks) res_.counter = CounterPlay{c, {}, std::nullopt, true};
      else if (chain_.empty())
        res_.counterNote = "the mission has no step for the counter-strategy to defeat (its goals hold at the start)";
      else if (!counterPossible()) res_.counterNote = "the start is refused by a conjunct that the run would not break yet";
      break;
    }
  }
  // Each motion action gets one attractor, inside the intersection of the
  // safe sets of every prediction it runs under (a reaction's: all of them).
  // Most actions run under one prediction: a copy only where they differ.
  auto& within = within_;
  auto intersect = [](const CellBits*& set, std::optional<CellBits>& own, const CellBits& with) {
    if (set == &with) return;
    if (!own) {
      own = *set;
      set = &*own;
    }
    *own &= with;
  };
  auto use = [&](uint32_t action, const CellBits& safe) {
    auto [it, added] = within.try_emplace(action);
    if (added) it->second.set = &safe;
    else intersect(it->second.set, it->second.own, safe);
  };
  std::vector<StepRange> mainRanges;
  for (const auto& goal : m_.goals) mainRanges.push_back(goal.steps);
  mainRanges.push_back(m_.cycleSteps);
  const CellBits* everySafe = &safe0;
  std::optional<CellBits> everyOwn;
  for (const auto& r : mainRanges)
    for (size_t i = r.begin; i < r.end; ++i) {
      const PlanStep& step = m_.plan.steps[i];
      const CellBits& safe = safeFor(step.before);
      intersect(everySafe, everyOwn, safe);
      if (m_.plan.actions[step.action].isMotion()) use(step.action, safe);
    }
  for (const auto& r : m_.reactions)
    for (size_t i = r.steps.begin; i < r.steps.end; ++i)
      if (m_.plan.actions[m_.plan.steps[i].action].isMotion()) use(m_.plan.steps[i].action, *everySafe);
  // Moves that only a reaction's detour makes necessary can run any time.
  for (uint32_t action : m_.plan.standby) use(action, *everySafe);
  if (mask_) limitFirstPhase();
  // Next-step responses: the answers the shield reads, and where a q may
  // hold at any step of the mission (the moves there are limited).
  for (const auto& item : spec_.items) {
    if (item.kind != ConjunctKind::NextResponse) continue;
    CellBits answer = cellsWhere(g_, item.body, req_.startState, true);
    answer &= *everySafe;
    responses_.push_back({&item, std::move(answer)});
  }
  if (!responses_.empty()) {
    // One demand per set of responses that may be due together at some step
    // of the mission (its trigger: where, at any of them), with the
    // intersection of their answers (Fixpoints.h, reachFixpointLimited).
    std::vector<const PlanState*> states{&req_.startState};
    for (size_t pos : chain_) states.push_back(&m_.plan.steps[pos].before);
    for (const auto& re : m_.reactions)
      for (size_t i = re.steps.begin; i < re.steps.end; ++i) states.push_back(&m_.plan.steps[i].before);
    Items rs;
    std::vector<CellBits> answers;
    for (const Response& r : responses_) {
      rs.push_back(r.item);
      answers.push_back(r.answer);
    }
    std::vector<ResponseDemand> demands = demandsOf(rs, answers, [&](const StateFormula& q) {
      CellBits t(n);
      for (const PlanState* st : states) t |= cellsWhere(g_, q, *st, false);
      return t;
    });
    res_.responseLimits = std::move(demands);
    limits_ = &res_.responseLimits;
  }
  // Early: a later phase of G (q -> G s) is played by the shield even when
  // its own walk from the start fails.
  for (const Response& r : responses_) res_.responseAnswers.push_back(r.answer);

  auto t0 = Clock::now();
  // The attractors are independent: on a large grid two run at once (the
  // machine has two cores), each on its own output, reading the same const
  // game; the results are the same as one after the other. The progress
  // callback writes to the terminal and is not thread-safe: with it, they
  // run one after the other.
  std::vector<std::pair<uint32_t, const CellBits*>> jobs;
  for (const auto& [action, w] : within) jobs.emplace_back(action, w.set);
  std::vector<Attractor> solved(jobs.size());
  auto solve = [&](size_t i) {
    const GroundAction& a = m_.plan.actions[jobs[i].first];
    SearchControl control;
    control.cancel = req_.cancel;
    if (req_.progress)
      control.progress = [&, i](size_t reached, size_t of) {
        req_.progress(a.label, i, jobs.size(), of ? double(reached) / double(of) : 1.0);
      };
    if (control.cancelled()) {
      solved[i].cancelled = true;
      return;
    }
    solved[i] = attractor(jobs[i].first, *jobs[i].second, seedsOf(jobs[i].first, *a.motionTarget), &control);
  };
  constexpr size_t kParallelCells = size_t(1) << 16;
  if (jobs.size() >= 2 && !req_.progress && n >= kParallelCells) {
    std::exception_ptr failure;
    std::thread other([&] {
      try {
        for (size_t i = 1; i < jobs.size(); i += 2) solve(i);
      } catch (...) {
        failure = std::current_exception();
      }
    });
    try {
      for (size_t i = 0; i < jobs.size(); i += 2) solve(i);
    } catch (...) {
      other.join();
      throw;
    }
    other.join();
    if (failure) std::rethrow_exception(failure);
  } else {
    for (size_t i = 0; i < jobs.size(); ++i) {
      solve(i);
      if (solved[i].cancelled) return cancelled();
    }
  }
  for (size_t i = 0; i < jobs.size(); ++i) {
    if (solved[i].cancelled) return cancelled();
    res_.attractorOf[jobs[i].first] = res_.attractors.size();
    res_.attractors.push_back(std::move(solved[i]));
    res_.attractorLabels.push_back(m_.plan.actions[jobs[i].first].label);
  }
  {
    SearchControl control;
    control.cancel = req_.cancel;
    if (!restrictEnds(control)) return cancelled();
  }
  // W: the union of the attractors, made once they are all there (the
  // search's scratch is gone by then).
  if (res_.attractors.empty()) {
    res_.winning = safe0;
  } else {
    res_.winning = res_.attractors.front().cells;
    for (size_t i = 1; i < res_.attractors.size(); ++i) res_.winning |= res_.attractors[i].cells;
  }
  res_.region = regionAt(cycleAt_ < chain_.size() ? cycleAt_ : 0, safe0);
  res_.reachMs += msSince(t0);
  if (start_refused_) {
    // A start the responses refuse: the environment plays from there.
    if (!res_.counter && res_.counterNote.empty()) counterPlay(req_.startCells);
    return finish();
  }

  // Algorithm 7: the legs in execution order, each starting where the last
  // can end; then the G F cycle again from its own end until the set of
  // places a cycle can end in stops growing (ReturnToFirst).
  CellSet current = req_.startCells;
  CellBits visited(n);
  for (CellIndex c : current) visited.set(c);
  // Where the robot may be when the mission gives way, by phase of
  // G (q -> G s) (one phase: this one).
  std::map<uint32_t, CellSet, std::greater<uint32_t>> ends;
  if (mask_) {
    // Its walk is its own, over every phase at once (reactions included).
    if (!walkPhases(visited, ends)) return finish();
  } else {
    if (!walkAll(current, visited)) return finish();
    ends[0] = res_.endCells;
  }

  // Where a cycle ends the robot may wait a tick (the cycle starts again at
  // the next), or for ever when every place of the cycle holds there (the
  // plan found them held: keepPlaces guards each by its move); a next-step
  // response due there that staying does not answer makes the shield push
  // it (Executor::enforceResponses: the answering move of lowest layer in
  // the cycle's first move). From where that push ends the cycle must be
  // winnable: its first move's attractor, or without one every guard's
  // (sound; found by ExactGame's long mode: a patrol whose targets all held
  // at the start, pushed off one, could not return). A mission without a
  // cycle never waits: its end is where it gives way (below).
  bool recurring = false;
  for (const auto& item : spec_.items) recurring = recurring || item.kind == ConjunctKind::Recur;
  std::set<uint32_t> cycleMoves(m_.plan.standby.begin(), m_.plan.standby.end());
  for (size_t i = m_.cycleSteps.begin; i < m_.cycleSteps.end; ++i) cycleMoves.insert(m_.plan.steps[i].action);
  // In each phase of G (q -> G s) the robot may end in, with that phase's
  // demands, answers and attractors.
  CellSet pushed;
  for (const auto& [P, cells] : ends) {
    const WinningResult& w = resultOf(P);
    if (!w.responseLimits.empty() && recurring) {
      for (CellIndex h : cells) {
        for (const ResponseDemand& d : w.responseLimits) {
          if (!d.trigger.test(h) || d.answer.test(h)) continue;
          // The push the shield makes: the answering move of lowest layer in
          // the cycle's first move (Executor::enforceResponses), else in
          // the guards of held places.
          auto outcomes = [&](int dir) {
            std::vector<CellIndex> outs;
            g_.forEachOutcome(h, dir, [&](CellIndex o) { outs.push_back(o); });
            return outs;
          };
          // Without a first move, the guards of held places go on (the
          // highest of their layers ranks the push: worstLayerOf).
          const std::optional<uint32_t> nextAction = m_.firstCycleMove();
          std::vector<const Attractor*> next;
          if (nextAction) next.push_back(&w.attractors[w.attractorOf.at(*nextAction)]);
          else
            for (uint32_t guard : m_.plan.standby)
              if (auto it = w.attractorOf.find(guard); it != w.attractorOf.end()) next.push_back(&w.attractors[it->second]);
          int best = -1;
          uint32_t bestLayer = kNoLayer;
          const uint8_t mask = g_.moveMask(h);
          for (int dir = 0; dir < g_.directions(); ++dir) {
            if (!(mask & (1u << dir))) continue;
            bool answers = true;
            for (CellIndex o : outcomes(dir)) answers = answers && d.answer.test(o);
            if (!answers) continue;
            const uint32_t l = worstLayerOf(next, g_.step(h, dir));
            if (best < 0 || l < bestLayer) { best = dir; bestLayer = l; }
          }
          if (best < 0) continue;   // no answering move: h is not in the safe set
          // From where it ends the cycle starts again: with its first move
          // when it has one (whose ends the rest of the cycle is won from),
          // else with the guard of a place that no longer holds.
          // Where the push lands some q of the phase may hold: the cycle
          // then starts again in the phase after them (found by
          // ExactGame.PersistWithResponsesMatchesThePhasedInputGame).
          // An input may also raise some q at h while the push is on its
          // way (the shield keeps no phase limits here: this check is the
          // push's); the phases it may then be in at o are those from the
          // phases it may be in at h.
          const PlanState& again = cycleAt_ < chain_.size() ? m_.plan.steps[chain_[cycleAt_]].before : m_.endState;
          std::set<uint32_t> atH{P};
          forEachPhaseAt(P, h, again, {}, [&](uint32_t X) { atH.insert(X); });
          for (CellIndex o : outcomes(best)) {
            std::set<uint32_t> atO;
            for (uint32_t X : atH) forEachPhaseAt(X, o, again, {}, [&](uint32_t Q) { atO.insert(Q); });
            for (uint32_t Q : atO) {
              const WinningResult& wq = resultOf(Q);
              for (const auto& [action, idx] : wq.attractorOf) {
                const bool runs = nextAction ? action == *nextAction : cycleMoves.count(action) > 0;
                if (runs && !wq.attractors[idx].cells.test(o)) {
                  if (!res_.counter && res_.counterNote.empty()) counterPlay(req_.startCells);
                  fail("the cycle may end at " + cellName(grid_, h) +
                       ", where a next-step response may push the robot to " + cellName(grid_, o) +
                       " before the cycle starts again, and " + m_.plan.actions[action].label +
                       " cannot be won from there" + (Q == mask_ ? "" : " (after " + phasedText(mask_ & ~Q) + ")"));
                  return finish();
                }
              }
            }
          }
        }
      }
    }
    // A next-step response that is due where the mission gives way still
    // moves the robot on its last tick (Executor::enforceResponses): the next
    // mission may start from any cell that move can reach (found by the
    // session property test: a mission planned from the target cell found
    // the robot pushed off it).
    size_t k = 0;
    for (const auto& item : spec_.items) {
      if (item.kind != ConjunctKind::NextResponse) continue;
      const CellBits& answer = w.responseAnswers[k++];
      const CellBits due = cellsWhere(g_, item.trigger, m_.endState, false);
      for (CellIndex c : cells) {
        if (!due.test(c) || answer.test(c)) continue;
        g_.forEachSuccessor(c, [&](CellIndex d) {
          if (answer.test(d)) pushed = pushed.unite(CellSet::single(d));
        });
      }
    }
  }
  if (!pushed.empty()) res_.endCells = res_.endCells.unite(pushed);
  return finish();
}

}  // namespace

namespace {

WinningResult solveOnce(const WinningRequest& request, const Phases* phases, uint32_t mask, bool later) {
  Solver solver(request, phases, mask, later);
  try {
    return solver.run();
  } catch (const InputSearchTooLarge& e) {
    WinningResult r;
    r.realizable = false;
    // A mission already refused at its start keeps that reason (its W, which
    // the search was solving for `show winning`, stays empty).
    r.reason = solver.refusedAtStart() ? solver.reason()
               : !e.reason.empty()       ? e.reason
                                         : "'" + e.formula + "' reads its inputs in a way too costly to decide exactly (more than " +
                         std::to_string(kInputSearchBudget) + " partial valuations searched)";
    r.winning = CellBits(request.game->cellCount());
    r.undecided = true;
    return r;
  }
}

// The G (q -> G s) conjuncts solved exactly in phases: those not yet
// triggered, in a mission without reactions and, with next-step responses
// and a q that reads an input, only when every action is a move. An input
// in q can raise it while the robot is between cells, after the phase
// chose its move: where it may rise, the phase's moves must end where the
// later phase wins (Solver::limitFirstPhase, firstPhaseLimits), and the
// push at a cycle's end is checked in every phase it may lead to (run()).
// The others are kept as G s from the start (refuseOrUndecide;
// docs/semantics.md says why: a reaction's actions and the guards of held
// places, which a detour or a response's push sets going, would have to be
// limited and walked in every phase, found in review; and the pushes made
// while another action runs are not checked against the phases).
std::vector<size_t> phasedItems(const MissionSpec& spec, const SynthesizedMission& mission, std::string& whyNot) {
  std::vector<size_t> found;
  bool responses = false, inputs = false;
  for (size_t i = 0; i < spec.items.size(); ++i) {
    const auto& item = spec.items[i];
    if (item.kind == ConjunctKind::Reaction) {
      whyNot = "with a reaction (" + item.text + ")";
      return {};
    }
    responses = responses || item.kind == ConjunctKind::NextResponse;
    if (item.kind == ConjunctKind::PersistResponse && !item.triggered) {
      found.push_back(i);
      inputs = inputs || item.trigger.mentions(AtomRef::Kind::Input);
    }
  }
  if (responses && inputs)
    for (const auto& a : mission.plan.actions)
      if (!a.isMotion()) {
        whyNot = "with next-step responses, a q that reads an input and an action other than a move (" + a.label + ")";
        return {};
      }
  // The guards of held places (run when a response pushes the robot off
  // one) are neither limited nor walked in the phases (found in review: a
  // G F cycle of held places, `G (Q -> G !Q) & G (a -> X !H) & GF P`,
  // was called realizable and its guard walked into Q).
  if (!mission.plan.standby.empty()) {
    whyNot = "with places that hold where the plan reaches them, guarded by " +
             mission.plan.actions[mission.plan.standby.front()].label + " (run when the robot is pushed off)";
    return {};
  }
  return found;
}

// A mission whose G (q -> G s) are kept as G s from the start (phasedItems
// left them out) and refused that way: the refusal may be conservative.
// It stands only if the mission is refused without those conjuncts too
// (a strategy for the mission wins the mission without them); then the
// reason and counter-run are that solve's, true of the mission as well.
// Otherwise neither verdict is proved: UNDECIDED, with G s's W (a part of
// the true one) and why.
WinningResult refuseOrUndecide(const WinningRequest& request, WinningResult asGs, const std::string& notPhased) {
  MissionSpec relaxed = *request.spec;
  std::string texts;
  for (size_t i = 0; i < relaxed.items.size(); ++i)
    if (relaxed.items[i].kind == ConjunctKind::PersistResponse && !relaxed.items[i].triggered) {
      texts += (texts.empty() ? "" : ", ") + relaxed.items[i].text;
      relaxed.drop(i);   // G true, a plain G conjunct: the counter-run is made
    }
  if (texts.empty()) return asGs;
  WinningRequest without = request;
  without.spec = &relaxed;
  WinningResult r = solveOnce(without, nullptr, 0, false);
  if (r.cancelled || r.undecided) return r;
  if (!r.realizable) {
    r.safetyMs += asGs.safetyMs;
    r.reachMs += asGs.reachMs;
    r.reason += " (even without " + texts + ")";
    return r;
  }
  asGs.undecided = true;
  asGs.counter.reset();
  asGs.reason = "with " + texts + " kept as G s from the start the mission is refused (" + asGs.reason +
                ") and realizable without " + (texts.find(", ") == std::string::npos ? "it" : "them") + "; " +
                notPhased + ": neither verdict is proved";
  asGs.safetyMs += r.safetyMs;
  asGs.reachMs += r.reachMs;
  return asGs;
}

}  // namespace

WinningResult getWinningRegion(const WinningRequest& request) {
  // G (q -> G s) kept as G s from the start: when that wins, s is simply
  // always kept (one strategy, no memory).
  Phases phases;
  std::string whyNot;
  if (request.exact) phases.items = phasedItems(*request.spec, *request.mission, whyNot);
  const size_t wanted = phases.items.size();
  if (wanted > kMaxPersistPhased) phases.items.clear();
  const size_t k = phases.items.size();
  WinningResult always = solveOnce(request, k ? &phases : nullptr, 0, k > 0);
  if (always.realizable || always.cancelled || always.undecided) return always;
  if (k == 0 && !request.exact) return always;
  if (wanted > kMaxPersistPhased)
    return refuseOrUndecide(request, std::move(always),
                            "deciding " + std::to_string(wanted) + " G (q -> G s) exactly takes 2^" +
                                std::to_string(wanted) + " phases, more than the limit of 2^" +
                                std::to_string(kMaxPersistPhased) + " (kMaxPersistPhased)");
  if (k == 0)
    return refuseOrUndecide(request, std::move(always),
                            whyNot + ", G (q -> G s) is not solved in phases (docs/semantics.md)");
  // Otherwise the exact game: each conjunct's s is kept only once its q has
  // held, and until then the robot may go where s fails, as long as
  // wherever some q may come the phase that follows wins from there. Each
  // phase is solved after its subsets (smaller masks), the last (every s
  // kept) being `always`.
  const uint32_t full = (uint32_t(1) << k) - 1;
  phases.solved.emplace(0, std::make_shared<const WinningResult>(std::move(always)));
  for (uint32_t mask = 1; mask < full; ++mask) {
    WinningResult r = solveOnce(request, &phases, mask, true);
    if (r.cancelled || r.undecided) return r;
    phases.solved.emplace(mask, std::make_shared<const WinningResult>(std::move(r)));
  }
  WinningResult first = solveOnce(request, &phases, full, false);
  // --timing reports what the whole decision cost: every phase's solve.
  for (const auto& [mask, later] : phases.solved) {
    first.safetyMs += later->safetyMs;
    first.reachMs += later->reachMs;
  }
  if (first.cancelled || first.undecided || !first.realizable) return first;
  first.persistItems = std::move(phases.items);
  first.phaseMask = full;
  first.laterPhases = std::move(phases.solved);
  return first;
}

}  // namespace btsynth::interp
