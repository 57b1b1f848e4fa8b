// SPDX-License-Identifier: GPL-3.0-or-later
#include "interpreter/check/AtomText.h"

#include <cctype>
#include <charconv>

namespace btsynth::check {

namespace {

std::string withoutSpaces(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (char ch : text)
    if (!std::isspace(static_cast<unsigned char>(ch))) out += ch;
  return out;
}

}  // namespace

// atom ::= NAME [ '(' [ arg { ',' arg } ] ')' ]   where arg may hold '(...)'
std::optional<AtomParts> splitAtom(std::string_view text) {
  std::string s = withoutSpaces(text);
  AtomParts parts;
  size_t open = s.find('(');
  if (open == std::string::npos) {
    if (s.find(')') != std::string::npos || s.find(',') != std::string::npos) return std::nullopt;
    parts.predicate = s;
    return parts;
  }
  if (s.back() != ')') return std::nullopt;
  parts.predicate = s.substr(0, open);
  // Split the inside at depth-0 commas; the closing parenthesis must be the
  // one that matches `open`, so `f(a)(b)` is rejected.
  int depth = 0;
  std::string arg;
  for (size_t i = open + 1; i + 1 < s.size(); ++i) {
    char ch = s[i];
    if (ch == '(') ++depth;
    else if (ch == ')' && --depth < 0) return std::nullopt;
    if (ch == ',' && depth == 0) {
      parts.args.push_back(std::move(arg));
      arg.clear();
    } else {
      arg += ch;
    }
  }
  if (depth != 0) return std::nullopt;
  if (!arg.empty() || !parts.args.empty()) parts.args.push_back(std::move(arg));
  return parts;
}

std::string atomText(const AtomParts& parts) {
  if (parts.args.empty()) return parts.predicate;
  std::string out = parts.predicate + "(";
  for (size_t i = 0; i < parts.args.size(); ++i) {
    if (i) out += ", ";
    out += parts.args[i];
  }
  return out + ")";
}

std::string atomText(const lang::Atom& atom) {
  AtomParts parts;
  parts.predicate = atom.predicate.text;
  for (const lang::Term& term : atom.args) {
    if (term.kind == lang::Term::Kind::Cell)
      parts.args.push_back(cellText(GridCell{term.cell.row, term.cell.col}));
    else
      parts.args.push_back(term.name.text);
  }
  return atomText(parts);
}

std::string canonicalAtom(std::string_view text) {
  if (auto parts = splitAtom(text)) return atomText(*parts);
  return withoutSpaces(text);
}

// cell ::= '(' INT ',' INT ')'
std::optional<GridCell> parseCellText(std::string_view text) {
  std::string s = withoutSpaces(text);
  if (s.size() < 5 || s.front() != '(' || s.back() != ')') return std::nullopt;
  size_t comma = s.find(',');
  if (comma == std::string::npos) return std::nullopt;
  auto number = [](std::string_view digits, int64_t& out) {
    if (digits.empty()) return false;
    auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), out);
    return ec == std::errc() && end == digits.data() + digits.size();
  };
  GridCell c;
  std::string_view body(s);
  if (!number(body.substr(1, comma - 1), c.row) ||
      !number(body.substr(comma + 1, s.size() - comma - 2), c.col))
    return std::nullopt;
  return c;
}

}  // namespace btsynth::check
