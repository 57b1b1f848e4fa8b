// SPDX-License-Identifier: GPL-3.0-or-later
// Writing the files statements name (`export`, `save`, `snapshot`): missing
// folders on the way are made, as `snapshot every 1 s "frames/f%04d.png"`
// leads a user to expect of every statement that writes.
#pragma once

#include <optional>
#include <string>

namespace btsynth::interp {

// Makes the folders above `path`; when that fails, writing the file says why.
void makeParentFolders(const std::string& path);

// Writes `text` to `path` (folders made, truncated); the error names the
// path and the reason.
std::optional<std::string> writeFile(const std::string& path, const std::string& text);

}  // namespace btsynth::interp
