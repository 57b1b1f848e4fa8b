// SPDX-License-Identifier: GPL-3.0-or-later
// golden_tests: one GoogleTest per tests/golden/<feature>/<case>.bts, found
// when the executable starts (so a new case needs no rebuild). Each runs the
// real btsynth in the feature folder as
//   btsynth <case>.bts [# args: ...] --trace <tmp>/<case>.jsonl
// and compares its stdout, stderr and exit status with <case>.expected
// (README.md). UPDATE_GOLDEN=1 rewrites the .expected files instead.
#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "tests/golden/Transcript.h"
#ifdef BTSYNTH_HAVE_TRACE_CHECK
#include "interpreter/check/TraceCheck.h"
#endif

namespace btsynth::golden {
namespace {

namespace fs = std::filesystem;

constexpr std::chrono::seconds kCaseTimeout{60};

bool readFile(const fs::path& p, std::string& text) {
  std::ifstream in(p, std::ios::binary);
  if (!in) return false;
  std::stringstream s;
  s << in.rdbuf();
  text = s.str();
  return true;
}

bool writeFile(const fs::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out << text;
  return static_cast<bool>(out);
}

bool updating() {
  const char* v = std::getenv("UPDATE_GOLDEN");
  return v != nullptr && std::string(v) == "1";
}

// GoogleTest names: letters, digits and underscores.
std::string testName(const std::string& s) {
  std::string out = s;
  for (char& c : out)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return out;
}

// A scratch directory for one case's trace, removed when done.
class TempDir {
 public:
  TempDir() {
    const char* base = std::getenv("TMPDIR");
    std::string tmpl = std::string(base && *base ? base : "/tmp") + "/btsynth-golden-XXXXXX";
    if (mkdtemp(tmpl.data()) != nullptr) path_ = tmpl;
  }
  ~TempDir() {
    std::error_code ec;
    if (!path_.empty()) fs::remove_all(path_, ec);
  }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

class GoldenCase : public ::testing::Test {
 public:
  explicit GoldenCase(fs::path script) : script_(std::move(script)) {}

  void TestBody() override {
    const fs::path dir = script_.parent_path();
    const std::string name = script_.stem().string();
    const fs::path expectedPath = dir / (name + ".expected");
    const fs::path receivedPath = dir / (name + ".received");
    const fs::path receivedTracePath = dir / (name + ".received.jsonl");

    std::string scriptText;
    ASSERT_TRUE(readFile(script_, scriptText)) << "cannot read " << script_;
    std::string argsError;
    std::vector<std::string> extra = argsFromScript(scriptText, argsError);
    ASSERT_EQ(argsError, "") << script_;

    TempDir tmp;
    ASSERT_FALSE(tmp.path().empty()) << "cannot make a temporary directory";
    // A case that sets its own --trace (say, to test a bad path) gets no
    // trace of ours and no trace check.
    bool ownTrace = false;
    for (const std::string& a : extra) ownTrace |= a == "--trace" || a.starts_with("--trace=");
    const fs::path tracePath = tmp.path() / (name + ".jsonl");

    ProcessRequest req;
    req.binary = BTSYNTH_BINARY;
    req.args.push_back(script_.filename().string());
    req.args.insert(req.args.end(), extra.begin(), extra.end());
    if (!ownTrace) {
      req.args.push_back("--trace");
      req.args.push_back(tracePath.string());
    }
    req.workingDirectory = dir.string();
    req.extraEnv = {"NO_COLOR=1"};   // transcripts never hold colour codes
    req.timeout = kCaseTimeout;
    const ProcessResult result = runProcess(req);
    const std::string received = renderTranscript(result);

    std::error_code ec;
    if (updating()) {
      ASSERT_TRUE(writeFile(expectedPath, received)) << "cannot write " << expectedPath;
      fs::remove(receivedPath, ec);
      std::cout << "updated " << expectedPath.string() << "\n";
    } else {
      std::string expected;
      if (!readFile(expectedPath, expected)) {
        writeFile(receivedPath, received);
        FAIL() << "no " << expectedPath.string() << "; the output is in " << receivedPath.string()
               << " (UPDATE_GOLDEN=1 creates the .expected)\n"
               << received;
      }
      if (expected != received) {
        writeFile(receivedPath, received);
        ADD_FAILURE() << script_.string() << ": output differs (all of it is in "
                      << receivedPath.string() << ")\n"
                      << diffLines(expected, received);
      } else {
        fs::remove(receivedPath, ec);
      }
    }
    ASSERT_FALSE(result.timedOut) << "timed out after " << kCaseTimeout.count() << " s";

#ifdef BTSYNTH_HAVE_TRACE_CHECK
    fs::remove(receivedTracePath, ec);
    if (!ownTrace && fs::exists(tracePath) && fs::file_size(tracePath, ec) > 0) {
      std::string report;
      if (!btsynth::check::checkTraceFile(tracePath.string(), report)) {
        fs::copy_file(tracePath, receivedTracePath, fs::copy_options::overwrite_existing, ec);
        ADD_FAILURE() << "the trace fails its check (kept as " << receivedTracePath.string()
                      << "):\n"
                      << report;
      }
    }
#endif
  }

 private:
  fs::path script_;
};

// Every <feature>/<case>.bts directly under the golden folder, sorted, so
// test order is the same everywhere. Scripts in deeper folders are helpers
// (for `load`), not cases.
void registerCases(const fs::path& root) {
  std::vector<fs::path> scripts;
  std::error_code ec;
  for (const auto& feature : fs::directory_iterator(root, ec)) {
    if (!feature.is_directory()) continue;
    for (const auto& entry : fs::directory_iterator(feature.path(), ec))
      if (entry.is_regular_file() && entry.path().extension() == ".bts")
        scripts.push_back(entry.path());
  }
  std::sort(scripts.begin(), scripts.end());
  for (const fs::path& script : scripts) {
    const std::string suite = testName(script.parent_path().filename().string());
    const std::string name = testName(script.stem().string());
    ::testing::RegisterTest(suite.c_str(), name.c_str(), nullptr, nullptr, __FILE__, __LINE__,
                            [script]() -> ::testing::Test* { return new GoldenCase(script); });
  }
}

}  // namespace
}  // namespace btsynth::golden

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  btsynth::golden::registerCases(GOLDEN_DIR);
  return RUN_ALL_TESTS();
}
