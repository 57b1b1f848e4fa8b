// SPDX-License-Identifier: GPL-3.0-or-later
// Resolves the names in atoms and state formulas against the model: which
// atoms read the robot's cell, an object's cell, a fact, an event or an
// input. Unknown names and wrong kinds become diagnostics here.
#pragma once

#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "interpreter/model/Model.h"
#include "interpreter/model/StateFormula.h"
#include "interpreter/model/Symbols.h"
#include "lang/Ast.h"
#include "lang/Diagnostic.h"

namespace btsynth::interp {

class Resolver {
 public:
  Resolver(const Model& model, Symbols& symbols) : model_(model), symbols_(symbols) {}

  // A ground atom; the error says why it names nothing.
  std::variant<AtomRef, std::string> ground(const std::string& predicate, const std::vector<Term>& args,
                                            bool bare) const;
  // An atom of a formula, `fact` statement, or mission.
  std::variant<AtomRef, lang::Diagnostic> atom(const lang::Atom& a) const;
  // A state formula (no temporal operators; the classifier guarantees it).
  std::variant<StateFormula, lang::Diagnostic> stateFormula(const lang::Formula& f) const;

  // The cells a location term denotes: a region or a cell of the grid.
  std::optional<CellSet> location(const Term& term) const;
  // A term as written (its cell is checked by atom()).
  static Term termOf(const lang::Term& t);
  bool isEventPredicate(const std::string& predicate, size_t arity) const;
  uint32_t objectId(const std::string& name) const { return symbols_.objects.find(name); }

 private:
  std::optional<uint32_t> buildFormula(const lang::Formula& f, StateFormula& out,
                                       std::optional<lang::Diagnostic>& error) const;
  const Model& model_;
  Symbols& symbols_;
};

}  // namespace btsynth::interp
