// SPDX-License-Identifier: GPL-3.0-or-later
// The canonical spelling atoms are compared by.
#include <gtest/gtest.h>

#include "interpreter/check/AtomText.h"

namespace btsynth::check {
namespace {

TEST(AtomText, CanonicalSpelling) {
  EXPECT_EQ(canonicalAtom("at(O, (1,1))"), "at(O, (1,1))");
  EXPECT_EQ(canonicalAtom("at( O ,( 1 , 1 ) )"), "at(O, (1,1))");
  EXPECT_EQ(canonicalAtom("at(O,(1,1))"), "at(O, (1,1))");
  EXPECT_EQ(canonicalAtom("holding(R,O)"), "holding(R, O)");
  EXPECT_EQ(canonicalAtom("free"), "free");
  EXPECT_EQ(canonicalAtom("free()"), "free");
  EXPECT_EQ(canonicalAtom(" image(p1) "), "image(p1)");
  // Not an atom: kept, white space removed.
  EXPECT_EQ(canonicalAtom("f(a))("), "f(a))(");
  EXPECT_EQ(canonicalAtom("f (a) (b)"), "f(a)(b)");
}

TEST(AtomText, Split) {
  auto p = splitAtom("at(O, (1,1))");
  ASSERT_TRUE(p);
  EXPECT_EQ(p->predicate, "at");
  EXPECT_EQ(p->args, (std::vector<std::string>{"O", "(1,1)"}));
  EXPECT_FALSE(splitAtom("f(a"));
  EXPECT_FALSE(splitAtom("f(a))"));
  EXPECT_FALSE(splitAtom("f(a)(b)"));
  EXPECT_FALSE(splitAtom("a,b"));
  auto empty = splitAtom("f(,)");
  ASSERT_TRUE(empty);
  EXPECT_EQ(empty->args, (std::vector<std::string>{"", ""}));
}

TEST(AtomText, Cells) {
  EXPECT_EQ(parseCellText("(1,1)"), (GridCell{1, 1}));
  EXPECT_EQ(parseCellText(" ( 12 , -3 ) "), (GridCell{12, -3}));
  EXPECT_FALSE(parseCellText("(1,)"));
  EXPECT_FALSE(parseCellText("(a,1)"));
  EXPECT_FALSE(parseCellText("(1,1"));
  EXPECT_FALSE(parseCellText("(99999999999999999999,1)"));
  EXPECT_FALSE(parseCellText("T"));
  EXPECT_EQ(cellText({7, 1}), "(7,1)");
}

TEST(AtomText, FromTheSyntaxTree) {
  lang::Atom a;
  a.predicate.text = "at";
  a.hasParens = true;
  lang::Term o;
  o.name.text = "O";
  lang::Term c;
  c.kind = lang::Term::Kind::Cell;
  c.cell.row = 6;
  c.cell.col = 9;
  a.args = {o, c};
  EXPECT_EQ(atomText(a), "at(O, (6,9))");
  lang::Atom bare;
  bare.predicate.text = "alarm";
  EXPECT_EQ(atomText(bare), "alarm");
}

}  // namespace
}  // namespace btsynth::check
