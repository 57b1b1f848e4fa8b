// SPDX-License-Identifier: GPL-3.0-or-later
// toSpotString: formulas back to text that Spot (and our parser) reads as
// the same tree.
#include "lang/Ast.h"
#include "lang/FormulaParser.h"

namespace btsynth::lang {

namespace {

// Binding strength, loosest first; see FormulaParser.h.
int precedence(FormulaOp op) {
  switch (op) {
    case FormulaOp::Iff: return 1;
    case FormulaOp::Implies: return 2;
    case FormulaOp::Or: return 3;
    case FormulaOp::And: return 4;
    case FormulaOp::Until:
    case FormulaOp::Release:
    case FormulaOp::WeakUntil: return 5;
    case FormulaOp::Not:
    case FormulaOp::Next:
    case FormulaOp::Finally:
    case FormulaOp::Globally: return 6;
    case FormulaOp::True:
    case FormulaOp::False:
    case FormulaOp::Atom: return 7;
  }
  return 7;
}

bool groupsRight(FormulaOp op) {
  return op == FormulaOp::Iff || op == FormulaOp::Implies || op == FormulaOp::Until ||
         op == FormulaOp::Release || op == FormulaOp::WeakUntil;
}

const char* binarySymbol(FormulaOp op) {
  switch (op) {
    case FormulaOp::Iff: return " <-> ";
    case FormulaOp::Implies: return " -> ";
    case FormulaOp::Or: return " | ";
    case FormulaOp::And: return " & ";
    case FormulaOp::Until: return " U ";
    case FormulaOp::Release: return " R ";
    default: return " W ";
  }
}

bool isPlainName(std::string_view s) {
  if (s.empty()) return false;
  for (size_t i = 0; i < s.size(); ++i) {
    char c = s[i];
    bool letter = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_';
    if (!letter && !(i > 0 && c >= '0' && c <= '9')) return false;
  }
  return true;
}

void printAtom(const Atom& a, std::string& out) {
  const std::string& name = a.predicate.text;
  if (isPlainName(name) && !isReservedFormulaWord(name)) {
    out += name;
  } else {
    // Spot's quoting: `"R"` is the atom R, not the release operator.
    out += '"';
    for (char c : name) {
      if (c == '"' || c == '\\') out += '\\';
      out += c;
    }
    out += '"';
  }
  if (!a.hasParens) return;
  out += '(';
  for (size_t i = 0; i < a.args.size(); ++i) {
    if (i > 0) out += ", ";
    const Term& t = a.args[i];
    if (t.kind == Term::Kind::Name)
      out += t.name.text;
    else
      out += "(" + std::to_string(t.cell.row) + "," + std::to_string(t.cell.col) + ")";
  }
  out += ')';
}

void print(const Formula& f, std::string& out);

void printWrapped(const Formula& f, bool parens, std::string& out) {
  if (parens) out += '(';
  print(f, out);
  if (parens) out += ')';
}

void print(const Formula& f, std::string& out) {
  switch (f.op) {
    case FormulaOp::True: out += "true"; return;
    case FormulaOp::False: out += "false"; return;
    case FormulaOp::Atom: printAtom(f.atom, out); return;
    case FormulaOp::Not:
      out += '!';
      printWrapped(*f.kids[0], precedence(f.kids[0]->op) < 6, out);
      return;
    case FormulaOp::Next:
    case FormulaOp::Finally:
    case FormulaOp::Globally: {
      const Formula* kid = f.kids[0].get();
      if (f.op == FormulaOp::Globally && kid->op == FormulaOp::Finally) {
        out += "GF ";
        kid = kid->kids[0].get();
      } else {
        out += f.op == FormulaOp::Next ? "X " : f.op == FormulaOp::Finally ? "F " : "G ";
      }
      printWrapped(*kid, precedence(kid->op) < 6, out);
      return;
    }
    default: break;
  }
  int mine = precedence(f.op);
  const Formula& left = *f.kids[0];
  const Formula& right = *f.kids[1];
  // Spot gives '->' and '<->' one precedence level; ours puts '<->' below.
  // Bracketing an '->' under a '<->' reads the same in both.
  bool clash = f.op == FormulaOp::Iff;
  int l = precedence(left.op), r = precedence(right.op);
  printWrapped(left, l < mine || (l == mine && groupsRight(f.op)) ||
                         (clash && left.op == FormulaOp::Implies),
               out);
  out += binarySymbol(f.op);
  printWrapped(right, r < mine || (r == mine && !groupsRight(f.op)) ||
                          (clash && right.op == FormulaOp::Implies),
               out);
}

}  // namespace

std::string toSpotString(const Formula& f) {
  std::string out;
  print(f, out);
  return out;
}

}  // namespace btsynth::lang
