// SPDX-License-Identifier: GPL-3.0-or-later
#include "lang/ParseContext.h"

#include <algorithm>
#include <cassert>

#include "lang/Keywords.h"

namespace btsynth::lang {

ParseContext::ParseContext(const SourceBuffer& source, LexResult lexed, LexMode mode,
                           const ParseLimits& limits, Diagnostics& diagnostics)
    : source_(source),
      raw_(std::move(lexed.raw)),
      values_(std::move(lexed.values)),
      stream_(std::move(lexed.stream)),
      mode_(mode),
      limits_(limits),
      diagnostics_(diagnostics) {
  assert(!stream_.empty() && raw_[stream_.back()].kind == TokenKind::End);
}

const Token& ParseContext::peek(size_t ahead) const {
  size_t i = pos_ + ahead;
  return raw_[i < stream_.size() ? stream_[i] : stream_.back()];
}

const Token& ParseContext::previous() const {
  assert(pos_ > 0);
  return tokenAt(pos_ - 1);
}

const Token& ParseContext::advance() {
  const Token& t = tokenAt(pos_);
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

void ParseContext::skipStatement(size_t start) {
  const auto& keywords = statementKeywords();
  for (size_t i = std::max(pos_, start + 1);; ++i) {
    const Token& t = tokenAt(i);
    if (t.kind == TokenKind::End) {
      pos_ = i;
      return;
    }
    if (t.kind == TokenKind::Newline) {
      pos_ = i + 1;
      return;
    }
    // `at(R, p)` opening a line is an atom, not the `at` statement.
    bool keyword = t.lineStart && t.kind == TokenKind::Identifier &&
                   tokenAt(i + 1).kind != TokenKind::LParen &&
                   std::find(keywords.begin(), keywords.end(), t.text) != keywords.end();
    if (keyword) {
      std::vector<uint32_t> rest = joinLines(raw_, stream_[i], mode_);
      stream_.resize(i);
      stream_.insert(stream_.end(), rest.begin(), rest.end());
      pos_ = i;
      return;
    }
  }
}

SourceRange ParseContext::hereRange() const {
  const Token& t = peek();
  // A missing token is missing where the text stopped: after the previous
  // token, also when the statement ran on into the next line.
  bool stopped = t.kind == TokenKind::Newline || t.kind == TokenKind::End ||
                 (pos_ > 0 && t.range.begin.line > previous().range.end.line);
  if (stopped && pos_ > 0) {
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
  return quoted(t.text);
}

void ParseContext::fail(Diagnostic d) {
  diagnostics_.push_back(std::move(d));
  throw SyntaxError{};
}

void ParseContext::failAt(SourceRange range, std::string message) {
  fail(Diagnostic::error(range, std::move(message)));
}

void ParseContext::failHere(std::string message) {
  if (check(TokenKind::Error)) failAt(peek().range, valueOf(peek()));
  failAt(hereRange(), std::move(message));
}

void ParseContext::failHere(std::string message, SourceRange noteRange, std::string note) {
  if (check(TokenKind::Error)) failAt(peek().range, valueOf(peek()));
  Diagnostic d = Diagnostic::error(hereRange(), std::move(message));
  d.withNote(noteRange, std::move(note));
  fail(std::move(d));
}

}  // namespace btsynth::lang
