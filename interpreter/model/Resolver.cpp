// SPDX-License-Identifier: GPL-3.0-or-later
#include "interpreter/model/Resolver.h"

#include <algorithm>
#include <climits>

namespace btsynth::interp {

std::optional<CellSet> Resolver::location(const Term& term) const {
  if (const auto* c = std::get_if<world::Cell>(&term)) {
    if (!model_.grid.contains(*c)) return std::nullopt;
    return CellSet::single(model_.grid.index(*c));
  }
  if (auto it = model_.regions.find(std::get<Entity>(term).name); it != model_.regions.end()) return it->second.cells;
  return std::nullopt;
}

Term Resolver::termOf(const lang::Term& t) {
  if (t.kind == lang::Term::Kind::Name) return Entity{t.name.text};
  // Coordinates beyond int32 are outside every grid; clamp so they stay so.
  auto clamp = [](int64_t v) { return int32_t(std::clamp<int64_t>(v, INT32_MIN, INT32_MAX)); };
  return world::Cell{clamp(t.cell.row), clamp(t.cell.col)};
}

bool Resolver::isEventPredicate(const std::string& predicate, size_t arity) const {
  for (const auto& a : model_.actions)
    for (const auto& e : a.emits)
      if (e.predicate == predicate && e.args.size() == arity) return true;
  return false;
}

std::variant<AtomRef, std::string> Resolver::ground(const std::string& predicate, const std::vector<Term>& args,
                                                    bool bare) const {
  AtomRef r;
  r.text = atomText(predicate, args, bare);
  r.predicate = predicate;
  r.args = args;
  const std::string robot = model_.robot ? model_.robot->name : std::string();
  if (bare) {
    if (auto it = model_.regions.find(predicate); it != model_.regions.end()) {
      if (!model_.robot)
        return "the region atom '" + predicate + "' reads the robot's cell, but no robot is declared";
      r.kind = AtomRef::Kind::RobotIn;
      r.cells = it->second.cells;
      r.predicate = "at";
      r.args = {Entity{robot}, Entity{predicate}};
      return r;
    }
    if (model_.inputs.count(predicate)) {
      r.kind = AtomRef::Kind::Input;
      r.id = symbols_.inputs.intern(predicate);
      return r;
    }
    if (isEventPredicate(predicate, 0)) {
      r.kind = AtomRef::Kind::Event;
      r.id = symbols_.events.intern(r.text);
      return r;
    }
    bool known = model_.initialFacts.count(predicate) > 0;
    for (const auto& a : model_.actions)
      for (const auto& e : a.eff)
        known = known || (e.atom.predicate == predicate && e.atom.args.empty());
    if (!known)
      return "unknown name '" + predicate + "': not a region, an input, a fact or an event";
    r.kind = AtomRef::Kind::Fact;
    r.id = symbols_.facts.intern(r.text);
    return r;
  }
  if (predicate == "at" && args.size() == 2) {
    auto where = location(args[1]);
    if (!where) return "'" + termText(args[1]) + "' is not a region or a cell of the grid";
    const Entity* who = entityOf(args[0]);
    if (model_.robot && who && who->name == robot) {
      r.kind = AtomRef::Kind::RobotIn;
      r.cells = *where;
      return r;
    }
    if (who && model_.agent(who->name)) {
      r.kind = AtomRef::Kind::AgentIn;
      r.id = uint32_t(model_.agent(who->name) - model_.agents.data());
      r.cells = *where;
      return r;
    }
    if (who && model_.objects.count(who->name)) {
      r.kind = AtomRef::Kind::ObjectIn;
      r.id = symbols_.objects.intern(who->name);
      r.cells = *where;
      return r;
    }
    if (!who) return "at(" + termText(args[0]) + ", ...) needs the robot or an object first, not a cell";
    return "at(" + who->name + ", ...) needs the robot or an object first, and '" + who->name + "' is " +
           nameKindNoun(model_.kindOf(who->name));
  }
  // meets(R, B) and near(R, B): the robot and an environment agent (issue 12).
  if ((predicate == "meets" || predicate == "near") && args.size() == 2) {
    const Entity* who = entityOf(args[0]);
    const Entity* other = entityOf(args[1]);
    const Agent* agent = other ? model_.agent(other->name) : nullptr;
    if (agent || (who && model_.agent(who->name))) {
      if (!agent || !model_.robot || !who || who->name != robot)
        return predicate + "(ROBOT, AGENT) reads where the robot and an agent are: the robot first, then the agent";
      r.kind = predicate == "meets" ? AtomRef::Kind::AgentMeets : AtomRef::Kind::AgentNear;
      r.id = uint32_t(agent - model_.agents.data());
      return r;
    }
  }
  if (isEventPredicate(predicate, args.size())) {
    r.kind = AtomRef::Kind::Event;
    r.id = symbols_.events.intern(r.text);
    return r;
  }
  r.kind = AtomRef::Kind::Fact;
  r.id = symbols_.facts.intern(r.text);
  return r;
}

std::variant<AtomRef, lang::Diagnostic> Resolver::atom(const lang::Atom& a) const {
  std::vector<Term> args;
  for (const auto& t : a.args) {
    if (t.kind == lang::Term::Kind::Cell) {
      if (t.cell.row < 1 || t.cell.col < 1 || t.cell.row > model_.grid.rows ||
          t.cell.col > model_.grid.cols)
        return lang::Diagnostic::error(t.range, "cell " + termText(termOf(t)) + " is outside the " +
                                                    std::to_string(model_.grid.rows) + " by " +
                                                    std::to_string(model_.grid.cols) + " grid");
    } else {
      auto k = model_.kindOf(t.name.text);
      if (k == Model::NameKind::None)
        return lang::Diagnostic::error(t.range, "unknown name '" + t.name.text + "'");
      if (k != Model::NameKind::Region && k != Model::NameKind::Robot && k != Model::NameKind::Object &&
          k != Model::NameKind::Agent)
        return lang::Diagnostic::error(t.range, "'" + t.name.text + "' is " + nameKindNoun(k) +
                                                    "; an atom's arguments are the robot, agents, objects, "
                                                    "regions and cells");
    }
    args.push_back(termOf(t));
  }
  const bool bare = !a.hasParens && a.args.empty();
  auto r = ground(a.predicate.text, args, bare);
  if (auto* msg = std::get_if<std::string>(&r)) return lang::Diagnostic::error(a.range, *msg);
  return std::get<AtomRef>(std::move(r));
}

std::optional<uint32_t> Resolver::buildFormula(const lang::Formula& f, StateFormula& out,
                                               std::optional<lang::Diagnostic>& error) const {
  using lang::FormulaOp;
  auto kid = [&](size_t i) { return buildFormula(*f.kids[i], out, error); };
  switch (f.op) {
    case FormulaOp::True: { AtomRef t; t.kind = AtomRef::Kind::True; t.text = "true"; return out.addAtom(t); }
    case FormulaOp::False: { AtomRef t; t.kind = AtomRef::Kind::False; t.text = "false"; return out.addAtom(t); }
    case FormulaOp::Atom: {
      auto r = atom(f.atom);
      if (auto* d = std::get_if<lang::Diagnostic>(&r)) { error = *d; return std::nullopt; }
      return out.addAtom(std::get<AtomRef>(std::move(r)));
    }
    case FormulaOp::Not: {
      auto a = kid(0);
      if (!a) return std::nullopt;
      return out.addNot(*a);
    }
    case FormulaOp::And:
    case FormulaOp::Or:
    case FormulaOp::Implies:
    case FormulaOp::Iff: {
      auto a = kid(0);
      if (!a) return std::nullopt;
      auto b = kid(1);
      if (!b) return std::nullopt;
      if (f.op == FormulaOp::And) return out.addAnd(*a, *b);
      if (f.op == FormulaOp::Or) return out.addOr(*a, *b);
      if (f.op == FormulaOp::Implies) return out.addOr(out.addNot(*a), *b);
      // a <-> b as (a & b) | (!a & !b), both halves on the same a and b
      // nodes: rebuilding them for the second half doubled the formula at
      // every `<->`, so a chain of 22 took seconds and gigabytes.
      const uint32_t both = out.addAnd(*a, *b);
      const uint32_t notA = out.addNot(*a);
      const uint32_t neither = out.addAnd(notA, out.addNot(*b));
      return out.addOr(both, neither);
    }
    default:
      error = lang::Diagnostic::error(f.opRange, "a temporal operator cannot appear inside a state formula");
      return std::nullopt;
  }
}

std::variant<StateFormula, lang::Diagnostic> Resolver::stateFormula(const lang::Formula& f) const {
  StateFormula out;
  std::optional<lang::Diagnostic> error;
  auto root = buildFormula(f, out, error);
  if (!root) return *error;
  out.setRoot(*root);
  out.text = lang::toSpotString(f);
  return out;
}

}  // namespace btsynth::interp
