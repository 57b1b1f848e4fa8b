// SPDX-License-Identifier: GPL-3.0-or-later
// One error per broken statement, none for the good ones around it.
#include <gtest/gtest.h>

#include "LangTestUtil.h"

namespace btsynth::lang {
namespace {

using namespace test;

TEST(Recovery, ThreeErrorsThreeDiagnostics) {
  Parsed p = parseText(
      "world 7 by 9\n"
      "wrold 7 by 9\n"                      // 1
      "robot R at (7,1) radius\n"           // 2
      "object O at (1,1)\n"
      "mission m: G (a & ) & F b\n"         // 3
      "run\n");
  ASSERT_EQ(p.result.diagnostics.size(), 3u) << renderAll(p);
  EXPECT_EQ(p.result.diagnostics[0].message, "unknown statement 'wrold'; did you mean 'world'?");
  EXPECT_EQ(p.result.diagnostics[0].range.begin, (SourceLoc{2, 1}));
  EXPECT_EQ(p.result.diagnostics[1].message, "expected a number after 'radius'");
  EXPECT_EQ(p.result.diagnostics[1].range.begin, (SourceLoc{3, 24}));
  EXPECT_EQ(p.result.diagnostics[2].message, "expected a formula after '&'");
  EXPECT_EQ(p.result.diagnostics[2].range.begin, (SourceLoc{5, 19}));
  // The good statements all made it.
  ASSERT_EQ(p.result.statements.size(), 3u);
  EXPECT_TRUE(std::holds_alternative<WorldStmt>(p.result.statements[0].body));
  EXPECT_TRUE(std::holds_alternative<ObjectStmt>(p.result.statements[1].body));
  EXPECT_TRUE(std::holds_alternative<RunStmt>(p.result.statements[2].body));
  EXPECT_FALSE(p.result.incomplete);
}

TEST(Recovery, OneErrorPerStatementEvenWithSeveralProblems) {
  EXPECT_EQ(messages("world x by y moves 5 $$$ \xFF\nrun"),
            std::vector<std::string>{"expected the number of rows after 'world'"});
}

TEST(Recovery, UnclosedParenthesisRestartsAtTheNextStatementLine) {
  Parsed p = parseText(
      "robot R at (7,1\n"
      "object O at (1,1)\n"
      "wrold\n"
      "run\n");
  ASSERT_EQ(p.result.diagnostics.size(), 2u) << renderAll(p);
  EXPECT_EQ(p.result.diagnostics[0].message, "expected ')' after cell column");
  EXPECT_EQ(p.result.diagnostics[0].range.begin, (SourceLoc{1, 16}));
  EXPECT_EQ(p.result.diagnostics[1].message, "unknown statement 'wrold'; did you mean 'world'?");
  ASSERT_EQ(p.result.statements.size(), 2u);
  EXPECT_EQ(std::get<ObjectStmt>(p.result.statements[0].body).name.text, "O");
  EXPECT_TRUE(std::holds_alternative<RunStmt>(p.result.statements[1].body));
}

TEST(Recovery, AnAtomOpeningAContinuationLineIsNotAStatement) {
  // `at(...)` starts the line but belongs to the broken formula.
  Parsed p = parseText(
      "mission m: F (a b\n"
      "at(R, p))\n"
      "run\n");
  EXPECT_EQ(messages("mission m: F (a b\nat(R, p))\nrun\n"),
            std::vector<std::string>{"expected ')'"});
  ASSERT_EQ(p.result.statements.size(), 1u);
  EXPECT_TRUE(std::holds_alternative<RunStmt>(p.result.statements[0].body));
}

TEST(Recovery, ValidContinuationLinesAreNotSplit) {
  // A statement keyword opening a continuation line of a good statement is
  // just a word there (an atom named `step`).
  Parsed p = parseText("mission m: G (a ->\nstep)\nrun\n");
  EXPECT_EQ(renderAll(p), "");
  ASSERT_EQ(p.result.statements.size(), 2u);
  EXPECT_EQ(sexpr(*std::get<MissionStmt>(p.result.statements[0].body).formula),
            "(G (-> a step))");
}

TEST(Recovery, LexicalErrorsInCommentsAreReportedOnce) {
  Parsed p = parseText("run # \xFF\xFE\n# \xFF\nrun\n");
  ASSERT_EQ(p.result.diagnostics.size(), 2u);
  EXPECT_EQ(p.result.diagnostics[0].range.begin, (SourceLoc{1, 7}));
  EXPECT_EQ(p.result.diagnostics[1].range.begin, (SourceLoc{2, 3}));
  EXPECT_EQ(p.result.statements.size(), 1u);
}

TEST(Recovery, TooManyErrorsStops) {
  std::string text;
  for (int i = 0; i < 30; ++i) text += "wrold\n";
  Parsed p = parseText(text);
  ASSERT_EQ(p.result.diagnostics.size(), 21u);
  EXPECT_EQ(p.result.diagnostics[19].range.begin, (SourceLoc{20, 1}));
  EXPECT_EQ(p.result.diagnostics[20].message, "too many errors (more than 20), stopping now");
  EXPECT_FALSE(p.result.diagnostics[20].range.begin.valid());
  // Exactly the limit is not "too many".
  text.clear();
  for (int i = 0; i < 20; ++i) text += "wrold\n";
  EXPECT_EQ(parseText(text).result.diagnostics.size(), 20u);
}

}  // namespace
}  // namespace btsynth::lang
