// SPDX-License-Identifier: GPL-3.0-or-later
#include <gtest/gtest.h>

#include "LangTestUtil.h"

namespace btsynth::lang {
namespace {

using namespace test;

TEST(Source, LinesAndLocations) {
  SourceBuffer s("f.bts", "ab\r\ncd\n\nlast");
  EXPECT_EQ(s.name(), "f.bts");
  EXPECT_EQ(s.lineCount(), 4u);
  EXPECT_EQ(s.lineText(1), "ab");        // without the CR
  EXPECT_EQ(s.lineText(2), "cd");
  EXPECT_EQ(s.lineText(3), "");
  EXPECT_EQ(s.lineText(4), "last");
  EXPECT_EQ(s.lineText(0), "");
  EXPECT_EQ(s.lineText(5), "");
  EXPECT_EQ(s.locationOf(0), (SourceLoc{1, 1}));
  EXPECT_EQ(s.locationOf(4), (SourceLoc{2, 1}));
  EXPECT_EQ(s.locationOf(8), (SourceLoc{4, 1}));
  EXPECT_EQ(s.locationOf(12), (SourceLoc{4, 5}));   // end of text
  EXPECT_EQ(s.locationOf(99), (SourceLoc{4, 5}));
  SourceBuffer empty("e", "");
  EXPECT_EQ(empty.lineCount(), 1u);
  EXPECT_EQ(empty.locationOf(0), (SourceLoc{1, 1}));
}

TEST(Diagnostic, Builders) {
  Diagnostic d = Diagnostic::error(rangeOf(1, 2, 3), "bad");
  d.withNote(rangeOf(1, 1, 1), "here").withNote({}, "and more");
  EXPECT_EQ(d.severity, Severity::Error);
  ASSERT_EQ(d.notes.size(), 2u);
  EXPECT_EQ(d.notes[0].severity, Severity::Note);
  EXPECT_EQ(d.notes[1].message, "and more");
  EXPECT_EQ(Diagnostic::note({}, "n").severity, Severity::Note);
}

TEST(Diagnostic, CaretAndRange) {
  Parsed p = parseText("world 7 by 9\nwrold 7 by 9\n");
  EXPECT_EQ(renderAll(p),
            "t.bts:2:1: error: unknown statement 'wrold'; did you mean 'world'?\n"
            "wrold 7 by 9\n"
            "^~~~~\n");
}

TEST(Diagnostic, NoteAtTheOpener) {
  Parsed p = parseText("robot R at (7,1 radius 0.3\n");
  EXPECT_EQ(renderAll(p),
            "t.bts:1:17: error: expected ')' after cell column\n"
            "robot R at (7,1 radius 0.3\n"
            "                ^~~~~~\n"
            "t.bts:1:12: note: to match this '('\n"
            "robot R at (7,1 radius 0.3\n"
            "           ^\n");
}

TEST(Diagnostic, UnclosedParenthesisInAFormula) {
  Parsed p = parseText("mission m: G (a &\n   F b\nrun\n");
  EXPECT_EQ(renderAll(p),
            "t.bts:2:7: error: expected ')'\n"
            "   F b\n"
            "      ^\n"
            "t.bts:1:14: note: to match this '('\n"
            "mission m: G (a &\n"
            "             ^\n");
  ASSERT_EQ(p.result.statements.size(), 1u);   // `run` is parsed again
  EXPECT_TRUE(std::holds_alternative<RunStmt>(p.result.statements[0].body));
}

TEST(Diagnostic, MissingTokenAtTheEndOfTheLine) {
  Parsed p = parseText("robot R at (7,1) radius\nrun\n");
  EXPECT_EQ(renderAll(p),
            "t.bts:1:24: error: expected a number after 'radius'\n"
            "robot R at (7,1) radius\n"
            "                       ^\n");
}

TEST(Diagnostic, TabsAreOneColumnAndAreCopied) {
  Parsed p = parseText("\tworld\t7 by x\n");
  EXPECT_EQ(renderAll(p),
            "t.bts:1:13: error: expected the number of columns after 'by'\n"
            "\tworld\t7 by x\n"
            "\t     \t     ^\n");
}

TEST(Diagnostic, MultiByteCharactersTakeOneMark) {
  Parsed p = parseText("mission m: □ a ∧ (b\n");
  // '∧' is 3 bytes: column 22 is after 21 code points' worth of bytes.
  EXPECT_EQ(renderAll(p),
            "t.bts:1:24: error: expected ')'\n"
            "mission m: □ a ∧ (b\n"
            "                   ^\n"
            "t.bts:1:22: note: to match this '('\n"
            "mission m: □ a ∧ (b\n"
            "                 ^\n");
}

TEST(Diagnostic, WithoutAPosition) {
  SourceBuffer source("x.bts", "run\n");
  EXPECT_EQ(formatDiagnostic(Diagnostic::error({}, "cannot open"), source),
            "x.bts: error: cannot open\n");
  Diagnostic w{Severity::Warning, rangeOf(1, 1, 3), "careful", {}};
  EXPECT_EQ(formatDiagnostic(w, source), "x.bts:1:1: warning: careful\nrun\n^~~\n");
}

TEST(Diagnostic, RangeOverSeveralLinesUnderlinesToTheLineEnd) {
  SourceBuffer source("x", "G (a &\n  b)\n");
  Diagnostic d = Diagnostic::error({{1, 3}, {2, 4}}, "here");
  EXPECT_EQ(formatDiagnostic(d, source), "x:1:3: error: here\nG (a &\n  ^~~~\n");
}

TEST(Diagnostic, UnprintableBytesShowAsQuestionMarks) {
  std::string text = std::string("run \x01\xFF", 6);
  Parsed p = parseText(text);
  EXPECT_EQ(renderAll(p),
            "t.bts:1:5: error: unexpected control character U+0001\n"
            "run ??\n"
            "    ^\n");
}

TEST(Diagnostic, LongLinesAreCutAroundTheCaret) {
  std::string text = "obstacle " + std::string(600, 'x');
  SourceBuffer source("x", text);
  Diagnostic d = Diagnostic::error(rangeOf(1, 250, 400), "long");
  std::string out = formatDiagnostic(d, source);
  // 60 bytes before the caret, 200 shown, "..." on both sides.
  std::string line = "..." + std::string(200, 'x') + "...";
  std::string marks = "   " + std::string(60, ' ') + "^" + std::string(139, '~');
  EXPECT_EQ(out, "x:1:250: error: long\n" + line + "\n" + marks + "\n");
}

TEST(Diagnostic, Colour) {
  SourceBuffer source("x", "wrold\n");
  Diagnostic d = Diagnostic::error(rangeOf(1, 1, 5), "bad");
  d.withNote({}, "n");
  EXPECT_EQ(formatDiagnostic(d, source, DiagnosticStyle{true}),
            "\033[1mx:1:1:\033[0m \033[1;31merror:\033[0m \033[1mbad\033[0m\n"
            "wrold\n"
            "\033[1;32m^~~~~\033[0m\n"
            "\033[1mx:\033[0m \033[1;36mnote:\033[0m \033[1mn\033[0m\n");
  EXPECT_EQ(formatDiagnostic(d, source), "x:1:1: error: bad\nwrold\n^~~~~\nx: note: n\n");
}

}  // namespace
}  // namespace btsynth::lang
