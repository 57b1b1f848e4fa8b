// SPDX-License-Identifier: GPL-3.0-or-later
// The tokens of the mission language. Words such as `world`, `G` or `U` are
// plain identifiers: whether a word is a keyword or an operator depends on
// where it stands, so the parser decides, not the lexer.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "lang/Source.h"

namespace btsynth::lang {

enum class TokenKind : uint8_t {
  End,         // end of input
  Newline,     // a statement boundary (continuation line breaks are dropped)
  Error,       // a lexical error; `value` holds the message
  Identifier,  // [A-Za-z_][A-Za-z0-9_]*
  Number,      // 1  0.45  -2.5  1e3, optionally with a glued word: 40s, 3d
  String,      // "..." ; `value` holds the unescaped text
  LParen, RParen, LBrace, RBrace,
  Comma, Colon, Equals, DotDot, Minus,
  Not,         // ! ¬
  And,         // & && ∧
  Or,          // | || ∨
  Implies,     // -> →
  Iff,         // <-> ↔
  Box,         // [] □   (G)
  Diamond,     // <> ◇   (F)
  Circle,      // ○      (X)
};

const char* tokenKindName(TokenKind kind);

struct Token {
  TokenKind kind = TokenKind::End;
  std::string_view text;     // the bytes as written (a view into the buffer)
  size_t offset = 0;         // of text in the buffer
  SourceRange range;         // first to last byte
  double number = 0;         // Number
  bool whole = false;        // Number: an integral value
  std::string_view suffix;   // Number: the word glued to it ("s" in "40s"), part of text
  std::string value;         // String: contents; Error: message
};

}  // namespace btsynth::lang
