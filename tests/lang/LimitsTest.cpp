// SPDX-License-Identifier: GPL-3.0-or-later
// Hostile input: deep nesting, huge numbers, long formulas, binary bytes.
// Each must end in a clean diagnostic, quickly, without a crash.
#include <gtest/gtest.h>

#include <time.h>

#include <random>

#include "LangTestUtil.h"
#include "lang/Classifier.h"

namespace btsynth::lang {
namespace {

using namespace test;
// CPU time of this thread (user and system): what the parser costs, not
// how busy the shared machine happens to be.
double cpuSeconds() {
  timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + static_cast<double>(ts.tv_nsec) * 1e-9;
}

struct Stopwatch {
  double start = cpuSeconds();
  double seconds() const { return cpuSeconds() - start; }
};

TEST(Limits, DeepParenthesesGiveOneErrorFast) {
  Stopwatch watch;
  Parsed p = parseText("mission m: " + std::string(200000, '(') + "a" + std::string(200000, ')'));
  EXPECT_LT(watch.seconds(), 1.0);
  ASSERT_EQ(p.result.diagnostics.size(), 1u);
  EXPECT_EQ(p.result.diagnostics[0].message, "formula nested too deeply (more than 256 levels)");
  EXPECT_EQ(p.result.diagnostics[0].range.begin, (SourceLoc{1, 12 + 256}));
  EXPECT_TRUE(p.result.statements.empty());
}

TEST(Limits, DeepUnclosedParenthesesAreIncomplete) {
  Stopwatch watch;
  Parsed p = parseText("mission m: " + std::string(200000, '('));
  EXPECT_LT(watch.seconds(), 1.0);
  EXPECT_EQ(p.result.diagnostics.size(), 1u);
  EXPECT_TRUE(p.result.incomplete);
  // Outside a formula nothing recurses at all.
  p = parseText(std::string(200000, '('));
  ASSERT_EQ(p.result.diagnostics.size(), 1u);
  EXPECT_EQ(p.result.diagnostics[0].message, "expected a statement, found '('");
}

TEST(Limits, DeepUnaryChainsAreCapped) {
  Stopwatch watch;
  Parsed p = parseText("mission m: " + std::string(200000, '!') + "a");
  EXPECT_LT(watch.seconds(), 1.0);
  ASSERT_EQ(p.result.diagnostics.size(), 1u);
  EXPECT_EQ(p.result.diagnostics[0].message, "formula nested too deeply (more than 256 levels)");
  std::string gs;
  for (int i = 0; i < 100000; ++i) gs += "G ";
  EXPECT_EQ(messages("mission m: " + gs + "a"),
            std::vector<std::string>{"formula nested too deeply (more than 256 levels)"});
  EXPECT_EQ(messages("mission m: " + std::string(100000, 'G') + " a"),
            std::vector<std::string>{"formula nested too deeply (more than 256 levels)"});
}

TEST(Limits, NestingAtTheLimitIsFine) {
  std::string f = std::string(255, '(') + "a" + std::string(255, ')');
  EXPECT_EQ(renderAll(parseText("mission m: G " + f)), "");
  EXPECT_EQ(messages("mission m: G (" + f + ")"),
            std::vector<std::string>{"formula nested too deeply (more than 256 levels)"});
  ParseLimits tight;
  tight.maxNesting = 3;
  EXPECT_EQ(parseText("mission m: G ((a))", tight).result.diagnostics.size(), 0u);
  EXPECT_EQ(parseText("mission m: G (((a)))", tight).result.diagnostics.size(), 1u);
}

TEST(Limits, LongFormulasAreCapped) {
  std::string f = "G a";
  for (int i = 0; i < 100000; ++i) f += " & G a";
  Stopwatch watch;
  Parsed p = parseText("mission m: " + f);
  EXPECT_LT(watch.seconds(), 1.0);
  ASSERT_EQ(p.result.diagnostics.size(), 1u);
  EXPECT_EQ(p.result.diagnostics[0].message, "formula too large (more than 4096 operators and atoms)");

  // Under the cap, the later passes (classifier, printer) cope.
  std::string ok = "G a";
  for (int i = 0; i < 1300; ++i) ok += " & G a";
  Parsed q = parseText("mission m: " + ok);
  ASSERT_EQ(q.result.statements.size(), 1u) << renderAll(q);
  const auto& m = std::get<MissionStmt>(q.result.statements[0].body);
  auto c = classifyMission(*m.formula);
  ASSERT_TRUE(std::holds_alternative<ClassifiedMission>(c));
  EXPECT_EQ(std::get<ClassifiedMission>(c).conjuncts.size(), 1301u);
  EXPECT_EQ(toSpotString(*m.formula), ok);
}

TEST(Limits, HugeNumbers) {
  EXPECT_EQ(errorOf("world 99999999999999999999 by 9"),
            "number out of range (magnitude at most 1000000000)");
  EXPECT_EQ(errorOf("world 9 by 1e10"), "number out of range (magnitude at most 1000000000)");
  EXPECT_EQ(errorOf("run 1e308 s"), "number out of range (magnitude at most 1000000000)");
  EXPECT_EQ(errorOf("obstacle box at -1e400 0 size 1 1"),
            "number out of range (magnitude at most 1000000000)");
  EXPECT_EQ(errorOf("run " + std::string(100000, '9') + " s"),
            "number out of range (magnitude at most 1000000000)");
  EXPECT_EQ(single<WorldStmt>("world 1000000000 by 1").rows, 1000000000);
}

TEST(Limits, HugeNumberIsUnderlinedWithinAScreen) {
  Parsed p = parseText("run " + std::string(100000, '9') + " s");
  std::string out = renderAll(p);
  EXPECT_LT(out.size(), 700u);
  EXPECT_EQ(out.rfind("t.bts:1:5: error: number out of range (magnitude at most 1000000000)\n"
                      "run 999",
                      0),
            0u);
}

TEST(Limits, HugeNamesAreCutInMessages) {
  std::string name(100000, 'a');
  EXPECT_EQ(errorOf(name), "unknown statement '" + std::string(32, 'a') + "...'");
  EXPECT_EQ(errorOf("world 2 by 2 " + name), "unknown option '" + std::string(32, 'a') +
                                                 "...' for 'world'; expected 'cell' or 'moves'");
}

TEST(Limits, BinaryGarbage) {
  std::mt19937 rng(7);
  std::string text(1 << 20, '\0');
  for (char& c : text) c = static_cast<char>(rng() & 0xFF);
  Stopwatch watch;
  Parsed p = parseText(text);
  std::string out = renderAll(p);
  EXPECT_LT(watch.seconds(), 2.0);
  ASSERT_EQ(p.result.diagnostics.size(), 21u);
  EXPECT_EQ(p.result.diagnostics.back().message, "too many errors (more than 20), stopping now");
  // Nothing unprintable reaches the terminal.
  for (char c : out)
    ASSERT_TRUE(c == '\n' || c == '\t' || (static_cast<unsigned char>(c) >= 0x20 && c != 0x7F));
}

TEST(Limits, NulBytes) {
  Parsed p = parseText(std::string("world 2 by 2\n\0\0\0\nrun\n", 21));
  ASSERT_EQ(p.result.diagnostics.size(), 1u);
  EXPECT_EQ(p.result.diagnostics[0].message, "unexpected NUL byte");
  EXPECT_EQ(p.result.diagnostics[0].range.begin, (SourceLoc{2, 1}));
  EXPECT_EQ(p.result.statements.size(), 2u);
}

}  // namespace
}  // namespace btsynth::lang
