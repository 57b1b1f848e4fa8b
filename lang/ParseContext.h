// SPDX-License-Identifier: GPL-3.0-or-later
// The parser's cursor over the token list, and how it reports errors: a
// failing rule records one diagnostic and unwinds to the statement loop,
// which skips to the next statement boundary (Lua's luaX_syntaxerror, with
// an exception in place of longjmp). The exception never leaves the parser.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "lang/Diagnostic.h"
#include "lang/Lexer.h"
#include "lang/Parser.h"
#include "lang/Token.h"

namespace btsynth::lang {

// Thrown once the diagnostic is recorded; caught at the statement boundary.
struct SyntaxError {};

class ParseContext {
 public:
  ParseContext(const SourceBuffer& source, LexResult lexed, LexMode mode,
               const ParseLimits& limits, Diagnostics& diagnostics);

  const SourceBuffer& source() const { return source_; }
  const ParseLimits& limits() const { return limits_; }

  const Token& peek(size_t ahead = 0) const;
  const Token& previous() const;   // the last consumed token
  bool atStart() const { return pos_ == 0; }
  size_t position() const { return pos_; }
  const Token& tokenAt(size_t index) const { return raw_[stream_[index]]; }
  // A String's contents or an Error's message.
  const std::string& valueOf(const Token& t) const { return values_[t.value]; }
  const Token& advance();
  bool check(TokenKind kind) const { return peek().kind == kind; }
  bool checkWord(std::string_view word) const;
  bool accept(TokenKind kind);
  bool acceptWord(std::string_view word);
  const Token& expect(TokenKind kind, std::string message);
  const Token& expectWord(std::string_view word, std::string message);
  bool atStatementEnd() const;     // a Newline or the End
  bool atInputEnd() const { return check(TokenKind::End); }

  // After an error in the statement that began at token `start`: skips to
  // the next statement. That is the next Newline, or sooner, a line that an
  // unclosed '(' joined to this statement and that starts with a statement
  // keyword: then the line rule restarts there. Valid text never gets here,
  // so the guess cannot change what a correct script means.
  void skipStatement(size_t start);

  // Where an error about the next token points: at the token, or just past
  // the previous token when the statement ended there or the next token is
  // on a later line.
  SourceRange hereRange() const;
  // "'x'" for a token as written; "end of line", "end of input" for the ends.
  std::string describe(const Token& t) const;

  // Errors. The *Here forms report a lexical error instead when the next
  // token is one, since that is the real problem.
  [[noreturn]] void fail(Diagnostic d);
  [[noreturn]] void failAt(SourceRange range, std::string message);
  [[noreturn]] void failHere(std::string message);
  [[noreturn]] void failHere(std::string message, SourceRange noteRange, std::string note);

 private:
  const SourceBuffer& source_;
  std::vector<Token> raw_;
  std::vector<std::string> values_;
  std::vector<uint32_t> stream_;   // the statement stream, as indexes into raw_
  LexMode mode_;
  const ParseLimits& limits_;
  Diagnostics& diagnostics_;
  size_t pos_ = 0;
};

// The source range from `first` to `last` (both inclusive).
inline SourceRange spanOf(const SourceRange& first, const SourceRange& last) {
  return {first.begin, last.end};
}

}  // namespace btsynth::lang
