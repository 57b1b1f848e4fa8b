// SPDX-License-Identifier: GPL-3.0-or-later
#include "lang/Lexer.h"

#include <algorithm>
#include <cassert>
#include <charconv>
#include <cmath>
#include <cstdio>

#include "lang/Utf8.h"

namespace btsynth::lang {

const char* tokenKindName(TokenKind kind) {
  switch (kind) {
    case TokenKind::End: return "end of input";
    case TokenKind::Newline: return "end of line";
    case TokenKind::Error: return "error";
    case TokenKind::Identifier: return "identifier";
    case TokenKind::Number: return "number";
    case TokenKind::String: return "string";
    case TokenKind::LParen: return "'('";
    case TokenKind::RParen: return "')'";
    case TokenKind::LBrace: return "'{'";
    case TokenKind::RBrace: return "'}'";
    case TokenKind::Comma: return "','";
    case TokenKind::Colon: return "':'";
    case TokenKind::Equals: return "'='";
    case TokenKind::DotDot: return "'..'";
    case TokenKind::Minus: return "'-'";
    case TokenKind::Not: return "'!'";
    case TokenKind::And: return "'&'";
    case TokenKind::Or: return "'|'";
    case TokenKind::Implies: return "'->'";
    case TokenKind::Iff: return "'<->'";
    case TokenKind::Box: return "'[]'";
    case TokenKind::Diamond: return "'<>'";
    case TokenKind::Circle: return "'○'";
  }
  return "token";
}

namespace {

bool isDigit(char c) { return c >= '0' && c <= '9'; }
bool isIdentStart(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; }
bool isIdentChar(char c) { return isIdentStart(c) || isDigit(c); }

std::string hex(unsigned value, int digits, const char* prefix) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "%s%0*X", prefix, digits, value);
  return buf;
}

// The non-ASCII operators, by code point.
struct UnicodeOperator {
  char32_t codePoint;
  TokenKind kind;
};
constexpr UnicodeOperator kUnicodeOperators[] = {
    {U'¬', TokenKind::Not},     {U'∧', TokenKind::And},     {U'∨', TokenKind::Or},
    {U'→', TokenKind::Implies}, {U'↔', TokenKind::Iff},     {U'□', TokenKind::Box},
    {U'◇', TokenKind::Diamond}, {U'○', TokenKind::Circle},
};

class Lexer {
 public:
  Lexer(const SourceBuffer& source, const ParseLimits& limits)
      : text_(source.text()), limits_(limits) {}

  std::vector<Token> run();
  std::vector<std::string> takeValues() { return std::move(values_); }
  bool endedInString() const { return ended_in_string_; }

 private:
  std::string_view text_;
  const ParseLimits& limits_;
  size_t pos_ = 0;
  // Where the current line starts: tokens come in order and no token spans
  // a line break, so locations need no search.
  uint32_t line_ = 1;
  size_t line_start_ = 0;
  bool ended_in_string_ = false;
  std::vector<Token> tokens_;
  std::vector<std::string> values_{std::string()};

  Token& push(TokenKind kind, size_t begin, size_t end);
  void pushWithValue(TokenKind kind, size_t begin, size_t end, std::string value);
  void pushError(size_t begin, size_t end, std::string message) {
    pushWithValue(TokenKind::Error, begin, end, std::move(message));
  }
  // Why the byte at `at` cannot start a token; `length` gets its extent.
  std::string badCharacter(size_t at, size_t& length) const;
  void lexComment();
  void lexIdentifier();
  void lexNumber();
  void lexString();
  void lexPunctuation();
};

Token& Lexer::push(TokenKind kind, size_t begin, size_t end) {
  Token t;
  t.kind = kind;
  t.offset = static_cast<uint32_t>(begin);
  t.text = text_.substr(begin, end - begin);
  size_t last = end > begin ? end - 1 : begin;
  t.range.begin = {line_, static_cast<uint32_t>(begin - line_start_ + 1)};
  t.range.end = {line_, static_cast<uint32_t>(last - line_start_ + 1)};
  t.lineStart = tokens_.empty() || tokens_.back().kind == TokenKind::Newline;
  if (kind == TokenKind::Newline) {
    ++line_;
    line_start_ = end;
  }
  tokens_.push_back(std::move(t));
  return tokens_.back();
}

void Lexer::pushWithValue(TokenKind kind, size_t begin, size_t end, std::string value) {
  push(kind, begin, end).value = static_cast<uint32_t>(values_.size());
  values_.push_back(std::move(value));
}

std::string Lexer::badCharacter(size_t at, size_t& length) const {
  unsigned char c = static_cast<unsigned char>(text_[at]);
  length = 1;
  if (c == 0) return "unexpected NUL byte";
  if (c < 0x20 || c == 0x7F) return "unexpected control character " + hex(c, 4, "U+");
  if (c < 0x80) {
    std::string ch(1, static_cast<char>(c));
    if (c == ';') return "unexpected character ';' (a statement ends at the end of its line)";
    if (c == '[') return "unexpected character '['; did you mean '[]'?";
    if (c == '<') return "unexpected character '<'; did you mean '<->' or '<>'?";
    return "unexpected character '" + ch + "'";
  }
  Utf8Char u = decodeUtf8(text_, at);
  if (u.length == 0) return "invalid UTF-8 byte " + hex(c, 2, "0x");
  length = u.length;
  if (u.codePoint >= 0x80 && u.codePoint < 0xA0)
    return "unexpected control character " + hex(u.codePoint, 4, "U+");
  return "unexpected character '" + std::string(text_.substr(at, u.length)) + "' (" +
         hex(u.codePoint, 4, "U+") + ")";
}

std::vector<Token> Lexer::run() {
  // At most one token per byte, plus End. Reserving only costs address
  // space (pages are touched as tokens arrive) and saves the copies of
  // growing; past 4M tokens the vector grows as usual.
  tokens_.reserve(std::min<size_t>(text_.size() + 1, size_t{1} << 22));
  // A byte order mark is an encoding artefact, not text.
  if (text_.substr(0, 3) == "\xEF\xBB\xBF") pos_ = 3;
  while (pos_ < text_.size()) {
    char c = text_[pos_];
    if (c == ' ' || c == '\t' || c == '\r') {
      ++pos_;
    } else if (c == '\n') {
      push(TokenKind::Newline, pos_, pos_ + 1);
      ++pos_;
    } else if (c == '#') {
      lexComment();
    } else if (isIdentStart(c)) {
      lexIdentifier();
    } else if (isDigit(c) || (c == '-' && pos_ + 1 < text_.size() && isDigit(text_[pos_ + 1]))) {
      lexNumber();
    } else if (c == '"') {
      lexString();
    } else {
      lexPunctuation();
    }
  }
  push(TokenKind::End, text_.size(), text_.size());
  return std::move(tokens_);
}

// comment ::= '#' {any character but a line break}
void Lexer::lexComment() {
  // Comments are skipped, but they must still be well-formed text: only the
  // first bad byte is reported, one error per comment is enough.
  bool reported = false;
  while (pos_ < text_.size() && text_[pos_] != '\n') {
    unsigned char c = static_cast<unsigned char>(text_[pos_]);
    size_t length = 1;
    bool bad = false;
    if (c >= 0x80) {
      Utf8Char u = decodeUtf8(text_, pos_);
      bad = u.length == 0 || u.codePoint < 0xA0;
      if (!bad) length = u.length;
    } else {
      bad = c == 0 || (c < 0x20 && c != '\t' && c != '\r') || c == 0x7F;
    }
    if (bad && !reported) {
      std::string message = badCharacter(pos_, length);
      pushError(pos_, pos_ + length, std::move(message));
      reported = true;
    }
    pos_ += length;
  }
}

// identifier ::= [A-Za-z_][A-Za-z0-9_]*
void Lexer::lexIdentifier() {
  size_t begin = pos_;
  while (pos_ < text_.size() && isIdentChar(text_[pos_])) ++pos_;
  push(TokenKind::Identifier, begin, pos_);
}

// number ::= ['-'] digits ['.' digits] [('e'|'E') ['+'|'-'] digits] [identifier]
void Lexer::lexNumber() {
  size_t begin = pos_;
  auto digits = [&] {
    while (pos_ < text_.size() && isDigit(text_[pos_])) ++pos_;
  };
  auto digitAt = [&](size_t i) { return i < text_.size() && isDigit(text_[i]); };
  if (text_[pos_] == '-') ++pos_;
  digits();
  // "1..3" is a range of cells, not the real "1." followed by ".3".
  if (pos_ < text_.size() && text_[pos_] == '.' && digitAt(pos_ + 1)) {
    ++pos_;
    digits();
  }
  if (pos_ < text_.size() && (text_[pos_] == 'e' || text_[pos_] == 'E')) {
    size_t k = pos_ + 1;
    if (k < text_.size() && (text_[k] == '+' || text_[k] == '-')) ++k;
    if (digitAt(k)) {
      pos_ = k;
      digits();
    }
  }
  size_t numberEnd = pos_;
  // A word glued to a number ("40s", "3d") is kept as its suffix; the parser
  // accepts it where a unit may follow and rejects it elsewhere.
  while (pos_ < text_.size() && isIdentChar(text_[pos_])) ++pos_;

  double value = 0;
  auto [ptr, ec] = std::from_chars(text_.data() + begin, text_.data() + numberEnd, value);
  assert(ptr == text_.data() + numberEnd || ec != std::errc());
  if (ec != std::errc() || !std::isfinite(value) ||
      std::fabs(value) > static_cast<double>(limits_.maxNumberMagnitude)) {
    pushError(begin, numberEnd,
              "number out of range (magnitude at most " +
                  std::to_string(limits_.maxNumberMagnitude) + ")");
    return;
  }
  Token& t = push(TokenKind::Number, begin, pos_);
  t.number = value;
  t.whole = value == std::trunc(value);
  t.suffixLength = static_cast<uint32_t>(pos_ - numberEnd);
}

// string ::= '"' {character | '\"' | '\\'} '"'    -- on one line
void Lexer::lexString() {
  size_t begin = pos_++;
  std::string value;
  std::string problem;
  size_t problemAt = 0, problemLength = 0;
  auto report = [&](size_t at, size_t length, std::string message) {
    if (!problem.empty()) return;
    problem = std::move(message);
    problemAt = at;
    problemLength = length;
  };
  for (;;) {
    if (pos_ >= text_.size() || text_[pos_] == '\n') {
      size_t end = pos_;
      if (pos_ >= text_.size())
        ended_in_string_ = true;
      else if (end > begin + 1 && text_[end - 1] == '\r')
        --end;
      pushError(begin, end, "missing terminating '\"' character");
      return;
    }
    char c = text_[pos_];
    if (c == '"') {
      ++pos_;
      break;
    }
    if (c == '\\') {
      char e = pos_ + 1 < text_.size() ? text_[pos_ + 1] : '\0';
      if (e == '"' || e == '\\') {
        value += e;
        pos_ += 2;
        continue;
      }
      if (e == '\n' || pos_ + 1 >= text_.size()) {
        ++pos_;   // the missing quote is reported next round
        continue;
      }
      size_t length = 1;
      if (static_cast<unsigned char>(e) >= 0x80) {
        Utf8Char u = decodeUtf8(text_, pos_ + 1);
        length = u.length ? u.length : 1;
      }
      report(pos_, 1 + length,
             "unknown escape sequence '\\" + std::string(text_.substr(pos_ + 1, length)) +
                 "' (only \\\" and \\\\ are allowed)");
      pos_ += 1 + length;
      continue;
    }
    unsigned char u8 = static_cast<unsigned char>(c);
    if ((u8 < 0x20 && u8 != '\t') || u8 == 0x7F) {
      size_t length;
      std::string message = badCharacter(pos_, length);
      report(pos_, length, std::move(message));
      ++pos_;
      continue;
    }
    if (u8 >= 0x80) {
      Utf8Char u = decodeUtf8(text_, pos_);
      if (u.length == 0 || u.codePoint < 0xA0) {
        size_t length;
        std::string message = badCharacter(pos_, length);
        report(pos_, length, std::move(message));
        pos_ += u.length ? u.length : 1;
        continue;
      }
      value.append(text_.substr(pos_, u.length));
      pos_ += u.length;
      continue;
    }
    value += c;
    ++pos_;
  }
  if (!problem.empty()) {
    pushError(problemAt, problemAt + problemLength, std::move(problem));
    return;
  }
  pushWithValue(TokenKind::String, begin, pos_, std::move(value));
}

// Operators and punctuation, ASCII and Unicode; anything else is an error.
void Lexer::lexPunctuation() {
  size_t begin = pos_;
  auto next = [&](size_t k) { return pos_ + k < text_.size() ? text_[pos_ + k] : '\0'; };
  auto single = [&](TokenKind kind, size_t length) {
    pos_ += length;
    push(kind, begin, pos_);
  };
  switch (text_[pos_]) {
    case '(': return single(TokenKind::LParen, 1);
    case ')': return single(TokenKind::RParen, 1);
    case '{': return single(TokenKind::LBrace, 1);
    case '}': return single(TokenKind::RBrace, 1);
    case ',': return single(TokenKind::Comma, 1);
    case ':': return single(TokenKind::Colon, 1);
    case '=': return single(TokenKind::Equals, 1);
    case '!': return single(TokenKind::Not, 1);
    case '&': return single(TokenKind::And, next(1) == '&' ? 2 : 1);
    case '|': return single(TokenKind::Or, next(1) == '|' ? 2 : 1);
    case '-':
      if (next(1) == '>') return single(TokenKind::Implies, 2);
      return single(TokenKind::Minus, 1);
    case '<':
      if (next(1) == '-' && next(2) == '>') return single(TokenKind::Iff, 3);
      if (next(1) == '>') return single(TokenKind::Diamond, 2);
      break;
    case '[':
      if (next(1) == ']') return single(TokenKind::Box, 2);
      break;
    case '.':
      if (next(1) == '.') return single(TokenKind::DotDot, 2);
      break;
    default:
      break;
  }
  if (static_cast<unsigned char>(text_[pos_]) >= 0x80) {
    Utf8Char u = decodeUtf8(text_, pos_);
    for (const UnicodeOperator& op : kUnicodeOperators)
      if (u.length && u.codePoint == op.codePoint) return single(op.kind, u.length);
  }
  size_t length;
  std::string message = badCharacter(pos_, length);
  pos_ += length;
  pushError(begin, pos_, std::move(message));
}

// A line that ends with one of these goes on on the next line.
bool continuesLine(const Token& t, bool inFormula) {
  switch (t.kind) {
    case TokenKind::Comma:
    case TokenKind::And:
    case TokenKind::Or:
    case TokenKind::Implies:
    case TokenKind::Iff:
      return true;
    case TokenKind::Identifier:
      // Outside a formula, U R W are names (a robot called R).
      return inFormula && (t.text == "U" || t.text == "R" || t.text == "W");
    default:
      return false;
  }
}

}  // namespace

std::vector<uint32_t> joinLines(const std::vector<Token>& raw, uint32_t from, LexMode mode,
                                bool* incomplete) {
  std::vector<uint32_t> stream;
  stream.reserve(raw.size() - from);
  constexpr uint32_t kNone = static_cast<uint32_t>(-1);
  size_t depth = 0;
  uint32_t last = kNone;          // the statement's last token so far
  bool missionStatement = false;
  bool inFormula = mode == LexMode::Formula;
  for (uint32_t i = from; i < raw.size(); ++i) {
    const Token& t = raw[i];
    if (t.kind == TokenKind::Newline) {
      bool continued = mode == LexMode::Formula || depth > 0 ||
                       (last != kNone && continuesLine(raw[last], inFormula));
      if (continued) continue;
      stream.push_back(i);
      last = kNone;
      missionStatement = false;
      inFormula = false;
      continue;
    }
    if (t.kind == TokenKind::End) {
      if (incomplete)
        *incomplete = depth > 0 || (last != kNone && continuesLine(raw[last], inFormula));
      stream.push_back(i);
      break;
    }
    if (last == kNone && t.kind == TokenKind::Identifier && t.text == "mission")
      missionStatement = true;
    if (missionStatement && t.kind == TokenKind::Colon) inFormula = true;
    if (t.kind == TokenKind::LParen || t.kind == TokenKind::LBrace) ++depth;
    if ((t.kind == TokenKind::RParen || t.kind == TokenKind::RBrace) && depth > 0) --depth;
    stream.push_back(i);
    last = i;
  }
  return stream;
}

LexResult lex(const SourceBuffer& source, const ParseLimits& limits, LexMode mode) {
  Lexer lexer(source, limits);
  LexResult result;
  assert(source.text().size() < UINT32_MAX && "offsets are 32-bit");
  result.raw = lexer.run();
  result.values = lexer.takeValues();
  result.stream = joinLines(result.raw, 0, mode, &result.incomplete);
  result.incomplete = result.incomplete || lexer.endedInString();
  return result;
}

}  // namespace btsynth::lang
