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

// Kept small (56 bytes): a file of a million tokens must lex quickly.
struct Token {
  TokenKind kind = TokenKind::End;
  bool whole = false;          // Number: an integral value
  bool lineStart = false;      // the first token on its source line
  uint32_t offset = 0;         // of text in the buffer
  std::string_view text;       // the bytes as written (a view into the buffer)
  SourceRange range;           // first to last byte
  double number = 0;           // Number
  uint32_t suffixLength = 0;   // Number: the word glued to it ("s" in "40s")
  uint32_t value = 0;          // String, Error: index of its text in LexResult::values

  // Number: the glued word, part of `text`; empty for most numbers.
  std::string_view suffix() const { return text.substr(text.size() - suffixLength); }
  // Number: the digits without the suffix.
  std::string_view digits() const { return text.substr(0, text.size() - suffixLength); }
};

}  // namespace btsynth::lang
