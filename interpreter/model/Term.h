// SPDX-License-Identifier: GPL-3.0-or-later
// The arguments of atoms as values: a ground term is a cell or a declared
// entity (the robot, an object, a region) by its name; a schema term is a
// ground term or an action parameter. Unification and lookups compare these
// structurally; "(2,3)" is printed at the edges only (termText).
#pragma once

#include <compare>
#include <cstddef>
#include <string>
#include <variant>
#include <vector>

#include "world/Grid.h"

namespace btsynth::interp {

// The robot, an object or a region, as declared (names are unique across kinds).
struct Entity {
  std::string name;
  friend auto operator<=>(const Entity&, const Entity&) = default;
};

using Term = std::variant<world::Cell, Entity>;

// The index-th parameter of the action schema the term appears in.
struct Param {
  size_t index = 0;
  friend auto operator<=>(const Param&, const Param&) = default;
};

using SchemaTerm = std::variant<Param, Term>;

inline const Entity* entityOf(const Term& t) { return std::get_if<Entity>(&t); }
inline bool isEntity(const Term& t, const std::string& name) {
  const Entity* e = entityOf(t);
  return e && e->name == name;
}
inline const Param* paramOf(const SchemaTerm& t) { return std::get_if<Param>(&t); }
inline const Term* groundOf(const SchemaTerm& t) { return std::get_if<Term>(&t); }

// "(r,c)" for a cell, the name for an entity: how the language writes it.
inline std::string termText(const Term& t) {
  if (const auto* c = std::get_if<world::Cell>(&t))
    return "(" + std::to_string(c->row) + "," + std::to_string(c->col) + ")";
  return std::get<Entity>(t).name;
}

// "pred(a, b)", or the bare predicate.
inline std::string atomText(const std::string& predicate, const std::vector<Term>& args, bool bare) {
  if (bare) return predicate;
  std::string s = predicate + "(";
  for (size_t i = 0; i < args.size(); ++i) s += (i ? ", " : "") + termText(args[i]);
  return s + ")";
}

}  // namespace btsynth::interp
