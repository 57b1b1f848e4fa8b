// SPDX-License-Identifier: GPL-3.0-or-later
// A state formula (atoms under ! & |) compiled against the session's names:
// every atom is resolved once to what it reads (the robot's cell, an
// object's cell, a fact, an event or an input), so that evaluating it during
// a tick or over a whole grid touches no strings.
//
// The nodes form a DAG, not a tree: `a <-> b` is (a & b) | (!a & !b) with a
// and b built once and referenced twice, so that a chain of n `<->` stays
// linear in size. Everything that walks the nodes therefore visits a shared
// node once (evaluation runs bottom-up over the array, copies are memoized),
// or could take exponential time.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "interpreter/model/CellSet.h"
#include "interpreter/model/Term.h"

namespace btsynth::interp {

struct AtomRef {
  // AgentIn: at(B, p) of an environment agent; AgentMeets: meets(R, B), the
  // robot in the agent's cell; AgentNear: near(R, B), in it or a
  // neighbouring one (a king's move apart). Issue 12.
  enum class Kind : uint8_t { True, False, RobotIn, ObjectIn, Fact, Event, Input, AgentIn, AgentMeets, AgentNear };
  Kind kind = Kind::True;
  uint32_t id = 0;            // object, fact, event, input or agent (Model::agents) id
  CellSet cells;              // RobotIn / ObjectIn / AgentIn
  std::string text;           // as the language writes it, e.g. "at(O, T)"
  // The ground atom in normal form: a bare region `T` becomes at(ROBOT, T),
  // so that goals and effects unify on (predicate, args) alone.
  std::string predicate;
  std::vector<Term> args;
  bool dependsOnCell() const { return kind == Kind::RobotIn || kind == Kind::AgentMeets || kind == Kind::AgentNear; }
  bool readsAgent() const { return kind == Kind::AgentIn || kind == Kind::AgentMeets || kind == Kind::AgentNear; }
};

// What a formula is evaluated against.
struct WorldView {
  virtual ~WorldView() = default;
  virtual CellIndex robotCell() const = 0;
  virtual std::optional<CellIndex> objectCell(uint32_t object) const = 0;
  virtual bool fact(uint32_t id) const = 0;
  virtual bool event(uint32_t id) const = 0;
  virtual bool input(uint32_t id) const = 0;
  // An environment agent's cell (Model::agents[agent]); none in a view without agents.
  virtual std::optional<CellIndex> agentCell(uint32_t) const { return std::nullopt; }
  // The grid's columns, for near(R, B).
  virtual int32_t gridColumns() const { return 1; }
};

// near(R, B): robot cell r and agent cell a a king's move apart (or one cell).
inline bool cellsNear(CellIndex r, CellIndex a, int32_t cols) {
  const int64_t dr = int64_t(r / uint32_t(cols)) - int64_t(a / uint32_t(cols));
  const int64_t dc = int64_t(r % uint32_t(cols)) - int64_t(a % uint32_t(cols));
  return dr >= -1 && dr <= 1 && dc >= -1 && dc <= 1;
}

class StateFormula {
 public:
  enum class Op : uint8_t { Atom, Not, And, Or };
  struct Node {
    Op op = Op::Atom;
    uint32_t a = 0, b = 0;    // kids (Not: a), or the atom index for Op::Atom
  };

  // Builders, used by the resolver (model/Resolver.cpp). A kid is a node
  // built before, so every node comes after its kids in the array; a kid
  // may be passed to more than one builder (shared).
  uint32_t addAtom(AtomRef atom);
  uint32_t addNot(uint32_t a);
  uint32_t addAnd(uint32_t a, uint32_t b);
  uint32_t addOr(uint32_t a, uint32_t b);
  void setRoot(uint32_t r) { root_ = r; }

  bool eval(const WorldView& w) const;
  // Whether it may hold in w for some values of the inputs (w's own are not
  // read): three-valued, so true unless the other atoms rule it out — what
  // a check must assume of a q the environment can raise at any time.
  bool mayHoldForSomeInputs(const WorldView& w) const;
  // Evaluates with `value(atom)` for each atom: for predictions and for
  // whole-grid evaluation, where a WorldView would be too narrow. One pass
  // over the array, kids before parents: each shared node is evaluated
  // once, and no recursion (a long chain of `&` is as deep as it is long).
  // Without short-circuiting, so every atom is read; value() has no effects.
  template <class F> bool evalWith(F&& value) const {
    if (nodes_.empty()) return true;
    uint8_t small[64];
    std::vector<uint8_t> large;
    uint8_t* v = small;
    if (root_ >= sizeof small) {
      large.resize(size_t{root_} + 1);
      v = large.data();
    }
    for (uint32_t i = 0; i <= root_; ++i) {
      const Node& node = nodes_[i];
      switch (node.op) {
        case Op::Atom: v[i] = value(atoms_[node.a]); break;
        case Op::Not: v[i] = !v[node.a]; break;
        case Op::And: v[i] = v[node.a] && v[node.b]; break;
        case Op::Or: v[i] = v[node.a] || v[node.b]; break;
      }
    }
    return v[root_];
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
  // Whether an atom of kind k occurs under an odd number of negations.
  bool mentionsNegated(AtomRef::Kind k) const;
  bool empty() const { return nodes_.empty(); }
  // Nodes in the array, shared ones once: linear in the formula's source.
  size_t nodeCount() const { return nodes_.size(); }
  std::string text;           // Spot form, for messages and condition labels

  // The single positive atom when the formula is just `atom`; a goal that a
  // planner can back-chain on.
  const AtomRef* singleAtom() const;
  // The conjuncts of a top-level conjunction of literals (atom or !atom), or
  // nullopt when the formula has another shape.
  struct Lit { bool negated; const AtomRef* atom; };
  std::optional<std::vector<Lit>> asConjunctionOfLiterals() const;
  // The disjuncts when the formula is a disjunction (each a sub-formula,
  // its text printed from its nodes, e.g. "a & b").
  std::vector<StateFormula> disjuncts() const;
  // `a & b` as one formula (an empty formula is true).
  static StateFormula both(const StateFormula& a, const StateFormula& b);
  // `!a` as one formula (of the empty formula, true: false).
  static StateFormula negation(const StateFormula& a);
  // The formula's structure as a string: each reachable node once, in
  // post-order, with its op and its kids' numbers in that order, and each
  // atom's identity (kind, id, cells), not its text. Two formulas with the
  // same key evaluate alike; `a & b` and `c & d` never share one, whatever
  // their labels say (a planner's conditions are deduplicated by it).
  std::string key() const;
  // Spot form printed from the nodes (shared sub-formulas in full), cut
  // after about `limit` characters with "...": a DAG can print
  // exponentially long.
  std::string print(size_t limit = kPrintLimit) const;
  static constexpr size_t kPrintLimit = 200;

 private:
  bool collectLits(uint32_t n, bool neg, std::vector<Lit>& out, std::vector<bool>& seen) const;
  void collectOr(uint32_t n, std::vector<uint32_t>& out, std::vector<bool>& seen) const;
  uint32_t copyInto(StateFormula& dst, uint32_t n, std::vector<uint32_t>& copied) const;
  void printNode(uint32_t n, size_t limit, std::string& out) const;
  std::vector<Node> nodes_;
  std::vector<AtomRef> atoms_;
  uint32_t root_ = 0;
};

}  // namespace btsynth::interp
