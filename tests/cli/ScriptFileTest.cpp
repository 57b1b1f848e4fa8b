// SPDX-License-Identifier: GPL-3.0-or-later
// Reading scripts: files and pipes through one path, errors with errno's
// words, the size cap at its exact boundary.
#include "interpreter/cli/ScriptFile.h"

#include <filesystem>
#include <fstream>
#include <thread>

#include <gtest/gtest.h>
#include <unistd.h>

namespace btsynth::cli {
namespace {

namespace fs = std::filesystem;
using namespace std::string_literals;

class ScriptFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    char tmpl[] = "/tmp/btsynth-script-XXXXXX";
    ASSERT_NE(mkdtemp(tmpl), nullptr);
    dir_ = tmpl;
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string file(const std::string& name, const std::string& text) {
    const std::string p = (dir_ / name).string();
    std::ofstream(p, std::ios::binary) << text;
    return p;
  }
  fs::path dir_;
};

TEST_F(ScriptFileTest, ReadsTheWholeFileByteForByte) {
  const std::string text = "world 3 by 3\r\n# comment\n\0binary\xff"s;
  ScriptText r = readScriptFile(file("a.bts", text));
  EXPECT_TRUE(r.ok());
  EXPECT_EQ(r.text, text);
  EXPECT_TRUE(readScriptFile(file("empty.bts", "")).ok());
}

TEST_F(ScriptFileTest, MissingFile) {
  ScriptText r = readScriptFile("no/such.bts");
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(r.error, "cannot read 'no/such.bts': No such file or directory");
  EXPECT_EQ(r.text, "");
}

TEST_F(ScriptFileTest, Directory) {
  EXPECT_EQ(readScriptFile(dir_.string()).error,
            "cannot read '" + dir_.string() + "': Is a directory");
}

TEST_F(ScriptFileTest, SizeCapIsInclusive) {
  EXPECT_TRUE(readScriptFile(file("at.bts", std::string(1000, 'x')), 1000).ok());
  ScriptText over = readScriptFile(file("over.bts", std::string(1001, 'x')), 1000);
  EXPECT_EQ(over.error, "'" + (dir_ / "over.bts").string() +
                            "' is larger than the 1000-byte limit for a script");
  EXPECT_EQ(over.text, "");
}

TEST_F(ScriptFileTest, TheDefaultCapIs16MiB) {
  EXPECT_EQ(kMaxScriptBytes, 16u * 1024 * 1024);
  ScriptText over = readScriptFile(file("big.bts", std::string(kMaxScriptBytes + 1, '#')));
  EXPECT_EQ(over.error,
            "'" + (dir_ / "big.bts").string() + "' is larger than the 16 MiB limit for a script");
}

TEST_F(ScriptFileTest, APipeReadsLikeAFile) {
  int fds[2];
  ASSERT_EQ(pipe(fds), 0);
  // Larger than a pipe's buffer, so the reader must loop while we write.
  const std::string text(200000, 'y');
  std::thread writer([&] {
    size_t done = 0;
    while (done < text.size()) {
      ssize_t n = ::write(fds[1], text.data() + done, text.size() - done);
      if (n <= 0) break;
      done += static_cast<size_t>(n);
    }
    close(fds[1]);
  });
  ScriptText r = readScriptFd(fds[0], "<stdin>");
  writer.join();
  close(fds[0]);
  EXPECT_TRUE(r.ok());
  EXPECT_EQ(r.text, text);
}

TEST_F(ScriptFileTest, AClosedDescriptorIsAReadError) {
  EXPECT_EQ(readScriptFd(-1, "<stdin>").error, "cannot read '<stdin>': Bad file descriptor");
}

}  // namespace
}  // namespace btsynth::cli
