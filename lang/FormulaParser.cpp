// SPDX-License-Identifier: GPL-3.0-or-later
#include "lang/FormulaParser.h"

#include <vector>

#include "lang/Terms.h"

namespace btsynth::lang {

bool isUnaryOperatorWord(std::string_view word) {
  if (word.empty()) return false;
  for (char c : word)
    if (c != 'F' && c != 'G' && c != 'X') return false;
  return true;
}

bool isReservedFormulaWord(std::string_view word) {
  return isUnaryOperatorWord(word) || word == "U" || word == "R" || word == "W" ||
         word == "true" || word == "false";
}

namespace {

using Node = std::shared_ptr<Formula>;

bool isUntilWord(const Token& t) {
  return t.kind == TokenKind::Identifier && (t.text == "U" || t.text == "R" || t.text == "W");
}

FormulaOp untilOp(std::string_view word) {
  return word == "U" ? FormulaOp::Until : word == "R" ? FormulaOp::Release : FormulaOp::WeakUntil;
}

class FormulaParser {
 public:
  explicit FormulaParser(ParseContext& cx) : cx_(cx) {}
  Node parseToEnd();

 private:
  ParseContext& cx_;
  uint32_t depth_ = 0;   // open parentheses and unary operators around the cursor
  uint32_t size_ = 0;    // nodes made so far

  Node make(FormulaOp op, SourceRange range, SourceRange opRange);
  Node binary(FormulaOp op, Node left, Node right, SourceRange opRange);
  // Checked before descending, so hostile nesting fails fast, not by
  // overflowing the stack.
  void deepen(uint32_t levels, SourceRange at);

  Node parseIff();
  Node parseImplies();
  Node parseOr();
  Node parseAnd();
  Node parseUntil();
  Node parseUnary();
  Node parsePrimary();

  // Right-associative levels: collect `x op x op x`, then fold from the right.
  template <class Operand, class IsOp, class OpOf>
  Node rightChain(Operand operand, IsOp isOp, OpOf opOf);
  // Left-associative levels.
  template <class Operand>
  Node leftChain(Operand operand, TokenKind kind, FormulaOp op);
};

Node FormulaParser::make(FormulaOp op, SourceRange range, SourceRange opRange) {
  if (++size_ > cx_.limits().maxFormulaSize)
    cx_.failAt(opRange, "formula too large (more than " +
                            std::to_string(cx_.limits().maxFormulaSize) +
                            " operators and atoms)");
  auto n = std::make_shared<Formula>();
  n->op = op;
  n->range = range;
  n->opRange = opRange;
  return n;
}

Node FormulaParser::binary(FormulaOp op, Node left, Node right, SourceRange opRange) {
  Node n = make(op, spanOf(left->range, right->range), opRange);
  n->kids = {std::move(left), std::move(right)};
  return n;
}

void FormulaParser::deepen(uint32_t levels, SourceRange at) {
  if (depth_ + levels > cx_.limits().maxNesting)
    cx_.failAt(at, "formula nested too deeply (more than " +
                       std::to_string(cx_.limits().maxNesting) + " levels)");
  depth_ += levels;
}

template <class Operand, class IsOp, class OpOf>
Node FormulaParser::rightChain(Operand operand, IsOp isOp, OpOf opOf) {
  std::vector<Node> operands{(this->*operand)()};
  std::vector<const Token*> ops;
  while (isOp(cx_.peek())) {
    ops.push_back(&cx_.advance());
    operands.push_back((this->*operand)());
  }
  Node n = operands.back();
  for (size_t i = ops.size(); i-- > 0;)
    n = binary(opOf(*ops[i]), operands[i], n, ops[i]->range);
  return n;
}

template <class Operand>
Node FormulaParser::leftChain(Operand operand, TokenKind kind, FormulaOp op) {
  Node n = (this->*operand)();
  while (cx_.check(kind)) {
    SourceRange opRange = cx_.advance().range;
    n = binary(op, n, (this->*operand)(), opRange);
  }
  return n;
}

// formula ::= iff
Node FormulaParser::parseToEnd() {
  Node f = parseIff();
  if (!cx_.atStatementEnd()) {
    if (cx_.check(TokenKind::RParen)) cx_.failAt(cx_.peek().range, "unmatched ')'");
    cx_.failHere("expected an operator before " + cx_.describe(cx_.peek()));
  }
  return f;
}

// iff ::= implies ['<->' iff]
Node FormulaParser::parseIff() {
  return rightChain(
      &FormulaParser::parseImplies, [](const Token& t) { return t.kind == TokenKind::Iff; },
      [](const Token&) { return FormulaOp::Iff; });
}

// implies ::= or ['->' implies]
Node FormulaParser::parseImplies() {
  return rightChain(
      &FormulaParser::parseOr, [](const Token& t) { return t.kind == TokenKind::Implies; },
      [](const Token&) { return FormulaOp::Implies; });
}

// or ::= and {'|' and}
Node FormulaParser::parseOr() {
  return leftChain(&FormulaParser::parseAnd, TokenKind::Or, FormulaOp::Or);
}

// and ::= until {'&' until}
Node FormulaParser::parseAnd() {
  return leftChain(&FormulaParser::parseUntil, TokenKind::And, FormulaOp::And);
}

// until ::= unary [('U' | 'R' | 'W') until]
Node FormulaParser::parseUntil() {
  return rightChain(&FormulaParser::parseUnary, isUntilWord,
                    [](const Token& t) { return untilOp(t.text); });
}

// unary ::= {'!' | 'X' | 'F' | 'G' | '[]' | '<>' | '○' | [FGX]+} primary
Node FormulaParser::parseUnary() {
  struct Prefix {
    FormulaOp op;
    SourceRange range;
  };
  // Prefixes are collected in a loop: a long run of them must not recurse.
  std::vector<Prefix> prefixes;
  for (;;) {
    const Token& t = cx_.peek();
    size_t before = prefixes.size();
    switch (t.kind) {
      case TokenKind::Not: prefixes.push_back({FormulaOp::Not, t.range}); break;
      case TokenKind::Box: prefixes.push_back({FormulaOp::Globally, t.range}); break;
      case TokenKind::Diamond: prefixes.push_back({FormulaOp::Finally, t.range}); break;
      case TokenKind::Circle: prefixes.push_back({FormulaOp::Next, t.range}); break;
      case TokenKind::Identifier:
        if (!isUnaryOperatorWord(t.text)) break;
        // "GF" is G then F: each letter is its own operator with its own column.
        for (size_t i = 0; i < t.text.size(); ++i) {
          SourceLoc at = t.range.begin;
          at.col += static_cast<uint32_t>(i);
          FormulaOp op = t.text[i] == 'F'   ? FormulaOp::Finally
                         : t.text[i] == 'G' ? FormulaOp::Globally
                                            : FormulaOp::Next;
          prefixes.push_back({op, {at, at}});
        }
        break;
      default: break;
    }
    if (prefixes.size() == before) break;
    deepen(static_cast<uint32_t>(prefixes.size() - before), t.range);
    cx_.advance();
  }
  Node n = parsePrimary();
  depth_ -= static_cast<uint32_t>(prefixes.size());
  for (size_t i = prefixes.size(); i-- > 0;) {
    Node u = make(prefixes[i].op, {prefixes[i].range.begin, n->range.end}, prefixes[i].range);
    u->kids = {std::move(n)};
    n = std::move(u);
  }
  return n;
}

// primary ::= 'true' | 'false' | atom | '(' formula ')'
Node FormulaParser::parsePrimary() {
  const Token& t = cx_.peek();
  if (t.kind == TokenKind::LParen) {
    const Token& open = cx_.advance();
    deepen(1, open.range);
    Node inner = parseIff();
    if (!cx_.check(TokenKind::RParen))
      cx_.failHere("expected ')'", open.range, "to match this '('");
    inner->range = spanOf(open.range, cx_.advance().range);
    --depth_;
    return inner;
  }
  if (t.kind == TokenKind::Identifier && (t.text == "true" || t.text == "false")) {
    cx_.advance();
    return make(t.text == "true" ? FormulaOp::True : FormulaOp::False, t.range, t.range);
  }
  if ((t.kind == TokenKind::Identifier && !isUntilWord(t)) || t.kind == TokenKind::String) {
    Atom atom = parseAtom(cx_);
    Node n = make(FormulaOp::Atom, atom.range, atom.predicate.range);
    n->atom = std::move(atom);
    return n;
  }
  if (cx_.atStart()) cx_.failHere("expected a formula");
  cx_.failHere("expected a formula after " + cx_.describe(cx_.previous()));
}

}  // namespace

FormulaPtr parseFormulaToEnd(ParseContext& cx) { return FormulaParser(cx).parseToEnd(); }

}  // namespace btsynth::lang
