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
  std::vector<Token> raw;          // every token, every line break, then End
  // String contents (unescaped) and Error messages; values[0] is "".
  std::vector<std::string> values;
  // The statement stream after the line rule: indexes into `raw` (tokens
  // are not copied), ending with the End token's.
  std::vector<uint32_t> stream;
  // The text ends inside a construct: an open bracket, after a binary
  // operator or a comma, or inside a string.
  bool incomplete = false;

  size_t size() const { return stream.size(); }
  const Token& operator[](size_t i) const { return raw[stream[i]]; }
  const std::string& valueOf(const Token& t) const { return values[t.value]; }
};

LexResult lex(const SourceBuffer& source, const ParseLimits& limits, LexMode mode);

// Applies the line rule to raw[from...] afresh, as if a statement began
// there. Error recovery uses it to restart inside a statement that an
// unclosed '(' ran on into the following lines.
std::vector<uint32_t> joinLines(const std::vector<Token>& raw, uint32_t from, LexMode mode,
                                bool* incomplete = nullptr);

}  // namespace btsynth::lang
