// SPDX-License-Identifier: GPL-3.0-or-later
#include "lang/Terms.h"

#include "lang/Keywords.h"

namespace btsynth::lang {

const Token& expectNumber(ParseContext& cx, std::string message) {
  const Token& t = cx.expect(TokenKind::Number, std::move(message));
  if (t.suffixLength > 0)
    cx.failAt(t.range, "unexpected " + quoted(t.suffix()) + " after the number " +
                           quoted(t.digits()));
  return t;
}

int64_t expectWholeNumber(ParseContext& cx, std::string message, std::string_view what,
                          int64_t minimum) {
  const Token& t = expectNumber(cx, std::move(message));
  if (!t.whole) cx.failAt(t.range, std::string(what) + " must be a whole number");
  auto value = static_cast<int64_t>(t.number);
  if (value < minimum)
    cx.failAt(t.range, std::string(what) + " must be at least " + std::to_string(minimum));
  return value;
}

// cell ::= '(' INTEGER ',' INTEGER ')'
CellRef parseCell(ParseContext& cx) {
  const Token& open = cx.expect(TokenKind::LParen, "expected a cell '(row, col)'");
  CellRef cell;
  cell.row = expectWholeNumber(cx, "expected a row number after '('", "the cell row", 1);
  cx.expect(TokenKind::Comma, "expected ',' after cell row");
  cell.col = expectWholeNumber(cx, "expected a column number after ','", "the cell column", 1);
  if (!cx.check(TokenKind::RParen))
    cx.failHere("expected ')' after cell column", open.range, "to match this '('");
  const Token& close = cx.advance();
  cell.range = spanOf(open.range, close.range);
  return cell;
}

// cellitem ::= cell ['..' cell]
CellItem parseCellItem(ParseContext& cx) {
  CellItem item;
  item.first = item.last = parseCell(cx);
  if (cx.accept(TokenKind::DotDot)) {
    if (!cx.check(TokenKind::LParen)) cx.failHere("expected a cell '(row, col)' after '..'");
    item.last = parseCell(cx);
    item.isRange = true;
  }
  item.range = spanOf(item.first.range, item.last.range);
  return item;
}

// cells ::= cellitem {[','] cellitem}
std::vector<CellItem> parseCellList(ParseContext& cx, std::string_view after) {
  std::vector<CellItem> cells;
  if (!cx.check(TokenKind::LParen))
    cx.failHere("expected a cell '(row, col)' after '" + std::string(after) + "'");
  cells.push_back(parseCellItem(cx));
  for (;;) {
    if (cx.accept(TokenKind::Comma)) {
      if (!cx.check(TokenKind::LParen)) cx.failHere("expected a cell '(row, col)' after ','");
    } else if (!cx.check(TokenKind::LParen)) {
      return cells;
    }
    cells.push_back(parseCellItem(cx));
  }
}

bool atAtom(const ParseContext& cx) {
  return cx.check(TokenKind::Identifier) || cx.check(TokenKind::String);
}

// atom ::= (NAME | STRING) ['(' [term {',' term}] ')']
// term ::= NAME | cell
Atom parseAtom(ParseContext& cx) {
  const Token& head = cx.advance();
  Atom atom;
  // A quoted name is Spot's way to write an atom that looks like an operator.
  atom.predicate.text = head.kind == TokenKind::String ? cx.valueOf(head) : std::string(head.text);
  atom.predicate.range = head.range;
  atom.range = head.range;
  if (atom.predicate.text.empty()) cx.failAt(head.range, "an atom needs a name");
  if (!cx.check(TokenKind::LParen)) return atom;

  const Token& open = cx.advance();
  atom.hasParens = true;
  if (!cx.check(TokenKind::RParen)) {
    for (;;) {
      Term term;
      if (cx.check(TokenKind::Identifier)) {
        const Token& t = cx.advance();
        term.kind = Term::Kind::Name;
        term.name = {std::string(t.text), t.range};
        term.range = t.range;
      } else if (cx.check(TokenKind::LParen)) {
        term.kind = Term::Kind::Cell;
        term.cell = parseCell(cx);
        term.range = term.cell.range;
      } else {
        cx.failHere("expected a name or a cell after " + cx.describe(cx.previous()));
      }
      atom.args.push_back(std::move(term));
      if (cx.accept(TokenKind::Comma)) continue;
      if (cx.check(TokenKind::RParen)) break;
      cx.failHere("expected ',' or ')' after an argument of " + quoted(atom.predicate.text),
                  open.range, "to match this '('");
    }
  }
  atom.range = spanOf(head.range, cx.advance().range);
  return atom;
}

}  // namespace btsynth::lang
