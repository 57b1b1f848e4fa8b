// SPDX-License-Identifier: GPL-3.0-or-later
// Runtime errors are errors, not crashes: a path that cannot be written, a
// file that is missing, a trace whose disk is full or whose file went away.
// Each one says what happened once, and the session goes on.
#include <unistd.h>

#include <string>

#include <gtest/gtest.h>

#include "interpreter/check/Trace.h"
#include "tests/support/Child.h"
#include "tests/robustness/SessionHarness.h"

namespace btsynth::robustness {

using namespace btsynth::support;
namespace {

using lang::RunStatus;

const char* const kPatrol =
    "world 6 by 6\n"
    "region a = (1,6)\n"
    "region b = (6,1)\n"
    "robot R at (1,1)\n"
    "action MoveTo(p)     pre -          eff at(R, p)\n"
    "action TakeImage(p)  pre at(R, p)   emits image(p)   takes 1\n"
    "mission patrol: GF image(a) & GF image(b)";

// Root writes anywhere, so "unwritable" is a path under a file.
TEST(RuntimeErrors, UnwritableSnapshotPath) {
  SessionHarness h;
  ASSERT_EQ(h.run("world 3 by 3\nrobot R at (1,1)"), RunStatus::Ok);
  EXPECT_EQ(h.run("snapshot \"/dev/null/x.png\""), RunStatus::Error);
  EXPECT_EQ(h.takeErr(),
            "<stdin>:1:10: error: snapshot failed: cannot write '/dev/null/x.png': Not a directory\n"
            "snapshot \"/dev/null/x.png\"\n"
            "         ^~~~~~~~~~~~~~~~~\n");
  h.takeOut();
  EXPECT_EQ(h.run("show facts"), RunStatus::Ok);
  EXPECT_EQ(h.takeOut(), "at t=0.0 s\n  at(R, (1,1))\n");
}

TEST(RuntimeErrors, UnwritableExportPath) {
  SessionHarness h;
  ASSERT_EQ(h.run("world 3 by 3"), RunStatus::Ok);
  EXPECT_EQ(h.run("export world \"/dev/null/w.json\""), RunStatus::Error);
  const std::string err = h.takeErr();
  EXPECT_EQ(err.substr(0, err.find('\n')),
            "<stdin>:1:14: error: cannot write '/dev/null/w.json': Not a directory");
  EXPECT_EQ(h.run("world 3 by 3"), RunStatus::Error);   // the session still has its world
  EXPECT_NE(h.takeErr().find("the world is already declared (3 by 3)"), std::string::npos);
}

TEST(RuntimeErrors, MissingLoadFile) {
  TempDir dir;
  SessionHarness h;
  const std::string missing = dir.file("nope.bts");
  const std::string stmt = "load \"" + missing + "\"";
  EXPECT_EQ(h.run(stmt), RunStatus::Error);
  EXPECT_EQ(h.takeErr(), "<stdin>:1:6: error: cannot load '" + missing + "': No such file or directory\n" +
                             stmt + "\n     ^" + std::string(stmt.size() - 6, '~') + "\n");
  EXPECT_EQ(h.run("world 2 by 2"), RunStatus::Ok);
}

TEST(RuntimeErrors, LoadADirectory) {
  TempDir dir;
  SessionHarness h;
  EXPECT_EQ(h.run("load \"" + dir.path() + "\""), RunStatus::Error);
  const std::string err = h.takeErr();
  EXPECT_EQ(err.substr(0, err.find('\n')),
            "<stdin>:1:6: error: cannot load '" + dir.path() + "': it is a directory");
}

#ifdef BTSYNTH_BINARY
TEST(RuntimeErrors, UnwritableTraceAtStart) {
  TempDir dir;
  const std::string script = dir.write("s.bts", "world 3 by 3\n");
  ChildResult r = runChild(BTSYNTH_BINARY, {"--trace", "/dev/null/t.jsonl", script});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err, "btsynth: error: cannot write the trace '/dev/null/t.jsonl': Not a directory\n");
}
#endif

// ENOSPC on the first line: one message, then the run goes on without the
// file, and `check` still reads the run (from memory).
TEST(RuntimeErrors, TraceOnAFullDisk) {
  interp::SessionOptions o;
  o.tracePath = "/dev/full";
  SessionHarness h(o);
  ASSERT_EQ(h.run(kPatrol), RunStatus::Ok);
  EXPECT_EQ(h.takeErr(),
            "btsynth: error: writing the trace '/dev/full' failed: No space left on device; the run goes on without it\n");
  EXPECT_EQ(h.run("run 2 cycles"), RunStatus::Ok);
  EXPECT_EQ(h.run("check patrol"), RunStatus::Ok);
  EXPECT_EQ(h.takeErr(), "");
  const std::string out = h.takeOut();
  EXPECT_NE(out.find("patrol completes cycle 2"), std::string::npos) << out;
  EXPECT_NE(out.find("patrol: satisfied so far"), std::string::npos) << out;
}

// A trace file removed between statements: said once, at the end of the
// statement that noticed; the run and `check` go on.
TEST(RuntimeErrors, TraceFileRemovedMidRun) {
  TempDir dir;
  interp::SessionOptions o;
  o.tracePath = dir.file("t.jsonl");
  SessionHarness h(o);
  ASSERT_EQ(h.run(kPatrol), RunStatus::Ok);
  ASSERT_EQ(h.run("run 1 cycles"), RunStatus::Ok);
  EXPECT_EQ(h.takeErr(), "");
  ASSERT_EQ(unlink(o.tracePath.c_str()), 0);
  EXPECT_EQ(h.run("run 1 cycles"), RunStatus::Ok);
  EXPECT_EQ(h.takeErr(), "btsynth: error: the trace '" + o.tracePath +
                             "' was removed; the run goes on without it\n");
  EXPECT_EQ(h.run("run 1 cycles"), RunStatus::Ok);
  EXPECT_EQ(h.run("check patrol"), RunStatus::Ok);
  EXPECT_EQ(h.takeErr(), "");
  EXPECT_NE(access(o.tracePath.c_str(), F_OK), 0) << "the trace came back";
}

}  // namespace
}  // namespace btsynth::robustness
