// SPDX-License-Identifier: GPL-3.0-or-later
// What the declarations of a session build up: the grid, its obstacles,
// regions and slippery cells, the robot, objects, initial facts, inputs and
// the action bank. Plain data; statements validate against it first and
// change it only once they cannot fail (docs/architecture.md).
#pragma once

#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "interpreter/model/CellSet.h"
#include "interpreter/model/Term.h"
#include "lang/Ast.h"
#include "world/GridWorld.h"

namespace btsynth::interp {

struct Region {
  std::string name;
  CellSet cells;
};

struct Robot {
  std::string name;
  CellIndex start = 0;        // the cell it was declared at
  double radius = 0.3;        // metres
  double speed = 1.0;         // metres per second
};

// An agent the environment moves (issue 12; docs/semantics.md,
// "Environment agents").
struct Agent {
  std::string name;
  CellIndex start = 0;
  double radius = 0.3;        // metres
  bool moves8 = true;
  uint32_t every = 1;         // it moves on one step in `every`
  std::optional<std::string> region;   // confined to its cells
  bool chases = false;        // towards the robot, else free
};

struct Object {
  std::string name;
  CellIndex start = 0;
};


struct SchemaAtom {
  std::string predicate;
  std::vector<SchemaTerm> args;
  bool bare = false;          // written without parentheses
};

struct SchemaLiteral {
  bool negated = false;
  SchemaAtom atom;
};

struct ActionSchema {
  std::string name;
  std::vector<std::string> params;
  std::vector<SchemaLiteral> pre;
  std::vector<SchemaLiteral> eff;
  std::vector<SchemaAtom> emits;
  uint32_t durationTicks = 0;  // `takes`, in ticks of 0.1 s
  // The index into `eff` of `at(ROBOT, p)`, when this is a motion action.
  std::optional<size_t> motionEffect;
};

struct Model {
  bool hasWorld = false;
  world::GridSpec grid;
  std::vector<world::Obstacle> obstacles;       // in declaration order
  // Names given as `obstacle NAME = ...`; such an obstacle's label is its
  // name (every cell of a named cell list carries it).
  std::set<std::string> obstacleNames;
  std::map<std::string, Region> regions;
  std::set<CellIndex> slippery;
  std::optional<Robot> robot;
  std::vector<Agent> agents;                    // at most one for now
  std::map<std::string, Object> objects;
  std::set<std::string> initialFacts;           // ground atoms in canonical form
  std::map<std::string, lang::SourceRange> inputs;
  std::vector<ActionSchema> actions;

  // Which kind of thing a name denotes, for "wrong kind" diagnostics.
  enum class NameKind { None, Region, Robot, Agent, Object, Input, Action, Mission, Obstacle };
  NameKind kindOf(const std::string& name) const;
  const ActionSchema* action(const std::string& name) const;
  const Agent* agent(const std::string& name) const;
};

const char* nameKindNoun(Model::NameKind k);    // "a region", "the robot", ...

// "(r,c)", 1-based, the way atoms and the trace write cells.
std::string cellName(const world::GridSpec& g, CellIndex c);

}  // namespace btsynth::interp
