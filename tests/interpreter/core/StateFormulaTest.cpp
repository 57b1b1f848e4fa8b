// SPDX-License-Identifier: GPL-3.0-or-later
// Resolved state formulas as DAGs: `a <-> b` references its operands twice
// instead of building them twice, so a chain of `<->` stays linear in size,
// and everything that walks the nodes (evaluation, literals, disjuncts,
// copies, keys, printing) stays linear on shared nodes and agrees with the
// formula's meaning. The structural key tells apart what the text may not.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "interpreter/model/Resolver.h"
#include "lang/Parser.h"
#include "lang/Source.h"

namespace btsynth::interp::test {
namespace {

// A 3 by 3 grid, region T = (1,1), the robot R at (2,2), and the facts
// a, b, c, d, a1 ... a10.
struct Names {
  Model model;
  Symbols symbols;
  Names() {
    model.hasWorld = true;
    model.grid.rows = 3;
    model.grid.cols = 3;
    model.regions.emplace("T", Region{"T", CellSet::single(0)});
    model.robot = Robot{"R", 4, 0.3, 1.0};
    for (const char* f : {"a", "b", "c", "d"}) model.initialFacts.insert(f);
    for (int i = 1; i <= 10; ++i) model.initialFacts.insert("a" + std::to_string(i));
  }
  StateFormula resolve(const std::string& text) {
    lang::SourceBuffer src("<test>", text);
    auto parsed = lang::parseFormula(src);
    EXPECT_TRUE(parsed.formula) << text;
    if (!parsed.formula) return {};
    auto r = Resolver(model, symbols).stateFormula(*parsed.formula);
    EXPECT_TRUE(std::holds_alternative<StateFormula>(r)) << text;
    if (!std::holds_alternative<StateFormula>(r)) return {};
    return std::get<StateFormula>(std::move(r));
  }
};

// "x <-> x <-> ... <-> x", n operands.
std::string chain(const std::string& x, int n) {
  std::string s = x;
  for (int i = 1; i < n; ++i) s += " <-> " + x;
  return s;
}

// The robot at one cell, no objects, facts from a set of ids.
struct View : WorldView {
  CellIndex cell = 0;
  CellIndex robotCell() const override { return cell; }
  std::optional<CellIndex> objectCell(uint32_t) const override { return std::nullopt; }
  bool fact(uint32_t) const override { return false; }
  bool event(uint32_t) const override { return false; }
  bool input(uint32_t) const override { return false; }
};

// Issue 11: the 23 operands of `G (T <-> ... <-> T)` once resolved to
// millions of nodes (23 s and 3.2 GB). Each `<->` now adds five nodes on
// top of its operands: a & b, !a, !b, !a & !b and the disjunction.
TEST(StateFormula, IffChainIsLinear) {
  Names n;
  for (int k : {2, 3, 12, 23, 46, 400}) {
    StateFormula f = n.resolve(chain("T", k));
    // ASSERT: were the resolver exponential again, the larger chains after
    // a failing one would not finish.
    ASSERT_EQ(f.nodeCount(), size_t(6 * k - 5)) << k << " operands";
    EXPECT_EQ(f.atoms().size(), size_t(k)) << "each operand resolved once";
  }
}

// A right-nested chain of `<->` over T is T for an odd number of operands
// and true for an even one: the shared nodes evaluate like the tree would.
TEST(StateFormula, IffChainOverOneAtomEvaluates) {
  Names n;
  View inT, outside;
  inT.cell = 0;
  outside.cell = 4;
  for (int k : {22, 23}) {
    StateFormula f = n.resolve(chain("T", k));
    EXPECT_TRUE(f.eval(inT)) << k;
    EXPECT_EQ(f.eval(outside), k % 2 == 0) << k;
  }
}

// a1 <-> ... <-> a10 holds exactly when an even number of them is false,
// for each of the 1024 valuations.
TEST(StateFormula, IffChainIsParity) {
  Names n;
  std::string text = "a1";
  for (int i = 2; i <= 10; ++i) text += " <-> a" + std::to_string(i);
  StateFormula f = n.resolve(text);
  ASSERT_EQ(f.atoms().size(), 10u);
  for (uint32_t v = 0; v < 1024; ++v) {
    int falses = 0;
    for (int i = 0; i < 10; ++i) falses += !((v >> i) & 1);
    const bool got = f.evalWith([&](const AtomRef& a) {
      const int i = std::stoi(a.text.substr(1)) - 1;
      return bool((v >> i) & 1);
    });
    EXPECT_EQ(got, falses % 2 == 0) << v;
  }
}

// The disjuncts of a long chain are copies that keep the sharing (not
// exponential), with a printed text cut to a bounded length, and together
// they evaluate like the whole.
TEST(StateFormula, DisjunctsOfAChainKeepTheSharing) {
  Names n;
  StateFormula f = n.resolve(chain("T", 23));
  auto ds = f.disjuncts();
  ASSERT_EQ(ds.size(), 2u);
  View inT, outside;
  inT.cell = 0;
  outside.cell = 4;
  for (const auto& d : ds) {
    EXPECT_LT(d.nodeCount(), f.nodeCount());
    EXPECT_LE(d.text.size(), StateFormula::kPrintLimit + 3);
    EXPECT_TRUE(d.text.ends_with("...")) << d.text;
  }
  EXPECT_TRUE(ds[0].text.starts_with("T & (T & ")) << ds[0].text;
  EXPECT_TRUE(ds[1].text.starts_with("!T & !(T & ")) << ds[1].text;
  for (const View* w : {&inT, &outside})
    EXPECT_EQ(ds[0].eval(*w) || ds[1].eval(*w), f.eval(*w));
}

// Nodes shared 2^40 ways, built by hand: every walk visits each node once.
TEST(StateFormula, WalksAreLinearOnSharedNodes) {
  AtomRef a;
  a.kind = AtomRef::Kind::Fact;
  a.text = "a";
  StateFormula conj, disj;
  uint32_t c = conj.addAtom(a), d = disj.addAtom(a);
  for (int i = 0; i < 40; ++i) {
    c = conj.addAnd(c, c);
    d = disj.addOr(d, d);
  }
  conj.setRoot(c);
  disj.setRoot(d);
  auto lits = conj.asConjunctionOfLiterals();
  ASSERT_TRUE(lits);
  EXPECT_LE(lits->size(), 2u);
  EXPECT_EQ(disj.disjuncts().size(), 1u);
  EXPECT_TRUE(conj.evalWith([](const AtomRef&) { return true; }));
  EXPECT_FALSE(disj.evalWith([](const AtomRef&) { return false; }));
  EXPECT_LE(conj.print().size(), StateFormula::kPrintLimit + 3);
  EXPECT_LT(conj.key().size(), 1000u);
}

// The key is the structure and the atoms' identities: `a & b` and `c & d`
// differ, a disjunct's key is that of the same formula written alone, and
// `T` is at(R, T).
TEST(StateFormula, KeysAreStructural) {
  Names n;
  StateFormula ab = n.resolve("a & b"), cd = n.resolve("c & d");
  StateFormula both = n.resolve("(a & b) | (c & d)");
  EXPECT_NE(ab.key(), cd.key());
  EXPECT_NE(ab.key(), n.resolve("b & a").key());
  EXPECT_NE(ab.key(), n.resolve("a | b").key());
  EXPECT_NE(n.resolve("a").key(), n.resolve("!a").key());
  auto ds = both.disjuncts();
  ASSERT_EQ(ds.size(), 2u);
  EXPECT_EQ(ds[0].key(), ab.key());
  EXPECT_EQ(ds[1].key(), cd.key());
  EXPECT_EQ(ds[0].text, "a & b");
  EXPECT_EQ(ds[1].text, "c & d");
  EXPECT_EQ(n.resolve("T").key(), n.resolve("at(R, T)").key());
  EXPECT_EQ(n.resolve("T").key(), n.resolve("at(R, (1,1))").key());
  EXPECT_NE(n.resolve("T").key(), n.resolve("at(R, (1,2))").key());
}

// Printing from the nodes brackets the way toSpotString does.
TEST(StateFormula, PrintsInSpotForm) {
  Names n;
  for (const char* text : {"a & b", "a | b & c", "(a | b) & c", "a & (b & c)", "a & b & c",
                           "!(a & b) | !c", "!!a", "at(R, (1,2)) | T"})
    EXPECT_EQ(n.resolve(text).print(), text);
  EXPECT_EQ(n.resolve("a -> b").print(), "!a | b");
  EXPECT_EQ(n.resolve("a <-> b").print(), "a & b | !a & !b");
}

}  // namespace
}  // namespace btsynth::interp::test
