// SPDX-License-Identifier: GPL-3.0-or-later
// The prompt's history file: where it lives, its escaping, its cap, and
// silence when it cannot be kept.
#include "interpreter/cli/HistoryFile.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <sys/stat.h>

namespace btsynth::cli {
namespace {

namespace fs = std::filesystem;
using Strings = std::vector<std::string>;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

class History : public ::testing::Test {
 protected:
  void SetUp() override {
    char tmpl[] = "/tmp/btsynth-history-XXXXXX";
    ASSERT_NE(mkdtemp(tmpl), nullptr);
    dir_ = tmpl;
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST(HistoryPath, FollowsXdgThenHome) {
  EXPECT_EQ(historyPath("/state", "/home/u"), "/state/btsynth/history");
  EXPECT_EQ(historyPath(nullptr, "/home/u"), "/home/u/.local/state/btsynth/history");
  EXPECT_EQ(historyPath("", "/home/u"), "/home/u/.local/state/btsynth/history");
  EXPECT_EQ(historyPath("relative/state", "/home/u"), "/home/u/.local/state/btsynth/history");
  EXPECT_EQ(historyPath("/state", nullptr), "/state/btsynth/history");
  EXPECT_EQ(historyPath(nullptr, nullptr), "");
  EXPECT_EQ(historyPath(nullptr, ""), "");
}

TEST(HistoryEncoding, RoundTripsNewlinesAndBackslashes) {
  EXPECT_EQ(encodeHistoryEntry("mission m: G !a &\nF b"), "mission m: G !a &\\nF b");
  EXPECT_EQ(encodeHistoryEntry("a\\nb"), "a\\\\nb");
  for (const std::string& e : {std::string("plain"), std::string("x\ny\n"),
                               std::string("back\\slash\\"), std::string("\\n\n\\")})
    EXPECT_EQ(decodeHistoryEntry(encodeHistoryEntry(e)), e);
  EXPECT_EQ(decodeHistoryEntry("odd\\x\\"), "odd\\x\\");   // unknown escapes are kept
}

TEST_F(History, AppendCreatesTheDirectoriesAndLoadReadsBack) {
  const fs::path path = dir_ / "state/btsynth/history";
  HistoryFile h(path.string());
  EXPECT_TRUE(h.load().empty());
  h.append("world 3 by 3");
  h.append("mission m: G !a &\nF b");
  h.append("");   // never an entry
  EXPECT_EQ(slurp(path), "world 3 by 3\nmission m: G !a &\\nF b\n");
  EXPECT_EQ(HistoryFile(path.string()).load(), (Strings{"world 3 by 3", "mission m: G !a &\nF b"}));
  struct stat st {};
  ASSERT_EQ(stat(path.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0600u);
}

TEST_F(History, LoadKeepsTheNewestAndTrimsTheFile) {
  const fs::path path = dir_ / "history";
  HistoryFile h(path.string(), 3);
  for (const char* e : {"one", "two", "three", "four", "five"}) h.append(e);
  EXPECT_EQ(h.load(), (Strings{"three", "four", "five"}));
  EXPECT_EQ(slurp(path), "three\nfour\nfive\n");
  EXPECT_FALSE(fs::exists(path.string() + ".tmp"));
}

TEST_F(History, BlankLinesInTheFileAreSkipped) {
  const fs::path path = dir_ / "history";
  std::ofstream(path) << "a\n\n\nb\n";
  EXPECT_EQ(HistoryFile(path.string()).load(), (Strings{"a", "b"}));
}

TEST_F(History, AHistoryThatCannotBeKeptIsNoError) {
  // The parent "directory" is a regular file: nothing can be created there.
  std::ofstream(dir_ / "file") << "x";
  HistoryFile h((dir_ / "file/btsynth/history").string());
  h.append("world 3 by 3");
  EXPECT_TRUE(h.load().empty());
  HistoryFile none("");
  none.append("x");
  EXPECT_TRUE(none.load().empty());
  // A directory where the file should be: unreadable, unwritable, silent.
  fs::create_directories(dir_ / "dir/history");
  HistoryFile d((dir_ / "dir/history").string());
  d.append("x");
  EXPECT_TRUE(d.load().empty());
}

}  // namespace
}  // namespace btsynth::cli
