// SPDX-License-Identifier: GPL-3.0-or-later
#include <gtest/gtest.h>

#include "LangTestUtil.h"

namespace btsynth::lang {
namespace {

using namespace test;

TEST(Formula, Atoms) {
  EXPECT_EQ(treeOf("RZ1"), "RZ1");
  EXPECT_EQ(treeOf("at(R, p)"), "at(R,p)");          // R is a name inside an argument list
  EXPECT_EQ(treeOf("at(G, F)"), "at(G,F)");
  EXPECT_EQ(treeOf("at(O, (2,3))"), "at(O,(2,3))");
  EXPECT_EQ(treeOf("reset()"), "reset()");
  EXPECT_EQ(treeOf("\"R\""), "R");                   // Spot's quoted atom
  EXPECT_EQ(treeOf("\"G\"(x)"), "G(x)");
  EXPECT_EQ(treeOf("true"), "true");
  EXPECT_EQ(treeOf("false"), "false");
  EXPECT_EQ(treeOf("Fa"), "Fa");                     // not F: one word
  EXPECT_EQ(treeOf("GFX1"), "GFX1");
}

TEST(Formula, UnarySpellings) {
  for (const char* g : {"G a", "[] a", "□ a", "[]a", "□a"}) EXPECT_EQ(treeOf(g), "(G a)") << g;
  for (const char* f : {"F a", "<> a", "◇ a", "<>a"}) EXPECT_EQ(treeOf(f), "(F a)") << f;
  for (const char* x : {"X a", "○ a", "○a"}) EXPECT_EQ(treeOf(x), "(X a)") << x;
  for (const char* n : {"!a", "! a", "¬a", "¬ a"}) EXPECT_EQ(treeOf(n), "(! a)") << n;
  EXPECT_EQ(treeOf("GF a"), "(G (F a))");
  EXPECT_EQ(treeOf("G F a"), "(G (F a))");
  EXPECT_EQ(treeOf("FG a"), "(F (G a))");
  EXPECT_EQ(treeOf("XX a"), "(X (X a))");
  EXPECT_EQ(treeOf("G(a)"), "(G a)");                // G is an operator, even before '('
  EXPECT_EQ(treeOf("G!a"), "(G (! a))");
  EXPECT_EQ(treeOf("[]<> a"), "(G (F a))");
}

TEST(Formula, BinarySpellings) {
  for (const char* s : {"a & b", "a && b", "a ∧ b", "a&b"}) EXPECT_EQ(treeOf(s), "(& a b)") << s;
  for (const char* s : {"a | b", "a || b", "a ∨ b"}) EXPECT_EQ(treeOf(s), "(| a b)") << s;
  for (const char* s : {"a -> b", "a → b"}) EXPECT_EQ(treeOf(s), "(-> a b)") << s;
  for (const char* s : {"a <-> b", "a ↔ b"}) EXPECT_EQ(treeOf(s), "(<-> a b)") << s;
  EXPECT_EQ(treeOf("a U b"), "(U a b)");
  EXPECT_EQ(treeOf("a R b"), "(R a b)");
  EXPECT_EQ(treeOf("a W b"), "(W a b)");
}

TEST(Formula, Precedence) {
  EXPECT_EQ(treeOf("a | b & c"), "(| a (& b c))");
  EXPECT_EQ(treeOf("a & b | c"), "(| (& a b) c)");
  EXPECT_EQ(treeOf("a -> b | c"), "(-> a (| b c))");
  EXPECT_EQ(treeOf("a <-> b -> c"), "(<-> a (-> b c))");
  EXPECT_EQ(treeOf("a -> b <-> c"), "(<-> (-> a b) c)");
  EXPECT_EQ(treeOf("a & b U c"), "(& a (U b c))");
  EXPECT_EQ(treeOf("a U b & c"), "(& (U a b) c)");
  EXPECT_EQ(treeOf("!a U b"), "(U (! a) b)");
  EXPECT_EQ(treeOf("F a U b"), "(U (F a) b)");
  EXPECT_EQ(treeOf("G a & F b"), "(& (G a) (F b))");
  EXPECT_EQ(treeOf("!a & b"), "(& (! a) b)");
  EXPECT_EQ(treeOf("!(a & b)"), "(! (& a b))");
}

TEST(Formula, Associativity) {
  EXPECT_EQ(treeOf("a & b & c"), "(& (& a b) c)");
  EXPECT_EQ(treeOf("a | b | c"), "(| (| a b) c)");
  EXPECT_EQ(treeOf("a -> b -> c"), "(-> a (-> b c))");
  EXPECT_EQ(treeOf("a <-> b <-> c"), "(<-> a (<-> b c))");
  EXPECT_EQ(treeOf("a U b U c"), "(U a (U b c))");
  EXPECT_EQ(treeOf("a U b R c W d"), "(U a (R b (W c d)))");
}

TEST(Formula, Ranges) {
  FormulaPtr f = formulaOf("G (alarm -> F at(R, base))");
  ASSERT_TRUE(f);
  EXPECT_EQ(f->range, rangeOf(1, 1, 26));
  EXPECT_EQ(f->opRange, rangeOf(1, 1, 1));
  const Formula& imp = *f->kids[0];
  EXPECT_EQ(imp.range, rangeOf(1, 3, 26));           // the parentheses belong to it
  EXPECT_EQ(imp.opRange, rangeOf(1, 10, 11));
  const Formula& fin = *imp.kids[1];
  EXPECT_EQ(fin.range, rangeOf(1, 13, 25));
  EXPECT_EQ(fin.kids[0]->atom.range, rangeOf(1, 15, 25));
  EXPECT_EQ(fin.kids[0]->opRange, rangeOf(1, 15, 16));   // an atom's: its name

  // "GF": one operator per letter.
  f = formulaOf("GF p");
  EXPECT_EQ(f->opRange, rangeOf(1, 1, 1));
  EXPECT_EQ(f->kids[0]->opRange, rangeOf(1, 2, 2));
  EXPECT_EQ(f->kids[0]->range, rangeOf(1, 2, 4));
}

TEST(Formula, ParseFormulaErrors) {
  auto error = [](const std::string& text) {
    SourceBuffer source("f", text);
    FormulaParseResult r = parseFormula(source);
    EXPECT_FALSE(r.formula) << text;
    return r.diagnostics.size() == 1 ? r.diagnostics[0].message : "<" + std::to_string(r.diagnostics.size()) + " diagnostics>";
  };
  EXPECT_EQ(error(""), "expected a formula");
  EXPECT_EQ(error("a &"), "expected a formula after '&'");
  EXPECT_EQ(error("G"), "expected a formula after 'G'");
  EXPECT_EQ(error("U a"), "expected a formula");
  EXPECT_EQ(error("a U"), "expected a formula after 'U'");
  EXPECT_EQ(error("(a"), "expected ')'");
  EXPECT_EQ(error("a)"), "unmatched ')'");
  EXPECT_EQ(error("a b"), "expected an operator before 'b'");
  EXPECT_EQ(error("a & 3"), "expected a formula after '&'");
  EXPECT_EQ(error("a $ b"), "unexpected character '$'");
  EXPECT_EQ(error("\"\""), "an atom needs a name");
}

TEST(Formula, MultiLineFormulaForParseFormula) {
  EXPECT_EQ(treeOf("G a\n& F b"), "(& (G a) (F b))");
}

TEST(SpotString, Examples) {
  auto spot = [](const std::string& text) {
    FormulaPtr f = formulaOf(text);
    return f ? toSpotString(*f) : "<error>";
  };
  EXPECT_EQ(spot("G !RZ1 & G !RZ2 & F at(O, T)"), "G !RZ1 & G !RZ2 & F at(O, T)");
  EXPECT_EQ(spot("[]¬RZ1 ∧ □ !RZ2 ∧ ◇at(O,T)"), "G !RZ1 & G !RZ2 & F at(O, T)");
  EXPECT_EQ(spot("G (alarm -> F at(R, base))"), "G (alarm -> F at(R, base))");
  EXPECT_EQ(spot("G(alarm→F at(R,base))"), "G (alarm -> F at(R, base))");
  EXPECT_EQ(spot("G F image(p1)"), "GF image(p1)");
  EXPECT_EQ(spot("GF image(p1) & GF image(p2)"), "GF image(p1) & GF image(p2)");
  EXPECT_EQ(spot("F G a"), "F G a");
  EXPECT_EQ(spot("G (F (a))"), "GF a");
  EXPECT_EQ(spot("((a))"), "a");
  EXPECT_EQ(spot("!(a & b)"), "!(a & b)");
  EXPECT_EQ(spot("!!a"), "!!a");
  EXPECT_EQ(spot("! G a"), "!G a");
  EXPECT_EQ(spot("G (a & b)"), "G (a & b)");
  EXPECT_EQ(spot("(a | b) & c"), "(a | b) & c");
  EXPECT_EQ(spot("a | b & c"), "a | b & c");
  EXPECT_EQ(spot("a & (b & c)"), "a & (b & c)");
  EXPECT_EQ(spot("(a & b) & c"), "a & b & c");
  EXPECT_EQ(spot("(a -> b) -> c"), "(a -> b) -> c");
  EXPECT_EQ(spot("a -> (b -> c)"), "a -> b -> c");
  EXPECT_EQ(spot("(a U b) U c"), "(a U b) U c");
  EXPECT_EQ(spot("a U (b U c)"), "a U b U c");
  EXPECT_EQ(spot("(F a) U b"), "F a U b");
  EXPECT_EQ(spot("F (a U b)"), "F (a U b)");
  EXPECT_EQ(spot("X (a R b) W c"), "X (a R b) W c");
  // Spot puts '->' and '<->' on one level: the bracket keeps the meaning.
  EXPECT_EQ(spot("a -> b <-> c"), "(a -> b) <-> c");
  EXPECT_EQ(spot("a <-> (b -> c)"), "a <-> (b -> c)");
  EXPECT_EQ(spot("(a <-> b) -> c"), "(a <-> b) -> c");
  EXPECT_EQ(spot("true & !false"), "true & !false");
  EXPECT_EQ(spot("at(R, (3,4))"), "at(R, (3,4))");
  EXPECT_EQ(spot("f()"), "f()");
  // Atoms that would read as operators are quoted, Spot-style.
  EXPECT_EQ(spot("F \"R\""), "F \"R\"");
  EXPECT_EQ(spot("\"GF\" & \"true\""), "\"GF\" & \"true\"");
  EXPECT_EQ(spot("\"a b\" | \"q\\\"\""), "\"a b\" | \"q\\\"\"");
}

TEST(SpotString, RoundTripsStructurally) {
  for (const char* text : {
           "G !RZ1 & G !RZ2 & F at(O, T)",
           "G !RZ1 & G !RZ2 & GF image(p1) & GF image(p2) & GF image(p3)",
           "G (alarm -> F at(R, base)) & G (a -> X !b) & G (a -> G c)",
           "a -> b <-> c", "a <-> b <-> c", "(a <-> b) <-> c", "a -> b -> c", "(a -> b) -> c",
           "a & (b & c)", "a | (b | c)", "(a | b) & (c | d)", "!(a -> b)", "X X F G a",
           "a U b R c W d", "((a U b) R c) W d", "F (a U b) & G (c W d)", "!G F a",
           "G F G F a", "\"R\" U \"W\"", "at(R, (1,2)) -> \"F\"(x)", "true <-> false",
           "¬(a ∨ b) ↔ ◇○□c", "G (F a)", "(G F a) U (F G b)", "!(a U b)", "(!a) U b",
       }) {
    FormulaPtr f = formulaOf(text);
    ASSERT_TRUE(f) << text;
    std::string once = toSpotString(*f);
    FormulaPtr g = formulaOf(once);
    ASSERT_TRUE(g) << once;
    EXPECT_EQ(sexpr(*g), sexpr(*f)) << text << " -> " << once;
    EXPECT_EQ(toSpotString(*g), once) << text;
  }
}

}  // namespace
}  // namespace btsynth::lang
