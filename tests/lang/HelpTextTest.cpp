// SPDX-License-Identifier: GPL-3.0-or-later
// The help text: a topic for every statement of LANGUAGE.md and for
// formulas, trace and cli, each with usage and examples, all in the index.
#include "lang/HelpText.h"

#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "lang/Parser.h"

namespace btsynth::lang {
namespace {

const std::vector<std::string> kStatements = {
    "world", "obstacle", "region", "slippery", "robot", "agent", "object", "fact",  "input", "action", "mission",
    "remove", "cancel", "save",
    "run",   "step",     "set",    "show",     "export", "snapshot", "check", "load", "help",  "quit"};

TEST(HelpText, EveryStatementHasATopicThatStartsWithItsUsage) {
  for (const std::string& s : kStatements) {
    std::optional<std::string> text = helpText(s);
    ASSERT_TRUE(text.has_value()) << s;
    // set's second form starts with `at`; its first line is still `set ...`.
    EXPECT_TRUE(text->starts_with(s)) << s;
    EXPECT_NE(text->find("Example"), std::string::npos) << s;
    EXPECT_EQ(text->back(), '\n') << s;
    EXPECT_EQ(text->find('\t'), std::string::npos) << s;
  }
}

TEST(HelpText, ExamplesUseTheirOwnStatement) {
  for (const std::string& s : kStatements) {
    const std::string text = *helpText(s);
    const std::string examples = text.substr(text.find("Example"));
    EXPECT_NE(examples.find("\n    " + s), std::string::npos) << s;
  }
}

TEST(HelpText, OtherTopics) {
  const std::string formulas = *helpText("formulas");
  for (const char* form : {"G s", "G (q -> X s)", "G (q -> G s)", "F s", "G F s", "G (q -> F s)",
                           "[] for G", "<> for F", "GF for G F", "□ ◇ ○ ¬ ∧ ∨ →"})
    EXPECT_NE(formulas.find(form), std::string::npos) << form;
  const std::string trace = *helpText("trace");
  for (const char* ev : {"world", "mission", "winning", "start", "done", "action", "cell", "fact",
                         "emit", "input", "collision", "error", "\"t\"", "\"ev\""})
    EXPECT_NE(trace.find(ev), std::string::npos) << ev;
  const std::string cli = *helpText("cli");
  for (const char* item : {"--trace", "--seed", "--timing", "--render", "-e", "-i", "NO_COLOR",
                           "XDG_STATE_HOME", "Ctrl-C", "Ctrl-D", "Tab"})
    EXPECT_NE(cli.find(item), std::string::npos) << item;
}

TEST(HelpText, AliasesAndUnknownTopics) {
  EXPECT_EQ(helpText("formula"), helpText("formulas"));
  EXPECT_EQ(helpText("ltl"), helpText("formulas"));
  EXPECT_EQ(helpText("options"), helpText("cli"));
  EXPECT_EQ(helpText("at"), helpText("set"));
  EXPECT_EQ(helpText("exit"), helpText("quit"));
  EXPECT_FALSE(helpText("nope").has_value());
  EXPECT_FALSE(helpText("").has_value());
  EXPECT_FALSE(helpText("World").has_value());   // keywords are lower case
}

TEST(HelpText, TopicsAreSortedAndComplete) {
  const auto& topics = helpTopics();
  EXPECT_TRUE(std::is_sorted(topics.begin(), topics.end()));
  EXPECT_EQ(topics.size(), kStatements.size() + 3);
  for (std::string_view t : topics) EXPECT_TRUE(helpText(t).has_value()) << t;
}

TEST(HelpText, TheIndexListsEveryTopicOnItsOwnLine) {
  const std::string index = helpIndex();
  EXPECT_TRUE(index.starts_with("Statements (help NAME for details and examples):\n"));
  for (std::string_view t : helpTopics())
    EXPECT_NE(index.find("\n  " + std::string(t) + " "), std::string::npos) << t;
  EXPECT_LT(index.find("\n  quit"), index.find("Other topics:\n"));
  EXPECT_GT(index.find("\n  formulas"), index.find("Other topics:\n"));
  EXPECT_EQ(index.find("  world     declare the grid"), index.find("\n") + 1);
}

// The example lines of a topic: the indented lines after "Example(s):".
std::vector<std::string> examples(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  bool inExamples = false;
  for (std::string line; std::getline(in, line);) {
    if (line == "  Examples:" || line == "  Example:") {
      inExamples = true;
    } else if (inExamples && line.starts_with("    ")) {
      out.push_back(line.substr(4));
    } else {
      inExamples = false;
    }
  }
  return out;
}

TEST(HelpText, EveryExampleParses) {
  size_t count = 0;
  for (std::string_view topic : helpTopics()) {
    for (const std::string& example : examples(*helpText(topic))) {
      // The cli and trace topics show shell commands and trace lines.
      if (example.starts_with("btsynth ") || example.starts_with("{")) continue;
      lang::SourceBuffer source("<help " + std::string(topic) + ">", example + "\n");
      lang::ParseResult r = lang::parse(source);
      EXPECT_TRUE(r.diagnostics.empty() && !r.incomplete && r.statements.size() == 1)
          << topic << ": " << example << "\n"
          << (r.diagnostics.empty() ? "" : lang::formatDiagnostic(r.diagnostics[0], source));
      ++count;
    }
  }
  EXPECT_GT(count, 50u);
}

TEST(HelpText, EveryStatementKeywordOfTheParserHasHelp) {
  for (std::string_view keyword : lang::statementKeywords())
    EXPECT_TRUE(helpText(keyword).has_value()) << keyword;
}

// The fuzzer's dictionary (tests/fuzz/btsynth.dict) offers every statement
// keyword, so that new statements get fuzzed too.
TEST(Keywords, TheFuzzDictionaryListsEveryStatementKeyword) {
  std::ifstream in(BTSYNTH_FUZZ_DICT);
  ASSERT_TRUE(in) << BTSYNTH_FUZZ_DICT;
  std::stringstream text;
  text << in.rdbuf();
  for (std::string_view keyword : statementKeywords())
    EXPECT_NE(text.str().find("=\"" + std::string(keyword) + "\"\n"), std::string::npos)
        << "tests/fuzz/btsynth.dict lacks kw_" << keyword << "=\"" << keyword << "\"";
}

}  // namespace
}  // namespace btsynth::lang
