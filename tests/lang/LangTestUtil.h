// SPDX-License-Identifier: GPL-3.0-or-later
// Helpers shared by the front-end tests: parse a string, render what came
// out, print formulas as S-expressions to compare trees exactly.
#pragma once

#include <gtest/gtest.h>

#include <string>
#include <variant>
#include <vector>

#include "lang/Parser.h"

namespace btsynth::lang::test {

struct Parsed {
  SourceBuffer source;
  ParseResult result;
};

inline Parsed parseText(std::string text, const ParseLimits& limits = {}) {
  SourceBuffer source("t.bts", std::move(text));
  ParseResult result = parse(source, limits);
  return {std::move(source), std::move(result)};
}

inline std::string renderAll(const SourceBuffer& source, const Diagnostics& ds) {
  std::string out;
  for (const Diagnostic& d : ds) out += formatDiagnostic(d, source);
  return out;
}

inline std::string renderAll(const Parsed& p) { return renderAll(p.source, p.result.diagnostics); }

inline std::vector<std::string> messages(const std::string& text) {
  std::vector<std::string> out;
  for (const Diagnostic& d : parseText(text).result.diagnostics) out.push_back(d.message);
  return out;
}

// The message of the one error `text` must produce.
inline std::string errorOf(const std::string& text) {
  Parsed p = parseText(text);
  EXPECT_EQ(p.result.diagnostics.size(), 1u) << renderAll(p);
  EXPECT_TRUE(p.result.statements.empty()) << text;
  return p.result.diagnostics.empty() ? "" : p.result.diagnostics[0].message;
}

// The one statement `text` must parse to, cleanly.
template <class T>
T single(const std::string& text) {
  Parsed p = parseText(text);
  EXPECT_EQ(renderAll(p), "") << text;
  if (p.result.statements.size() != 1 ||
      !std::holds_alternative<T>(p.result.statements[0].body)) {
    ADD_FAILURE() << "expected exactly one statement of the right kind: " << text;
    return T{};
  }
  return std::get<T>(p.result.statements[0].body);
}

inline std::string atomText(const Atom& a) {
  std::string s = a.predicate.text;
  if (!a.hasParens) return s;
  s += "(";
  for (size_t i = 0; i < a.args.size(); ++i) {
    if (i) s += ",";
    const Term& t = a.args[i];
    s += t.kind == Term::Kind::Name
             ? t.name.text
             : "(" + std::to_string(t.cell.row) + "," + std::to_string(t.cell.col) + ")";
  }
  return s + ")";
}

inline std::string opName(FormulaOp op) {
  switch (op) {
    case FormulaOp::True: return "true";
    case FormulaOp::False: return "false";
    case FormulaOp::Atom: return "atom";
    case FormulaOp::Not: return "!";
    case FormulaOp::And: return "&";
    case FormulaOp::Or: return "|";
    case FormulaOp::Implies: return "->";
    case FormulaOp::Iff: return "<->";
    case FormulaOp::Next: return "X";
    case FormulaOp::Finally: return "F";
    case FormulaOp::Globally: return "G";
    case FormulaOp::Until: return "U";
    case FormulaOp::Release: return "R";
    case FormulaOp::WeakUntil: return "W";
  }
  return "?";
}

// (& (G (! RZ1)) (F at(O,T))): the tree, no positions.
inline std::string sexpr(const Formula& f) {
  if (f.op == FormulaOp::Atom) return atomText(f.atom);
  if (f.kids.empty()) return opName(f.op);
  std::string s = "(" + opName(f.op);
  for (const FormulaPtr& k : f.kids) s += " " + sexpr(*k);
  return s + ")";
}

inline FormulaPtr formulaOf(const std::string& text) {
  SourceBuffer source("f", text);
  FormulaParseResult r = parseFormula(source);
  EXPECT_EQ(renderAll(source, r.diagnostics), "") << text;
  return r.formula;
}

inline std::string treeOf(const std::string& text) {
  FormulaPtr f = formulaOf(text);
  return f ? sexpr(*f) : "<error>";
}

inline SourceRange rangeOf(uint32_t line, uint32_t col, uint32_t endCol) {
  return {{line, col}, {line, endCol}};
}

}  // namespace btsynth::lang::test
