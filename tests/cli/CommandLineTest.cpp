// SPDX-License-Identifier: GPL-3.0-or-later
// parseCommandLine: every option, and every usage error with its exact text.
#include "interpreter/cli/CommandLine.h"

#include <gtest/gtest.h>

namespace btsynth::cli {
namespace {

using Kind = ScriptItem::Kind;

CommandLine parseOk(const std::vector<std::string>& args) {
  CommandLineResult r = parseCommandLine(args);
  EXPECT_TRUE(r.ok()) << r.error;
  return r.commandLine;
}

std::string parseError(const std::vector<std::string>& args) {
  CommandLineResult r = parseCommandLine(args);
  EXPECT_FALSE(r.ok());
  return r.error;
}

TEST(CommandLine, NoArgumentsMeansDefaults) {
  CommandLine cl = parseOk({});
  EXPECT_TRUE(cl.scripts.empty());
  EXPECT_FALSE(cl.stayInteractive);
  EXPECT_EQ(cl.tracePath, "");
  EXPECT_EQ(cl.seed, 1u);
  EXPECT_FALSE(cl.timing);
  EXPECT_EQ(cl.renderBackend, "auto");
  EXPECT_FALSE(cl.help);
  EXPECT_FALSE(cl.version);
}

TEST(CommandLine, FilesStatementsAndStdinKeepTheirOrder) {
  CommandLine cl = parseOk({"a.bts", "-e", "show world", "-", "b.bts", "-erun"});
  std::vector<ScriptItem> want = {{Kind::File, "a.bts"},
                                  {Kind::Statements, "show world"},
                                  {Kind::Stdin, ""},
                                  {Kind::File, "b.bts"},
                                  {Kind::Statements, "run"}};
  EXPECT_EQ(cl.scripts, want);
  EXPECT_FALSE(cl.stayInteractive);
}

TEST(CommandLine, EmptyStatementsAreAllowed) {
  CommandLine cl = parseOk({"-e", ""});
  ASSERT_EQ(cl.scripts.size(), 1u);
  EXPECT_EQ(cl.scripts[0], (ScriptItem{Kind::Statements, ""}));
}

TEST(CommandLine, InteractiveTakesAFile) {
  CommandLine cl = parseOk({"-i", "world.bts"});
  EXPECT_TRUE(cl.stayInteractive);
  EXPECT_EQ(cl.scripts, (std::vector<ScriptItem>{{Kind::File, "world.bts"}}));
  CommandLine attached = parseOk({"a.bts", "-iworld.bts"});
  EXPECT_TRUE(attached.stayInteractive);
  EXPECT_EQ(attached.scripts,
            (std::vector<ScriptItem>{{Kind::File, "a.bts"}, {Kind::File, "world.bts"}}));
}

TEST(CommandLine, ValueOptionsBothSpellings) {
  CommandLine cl = parseOk({"--trace", "t.jsonl", "--seed", "42", "--render", "egl", "x.bts"});
  EXPECT_EQ(cl.tracePath, "t.jsonl");
  EXPECT_EQ(cl.seed, 42u);
  EXPECT_EQ(cl.renderBackend, "egl");
  CommandLine eq = parseOk({"--trace=u.jsonl", "--seed=7", "--render=osmesa"});
  EXPECT_EQ(eq.tracePath, "u.jsonl");
  EXPECT_EQ(eq.seed, 7u);
  EXPECT_EQ(eq.renderBackend, "osmesa");
  EXPECT_EQ(parseOk({"--render", "auto"}).renderBackend, "auto");
}

TEST(CommandLine, SlidesRandomOrWorst) {
  EXPECT_FALSE(parseOk({"x.bts"}).worstSlides);
  EXPECT_TRUE(parseOk({"--slides", "worst"}).worstSlides);
  EXPECT_FALSE(parseOk({"--slides=worst", "--slides=random"}).worstSlides);
  EXPECT_EQ(parseError({"--slides", "best"}), "invalid slide choice 'best': expected random or worst");
}

TEST(CommandLine, OptionsMayFollowFilesAndTheLastValueWins) {
  CommandLine cl = parseOk({"x.bts", "--seed", "3", "--timing", "--seed", "9", "--trace", "a",
                            "--trace", "b"});
  EXPECT_EQ(cl.scripts, (std::vector<ScriptItem>{{Kind::File, "x.bts"}}));
  EXPECT_EQ(cl.seed, 9u);
  EXPECT_TRUE(cl.timing);
  EXPECT_EQ(cl.tracePath, "b");
}

TEST(CommandLine, SeedCoversTheWholeUnsigned64BitRange) {
  EXPECT_EQ(parseOk({"--seed", "0"}).seed, 0u);
  EXPECT_EQ(parseOk({"--seed", "18446744073709551615"}).seed, 18446744073709551615u);
}

TEST(CommandLine, HelpAndVersion) {
  EXPECT_TRUE(parseOk({"--help"}).help);
  EXPECT_TRUE(parseOk({"-h"}).help);
  EXPECT_TRUE(parseOk({"--version"}).version);
  // The first wins, and what follows it is not looked at.
  CommandLine cl = parseOk({"x.bts", "--version", "--help", "--bogus"});
  EXPECT_TRUE(cl.version);
  EXPECT_FALSE(cl.help);
}

TEST(CommandLine, DoubleDashEndsOptions) {
  CommandLine cl = parseOk({"--", "-e", "--seed", "-"});
  std::vector<ScriptItem> want = {
      {Kind::File, "-e"}, {Kind::File, "--seed"}, {Kind::File, "-"}};
  EXPECT_EQ(cl.scripts, want);
}

TEST(CommandLine, UsageErrors) {
  EXPECT_EQ(parseError({"--frobnicate"}), "unknown option '--frobnicate'");
  EXPECT_EQ(parseError({"--frob=3"}), "unknown option '--frob'");
  EXPECT_EQ(parseError({"-x"}), "unknown option '-x'");
  EXPECT_EQ(parseError({"-hx"}), "unknown option '-hx'");
  EXPECT_EQ(parseError({"--seed"}), "option '--seed' needs an argument");
  EXPECT_EQ(parseError({"--trace"}), "option '--trace' needs an argument");
  EXPECT_EQ(parseError({"--render"}), "option '--render' needs an argument");
  EXPECT_EQ(parseError({"a.bts", "-e"}), "option '-e' needs an argument");
  EXPECT_EQ(parseError({"-i"}), "option '-i' needs an argument");
  EXPECT_EQ(parseError({"-i", ""}), "option '-i' needs a file name");
  EXPECT_EQ(parseError({"--trace="}), "option '--trace' needs a file name");
  EXPECT_EQ(parseError({"--timing=yes"}), "option '--timing' takes no argument");
  EXPECT_EQ(parseError({"--help=me"}), "option '--help' takes no argument");
  EXPECT_EQ(parseError({"-", "-"}), "standard input ('-') can be read only once");
  EXPECT_EQ(parseError({"--render", "vulkan"}),
            "invalid render backend 'vulkan': expected auto, osmesa or egl");
}

TEST(CommandLine, InvalidSeeds) {
  for (const char* bad : {"abc", "-1", "+1", "", " 1", "1 ", "0x10", "1.5", "3e2",
                          "18446744073709551616", "99999999999999999999999"}) {
    EXPECT_EQ(parseError({"--seed", bad}),
              std::string("invalid seed '") + bad + "': expected an unsigned 64-bit integer")
        << bad;
  }
}

TEST(CommandLine, AUsageErrorBeforeHelpWins) {
  EXPECT_EQ(parseError({"--bogus", "--help"}), "unknown option '--bogus'");
}

TEST(CommandLine, UsageErrorTextHasTheHint) {
  EXPECT_EQ(usageErrorText("unknown option '-x'"),
            "btsynth: error: unknown option '-x'\nRun 'btsynth --help' for usage.\n");
}

TEST(CommandLine, VersionAndUsageText) {
  EXPECT_EQ(versionText(), "btsynth 0.1.0\n");
  const std::string usage = usageText();
  EXPECT_TRUE(usage.starts_with("usage: btsynth [OPTIONS]"));
  for (const char* option : {"--trace", "--seed", "--timing", "--render", "--help", "--version",
                             "-e STATEMENTS", "-i FILE.bts", "Exit status", "NO_COLOR",
                             "XDG_STATE_HOME"})
    EXPECT_NE(usage.find(option), std::string::npos) << option;
  EXPECT_EQ(usage.back(), '\n');
}

}  // namespace
}  // namespace btsynth::cli

namespace btsynth::cli {
namespace {

TEST(CommandLine, TraceNodesAndReplay) {
  EXPECT_FALSE(parseOk({"x.bts"}).traceNodes);
  EXPECT_TRUE(parseOk({"--trace-nodes", "--trace", "t.jsonl", "x.bts"}).traceNodes);
  EXPECT_EQ(parseError({"--trace-nodes=yes"}), "option '--trace-nodes' takes no argument");
  CommandLine r = parseOk({"--replay", "t.jsonl", "-o", "t.html"});
  EXPECT_EQ(r.replayTrace, "t.jsonl");
  EXPECT_EQ(r.outputPath, "t.html");
  EXPECT_EQ(parseOk({"--replay=t.jsonl", "--output=p.html"}).outputPath, "p.html");
  EXPECT_EQ(parseOk({"-op.html", "--replay", "t.jsonl"}).outputPath, "p.html");
  EXPECT_EQ(parseError({"--replay", "t.jsonl"}), "--replay needs the page to write: -o FILE.html");
  EXPECT_EQ(parseError({"-o", "p.html", "x.bts"}), "-o names the page that --replay writes; use it with --replay TRACE.jsonl");
  EXPECT_EQ(parseError({"--replay", "t.jsonl", "-o", "p.html", "x.bts"}),
            "--replay runs no scripts: give either --replay TRACE.jsonl -o FILE.html or scripts");
  EXPECT_EQ(parseError({"--replay", ""}), "option '--replay' needs a trace file");
  EXPECT_EQ(parseError({"--replay"}), "option '--replay' needs an argument");
  EXPECT_EQ(parseError({"-o"}), "option '-o' needs an argument");
  // --help still wins.
  EXPECT_TRUE(parseOk({"--replay", "t.jsonl", "--help"}).help);
}

}  // namespace
}  // namespace btsynth::cli
