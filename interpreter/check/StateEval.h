// SPDX-License-Identifier: GPL-3.0-or-later
// State formulas evaluated in a replayed state, with the atom rules of
// docs/trace-check.md: a bare region name is the robot's cell, a bare input
// name is its value, `at(x, p)` reads the robot's cell or the object's
// location facts, and any other atom is a current fact or an event emitted
// at this very instant.
#pragma once

#include <string>
#include <vector>

#include "interpreter/check/Replay.h"
#include "lang/Ast.h"

namespace btsynth::check {

struct EvalContext {
  const Replay* replay = nullptr;
  std::string robot;          // the mission's robot, for bare region names
  // False between two observations: the state persists, but no event is
  // being emitted then.
  bool emitsNow = true;
};

bool evalAtom(const lang::Atom& atom, const EvalContext& ctx);
// Temporal operators never reach here (the classifier keeps them out); they
// evaluate to false.
bool evalState(const lang::Formula& f, const EvalContext& ctx);

// The distinct atoms of `f`, first appearance first.
std::vector<const lang::Atom*> atomsOf(const lang::Formula& f);

// Why `f` has the value it has: the robot's cell and every atom's value,
// e.g. "R in (5,2), RZ1 true, at(O, T) false".
std::string describeState(const lang::Formula& f, const EvalContext& ctx);

}  // namespace btsynth::check
