// SPDX-License-Identifier: GPL-3.0-or-later
// Randomised checks with fixed seeds: printed formulas read back as the same
// tree, and token soup never breaks the parser or the printer.
#include <gtest/gtest.h>

#include <random>

#include "LangTestUtil.h"
#include "lang/Classifier.h"

namespace btsynth::lang {
namespace {

using namespace test;

class FormulaGen {
 public:
  explicit FormulaGen(uint32_t seed) : rng_(seed) {}

  FormulaPtr make(int depth) {
    auto f = std::make_shared<Formula>();
    int pick = depth <= 0 ? 0 : static_cast<int>(rng_() % 14);
    static const FormulaOp kOps[] = {
        FormulaOp::Atom,    FormulaOp::True,  FormulaOp::False,   FormulaOp::Not,
        FormulaOp::Next,    FormulaOp::Finally, FormulaOp::Globally, FormulaOp::And,
        FormulaOp::Or,      FormulaOp::Implies, FormulaOp::Iff,   FormulaOp::Until,
        FormulaOp::Release, FormulaOp::WeakUntil};
    f->op = kOps[pick];
    if (pick == 0) {
      f->atom = atom();
    } else if (pick >= 3 && pick <= 6) {
      f->kids = {make(depth - 1)};
    } else if (pick >= 7) {
      f->kids = {make(depth - 1), make(depth - 1)};
    }
    return f;
  }

 private:
  std::mt19937 rng_;

  Atom atom() {
    // Names that print plain and names that must be quoted.
    static const char* kNames[] = {"a", "RZ1", "at", "free", "R", "G", "GF", "U", "true",
                                   "x y", "q\"t", "Fa", "_b9"};
    Atom a;
    a.predicate.text = kNames[rng_() % std::size(kNames)];
    if (rng_() % 2) {
      a.hasParens = true;
      size_t n = rng_() % 3;
      for (size_t i = 0; i < n; ++i) {
        Term t;
        if (rng_() % 3 == 0) {
          t.kind = Term::Kind::Cell;
          t.cell.row = 1 + rng_() % 9;
          t.cell.col = 1 + rng_() % 9;
        } else {
          t.name.text = i % 2 ? "R" : "p";
        }
        a.args.push_back(t);
      }
    }
    return a;
  }
};

TEST(Property, PrintedFormulasReadBackAsTheSameTree) {
  FormulaGen gen(12345);
  for (int i = 0; i < 3000; ++i) {
    FormulaPtr f = gen.make(1 + i % 6);
    std::string text = toSpotString(*f);
    SourceBuffer source("p", text);
    FormulaParseResult r = parseFormula(source);
    ASSERT_TRUE(r.formula) << text << "\n" << renderAll(source, r.diagnostics);
    ASSERT_EQ(sexpr(*r.formula), sexpr(*f)) << text;
  }
}

TEST(Property, TokenSoupNeverBreaksTheParser) {
  static const char* kPieces[] = {
      "world", "obstacle", "region", "robot", "object", "fact", "input", "action", "mission",
      "run", "step", "set", "at", "show", "export", "snapshot", "check", "load", "help",
      "quit", ":help", "by", "cell", "moves", "box", "cylinder", "size", "yaw", "radius",
      "pre", "eff", "emits", "takes", "bt", "winning", "every", "view", "3d", "s", "ticks",
      "R", "p", "G", "F", "X", "U", "GF", "true", "7", "0.5", "-2", "1e3", "1e99", "(", ")",
      "(1,2)", "..", ",", ":", "=", "!", "&", "|", "->", "<->", "[]", "<>", "□", "◇", "¬",
      "\"f.png\"", "\"", "\n", "\n", "\n", "#c\n", "$", "\xFF", "{", "}", "at(R, p)", "-",
  };
  std::mt19937 rng(99);
  for (int i = 0; i < 3000; ++i) {
    std::string text;
    size_t n = 1 + rng() % 40;
    for (size_t k = 0; k < n; ++k) {
      text += kPieces[rng() % std::size(kPieces)];
      text += rng() % 4 ? " " : "";
    }
    Parsed p = parseText(text);
    for (const Diagnostic& d : p.result.diagnostics) {
      EXPECT_EQ(d.severity, Severity::Error);
      if (d.range.begin.valid()) {
        EXPECT_LE(d.range.begin.line, p.source.lineCount()) << text;
        EXPECT_GE(d.range.begin.col, 1u) << text;
      }
    }
    std::string rendered = renderAll(p);   // must not crash or assert
    EXPECT_EQ(rendered.empty(), p.result.diagnostics.empty()) << text;
    // Same input, same answer.
    EXPECT_EQ(renderAll(parseText(text)), rendered);
    for (const Statement& s : p.result.statements) {
      const auto* m = std::get_if<MissionStmt>(&s.body);
      if (!m) continue;
      std::string spot = toSpotString(*m->formula);
      SourceBuffer again("m", spot);
      FormulaParseResult r = parseFormula(again);
      ASSERT_TRUE(r.formula) << spot;
      EXPECT_EQ(sexpr(*r.formula), sexpr(*m->formula)) << text;
      classifyMission(*m->formula);   // either answer, but an answer
    }
  }
}

}  // namespace
}  // namespace btsynth::lang
