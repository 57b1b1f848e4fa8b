// SPDX-License-Identifier: GPL-3.0-or-later
// The formula grammar, with Spot's precedence (lowest first):
//   <->   ->   |   &   U R W   ! X F G
// `->`, `<->` and `U R W` group to the right, `&` and `|` to the left.
#pragma once

#include "lang/Ast.h"
#include "lang/ParseContext.h"

namespace btsynth::lang {

// Parses a formula that runs to the end of the statement.
FormulaPtr parseFormulaToEnd(ParseContext& cx);

// An identifier made of the letters F G X only ("G", "GF", "XX") is a run
// of unary operators, never an atom.
bool isUnaryOperatorWord(std::string_view word);
// Words a bare atom cannot be called in a formula (they must be quoted).
bool isReservedFormulaWord(std::string_view word);

}  // namespace btsynth::lang
