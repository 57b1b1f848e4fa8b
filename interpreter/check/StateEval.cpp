// SPDX-License-Identifier: GPL-3.0-or-later
#include "interpreter/check/StateEval.h"

#include <algorithm>
#include <cassert>
#include <cstdlib>

#include "interpreter/check/AtomText.h"

namespace btsynth::check {

namespace {

// Cell `c` is the place `place` names: a region of the current world, or
// the cell itself when `place` is a cell.
bool cellIsIn(GridCell c, const lang::Term& place, const Replay& replay) {
  if (place.kind == lang::Term::Kind::Cell) return c == GridCell{place.cell.row, place.cell.col};
  const TraceWorld* w = replay.world();
  const std::vector<GridCell>* region = w ? w->region(place.name.text) : nullptr;
  return region && std::binary_search(region->begin(), region->end(), c);
}

bool robotIsIn(const std::string& robot, const lang::Term& place, const Replay& replay) {
  const RobotState* r = replay.robot(robot);
  return r && r->cell && cellIsIn(*r->cell, place, replay);
}

// Some true fact `at(object, x)` places the object in `place`: x is a cell
// of it, or x is literally the place's name.
bool objectIsIn(const std::string& object, const lang::Term& place, const Replay& replay) {
  const std::string prefix = "at(" + object + ", ";
  const std::set<std::string>& facts = replay.facts();
  for (auto it = facts.lower_bound(prefix); it != facts.end() && it->compare(0, prefix.size(), prefix) == 0;
       ++it) {
    auto parts = splitAtom(*it);
    if (!parts || parts->args.size() != 2) continue;
    const std::string& where = parts->args[1];
    if (auto c = parseCellText(where)) {
      if (cellIsIn(*c, place, replay)) return true;
    } else if (place.kind == lang::Term::Kind::Name && where == place.name.text) {
      return true;
    }
  }
  return false;
}

void collectAtoms(const lang::Formula& f, std::vector<const lang::Atom*>& out,
                  std::vector<std::string>& seen) {
  if (f.op == lang::FormulaOp::Atom) {
    std::string text = atomText(f.atom);
    if (std::find(seen.begin(), seen.end(), text) == seen.end()) {
      seen.push_back(std::move(text));
      out.push_back(&f.atom);
    }
    return;
  }
  for (const lang::FormulaPtr& kid : f.kids)
    if (kid) collectAtoms(*kid, out, seen);
}

}  // namespace

bool evalAtom(const lang::Atom& atom, const EvalContext& ctx) {
  const Replay& replay = *ctx.replay;
  const std::string& pred = atom.predicate.text;
  if (atom.args.empty()) {
    const TraceWorld* w = replay.world();
    if (w && w->region(pred)) {
      lang::Term place;
      place.name.text = pred;
      return robotIsIn(ctx.robot, place, replay);
    }
    if (replay.isInput(pred)) return replay.input(pred);
  } else if (pred == "at" && atom.args.size() == 2 && atom.args[0].kind == lang::Term::Kind::Name) {
    const std::string& who = atom.args[0].name.text;
    if (replay.isRobot(who)) return robotIsIn(who, atom.args[1], replay);
    // An agent of the world line: its cell from its cell lines (issue 12).
    if (const TraceWorld* w = replay.world(); w && w->agent(who)) {
      const AgentTrack* a = replay.agent(who);
      const GridCell at = a && a->cell ? *a->cell : w->agent(who)->cell;
      return cellIsIn(at, atom.args[1], replay);
    }
    if (objectIsIn(who, atom.args[1], replay)) return true;
  } else if ((pred == "meets" || pred == "near") && atom.args.size() == 2 &&
             atom.args[0].kind == lang::Term::Kind::Name && atom.args[1].kind == lang::Term::Kind::Name) {
    // meets(R, B): the robot and the agent in one cell; near(R, B): in one
    // cell or neighbouring ones (a king's move apart), docs/trace-check.md.
    const TraceWorld* w = replay.world();
    const TraceAgent* agent = w ? w->agent(atom.args[1].name.text) : nullptr;
    const RobotState* r = replay.robot(atom.args[0].name.text);
    if (agent && replay.isRobot(atom.args[0].name.text)) {
      if (!r || !r->cell) return false;
      const AgentTrack* a = replay.agent(agent->name);
      const GridCell at = a && a->cell ? *a->cell : agent->cell;
      const int64_t dr = std::llabs(at.row - r->cell->row), dc = std::llabs(at.col - r->cell->col);
      return pred == "meets" ? dr == 0 && dc == 0 : dr <= 1 && dc <= 1;
    }
  }
  std::string text = atomText(atom);
  return replay.fact(text) || (ctx.emitsNow && replay.emittedNow(text));
}

bool evalState(const lang::Formula& f, const EvalContext& ctx) {
  using lang::FormulaOp;
  auto kid = [&](size_t i) { return i < f.kids.size() && f.kids[i] && evalState(*f.kids[i], ctx); };
  switch (f.op) {
    case FormulaOp::True: return true;
    case FormulaOp::False: return false;
    case FormulaOp::Atom: return evalAtom(f.atom, ctx);
    case FormulaOp::Not: return !kid(0);
    case FormulaOp::And: return kid(0) && kid(1);
    case FormulaOp::Or: return kid(0) || kid(1);
    case FormulaOp::Implies: return !kid(0) || kid(1);
    case FormulaOp::Iff: return kid(0) == kid(1);
    default:
      assert(false && "temporal operator in a state formula");
      return false;
  }
}

std::vector<const lang::Atom*> atomsOf(const lang::Formula& f) {
  std::vector<const lang::Atom*> out;
  std::vector<std::string> seen;
  collectAtoms(f, out, seen);
  return out;
}

std::string describeState(const lang::Formula& f, const EvalContext& ctx) {
  std::vector<std::string> parts;
  if (!ctx.robot.empty()) {
    const RobotState* r = ctx.replay->robot(ctx.robot);
    if (r && r->cell) parts.push_back(ctx.robot + " in " + cellText(*r->cell));
    else parts.push_back(ctx.robot + " not placed");
  }
  // Where each agent is, when an atom names it.
  if (const TraceWorld* w = ctx.replay->world())
    for (const TraceAgent& agent : w->agents) {
      bool named = false;
      for (const lang::Atom* a : atomsOf(f))
        for (const lang::Term& t : a->args) named = named || (t.kind == lang::Term::Kind::Name && t.name.text == agent.name);
      if (!named) continue;
      const AgentTrack* track = ctx.replay->agent(agent.name);
      parts.push_back(agent.name + " in " + cellText(track && track->cell ? *track->cell : agent.cell));
    }
  for (const lang::Atom* a : atomsOf(f))
    parts.push_back(atomText(*a) + (evalAtom(*a, ctx) ? " true" : " false"));
  std::string out;
  for (size_t i = 0; i < parts.size(); ++i) out += (i ? ", " : "") + parts[i];
  return out;
}

}  // namespace btsynth::check
