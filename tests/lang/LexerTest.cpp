// SPDX-License-Identifier: GPL-3.0-or-later
#include <gtest/gtest.h>

#include "lang/Lexer.h"

namespace btsynth::lang {
namespace {

LexResult lexText(const std::string& text, LexMode mode = LexMode::Script) {
  static std::vector<std::unique_ptr<SourceBuffer>> keep;   // tokens view the text
  keep.push_back(std::make_unique<SourceBuffer>("t", text));
  return lex(*keep.back(), ParseLimits{}, mode);
}

std::string kinds(const std::string& text, LexMode mode = LexMode::Script) {
  std::string out;
  LexResult r = lexText(text, mode);
  for (size_t i = 0; i < r.size(); ++i) {
    const Token& t = r[i];
    if (!out.empty()) out += ' ';
    out += t.kind == TokenKind::Identifier ? "id:" + std::string(t.text) : tokenKindName(t.kind);
  }
  return out;
}

// The first error token's message and column.
std::pair<std::string, uint32_t> firstError(const std::string& text) {
  LexResult r = lexText(text);
  for (size_t i = 0; i < r.size(); ++i)
    if (r[i].kind == TokenKind::Error) return {r.valueOf(r[i]), r[i].range.begin.col};
  return {"", 0};
}

TEST(Lexer, EmptyAndCommentOnlyInput) {
  EXPECT_EQ(kinds(""), "end of input");
  EXPECT_EQ(kinds("# nothing here\n   # nor here"), "end of line end of input");
}

TEST(Lexer, Punctuation) {
  EXPECT_EQ(kinds("( ) { } , : = .. -"),
            "'(' ')' '{' '}' ',' ':' '=' '..' '-' end of input");
}

TEST(Lexer, AsciiOperators) {
  EXPECT_EQ(kinds("! & && | || -> <-> [] <>"),
            "'!' '&' '&' '|' '|' '->' '<->' '[]' '<>' end of input");
}

TEST(Lexer, UnicodeOperatorsAndTheirColumns) {
  LexResult r = lexText("¬ ∧ ∨ → ↔ □ ◇ ○");
  std::vector<TokenKind> want = {TokenKind::Not,     TokenKind::And, TokenKind::Or,
                                 TokenKind::Implies, TokenKind::Iff, TokenKind::Box,
                                 TokenKind::Diamond, TokenKind::Circle};
  ASSERT_EQ(r.size(), want.size() + 1);
  for (size_t i = 0; i < want.size(); ++i) EXPECT_EQ(r[i].kind, want[i]) << i;
  // Columns count bytes: '¬' is 2 bytes, the others 3.
  EXPECT_EQ(r[0].range, (SourceRange{{1, 1}, {1, 2}}));
  EXPECT_EQ(r[1].range, (SourceRange{{1, 4}, {1, 6}}));
  EXPECT_EQ(r[7].range.begin.col, 28u);
}

TEST(Lexer, IdentifiersAreCaseSensitiveWords) {
  EXPECT_EQ(kinds("world World _x a9 GF U"),
            "id:world id:World id:_x id:a9 id:GF id:U end of input");
}

TEST(Lexer, Numbers) {
  LexResult r = lexText("1 0.45 -2.5 1e3 2E-2 007 1000000000");
  std::vector<double> want = {1, 0.45, -2.5, 1000, 0.02, 7, 1e9};
  std::vector<bool> whole = {true, false, false, true, false, true, true};
  ASSERT_EQ(r.size(), want.size() + 1);
  for (size_t i = 0; i < want.size(); ++i) {
    EXPECT_EQ(r[i].kind, TokenKind::Number) << i;
    EXPECT_DOUBLE_EQ(r[i].number, want[i]) << i;
    EXPECT_EQ(r[i].whole, whole[i]) << i;
    EXPECT_TRUE(r[i].suffix().empty()) << i;
  }
}

TEST(Lexer, WordsGluedToNumbersAreSuffixes) {
  LexResult r = lexText("40s 3d 1e 2.5sec");
  ASSERT_EQ(r.size(), 5u);
  EXPECT_EQ(r[0].suffix(), "s");
  EXPECT_EQ(r[0].number, 40);
  EXPECT_EQ(r[1].text, "3d");
  EXPECT_EQ(r[1].suffix(), "d");
  EXPECT_EQ(r[2].suffix(), "e");   // no digits after 'e': not an exponent
  EXPECT_EQ(r[2].number, 1);
  EXPECT_EQ(r[3].suffix(), "sec");
  EXPECT_EQ(r[3].number, 2.5);
}

TEST(Lexer, CellRangeIsNotAReal) {
  EXPECT_EQ(kinds("(5,4)..(5,6)"),
            "'(' number ',' number ')' '..' '(' number ',' number ')' end of input");
  EXPECT_EQ(kinds("1..3"), "number '..' number end of input");
}

TEST(Lexer, MinusBeforeADigitIsANumberOtherwiseAToken) {
  EXPECT_EQ(kinds("pre - eff"), "id:pre '-' id:eff end of input");
  EXPECT_EQ(kinds("-3 ->"), "number '->' end of input");
}

TEST(Lexer, Strings) {
  LexResult r = lexText(R"("a b" "q\"x" "back\\" "R" "café")");
  ASSERT_EQ(r.size(), 6u);
  EXPECT_EQ(r.valueOf(r[0]), "a b");
  EXPECT_EQ(r.valueOf(r[1]), "q\"x");
  EXPECT_EQ(r.valueOf(r[2]), "back\\");
  EXPECT_EQ(r.valueOf(r[3]), "R");
  EXPECT_EQ(r.valueOf(r[4]), "café");
  EXPECT_EQ(r[0].text, "\"a b\"");
}

TEST(Lexer, CommentsCrLfAndByteOrderMark) {
  EXPECT_EQ(kinds("\xEF\xBB\xBFrun # go\r\nstep\r\n"),
            "id:run end of line id:step end of line end of input");
  LexResult r = lexText("\xEF\xBB\xBFrun");
  EXPECT_EQ(r[0].range.begin.col, 4u);
}

TEST(Lexer, LineRuleJoinsContinuationLines) {
  EXPECT_EQ(kinds("a (\n b\n )\nc"), "id:a '(' id:b ')' end of line id:c end of input");
  EXPECT_EQ(kinds("a {\n}"), "id:a '{' '}' end of input");
  EXPECT_EQ(kinds("a,\nb"), "id:a ',' id:b end of input");
  EXPECT_EQ(kinds("a &&   # comment\n b"), "id:a '&' id:b end of input");
  EXPECT_EQ(kinds("a ||\nb"), "id:a '|' id:b end of input");
  EXPECT_EQ(kinds("a ->\nb"), "id:a '->' id:b end of input");
  EXPECT_EQ(kinds("a <->\nb"), "id:a '<->' id:b end of input");
  EXPECT_EQ(kinds("a ∧\nb"), "id:a '&' id:b end of input");
  EXPECT_EQ(kinds("a ∨\nb"), "id:a '|' id:b end of input");
  EXPECT_EQ(kinds("a →\nb"), "id:a '->' id:b end of input");
  EXPECT_EQ(kinds("a ↔\nb"), "id:a '<->' id:b end of input");
  EXPECT_EQ(kinds("a !\nb"), "id:a '!' end of line id:b end of input");
}

TEST(Lexer, UntilReleaseWeakContinueOnlyInsideAMissionFormula) {
  EXPECT_EQ(kinds("mission m: a U\nb"), "id:mission id:m ':' id:a id:U id:b end of input");
  EXPECT_EQ(kinds("mission m: a R\nb"), "id:mission id:m ':' id:a id:R id:b end of input");
  EXPECT_EQ(kinds("mission m: a W\nb"), "id:mission id:m ':' id:a id:W id:b end of input");
  // A robot may be called R.
  EXPECT_EQ(kinds("check R\nrun"), "id:check id:R end of line id:run end of input");
  EXPECT_EQ(kinds("mission U\nrun"), "id:mission id:U end of line id:run end of input");
  // The formula of one mission does not make the next statement a formula.
  EXPECT_EQ(kinds("mission m: a\ninput U\nrun"),
            "id:mission id:m ':' id:a end of line id:input id:U end of line id:run end of input");
}

TEST(Lexer, FormulaModeDropsEveryLineBreak) {
  EXPECT_EQ(kinds("G\na", LexMode::Formula), "id:G id:a end of input");
}

TEST(Lexer, Incomplete) {
  auto incomplete = [](const std::string& t) { return lexText(t).incomplete; };
  EXPECT_FALSE(incomplete(""));
  EXPECT_FALSE(incomplete("run\n"));
  EXPECT_FALSE(incomplete("mission m: G"));   // a unary operator does not continue a line
  EXPECT_FALSE(incomplete("a )"));
  EXPECT_TRUE(incomplete("robot R at (7,"));
  EXPECT_TRUE(incomplete("robot R at (7\n"));
  EXPECT_TRUE(incomplete("x {"));
  EXPECT_TRUE(incomplete("mission m: a &"));
  EXPECT_TRUE(incomplete("mission m: a -> # more to come\n"));
  EXPECT_TRUE(incomplete("mission m: a U"));
  EXPECT_FALSE(incomplete("check U"));
  EXPECT_TRUE(incomplete("action A(p) pre a,"));
  EXPECT_TRUE(incomplete("load \"half"));
  EXPECT_FALSE(incomplete("load \"half\nrun"));   // strings do not span lines
  EXPECT_FALSE(incomplete("mission m: (a)\n"));
}

TEST(Lexer, Errors) {
  using E = std::pair<std::string, uint32_t>;
  EXPECT_EQ(firstError("run $"), E("unexpected character '$'", 5));
  EXPECT_EQ(firstError("run;"),
            E("unexpected character ';' (a statement ends at the end of its line)", 4));
  EXPECT_EQ(firstError("G [ a"), E("unexpected character '['; did you mean '[]'?", 3));
  EXPECT_EQ(firstError("a < b"), E("unexpected character '<'; did you mean '<->' or '<>'?", 3));
  EXPECT_EQ(firstError("a.b"), E("unexpected character '.'", 2));
  EXPECT_EQ(firstError("région"), E("unexpected character 'é' (U+00E9)", 2));
  EXPECT_EQ(firstError("a \xFF"), E("invalid UTF-8 byte 0xFF", 3));
  EXPECT_EQ(firstError("a \xC3"), E("invalid UTF-8 byte 0xC3", 3));        // truncated
  EXPECT_EQ(firstError("a \xC0\xAF"), E("invalid UTF-8 byte 0xC0", 3));    // overlong '/'
  EXPECT_EQ(firstError("a \xED\xA0\x80"), E("invalid UTF-8 byte 0xED", 3)); // a surrogate
  EXPECT_EQ(firstError(std::string("a \0 b", 5)), E("unexpected NUL byte", 3));
  EXPECT_EQ(firstError("a \x01"), E("unexpected control character U+0001", 3));
  EXPECT_EQ(firstError("a \xC2\x85"), E("unexpected control character U+0085", 3));
  EXPECT_EQ(firstError("load \"x"), E("missing terminating '\"' character", 6));
  EXPECT_EQ(firstError("load \"x\\q\""),
            E("unknown escape sequence '\\q' (only \\\" and \\\\ are allowed)", 8));
  EXPECT_EQ(firstError("load \"a\xFF\""), E("invalid UTF-8 byte 0xFF", 8));
  EXPECT_EQ(firstError("# a comment with a bad byte \xFE"), E("invalid UTF-8 byte 0xFE", 29));
  EXPECT_EQ(firstError("# fine: café ∧ ¬"), E("", 0));
}

TEST(Lexer, UnterminatedStringStopsAtTheLineEnd) {
  LexResult r = lexText("load \"abc\nrun");
  ASSERT_EQ(r.size(), 5u);
  EXPECT_EQ(r[1].kind, TokenKind::Error);
  EXPECT_EQ(r[1].range, (SourceRange{{1, 6}, {1, 9}}));
  EXPECT_EQ(r[3].text, "run");
}

TEST(Lexer, NumbersOutOfRange) {
  const std::string message = "number out of range (magnitude at most 1000000000)";
  EXPECT_EQ(firstError("1e999"), std::make_pair(message, 1u));
  EXPECT_EQ(firstError("x 1000000001"), std::make_pair(message, 3u));
  EXPECT_EQ(firstError("x -1000000001"), std::make_pair(message, 3u));
  EXPECT_EQ(firstError("x " + std::string(5000, '9')), std::make_pair(message, 3u));
  EXPECT_EQ(firstError("x 1e-400"), std::make_pair(message, 3u));
  EXPECT_EQ(firstError("x 1000000000 -1000000000 0.000001"), std::make_pair(std::string(), 0u));
}

TEST(Lexer, LimitIsConfigurable) {
  SourceBuffer source("t", "run 11 s");
  ParseLimits limits;
  limits.maxNumberMagnitude = 10;
  LexResult r = lex(source, limits, LexMode::Script);
  EXPECT_EQ(r[1].kind, TokenKind::Error);
  EXPECT_EQ(r.valueOf(r[1]), "number out of range (magnitude at most 10)");
}

}  // namespace
}  // namespace btsynth::lang
