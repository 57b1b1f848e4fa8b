// SPDX-License-Identifier: GPL-3.0-or-later
// How atoms are spelled. The trace writes facts and events as the language
// does (`at(O, (1,1))`: one space after each top-level comma, cells with no
// space); the checker compares atoms by that canonical text, so it
// re-spells both the trace's strings and the formula's atoms the same way
// rather than trusting either to be byte-exact.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "interpreter/check/Trace.h"
#include "lang/Ast.h"

namespace btsynth::check {

struct AtomParts {
  std::string predicate;
  std::vector<std::string> args;   // each canonical, e.g. "O", "(1,1)"
};

// `pred` or `pred(arg, ...)`; nullopt when the parentheses do not balance or
// text follows the closing one. `f()` splits as the bare name `f`.
std::optional<AtomParts> splitAtom(std::string_view text);

// The canonical spelling: `pred` or `pred(a1, a2)`.
std::string atomText(const AtomParts& parts);
std::string atomText(const lang::Atom& atom);

// The canonical spelling of a trace string; text that does not split as an
// atom is kept with its white space removed, so it still compares equal to
// itself.
std::string canonicalAtom(std::string_view text);

// "(r,c)" (white space allowed) as a cell.
std::optional<GridCell> parseCellText(std::string_view text);

}  // namespace btsynth::check
