// SPDX-License-Identifier: GPL-3.0-or-later
// The lexer: bytes in, tokens out. It also applies the line rule of the
// language: a line break ends a statement unless the line ends inside ( ) or
// { }, or after a binary operator or a comma; such breaks are dropped, so
// the parser sees one statement per Newline token.
#pragma once

#include <vector>

#include "lang/Parser.h"
#include "lang/Token.h"

namespace btsynth::lang {

enum class LexMode {
  Script,    // statements; `U R W` continue a line only in a mission's formula
  Formula,   // one formula (parseFormula): every line break is dropped
};

struct LexResult {
  std::vector<Token> tokens;   // ends with an End token
  // The text ends inside a construct: an open bracket, after a binary
  // operator or a comma, or inside a string.
  bool incomplete = false;
};

LexResult lex(const SourceBuffer& source, const ParseLimits& limits, LexMode mode);

}  // namespace btsynth::lang
