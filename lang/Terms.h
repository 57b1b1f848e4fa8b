// SPDX-License-Identifier: GPL-3.0-or-later
// The small pieces statements and formulas share: numbers, cells, cell
// lists and atoms.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "lang/Ast.h"
#include "lang/ParseContext.h"

namespace btsynth::lang {

// A number with no word glued to it; `message` is the error when missing.
const Token& expectNumber(ParseContext& cx, std::string message);
// A whole number >= minimum; `what` names it in errors ("the cell row").
int64_t expectWholeNumber(ParseContext& cx, std::string message, std::string_view what,
                          int64_t minimum);

CellRef parseCell(ParseContext& cx);
CellItem parseCellItem(ParseContext& cx);
// At least one cell item; `after` names what came before, for the error.
std::vector<CellItem> parseCellList(ParseContext& cx, std::string_view after);

bool atAtom(const ParseContext& cx);   // an identifier or a quoted name
Atom parseAtom(ParseContext& cx);

}  // namespace btsynth::lang
