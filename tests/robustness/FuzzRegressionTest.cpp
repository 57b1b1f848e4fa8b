// SPDX-License-Identifier: GPL-3.0-or-later
// Every input the fuzzers ever crashed on (tests/fuzz/regressions/) and the
// seed corpora, through the same target bodies, in the ordinary build: a
// fixed bug stays fixed without clang or libFuzzer.
#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "tests/fuzz/FuzzTargets.h"
#include "tests/support/Child.h"

namespace btsynth::robustness {

using namespace btsynth::support;
namespace {

namespace fs = std::filesystem;
using Target = bool (*)(const uint8_t*, size_t);

// The files of tests/fuzz/<kind>/<target>/, sorted; none when it is absent.
std::vector<fs::path> inputs(const std::string& kind, const std::string& target) {
  std::vector<fs::path> out;
  const fs::path dir = fs::path(BTSYNTH_FUZZ_DIR) / kind / target;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (e.is_regular_file()) out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

void replay(const std::string& kind, const std::string& target, Target run, size_t atLeast) {
  const auto files = inputs(kind, target);
  EXPECT_GE(files.size(), atLeast);
  for (const auto& f : files) {
    const std::string data = slurp(f.string());
    EXPECT_TRUE(run(reinterpret_cast<const uint8_t*>(data.data()), data.size())) << f;
  }
}

TEST(FuzzRegressions, Parser) { replay("regressions", "parser", fuzz::fuzzParser, 0); }
TEST(FuzzRegressions, Interpreter) { replay("regressions", "interpreter", fuzz::fuzzInterpreter, 0); }
TEST(FuzzRegressions, TraceCheck) { replay("regressions", "trace_check", fuzz::fuzzTraceCheck, 0); }

TEST(FuzzCorpus, Parser) { replay("corpus", "parser", fuzz::fuzzParser, 100); }
TEST(FuzzCorpus, Interpreter) { replay("corpus", "interpreter", fuzz::fuzzInterpreter, 100); }
TEST(FuzzCorpus, TraceCheck) { replay("corpus", "trace_check", fuzz::fuzzTraceCheck, 5); }

}  // namespace
}  // namespace btsynth::robustness
