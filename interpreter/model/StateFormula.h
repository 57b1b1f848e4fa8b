// SPDX-License-Identifier: GPL-3.0-or-later
// A state formula (atoms under ! & |) compiled against the session's names:
// every atom is resolved once to what it reads (the robot's cell, an
// object's cell, a fact, an event or an input), so that evaluating it during
// a tick or over a whole grid touches no strings.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "interpreter/model/CellSet.h"

namespace btsynth::interp {

struct AtomRef {
  enum class Kind : uint8_t { True, False, RobotIn, ObjectIn, Fact, Event, Input };
  Kind kind = Kind::True;
  uint32_t id = 0;            // object, fact, event or input id
  CellSet cells;              // RobotIn / ObjectIn
  std::string text;           // as the language writes it, e.g. "at(O, T)"
  // The ground atom in normal form: a bare region `T` becomes at(ROBOT, T),
  // so that goals and effects unify on (predicate, args) alone.
  std::string predicate;
  std::vector<std::string> args;
  bool dependsOnCell() const { return kind == Kind::RobotIn; }
};

// What a formula is evaluated against.
struct WorldView {
  virtual ~WorldView() = default;
  virtual CellIndex robotCell() const = 0;
  virtual std::optional<CellIndex> objectCell(uint32_t object) const = 0;
  virtual bool fact(uint32_t id) const = 0;
  virtual bool event(uint32_t id) const = 0;
  virtual bool input(uint32_t id) const = 0;
};

class StateFormula {
 public:
  enum class Op : uint8_t { Atom, Not, And, Or };
  struct Node {
    Op op = Op::Atom;
    uint32_t a = 0, b = 0;    // kids (Not: a), or the atom index for Op::Atom
  };

  // Builders, used by the resolver (session/Resolve.cpp).
  uint32_t addAtom(AtomRef atom);
  uint32_t addNot(uint32_t a);
  uint32_t addAnd(uint32_t a, uint32_t b);
  uint32_t addOr(uint32_t a, uint32_t b);
  void setRoot(uint32_t r) { root_ = r; }

  bool eval(const WorldView& w) const { return evalNode(root_, w); }
  // Evaluates with `value(atom)` for each atom: for predictions and for
  // whole-grid evaluation, where a WorldView would be too narrow.
  template <class F> bool evalWith(F&& value) const {
    return nodes_.empty() ? true : evalWithNode(root_, value);
  }
  // Three-valued evaluation for a partial assignment: `value(atom)` says
  // True, False or Unknown; Unknown where the known atoms do not decide.
  // One pass over the nodes in order (kids come before their parents), so
  // shared sub-formulas cost once.
  enum class Tri : uint8_t { False, True, Unknown };
  template <class F> Tri evalPartial(F&& value) const {
    if (nodes_.empty()) return Tri::True;
    std::vector<Tri> v(nodes_.size());
    for (size_t i = 0; i < nodes_.size(); ++i) {
      const Node& node = nodes_[i];
      switch (node.op) {
        case Op::Atom: v[i] = value(atoms_[node.a]); break;
        case Op::Not: v[i] = v[node.a] == Tri::Unknown ? Tri::Unknown : (v[node.a] == Tri::True ? Tri::False : Tri::True); break;
        case Op::And:
          v[i] = (v[node.a] == Tri::False || v[node.b] == Tri::False) ? Tri::False
                 : (v[node.a] == Tri::True && v[node.b] == Tri::True) ? Tri::True : Tri::Unknown;
          break;
        case Op::Or:
          v[i] = (v[node.a] == Tri::True || v[node.b] == Tri::True) ? Tri::True
                 : (v[node.a] == Tri::False && v[node.b] == Tri::False) ? Tri::False : Tri::Unknown;
          break;
      }
    }
    return v[root_];
  }
  const std::vector<AtomRef>& atoms() const { return atoms_; }
  bool mentions(AtomRef::Kind k) const;
  bool empty() const { return nodes_.empty(); }
  std::string text;           // Spot form, for messages

  // The single positive atom when the formula is just `atom`; a goal that a
  // planner can back-chain on.
  const AtomRef* singleAtom() const;
  // The conjuncts of a top-level conjunction of literals (atom or !atom), or
  // nullopt when the formula has another shape.
  struct Lit { bool negated; const AtomRef* atom; };
  std::optional<std::vector<Lit>> asConjunctionOfLiterals() const;
  // The disjuncts when the formula is a disjunction (each a sub-formula).
  std::vector<StateFormula> disjuncts() const;

 private:
  bool evalNode(uint32_t n, const WorldView& w) const;
  template <class F> bool evalWithNode(uint32_t n, F& value) const {
    const Node& node = nodes_[n];
    switch (node.op) {
      case Op::Atom: return value(atoms_[node.a]);
      case Op::Not: return !evalWithNode(node.a, value);
      case Op::And: return evalWithNode(node.a, value) && evalWithNode(node.b, value);
      case Op::Or: return evalWithNode(node.a, value) || evalWithNode(node.b, value);
    }
    return false;
  }
  bool collectLits(uint32_t n, bool neg, std::vector<Lit>& out) const;
  void collectOr(uint32_t n, std::vector<uint32_t>& out) const;
  uint32_t copyInto(StateFormula& dst, uint32_t n) const;
  std::vector<Node> nodes_;
  std::vector<AtomRef> atoms_;
  uint32_t root_ = 0;
};

}  // namespace btsynth::interp
