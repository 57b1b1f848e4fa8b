// SPDX-License-Identifier: GPL-3.0-or-later
#include "lang/ParseContext.h"

#include <cassert>

namespace btsynth::lang {

ParseContext::ParseContext(const SourceBuffer& source, std::vector<Token> tokens,
                           const ParseLimits& limits, Diagnostics& diagnostics)
    : source_(source), tokens_(std::move(tokens)), limits_(limits), diagnostics_(diagnostics) {
  assert(!tokens_.empty() && tokens_.back().kind == TokenKind::End);
}

const Token& ParseContext::peek(size_t ahead) const {
  size_t i = pos_ + ahead;
  return i < tokens_.size() ? tokens_[i] : tokens_.back();
}

const Token& ParseContext::previous() const {
  assert(pos_ > 0);
  return tokens_[pos_ - 1];
}

const Token& ParseContext::advance() {
  const Token& t = tokens_[pos_];
  if (t.kind != TokenKind::End) ++pos_;
  return t;
}

bool ParseContext::checkWord(std::string_view word) const {
  return check(TokenKind::Identifier) && peek().text == word;
}

bool ParseContext::accept(TokenKind kind) {
  if (!check(kind)) return false;
  advance();
  return true;
}

bool ParseContext::acceptWord(std::string_view word) {
  if (!checkWord(word)) return false;
  advance();
  return true;
}

const Token& ParseContext::expect(TokenKind kind, std::string message) {
  if (!check(kind)) failHere(std::move(message));
  return advance();
}

const Token& ParseContext::expectWord(std::string_view word, std::string message) {
  if (!checkWord(word)) failHere(std::move(message));
  return advance();
}

bool ParseContext::atStatementEnd() const {
  return check(TokenKind::Newline) || check(TokenKind::End);
}

void ParseContext::skipStatement() {
  while (!atStatementEnd()) advance();
  accept(TokenKind::Newline);
}

SourceRange ParseContext::hereRange() const {
  const Token& t = peek();
  if ((t.kind == TokenKind::Newline || t.kind == TokenKind::End) && pos_ > 0) {
    SourceLoc after = previous().range.end;
    ++after.col;
    return {after, after};
  }
  return t.range;
}

std::string ParseContext::describe(const Token& t) const {
  switch (t.kind) {
    case TokenKind::Newline: return "end of line";
    case TokenKind::End: return "end of input";
    default: break;
  }
  // Quote at most a screenful: a token may be a 100 000-digit number.
  constexpr size_t kMax = 32;
  if (t.text.size() <= kMax) return "'" + std::string(t.text) + "'";
  size_t cut = kMax;
  while (cut > 0 && (static_cast<unsigned char>(t.text[cut]) & 0xC0) == 0x80) --cut;
  return "'" + std::string(t.text.substr(0, cut)) + "...'";
}

void ParseContext::fail(Diagnostic d) {
  diagnostics_.push_back(std::move(d));
  throw SyntaxError{};
}

void ParseContext::failAt(SourceRange range, std::string message) {
  fail(Diagnostic::error(range, std::move(message)));
}

void ParseContext::failHere(std::string message) {
  if (check(TokenKind::Error)) failAt(peek().range, peek().value);
  failAt(hereRange(), std::move(message));
}

void ParseContext::failHere(std::string message, SourceRange noteRange, std::string note) {
  if (check(TokenKind::Error)) failAt(peek().range, peek().value);
  Diagnostic d = Diagnostic::error(hereRange(), std::move(message));
  d.withNote(noteRange, std::move(note));
  fail(std::move(d));
}

}  // namespace btsynth::lang
