// SPDX-License-Identifier: GPL-3.0-or-later
// PNG files through libpng. Reading accepts any PNG (grey, palette, 16-bit,
// with or without alpha) and converts it to RGBA8; writing always writes RGBA8.
// Failures are values carrying the message a user sees.
#pragma once

#include <string>

#include "render/Image.h"

namespace btsynth::render {

struct PngWriteResult {
  bool ok = false;
  std::string error;  // "cannot write 'x.png': Permission denied"
};

struct PngReadResult {
  bool ok = false;
  std::string error;  // "cannot read 'x.png': No such file or directory"
  Image image;
};

PngWriteResult writePng(const std::string& path, const Image& image);
PngReadResult readPng(const std::string& path);

}  // namespace btsynth::render
