// SPDX-License-Identifier: GPL-3.0-or-later
// golden_tests: one GoogleTest per tests/golden/<feature>/<case>.bts, found
// when the executable starts (so a new case needs no rebuild). Each runs the
// real btsynth in the feature folder as
//   btsynth <case>.bts [# args: ...] --trace <tmp>/<case>.jsonl
// and compares its stdout, stderr and exit status with <case>.expected
// (README.md). UPDATE_GOLDEN=1 rewrites the .expected files instead.
//
// Pictures: a case's snapshots go to out/<case>/ in its feature folder, and
// each out/<case>/<name>.png is compared with the golden <case>.<name>.png
// beside the script. A case with golden images runs once per back end
// (<case>_osmesa, <case>_egl, with --render), skipped where it cannot open.
#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include "render/ImageCompare.h"
#include "render/Png.h"
#include "render/Renderer.h"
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

// `# env: NAME=VALUE ...` among the comment lines that open the script: the
// environment of the run (to point the renderer at missing libraries, say).
// Quoted like the `# args:` line.
std::vector<std::string> envFromScript(const std::string& scriptText, std::string& error) {
  error.clear();
  std::istringstream in(scriptText);
  for (std::string line; std::getline(in, line) && line.starts_with("#");)
    if (line.starts_with("# env:")) return argsFromScript("# args:" + line.substr(6), error);
  return {};
}

// ---- Pictures ---------------------------------------------------------------

constexpr const char* kBackends[] = {"osmesa", "egl"};

// The golden images of a case, by picture name: <case>.<name>.png beside the
// script, where <name> holds no dot (so <name>.received.png and
// <name>.diff.png are not goldens).
std::map<std::string, fs::path> goldenImages(const fs::path& script) {
  std::map<std::string, fs::path> out;
  const std::string prefix = script.stem().string() + ".";
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(script.parent_path(), ec)) {
    const std::string f = e.path().filename().string();
    if (!e.is_regular_file() || !f.starts_with(prefix) || !f.ends_with(".png")) continue;
    const std::string name = f.substr(prefix.size(), f.size() - prefix.size() - 4);
    if (!name.empty() && name.find('.') == std::string::npos) out[name] = e.path();
  }
  return out;
}

// The PNGs a run left in out/<case>/, by picture name.
std::map<std::string, fs::path> producedImages(const fs::path& outDir) {
  std::map<std::string, fs::path> out;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(outDir, ec))
    if (e.is_regular_file() && e.path().extension() == ".png") out[e.path().stem().string()] = e.path();
  return out;
}

// "" when the back end opens in this process (and so in btsynth, which sees
// the same environment and libraries), else why not.
std::string backendUnavailable(const std::string& backend) {
  render::Scene tiny;
  tiny.rows = tiny.cols = 1;
  tiny.width = tiny.height = 16;
  tiny.showLegend = false;
  const render::ImageRenderResult r = render::renderToImage(tiny, *render::parseBackendChoice(backend));
  return r.status.ok ? "" : r.status.error;
}

// Holds an exclusive flock for the life of the object: the runs of one case
// on each back end share out/<case>/ and the .received files, and ctest may
// start them side by side.
class FileLock {
 public:
  explicit FileLock(const fs::path& p) : fd_(::open(p.c_str(), O_CREAT | O_RDWR | O_CLOEXEC, 0644)) {
    if (fd_ >= 0 && ::flock(fd_, LOCK_EX) != 0) {
      ::close(fd_);
      fd_ = -1;
    }
  }
  ~FileLock() {
    if (fd_ >= 0) ::close(fd_);
  }
  FileLock(const FileLock&) = delete;
  FileLock& operator=(const FileLock&) = delete;
  bool locked() const { return fd_ >= 0; }

 private:
  int fd_;
};

// Compares what the run drew with the goldens, or rewrites the goldens
// under UPDATE_GOLDEN=1. A mismatch keeps <case>.<name>.received.png and
// <case>.<name>.diff.png beside the golden for a person to look at.
void checkImages(const fs::path& script, const fs::path& outDir) {
  const fs::path dir = script.parent_path();
  const std::string stem = script.stem().string();
  const std::map<std::string, fs::path> goldens = goldenImages(script);
  const std::map<std::string, fs::path> produced = producedImages(outDir);
  auto beside = [&](const std::string& name, const char* suffix) {
    return dir / (stem + "." + name + suffix);
  };
  std::error_code ec;
  auto clearKept = [&](const std::string& name) {
    fs::remove(beside(name, ".received.png"), ec);
    fs::remove(beside(name, ".diff.png"), ec);
  };
  for (const auto& [name, path] : produced) {
    if (name.find('.') != std::string::npos) {
      ADD_FAILURE() << path.string() << ": a picture name holds no dot (the golden would be "
                    << stem << "." << name << ".png)";
      continue;
    }
    if (updating()) {
      fs::copy_file(path, beside(name, ".png"), fs::copy_options::overwrite_existing, ec);
      if (ec) ADD_FAILURE() << "cannot write " << beside(name, ".png").string() << ": " << ec.message();
      else std::cout << "updated " << beside(name, ".png").string() << "\n";
      clearKept(name);
      continue;
    }
    if (!goldens.count(name)) {
      fs::copy_file(path, beside(name, ".received.png"), fs::copy_options::overwrite_existing, ec);
      ADD_FAILURE() << "no golden " << beside(name, ".png").string() << " for " << path.string()
                    << "; it is in " << beside(name, ".received.png").string()
                    << " (UPDATE_GOLDEN=1 creates the golden)";
      continue;
    }
    const render::PngReadResult expected = render::readPng(goldens.at(name).string());
    const render::PngReadResult actual = render::readPng(path.string());
    if (!expected.ok || !actual.ok) {
      ADD_FAILURE() << (expected.ok ? actual.error : expected.error);
      continue;
    }
    const render::CompareResult cmp = render::compareImages(expected.image, actual.image);
    if (cmp.match) {
      clearKept(name);
      continue;
    }
    fs::copy_file(path, beside(name, ".received.png"), fs::copy_options::overwrite_existing, ec);
    std::string kept = beside(name, ".received.png").string();
    if (cmp.error.empty() && render::writePng(beside(name, ".diff.png").string(), cmp.diff).ok)
      kept += " and " + beside(name, ".diff.png").string();
    ADD_FAILURE() << goldens.at(name).string() << ": "
                  << (cmp.error.empty() ? render::describeComparison(cmp) : cmp.error) << "; see " << kept
                  << " (UPDATE_GOLDEN=1 accepts the new picture)";
  }
  for (const auto& [name, path] : goldens) {
    if (produced.count(name)) continue;
    if (updating()) {
      fs::remove(path, ec);
      clearKept(name);
      std::cout << "removed " << path.string() << "\n";
    } else {
      ADD_FAILURE() << "the run drew no " << (outDir / (name + ".png")).string() << " for the golden "
                    << path.string();
    }
  }
}

class GoldenCase : public ::testing::Test {
 public:
  // `backend` "" runs with btsynth's default; otherwise --render backend.
  GoldenCase(fs::path script, std::string backend) : script_(std::move(script)), backend_(std::move(backend)) {}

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
    std::vector<std::string> env = envFromScript(scriptText, argsError);
    ASSERT_EQ(argsError, "") << script_;

    if (!backend_.empty()) {
      const std::string why = backendUnavailable(backend_);
      if (!why.empty()) GTEST_SKIP() << "no " << backend_ << " back end here: " << why;
    }
    const fs::path outDir = dir / "out" / name;
    std::error_code ec;
    fs::create_directories(outDir.parent_path(), ec);
    ASSERT_FALSE(ec) << "cannot make " << outDir.parent_path().string() << ": " << ec.message();
    FileLock lock(outDir.parent_path() / ("." + name + ".lock"));
    ASSERT_TRUE(lock.locked()) << "cannot lock " << outDir.string();
    // Empty, so that only this run's pictures count.
    fs::remove_all(outDir, ec);
    fs::create_directories(outDir, ec);
    ASSERT_FALSE(ec) << "cannot make " << outDir.string() << ": " << ec.message();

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
    if (!backend_.empty()) {
      req.args.push_back("--render");
      req.args.push_back(backend_);
    }
    if (!ownTrace) {
      req.args.push_back("--trace");
      req.args.push_back(tracePath.string());
    }
    req.workingDirectory = dir.string();
    req.extraEnv = {"NO_COLOR=1"};   // transcripts never hold colour codes
    req.extraEnv.insert(req.extraEnv.end(), env.begin(), env.end());
    req.timeout = kCaseTimeout;
    ProcessResult result = runProcess(req);
    // A case pins the mission report lines it tests (`# report:`), no others.
    result.out = narrowMissionReports(result.out, reportPinsFromScript(scriptText));
    const std::string received = renderTranscript(result);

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
    checkImages(script_, outDir);
    fs::remove(outDir, ec);  // only when the case drew nothing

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
  std::string backend_;
};

// Every <feature>/<case>.bts directly under the golden folder, sorted, so
// test order is the same everywhere. Scripts in deeper folders are helpers
// (for `load`), not cases. A case with golden images is registered once per
// back end.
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
    std::vector<std::pair<std::string, std::string>> runs;  // test name, back end
    if (goldenImages(script).empty()) runs.emplace_back(name, "");
    else
      for (const char* b : kBackends) runs.emplace_back(name + "_" + b, b);
    for (const auto& run : runs) {
      const std::string backend = run.second;   // a copy: clang cannot capture a binding
      ::testing::RegisterTest(suite.c_str(), run.first.c_str(), nullptr, nullptr, __FILE__, __LINE__,
                              [script, backend]() -> ::testing::Test* { return new GoldenCase(script, backend); });
    }
  }
}

}  // namespace
}  // namespace btsynth::golden

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  btsynth::golden::registerCases(GOLDEN_DIR);
  return RUN_ALL_TESTS();
}
