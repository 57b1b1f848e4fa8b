// SPDX-License-Identifier: GPL-3.0-or-later
// Sorts a mission formula into the F-LTL forms of docs/language.md. The
// formula is a conjunction; each conjunct must be one of
//   G s | G (q -> X s) | G (q -> G s) | F s | G F s | G (q -> F s)
// with s, q state formulas (atoms under ! & | -> <-> and constants).
#pragma once

#include <variant>
#include <vector>

#include "lang/Ast.h"
#include "lang/Diagnostic.h"

namespace btsynth::lang {

enum class ConjunctKind {
  Safety,           // G s
  NextResponse,     // G (q -> X s)
  PersistResponse,  // G (q -> G s)
  Reach,            // F s
  Recur,            // G F s
  Reaction,         // G (q -> F s)
};

const char* conjunctKindName(ConjunctKind k);   // "safety", "response", ...

struct Conjunct {
  ConjunctKind kind = ConjunctKind::Safety;
  FormulaPtr trigger;    // q for the three response forms, else null
  FormulaPtr body;       // s
  FormulaPtr source;     // the conjunct as written
};

struct ClassifiedMission {
  std::vector<Conjunct> conjuncts;   // in source order
};

// True when `f` has no temporal operator.
bool isStateFormula(const Formula& f);

// Either the classified conjuncts or one error that names the offending
// sub-formula and operator and lists the supported forms (as a note).
std::variant<ClassifiedMission, Diagnostic> classifyMission(const Formula& f);

}  // namespace btsynth::lang
