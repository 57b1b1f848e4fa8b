// SPDX-License-Identifier: GPL-3.0-or-later
#include <gtest/gtest.h>

#include "LangTestUtil.h"
#include "lang/Classifier.h"

namespace btsynth::lang {
namespace {

using namespace test;

const char* kForms =
    "supported forms: G s, G (q -> X s), G (q -> G s), F s, G F s, G (q -> F s), "
    "where s and q are state formulas";

// "kind: trigger => body" for each conjunct.
std::string classes(const std::string& text) {
  FormulaPtr f = formulaOf(text);
  if (!f) return "<parse error>";
  auto r = classifyMission(*f);
  if (auto* d = std::get_if<Diagnostic>(&r)) return "error: " + d->message;
  std::string out;
  for (const Conjunct& c : std::get<ClassifiedMission>(r).conjuncts) {
    if (!out.empty()) out += "; ";
    out += conjunctKindName(c.kind);
    out += ": ";
    if (c.trigger) out += toSpotString(*c.trigger) + " => ";
    out += toSpotString(*c.body);
    EXPECT_TRUE(c.source) << text;
  }
  return out;
}

Diagnostic errorFor(const std::string& text) {
  FormulaPtr f = formulaOf(text);
  EXPECT_TRUE(f) << text;
  if (!f) return {};
  auto r = classifyMission(*f);
  EXPECT_TRUE(std::holds_alternative<Diagnostic>(r)) << text;
  return std::holds_alternative<Diagnostic>(r) ? std::get<Diagnostic>(r) : Diagnostic{};
}

TEST(Classifier, KindNames) {
  EXPECT_STREQ(conjunctKindName(ConjunctKind::Safety), "safety");
  EXPECT_STREQ(conjunctKindName(ConjunctKind::NextResponse), "response");
  EXPECT_STREQ(conjunctKindName(ConjunctKind::PersistResponse), "persistence");
  EXPECT_STREQ(conjunctKindName(ConjunctKind::Reach), "reachability");
  EXPECT_STREQ(conjunctKindName(ConjunctKind::Recur), "recurrence");
  EXPECT_STREQ(conjunctKindName(ConjunctKind::Reaction), "reaction");
}

TEST(Classifier, EachForm) {
  EXPECT_EQ(classes("G !RZ1"), "safety: !RZ1");
  EXPECT_EQ(classes("G (a | !b & c)"), "safety: a | !b & c");
  EXPECT_EQ(classes("G (q -> s)"), "safety: q -> s");   // both state: plain safety
  EXPECT_EQ(classes("G (q -> X s)"), "response: q => s");
  EXPECT_EQ(classes("G (q -> G s)"), "persistence: q => s");
  EXPECT_EQ(classes("F at(O, T)"), "reachability: at(O, T)");
  EXPECT_EQ(classes("GF image(p1)"), "recurrence: image(p1)");
  EXPECT_EQ(classes("G F (a & b)"), "recurrence: a & b");
  EXPECT_EQ(classes("G (alarm -> F at(R, base))"), "reaction: alarm => at(R, base)");
  EXPECT_EQ(classes("G (a & b -> F (c | d))"), "reaction: a & b => c | d");
  EXPECT_EQ(classes("F true"), "reachability: true");
}

TEST(Classifier, ConjunctionsFlattenInSourceOrder) {
  EXPECT_EQ(classes("G !RZ1 & G !RZ2 & F at(O, T)"),
            "safety: !RZ1; safety: !RZ2; reachability: at(O, T)");
  EXPECT_EQ(classes("G a & (F b & (GF c & G (d -> X e)))"),
            "safety: a; reachability: b; recurrence: c; response: d => e");
  FormulaPtr f = formulaOf("G a & F b");
  auto r = std::get<ClassifiedMission>(classifyMission(*f));
  ASSERT_EQ(r.conjuncts.size(), 2u);
  EXPECT_EQ(toSpotString(*r.conjuncts[1].source), "F b");
  EXPECT_EQ(r.conjuncts[1].source->range, rangeOf(1, 7, 9));
  EXPECT_FALSE(r.conjuncts[0].trigger);
}

TEST(Classifier, StateFormulas) {
  EXPECT_TRUE(isStateFormula(*formulaOf("a & !b | (c -> d) <-> true")));
  EXPECT_FALSE(isStateFormula(*formulaOf("a & X b")));
  EXPECT_FALSE(isStateFormula(*formulaOf("a U b")));
  EXPECT_FALSE(isStateFormula(*formulaOf("!(a -> F b)")));
}

struct Rejected {
  const char* formula;
  const char* message;
  uint32_t col;   // of the offending operator
};

TEST(Classifier, RejectedFormsNameTheOperator) {
  const Rejected cases[] = {
      {"F G p", "'F G p' is outside the supported fragment: 'G' under 'F' is not allowed", 3},
      {"p U q", "'p U q' is outside the supported fragment: 'U' at the top level is not allowed", 3},
      {"p R q", "'p R q' is outside the supported fragment: 'R' at the top level is not allowed", 3},
      {"p W q", "'p W q' is outside the supported fragment: 'W' at the top level is not allowed", 3},
      {"G a | F b", "'G a | F b' is outside the supported fragment: '|' at the top level is not allowed", 5},
      {"X p", "'X p' is outside the supported fragment: 'X' at the top level is not allowed", 1},
      {"!F p", "'!F p' is outside the supported fragment: '!' at the top level is not allowed", 1},
      {"F a -> G b", "'F a -> G b' is outside the supported fragment: '->' at the top level is not allowed", 5},
      {"p", "'p' is outside the supported fragment: a state formula needs 'G' or 'F' in front", 1},
      {"G a & p & F b", "'p' is outside the supported fragment: a state formula needs 'G' or 'F' in front", 7},
      {"G (p U q)", "'G (p U q)' is outside the supported fragment: 'U' under 'G' is not allowed", 6},
      {"G X p", "'G X p' is outside the supported fragment: 'X' under 'G' is not allowed", 3},
      {"G G p", "'G G p' is outside the supported fragment: 'G' under 'G' is not allowed", 3},
      {"G (a & F b)", "'G (a & F b)' is outside the supported fragment: 'F' under '&' is not allowed", 8},
      {"GF G p", "'GF G p' is outside the supported fragment: 'G' under 'F' is not allowed", 4},
      {"G (a -> F G b)", "'G (a -> F G b)' is outside the supported fragment: 'G' under 'F' is not allowed", 11},
      {"G (a -> X F b)", "'G (a -> X F b)' is outside the supported fragment: 'F' under 'X' is not allowed", 11},
      {"G (F a -> b)", "'G (F a -> b)' is outside the supported fragment: 'F' on the left of '->' is not allowed", 4},
      {"G (a -> (b U c))", "'G (a -> b U c)' is outside the supported fragment: 'U' under '->' is not allowed", 12},
      {"G (a -> b & F c)", "'G (a -> b & F c)' is outside the supported fragment: 'F' under '&' is not allowed", 13},
      {"G (a <-> F b)", "'G (a <-> F b)' is outside the supported fragment: 'F' under '<->' is not allowed", 10},
      {"F (a & X b)", "'F (a & X b)' is outside the supported fragment: 'X' under '&' is not allowed", 8},
  };
  for (const Rejected& c : cases) {
    Diagnostic d = errorFor(c.formula);
    EXPECT_EQ(d.message, c.message) << c.formula;
    EXPECT_EQ(d.range.begin, (SourceLoc{1, c.col})) << c.formula;
    EXPECT_EQ(d.severity, Severity::Error);
    ASSERT_EQ(d.notes.size(), 1u) << c.formula;
    EXPECT_EQ(d.notes[0].message, kForms);
    EXPECT_FALSE(d.notes[0].range.begin.valid());
  }
}

TEST(Classifier, FirstBadConjunctWins) {
  Diagnostic d = errorFor("G a & F G b & p U q");
  EXPECT_EQ(d.message, "'F G b' is outside the supported fragment: 'G' under 'F' is not allowed");
}

TEST(Classifier, RenderedWithTheMission) {
  Parsed p = parseText("mission m: G !a & F G p\n");
  ASSERT_EQ(p.result.statements.size(), 1u);
  const auto& m = std::get<MissionStmt>(p.result.statements[0].body);
  auto r = classifyMission(*m.formula);
  ASSERT_TRUE(std::holds_alternative<Diagnostic>(r));
  EXPECT_EQ(formatDiagnostic(std::get<Diagnostic>(r), p.source),
            "t.bts:1:21: error: 'F G p' is outside the supported fragment: 'G' under 'F' is not "
            "allowed\n"
            "mission m: G !a & F G p\n" +
                std::string(20, ' ') + "^\n" +
                "t.bts: note: " +
                std::string(kForms) + "\n");
}

}  // namespace
}  // namespace btsynth::lang
