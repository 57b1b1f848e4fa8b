// SPDX-License-Identifier: GPL-3.0-or-later
#include "interpreter/synthesis/Ground.h"

#include <algorithm>

namespace btsynth::interp {

static bool atomHolds(const AtomRef& a, const PlanState& s, bool negated) {
  switch (a.kind) {
    case AtomRef::Kind::True: return !negated;
    case AtomRef::Kind::False: return negated;
    // Where the robot is unknown (a reaction's answer: the trigger may come
    // anywhere), neither a place nor its negation holds (found in review:
    // `G (alarm -> F !B)` planned nothing, its !B taken as held).
    case AtomRef::Kind::RobotIn:
      if (s.robot.empty()) return false;
      return negated ? s.robot.disjointFrom(a.cells) : s.robot.subsetOf(a.cells);
    case AtomRef::Kind::ObjectIn: {
      const auto& o = s.objects[a.id];
      if (negated) return !o.present || o.cells.disjointFrom(a.cells);
      return o.present && !o.cells.empty() && o.cells.subsetOf(a.cells);
    }
    case AtomRef::Kind::Fact: return s.facts.count(a.id) != negated;
    // An event holds only at the instant it happens: right after the
    // action that makes it, until the next one starts.
    case AtomRef::Kind::Event:
      return (std::find(s.events.begin(), s.events.end(), a.id) != s.events.end()) != negated;
    // An input is the environment's, which may set it either way at any
    // time: neither it nor its negation is predicted to hold (found in
    // review: F (A & !door) was planned with !door held, and the tree
    // failed once the environment opened the door).
    case AtomRef::Kind::Input: return false;
    // Where the agent is, the plan cannot know: neither it nor its negation
    // is predicted to hold.
    case AtomRef::Kind::AgentIn:
    case AtomRef::Kind::AgentMeets:
    case AtomRef::Kind::AgentNear: return false;
  }
  return false;
}

bool holdsIn(const Literal& l, const PlanState& s) { return atomHolds(l.atom, s, l.negated); }

void applyEffects(const GroundAction& a, PlanState& s) {
  if (a.motionTarget) {
    s.robot = *a.motionTarget;
    s.robotTerm = a.motionTerm;
  }
  for (const auto& e : a.objectEffects) {
    auto& o = s.objects[e.object];
    if (e.place) {
      o.present = true;
      // Placed where the robot is, which the precondition puts inside `where`.
      o.cells = s.robot.intersect(e.where).empty() ? e.where : s.robot.intersect(e.where);
      o.term = e.term;
    } else if (o.present && !o.cells.disjointFrom(e.where)) {
      o.present = false;
      o.cells = CellSet();
      o.term.reset();
    }
  }
  for (auto [fact, value] : a.factEffects) {
    if (value) s.facts.insert(fact);
    else s.facts.erase(fact);
  }
  s.events = a.emits;
}

std::vector<ObjectChange> applyObjectEffects(const GroundAction& a, CellIndex robot,
                                             std::vector<std::optional<CellIndex>>& where) {
  std::vector<ObjectChange> out;
  for (const auto& e : a.objectEffects) {
    if (where.size() <= e.object) where.resize(e.object + 1);
    auto& at = where[e.object];
    if (e.place) {
      if (at) out.push_back({e.object, *at, false});
      at = robot;
      out.push_back({e.object, robot, true});
    } else if (at && e.where.contains(*at)) {
      out.push_back({e.object, *at, false});
      at.reset();
    }
  }
  return out;
}

}  // namespace btsynth::interp
