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
  assert(a < nodes_.size());
  nodes_.push_back({Op::Not, a, 0});
  return static_cast<uint32_t>(nodes_.size() - 1);
}
uint32_t StateFormula::addAnd(uint32_t a, uint32_t b) {
  assert(a < nodes_.size() && b < nodes_.size());
  nodes_.push_back({Op::And, a, b});
  return static_cast<uint32_t>(nodes_.size() - 1);
}
uint32_t StateFormula::addOr(uint32_t a, uint32_t b) {
  assert(a < nodes_.size() && b < nodes_.size());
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
    case AtomRef::Kind::AgentIn: {
      auto c = w.agentCell(a.id);
      return c && a.cells.contains(*c);
    }
    case AtomRef::Kind::AgentMeets: {
      auto c = w.agentCell(a.id);
      return c && *c == w.robotCell();
    }
    case AtomRef::Kind::AgentNear: {
      auto c = w.agentCell(a.id);
      return c && cellsNear(w.robotCell(), *c, w.gridColumns());
    }
  }
  return false;
}

bool StateFormula::eval(const WorldView& w) const {
  return evalWith([&w](const AtomRef& a) { return evalAtom(a, w); });
}

bool StateFormula::mayHoldForSomeInputs(const WorldView& w) const {
  return evalPartial([&w](const AtomRef& a) {
           if (a.kind == AtomRef::Kind::Input) return Tri::Unknown;
           return evalAtom(a, w) ? Tri::True : Tri::False;
         }) != Tri::False;
}

bool StateFormula::mentions(AtomRef::Kind k) const {
  for (const auto& a : atoms_)
    if (a.kind == k) return true;
  return false;
}

bool StateFormula::mentionsNegated(AtomRef::Kind k) const {
  if (nodes_.empty()) return false;
  // Polarities from the root down: bit 0 positive, bit 1 negative (kids
  // come before their parents, so a reverse pass reaches every parent first).
  std::vector<uint8_t> pol(nodes_.size(), 0);
  pol[root_] = 1;
  for (size_t i = root_ + 1; i-- > 0;) {
    const Node& n = nodes_[i];
    if (!pol[i]) continue;
    switch (n.op) {
      case Op::Atom:
        if ((pol[i] & 2) && atoms_[n.a].kind == k) return true;
        break;
      case Op::Not: pol[n.a] |= uint8_t(((pol[i] & 1) << 1) | ((pol[i] & 2) >> 1)); break;
      case Op::And:
      case Op::Or:
        pol[n.a] |= pol[i];
        pol[n.b] |= pol[i];
        break;
    }
  }
  return false;
}

const AtomRef* StateFormula::singleAtom() const {
  if (nodes_.empty() || nodes_[root_].op != Op::Atom) return nullptr;
  return &atoms_[nodes_[root_].a];
}

// The walks below recurse as deep as the formula is: the parser caps a
// formula at maxFormulaSize (4096) operators and atoms, and the resolver
// adds at most three levels per operator, so the depth stays in the
// thousands. `seen` keeps them linear on a DAG.

// A conjunction met again adds the same literals again: skipped. Atoms are
// not marked, so that `a` and `!a` over one shared atom both count.
bool StateFormula::collectLits(uint32_t n, bool neg, std::vector<Lit>& out,
                               std::vector<bool>& seen) const {
  const Node& node = nodes_[n];
  switch (node.op) {
    case Op::Atom: out.push_back({neg, &atoms_[node.a]}); return true;
    case Op::Not:
      if (nodes_[node.a].op != Op::Atom || neg) return false;
      return collectLits(node.a, true, out, seen);
    case Op::And:
      if (neg) return false;
      if (seen[n]) return true;
      seen[n] = true;
      return collectLits(node.a, false, out, seen) && collectLits(node.b, false, out, seen);
    case Op::Or: return false;
  }
  return false;
}

std::optional<std::vector<StateFormula::Lit>> StateFormula::asConjunctionOfLiterals() const {
  if (nodes_.empty()) return std::vector<Lit>{};
  std::vector<Lit> out;
  std::vector<bool> seen(nodes_.size());
  if (!collectLits(root_, false, out, seen)) return std::nullopt;
  return out;
}

// A node met again is the same disjunct (or the same disjunction) again.
void StateFormula::collectOr(uint32_t n, std::vector<uint32_t>& out, std::vector<bool>& seen) const {
  if (seen[n]) return;
  seen[n] = true;
  if (nodes_[n].op == Op::Or) {
    collectOr(nodes_[n].a, out, seen);
    collectOr(nodes_[n].b, out, seen);
  } else {
    out.push_back(n);
  }
}

// Memoized: a node shared in this formula is shared in the copy, which
// otherwise could grow exponentially (a disjunct of a chain of `<->`).
uint32_t StateFormula::copyInto(StateFormula& dst, uint32_t n, std::vector<uint32_t>& copied) const {
  if (copied[n] != UINT32_MAX) return copied[n];
  const Node& node = nodes_[n];
  uint32_t r = 0;
  switch (node.op) {
    case Op::Atom: r = dst.addAtom(atoms_[node.a]); break;
    case Op::Not: r = dst.addNot(copyInto(dst, node.a, copied)); break;
    case Op::And: {
      uint32_t a = copyInto(dst, node.a, copied);
      r = dst.addAnd(a, copyInto(dst, node.b, copied));
      break;
    }
    case Op::Or: {
      uint32_t a = copyInto(dst, node.a, copied);
      r = dst.addOr(a, copyInto(dst, node.b, copied));
      break;
    }
  }
  copied[n] = r;
  return r;
}

StateFormula StateFormula::both(const StateFormula& a, const StateFormula& b) {
  if (a.empty()) return b;
  if (b.empty()) return a;
  StateFormula f;
  std::vector<uint32_t> ca(a.nodes_.size(), UINT32_MAX), cb(b.nodes_.size(), UINT32_MAX);
  const uint32_t ra = a.copyInto(f, a.root_, ca);
  f.setRoot(f.addAnd(ra, b.copyInto(f, b.root_, cb)));
  f.text = "(" + a.text + ") & (" + b.text + ")";
  return f;
}

StateFormula StateFormula::negation(const StateFormula& a) {
  StateFormula f;
  if (a.empty()) {
    AtomRef no;
    no.kind = AtomRef::Kind::False;
    no.text = "false";
    f.setRoot(f.addAtom(std::move(no)));
    f.text = "false";
    return f;
  }
  std::vector<uint32_t> ca(a.nodes_.size(), UINT32_MAX);
  f.setRoot(f.addNot(a.copyInto(f, a.root_, ca)));
  f.text = "!(" + a.text + ")";
  return f;
}

std::vector<StateFormula> StateFormula::disjuncts() const {
  std::vector<StateFormula> out;
  if (nodes_.empty()) return out;
  std::vector<uint32_t> roots;
  std::vector<bool> seen(nodes_.size());
  collectOr(root_, roots, seen);
  for (uint32_t r : roots) {
    StateFormula f;
    std::vector<uint32_t> copied(nodes_.size(), UINT32_MAX);
    f.setRoot(copyInto(f, r, copied));
    f.text = f.print();
    out.push_back(std::move(f));
  }
  return out;
}

std::string StateFormula::key() const {
  if (nodes_.empty()) return "";
  // Post-order, numbering each node when first met; a shared node is
  // written once and referred to by its number after that.
  std::vector<uint32_t> number(nodes_.size(), UINT32_MAX);
  uint32_t next = 0;
  std::string out;
  struct Frame { uint32_t n; bool expanded; };
  std::vector<Frame> work{{root_, false}};
  while (!work.empty()) {
    Frame f = work.back();
    work.pop_back();
    if (number[f.n] != UINT32_MAX) continue;
    const Node& node = nodes_[f.n];
    if (node.op != Op::Atom && !f.expanded) {
      work.push_back({f.n, true});
      if (node.op != Op::Not) work.push_back({node.b, false});
      work.push_back({node.a, false});
      continue;
    }
    switch (node.op) {
      case Op::Atom: {
        const AtomRef& a = atoms_[node.a];
        out += 'A' + std::to_string(static_cast<int>(a.kind));
        if (a.kind != AtomRef::Kind::True && a.kind != AtomRef::Kind::False && a.kind != AtomRef::Kind::RobotIn)
          out += ':' + std::to_string(a.id);
        if (a.kind == AtomRef::Kind::RobotIn || a.kind == AtomRef::Kind::ObjectIn) {
          out += '@';
          for (CellIndex c : a.cells) out += std::to_string(c) + ',';
        }
        break;
      }
      case Op::Not: out += "!" + std::to_string(number[node.a]); break;
      case Op::And: out += "&" + std::to_string(number[node.a]) + ',' + std::to_string(number[node.b]); break;
      case Op::Or: out += "|" + std::to_string(number[node.a]) + ',' + std::to_string(number[node.b]); break;
    }
    out += ';';
    number[f.n] = next++;
  }
  return out;
}

namespace {

// Binding strength as lang/Formula.cpp's toSpotString has it.
int precedence(StateFormula::Op op) {
  switch (op) {
    case StateFormula::Op::Or: return 3;
    case StateFormula::Op::And: return 4;
    case StateFormula::Op::Not: return 6;
    case StateFormula::Op::Atom: return 7;
  }
  return 7;
}

}  // namespace

// Stops descending once `out` is past the limit; print() cuts the rest.
void StateFormula::printNode(uint32_t n, size_t limit, std::string& out) const {
  if (out.size() > limit) return;
  const Node& node = nodes_[n];
  auto wrapped = [&](uint32_t k, bool parens) {
    if (parens) out += '(';
    printNode(k, limit, out);
    if (parens) out += ')';
  };
  switch (node.op) {
    case Op::Atom: out += atoms_[node.a].text; return;
    case Op::Not:
      out += '!';
      wrapped(node.a, precedence(nodes_[node.a].op) < 6);
      return;
    case Op::And:
    case Op::Or: {
      // & and | group to the left: a & b & c is (a & b) & c.
      const int mine = precedence(node.op);
      wrapped(node.a, precedence(nodes_[node.a].op) < mine);
      out += node.op == Op::And ? " & " : " | ";
      wrapped(node.b, precedence(nodes_[node.b].op) <= mine);
      return;
    }
  }
}

std::string StateFormula::print(size_t limit) const {
  if (nodes_.empty()) return "true";
  std::string out;
  printNode(root_, limit, out);
  if (out.size() > limit) {
    // Not inside a UTF-8 sequence: the text goes into XML and DOT.
    size_t cut = limit;
    while (cut > 0 && (static_cast<unsigned char>(out[cut]) & 0xC0) == 0x80) --cut;
    out.resize(cut);
    out += "...";
  }
  return out;
}

}  // namespace btsynth::interp
