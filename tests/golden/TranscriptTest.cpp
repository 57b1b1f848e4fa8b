// SPDX-License-Identifier: GPL-3.0-or-later
// The golden runner's own parts: the subprocess, the args line, the
// transcript format and the diff.
#include "tests/golden/Transcript.h"

#include <gtest/gtest.h>

namespace btsynth::golden {
namespace {

using Strings = std::vector<std::string>;

Strings args(std::string_view text) {
  std::string error;
  Strings a = argsFromScript(text, error);
  EXPECT_EQ(error, "");
  return a;
}

TEST(ArgsLine, SplitsLikeAShell) {
  EXPECT_EQ(args("# args: --seed 3 --timing\nworld 3 by 3\n"), (Strings{"--seed", "3", "--timing"}));
  EXPECT_EQ(args("# args:   -e 'show world'  -e \"a \\\"b\\\"\" x\\ y\n"),
            (Strings{"-e", "show world", "-e", "a \"b\"", "x y"}));
  EXPECT_EQ(args("# args: -e ''\r\n"), (Strings{"-e", ""}));
  EXPECT_EQ(args("# args:\n"), Strings{});
}

TEST(ArgsLine, OnlyTheFirstLineCounts) {
  EXPECT_EQ(args("world 3 by 3\n# args: --seed 3\n"), Strings{});
  EXPECT_EQ(args("# a comment\n"), Strings{});
  EXPECT_EQ(args(""), Strings{});
}

TEST(ArgsLine, UnterminatedQuote) {
  std::string error;
  EXPECT_EQ(argsFromScript("# args: -e 'oops\n", error), Strings{});
  EXPECT_EQ(error, "unterminated ' in the '# args:' line");
}

TEST(Transcript, Format) {
  ProcessResult r;
  r.out = "a\nb\n";
  r.err = "";
  r.exited = true;
  r.exitCode = 1;
  EXPECT_EQ(renderTranscript(r), "--- stdout\na\nb\n--- stderr\n--- exit 1\n");
  r.err = "no newline";
  EXPECT_EQ(renderTranscript(r),
            "--- stdout\na\nb\n--- stderr\nno newline\n--- no newline at end\n--- exit 1\n");
  r.exited = false;
  r.termSignal = 11;
  EXPECT_EQ(renderTranscript(r).substr(renderTranscript(r).rfind("---")), "--- signal 11\n");
  r.timedOut = true;
  EXPECT_TRUE(renderTranscript(r).ends_with("--- timed out\n"));
}

TEST(Diff, EqualTextsHaveNoDiff) { EXPECT_EQ(diffLines("a\nb\n", "a\nb\n"), ""); }

TEST(Diff, OneChangedLineWithContext) {
  const std::string a = "1\n2\n3\n4\n5\n6\n7\n8\n9\n";
  const std::string b = "1\n2\n3\n4\nFIVE\n6\n7\n8\n9\n";
  EXPECT_EQ(diffLines(a, b),
            "--- expected\n+++ received\n@@ -2,7 +2,7 @@\n 2\n 3\n 4\n-5\n+FIVE\n 6\n 7\n 8\n");
}

TEST(Diff, InsertionsAndDeletionsAlign) {
  EXPECT_EQ(diffLines("a\nb\nc\n", "a\nx\nb\nc\n"),
            "--- expected\n+++ received\n@@ -1,3 +1,4 @@\n a\n+x\n b\n c\n");
  EXPECT_EQ(diffLines("a\nb\nc\n", "a\nc\n"),
            "--- expected\n+++ received\n@@ -1,3 +1,2 @@\n a\n-b\n c\n");
}

TEST(Diff, DistantChangesMakeSeparateHunks) {
  std::string a, b;
  for (int i = 1; i <= 20; ++i) {
    a += std::to_string(i) + "\n";
    b += (i == 2 || i == 18 ? "x" : std::to_string(i)) + "\n";
  }
  EXPECT_EQ(diffLines(a, b),
            "--- expected\n+++ received\n"
            "@@ -1,5 +1,5 @@\n 1\n-2\n+x\n 3\n 4\n 5\n"
            "@@ -15,6 +15,6 @@\n 15\n 16\n 17\n-18\n+x\n 19\n 20\n");
}

TEST(Diff, IsCutAfterMaxLines) {
  std::string a, b;
  for (int i = 0; i < 100; ++i) {
    a += "a\n";
    b += "b\n";
  }
  const std::string d = diffLines(a, b, 10);
  EXPECT_TRUE(d.ends_with("... (diff cut here)\n"));
  EXPECT_EQ(std::count(d.begin(), d.end(), '\n'), 11);
}

TEST(Process, CapturesBothStreamsAndTheExitCode) {
  ProcessRequest req;
  req.binary = "/bin/sh";
  req.args = {"-c", "echo out; echo err >&2; pwd; echo \"$GOLDEN_X\"; exit 3"};
  req.workingDirectory = "/usr";
  req.extraEnv = {"GOLDEN_X=set"};
  ProcessResult r = runProcess(req);
  EXPECT_TRUE(r.exited);
  EXPECT_EQ(r.exitCode, 3);
  EXPECT_EQ(r.out, "out\n/usr\nset\n");
  EXPECT_EQ(r.err, "err\n");
  EXPECT_FALSE(r.timedOut);
}

TEST(Process, StdinIsEmpty) {
  ProcessRequest req;
  req.binary = "/bin/cat";
  ProcessResult r = runProcess(req);
  EXPECT_EQ(r.exitCode, 0);
  EXPECT_EQ(r.out, "");
}

TEST(Process, LargeOutputOnBothStreamsDoesNotDeadlock) {
  ProcessRequest req;
  req.binary = "/bin/sh";
  req.args = {"-c", "head -c 300000 /dev/zero >&2; head -c 300000 /dev/zero"};
  ProcessResult r = runProcess(req);
  EXPECT_EQ(r.exitCode, 0);
  EXPECT_EQ(r.out.size(), 300000u);
  EXPECT_EQ(r.err.size(), 300000u);
}

TEST(Process, ATimeoutKills) {
  ProcessRequest req;
  req.binary = "/bin/sleep";
  req.args = {"30"};
  req.timeout = std::chrono::milliseconds(200);
  const auto t0 = std::chrono::steady_clock::now();
  ProcessResult r = runProcess(req);
  EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(5));
  EXPECT_TRUE(r.timedOut);
  EXPECT_FALSE(r.exited);
  EXPECT_EQ(r.termSignal, 9);
}

TEST(Process, AMissingBinary) {
  ProcessRequest req;
  req.binary = "/nonexistent/btsynth";
  ProcessResult r = runProcess(req);
  EXPECT_EQ(r.spawnError, "No such file or directory");
  EXPECT_TRUE(renderTranscript(r).ends_with("--- could not start: No such file or directory\n"));
}

// ---- Mission reports narrowed to what a case pins ---------------------------

constexpr const char* kReports =
    "mission m: F T\n"
    "  behavior tree: 8 nodes (show bt m)\n"
    "  plan: MoveTo(T)\n"
    "  on alarm: MoveTo(H)\n"
    "  winning set: 9 of 9 free cells; realizable from (1,1)\n"
    "  queued: runs next\n"
    "run: m done\n"
    "  not a report line: it follows no header\n"
    "mission q: G !Z & F T\n"
    "  behavior tree: 0 nodes\n"
    "  UNREALIZABLE: T cannot be reached\n"
    "  not queued: it will not run\n";

TEST(MissionReports, ANonPinningCaseKeepsOnlyEachReportsFirstLine) {
  EXPECT_EQ(narrowMissionReports(kReports, {}),
            "mission m: F T\n"
            "run: m done\n"
            "  not a report line: it follows no header\n"
            "mission q: G !Z & F T\n");
}

TEST(MissionReports, PinnedLabelsStay) {
  EXPECT_EQ(narrowMissionReports(kReports, {"plan", "UNREALIZABLE", "on"}),
            "mission m: F T\n"
            "  plan: MoveTo(T)\n"
            "  on alarm: MoveTo(H)\n"
            "run: m done\n"
            "  not a report line: it follows no header\n"
            "mission q: G !Z & F T\n"
            "  UNREALIZABLE: T cannot be reached\n");
  EXPECT_EQ(narrowMissionReports(kReports, {"all"}), kReports);
}

TEST(MissionReports, OnlyAReportStartsABlock) {
  // A check right after a report keeps its lines.
  EXPECT_EQ(narrowMissionReports("mission m: F T\n  plan: MoveTo(T)\n  ok   grid: 3 events\nm: satisfied\n", {}),
            "mission m: F T\n  ok   grid: 3 events\nm: satisfied\n");
  // The report ends with its queued line: a mission named `on` or `queued`
  // re-planned right after it keeps its line; labels out of order end it too.
  EXPECT_EQ(narrowMissionReports("mission m: F T\n  plan: a\n  queued: runs next\n  on re-planned from (1,1)\n", {}),
            "mission m: F T\n  on re-planned from (1,1)\n");
  EXPECT_EQ(narrowMissionReports("mission m: F T\n  winning set: 3\n  plan: later\n", {}),
            "mission m: F T\n  plan: later\n");
  EXPECT_EQ(narrowMissionReports("mission m: F T\n  on a: x\n  on b: y\n  queued: runs next\n", {"on"}),
            "mission m: F T\n  on a: x\n  on b: y\n");
  // "mission" not followed by NAME ": " starts no report.
  for (const std::string text : {"mission 1m: X T\n  plan: kept\n", "missions:\n  m  queued  F T\n",
                                 "mission m F T\n  plan: kept\n", "mission m: F T\n    deeper: kept\n"})
    EXPECT_EQ(narrowMissionReports(text, {}), text);
  EXPECT_EQ(narrowMissionReports("no newline\nmission m: F T\n  behavior tree: 1 nodes", {}),
            "no newline\nmission m: F T\n");
}

TEST(MissionReports, Labels) {
  EXPECT_EQ(reportLabel("  each cycle: a, b"), "each cycle");
  EXPECT_EQ(reportLabel("  queued after 2 missions"), "queued");
  EXPECT_EQ(reportLabel("  took: synthesis 1 ms"), "took");
  EXPECT_EQ(reportLabel("  ok   grid: 12 events follow the grid rules"), "");   // a check's line
  EXPECT_EQ(reportLabel("  planned: not a label"), "");
  EXPECT_EQ(reportLabel("  on alarm: MoveTo(H)"), "on");
  EXPECT_EQ(reportLabel("    plan: deeper"), "");
  EXPECT_EQ(reportLabel("plan: unindented"), "");
}

TEST(MissionReports, PinsFromTheOpeningComments) {
  EXPECT_EQ(reportPinsFromScript("# args: --seed 3\n# report: plan, winning set ,UNREALIZABLE\nworld 1 by 1\n"),
            (std::vector<std::string>{"plan", "winning set", "UNREALIZABLE"}));
  EXPECT_TRUE(reportPinsFromScript("world 1 by 1\n# report: plan\n").empty());
  EXPECT_TRUE(reportPinsFromScript("").empty());
}

}  // namespace
}  // namespace btsynth::golden
