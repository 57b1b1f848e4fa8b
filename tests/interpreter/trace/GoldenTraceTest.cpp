// SPDX-License-Identifier: GPL-3.0-or-later
// Golden traces with node states (--trace-nodes): two samples' whole
// traces, line for line, against tests/interpreter/trace/golden/NAME.jsonl.
// They pin the `tree` and `nodes` lines and the failure codes as a tool
// outside the project reads them. UPDATE_GOLDEN=1 rewrites them (look at
// the diff before committing).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "interpreter/session/Session.h"

namespace btsynth {
namespace {

namespace fs = std::filesystem;

void checkGoldenTrace(const std::string& sample) {
  std::ostringstream out, err;
  interp::SessionOptions options;
  options.traceNodes = true;
  interp::Session session(options, out, err);
  const lang::RunStatus st = session.runSource(
      lang::SourceBuffer("<test>", "load \"" + std::string(BTSYNTH_SOURCE_DIR) + "/samples/" + sample + ".bts\"\n"));
  ASSERT_EQ(st, lang::RunStatus::Ok) << err.str();
  std::string received;
  for (const std::string& l : session.traceLines()) received += l + "\n";
  const fs::path golden = fs::path(BTSYNTH_SOURCE_DIR) / "tests/interpreter/trace/golden" / (sample + ".jsonl");
  if (std::getenv("UPDATE_GOLDEN")) {
    std::ofstream(golden, std::ios::binary) << received;
    return;
  }
  std::ifstream f(golden, std::ios::binary);
  ASSERT_TRUE(f) << "no golden trace " << golden << " (UPDATE_GOLDEN=1 writes it)";
  std::stringstream expected;
  expected << f.rdbuf();
  // Line by line, so that a failure names the first line that differs.
  std::istringstream a(expected.str()), b(received);
  std::string la, lb;
  for (size_t line = 1;; ++line) {
    const bool ha = bool(std::getline(a, la)), hb = bool(std::getline(b, lb));
    if (!ha && !hb) break;
    ASSERT_EQ(ha, hb) << golden << ": the traces differ in length at line " << line;
    ASSERT_EQ(la, lb) << golden << ":" << line;
  }
}

TEST(GoldenTrace, ReactionSampleWithNodeStates) { checkGoldenTrace("03_reaction"); }
TEST(GoldenTrace, PaperScenario1WithNodeStates) { checkGoldenTrace("paper_scenario1"); }

}  // namespace
}  // namespace btsynth
