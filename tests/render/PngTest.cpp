// SPDX-License-Identifier: GPL-3.0-or-later
#include <gtest/gtest.h>
#include <png.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>

#include "render/Png.h"

namespace btsynth::render {
namespace {

std::string tempPath(const std::string& name) {
  return ::testing::TempDir() + "btsynth_png_" + std::to_string(getpid()) + "_" + name;
}

Image pattern(int w, int h) {
  Image img(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      img.set(x, y,
              {std::uint8_t(x * 37 + y), std::uint8_t(y * 91), std::uint8_t(x ^ y),
               std::uint8_t(255 - x)});
  return img;
}

TEST(Png, RoundTripKeepsEveryPixelAndChannel) {
  Image img = pattern(37, 23);  // odd sizes catch stride mistakes
  std::string path = tempPath("roundtrip.png");
  PngWriteResult w = writePng(path, img);
  ASSERT_TRUE(w.ok) << w.error;
  PngReadResult r = readPng(path);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.image.width, 37);
  EXPECT_EQ(r.image.height, 23);
  EXPECT_EQ(r.image.at(0, 0), (Rgba{0, 0, 0, 255}));
  EXPECT_EQ(r.image.at(36, 22),
            (Rgba{std::uint8_t(36 * 37 + 22), std::uint8_t(22 * 91), std::uint8_t(36 ^ 22), 219}));
  EXPECT_TRUE(r.image == img);
  std::remove(path.c_str());
}

TEST(Png, WriteToMissingDirectoryIsAnError) {
  PngWriteResult w = writePng("/nonexistent-btsynth-dir/x.png", pattern(4, 4));
  EXPECT_FALSE(w.ok);
  EXPECT_EQ(w.error, "cannot write '/nonexistent-btsynth-dir/x.png': No such file or directory");
}

TEST(Png, WriteEmptyImageIsAnError) {
  PngWriteResult w = writePng(tempPath("empty.png"), Image());
  EXPECT_FALSE(w.ok);
  EXPECT_EQ(w.error,
            "cannot write '" + tempPath("empty.png") + "': the image is empty or malformed");
}

TEST(Png, ReadMissingFileIsAnError) {
  PngReadResult r = readPng("/nonexistent-btsynth-dir/x.png");
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.error, "cannot read '/nonexistent-btsynth-dir/x.png': No such file or directory");
}

TEST(Png, ReadNonPngIsAnError) {
  std::string path = tempPath("text.png");
  std::ofstream(path) << "this is not a picture\n";
  PngReadResult r = readPng(path);
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.error, "cannot read '" + path + "': not a PNG file");
  std::remove(path.c_str());
}

TEST(Png, ReadTruncatedPngIsAnError) {
  std::string path = tempPath("cut.png");
  ASSERT_TRUE(writePng(path, pattern(64, 64)).ok);
  std::ifstream in(path, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), {});
  in.close();
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes.substr(0, bytes.size() / 2);
  PngReadResult r = readPng(path);
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.error.rfind("cannot read '" + path + "': ", 0), 0u) << r.error;
  EXPECT_EQ(r.image.width, 0);
  std::remove(path.c_str());
}

// Goldens written by other tools may be grey or without alpha; reading
// normalises them to RGBA8.
TEST(Png, ReadGreyImageExpandsToOpaqueRgba) {
  std::string path = tempPath("grey.png");
  std::FILE* f = std::fopen(path.c_str(), "wb");
  ASSERT_NE(f, nullptr);
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  png_init_io(png, f);
  png_set_IHDR(png, info, 3, 2, 8, PNG_COLOR_TYPE_GRAY, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  png_byte row0[3] = {0, 128, 255}, row1[3] = {10, 20, 30};
  png_write_row(png, row0);
  png_write_row(png, row1);
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  std::fclose(f);

  PngReadResult r = readPng(path);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.image.width, 3);
  EXPECT_EQ(r.image.height, 2);
  EXPECT_EQ(r.image.at(1, 0), (Rgba{128, 128, 128, 255}));
  EXPECT_EQ(r.image.at(2, 1), (Rgba{30, 30, 30, 255}));
  std::remove(path.c_str());
}

}  // namespace
}  // namespace btsynth::render
