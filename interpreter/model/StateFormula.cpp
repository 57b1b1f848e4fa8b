// SPDX-License-Identifier: GPL-3.0-or-later
#include "interpreter/model/StateFormula.h"

#include <cassert>

namespace btsynth::interp {

uint32_t StateFormula::addAtom(AtomRef atom) {
  atoms_.push_back(std::move(atom));
  nodes_.push_back({Op::Atom, static_cast<uint32_t>(atoms_.size() - 1), 0});
  return static_cast<uint32_t>(nodes_.size() - 1);
}
uint32_t StateFormula::addNot(uint32_t a) {
  nodes_.push_back({Op::Not, a, 0});
  return static_cast<uint32_t>(nodes_.size() - 1);
}
uint32_t StateFormula::addAnd(uint32_t a, uint32_t b) {
  nodes_.push_back({Op::And, a, b});
  return static_cast<uint32_t>(nodes_.size() - 1);
}
uint32_t StateFormula::addOr(uint32_t a, uint32_t b) {
  nodes_.push_back({Op::Or, a, b});
  return static_cast<uint32_t>(nodes_.size() - 1);
}

static bool evalAtom(const AtomRef& a, const WorldView& w) {
  switch (a.kind) {
    case AtomRef::Kind::True: return true;
    case AtomRef::Kind::False: return false;
    case AtomRef::Kind::RobotIn: return a.cells.contains(w.robotCell());
    case AtomRef::Kind::ObjectIn: {
      auto c = w.objectCell(a.id);
      return c && a.cells.contains(*c);
    }
    case AtomRef::Kind::Fact: return w.fact(a.id);
    case AtomRef::Kind::Event: return w.event(a.id);
    case AtomRef::Kind::Input: return w.input(a.id);
  }
  return false;
}

// Formulas are shallow (the parser caps nesting), so recursion is bounded.
bool StateFormula::evalNode(uint32_t n, const WorldView& w) const {
  const Node& node = nodes_[n];
  switch (node.op) {
    case Op::Atom: return evalAtom(atoms_[node.a], w);
    case Op::Not: return !evalNode(node.a, w);
    case Op::And: return evalNode(node.a, w) && evalNode(node.b, w);
    case Op::Or: return evalNode(node.a, w) || evalNode(node.b, w);
  }
  return false;
}

bool StateFormula::mentions(AtomRef::Kind k) const {
  for (const auto& a : atoms_)
    if (a.kind == k) return true;
  return false;
}

const AtomRef* StateFormula::singleAtom() const {
  if (nodes_.empty() || nodes_[root_].op != Op::Atom) return nullptr;
  return &atoms_[nodes_[root_].a];
}

bool StateFormula::collectLits(uint32_t n, bool neg, std::vector<Lit>& out) const {
  const Node& node = nodes_[n];
  switch (node.op) {
    case Op::Atom: out.push_back({neg, &atoms_[node.a]}); return true;
    case Op::Not:
      if (nodes_[node.a].op != Op::Atom || neg) return false;
      return collectLits(node.a, true, out);
    case Op::And:
      if (neg) return false;
      return collectLits(node.a, false, out) && collectLits(node.b, false, out);
    case Op::Or: return false;
  }
  return false;
}

std::optional<std::vector<StateFormula::Lit>> StateFormula::asConjunctionOfLiterals() const {
  if (nodes_.empty()) return std::vector<Lit>{};
  std::vector<Lit> out;
  if (!collectLits(root_, false, out)) return std::nullopt;
  return out;
}

void StateFormula::collectOr(uint32_t n, std::vector<uint32_t>& out) const {
  if (nodes_[n].op == Op::Or) {
    collectOr(nodes_[n].a, out);
    collectOr(nodes_[n].b, out);
  } else {
    out.push_back(n);
  }
}

uint32_t StateFormula::copyInto(StateFormula& dst, uint32_t n) const {
  const Node& node = nodes_[n];
  switch (node.op) {
    case Op::Atom: return dst.addAtom(atoms_[node.a]);
    case Op::Not: return dst.addNot(copyInto(dst, node.a));
    case Op::And: { uint32_t a = copyInto(dst, node.a); return dst.addAnd(a, copyInto(dst, node.b)); }
    case Op::Or: { uint32_t a = copyInto(dst, node.a); return dst.addOr(a, copyInto(dst, node.b)); }
  }
  assert(false);
  return 0;
}

std::vector<StateFormula> StateFormula::disjuncts() const {
  std::vector<StateFormula> out;
  if (nodes_.empty()) return out;
  std::vector<uint32_t> roots;
  collectOr(root_, roots);
  for (uint32_t r : roots) {
    StateFormula f;
    f.setRoot(copyInto(f, r));
    out.push_back(std::move(f));
  }
  return out;
}

}  // namespace btsynth::interp
