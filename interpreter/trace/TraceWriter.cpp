// SPDX-License-Identifier: GPL-3.0-or-later
#include "interpreter/trace/TraceWriter.h"

#include "interpreter/model/SimTime.h"

#include <sys/stat.h>

#include <cerrno>
#include <cstring>

namespace btsynth::interp {

TraceWriter::~TraceWriter() {
  if (file_) std::fclose(file_);
}

std::optional<std::string> TraceWriter::open(const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) return "cannot write the trace '" + path + "': " + std::strerror(errno);
  if (file_) std::fclose(file_);
  file_ = f;
  path_ = path;
  return std::nullopt;
}

void TraceWriter::write(uint64_t ticks, const char* ev, Json fields) {
  Json line = Json::object();
  // ticks / 10.0 is the double nearest to the decimal, so the shortest
  // round-trip form prints "12.3", never "12.300000000000001".
  line["t"] = SimTime::ofTicks(ticks).seconds();
  line["ev"] = ev;
  for (auto& [k, v] : fields.items()) line[k] = std::move(v);
  std::string text = line.dump(-1, ' ', false, Json::error_handler_t::replace);
  if (file_ && !failed_) {
    text.push_back('\n');
    if (std::fwrite(text.data(), 1, text.size(), file_) != text.size() || std::fflush(file_) != 0) {
      failed_ = true;
      error_ = "writing the trace '" + path_ + "' failed: " + std::strerror(errno) +
               "; the run goes on without it";
    }
    text.pop_back();
  }
  lines_.push_back(std::move(text));
}

std::optional<std::string> TraceWriter::takeError() {
  // Removing an open file is no write error: the lines would go on into an
  // inode nobody can read. Checked here, once a statement, not every line.
  struct stat st {};
  if (file_ && !failed_ && fstat(fileno(file_), &st) == 0 && S_ISREG(st.st_mode) && st.st_nlink == 0) {
    failed_ = true;
    error_ = "the trace '" + path_ + "' was removed; the run goes on without it";
  }
  auto e = std::move(error_);
  error_.reset();
  return e;
}

}  // namespace btsynth::interp
