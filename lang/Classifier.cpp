// SPDX-License-Identifier: GPL-3.0-or-later
#include "lang/Classifier.h"

#include <cassert>

namespace btsynth::lang {

const char* conjunctKindName(ConjunctKind k) {
  switch (k) {
    case ConjunctKind::Safety: return "safety";
    case ConjunctKind::NextResponse: return "response";
    case ConjunctKind::PersistResponse: return "persistence";
    case ConjunctKind::Reach: return "reachability";
    case ConjunctKind::Recur: return "recurrence";
    case ConjunctKind::Reaction: return "reaction";
  }
  return "?";
}

namespace {

bool isTemporal(FormulaOp op) {
  switch (op) {
    case FormulaOp::Next:
    case FormulaOp::Finally:
    case FormulaOp::Globally:
    case FormulaOp::Until:
    case FormulaOp::Release:
    case FormulaOp::WeakUntil:
      return true;
    default:
      return false;
  }
}

const char* opName(FormulaOp op) {
  switch (op) {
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
    case FormulaOp::True: return "true";
    case FormulaOp::False: return "false";
    case FormulaOp::Atom: return "atom";
  }
  return "?";
}

std::string quoted(FormulaOp op) { return std::string("'") + opName(op) + "'"; }

struct Found {
  const Formula* node = nullptr;
  const Formula* parent = nullptr;
};

// The first temporal operator in `f` (leftmost, outermost) and the node
// directly above it (`parent` for `f` itself). Iterative: the tree may be
// thousands deep.
Found firstTemporal(const Formula& f, const Formula* parent = nullptr) {
  std::vector<Found> stack{{&f, parent}};
  while (!stack.empty()) {
    Found at = stack.back();
    stack.pop_back();
    if (isTemporal(at.node->op)) return at;
    for (size_t i = at.node->kids.size(); i-- > 0;)
      stack.push_back({at.node->kids[i].get(), at.node});
  }
  return {};
}

constexpr const char* kSupportedForms =
    "supported forms: G s, G (q -> X s), G (q -> G s), F s, G F s, G (q -> F s), "
    "where s and q are state formulas";

Diagnostic outside(const Formula& conjunct, SourceRange at, const std::string& reason) {
  Diagnostic d = Diagnostic::error(
      at, "'" + toSpotString(conjunct) + "' is outside the supported fragment: " + reason);
  d.withNote({}, kSupportedForms);
  return d;
}

// Below `holder` (a temporal operator, or the '->' of a response form)
// stands a temporal operator where only a state formula may.
Diagnostic nested(const Formula& conjunct, const Formula& holder) {
  for (const FormulaPtr& kid : holder.kids) {
    Found t = firstTemporal(*kid, &holder);
    if (t.node)
      return outside(conjunct, t.node->opRange,
                     quoted(t.node->op) + " under " + quoted(t.parent->op) + " is not allowed");
  }
  assert(false && "nested() called on a state formula");
  return outside(conjunct, holder.opRange, "unsupported formula");
}

std::variant<Conjunct, Diagnostic> classifyConjunct(const FormulaPtr& c) {
  Conjunct out;
  out.source = c;
  const Formula& f = *c;
  if (isStateFormula(f))
    return outside(f, f.range, "a state formula needs 'G' or 'F' in front");

  if (f.op == FormulaOp::Finally) {
    const FormulaPtr& s = f.kids[0];
    if (!isStateFormula(*s)) return nested(f, f);
    out.kind = ConjunctKind::Reach;
    out.body = s;
    return out;
  }
  if (f.op != FormulaOp::Globally)
    return outside(f, f.opRange, quoted(f.op) + " at the top level is not allowed");

  const FormulaPtr& k = f.kids[0];
  // G s; this includes G (q -> s) with q and s state formulas.
  if (isStateFormula(*k)) {
    out.kind = ConjunctKind::Safety;
    out.body = k;
    return out;
  }
  if (k->op == FormulaOp::Finally) {
    if (!isStateFormula(*k->kids[0])) return nested(f, *k);
    out.kind = ConjunctKind::Recur;
    out.body = k->kids[0];
    return out;
  }
  if (k->op != FormulaOp::Implies) return nested(f, f);

  const FormulaPtr& q = k->kids[0];
  const FormulaPtr& r = k->kids[1];
  if (!isStateFormula(*q)) {
    Found t = firstTemporal(*q, k.get());
    return outside(f, t.node->opRange, quoted(t.node->op) + " on the left of '->' is not allowed");
  }
  ConjunctKind kind;
  switch (r->op) {
    case FormulaOp::Next: kind = ConjunctKind::NextResponse; break;
    case FormulaOp::Globally: kind = ConjunctKind::PersistResponse; break;
    case FormulaOp::Finally: kind = ConjunctKind::Reaction; break;
    default: return nested(f, *k);
  }
  if (!isStateFormula(*r->kids[0])) return nested(f, *r);
  out.kind = kind;
  out.trigger = q;
  out.body = r->kids[0];
  return out;
}

}  // namespace

bool isStateFormula(const Formula& f) { return firstTemporal(f).node == nullptr; }

std::variant<ClassifiedMission, Diagnostic> classifyMission(const Formula& f) {
  // Flatten the top-level conjunction, keeping source order.
  std::vector<FormulaPtr> conjuncts;
  std::vector<FormulaPtr> stack{std::make_shared<const Formula>(f)};
  while (!stack.empty()) {
    FormulaPtr n = stack.back();
    stack.pop_back();
    if (n->op == FormulaOp::And) {
      stack.push_back(n->kids[1]);
      stack.push_back(n->kids[0]);
    } else {
      conjuncts.push_back(n);
    }
  }
  ClassifiedMission mission;
  for (const FormulaPtr& c : conjuncts) {
    auto r = classifyConjunct(c);
    if (auto* d = std::get_if<Diagnostic>(&r)) return std::move(*d);
    mission.conjuncts.push_back(std::get<Conjunct>(std::move(r)));
  }
  return mission;
}

}  // namespace btsynth::lang
