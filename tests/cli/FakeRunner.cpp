// SPDX-License-Identifier: GPL-3.0-or-later
#include "tests/cli/FakeRunner.h"

#include <algorithm>
#include <chrono>
#include <csignal>
#include <thread>

namespace btsynth::cli::test {

lang::RunStatus FakeRunner::runSource(const lang::SourceBuffer& source) {
  const std::string& text = source.text();
  runs_.push_back({source.name(), text});
  if (text == "quit") return lang::RunStatus::Quit;
  if (text.find("bad") != std::string::npos) {
    err_ << source.name() << ":1:1: error: unknown statement" << std::endl;
    return lang::RunStatus::Error;
  }
  if (text == "spin") {
    const int before = cancelRequests_.load();
    out_ << "spinning" << std::endl;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
    while (cancelRequests_.load() == before && std::chrono::steady_clock::now() < deadline)
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    out_ << (cancelRequests_.load() != before ? "cancelled" : "not cancelled") << std::endl;
    return lang::RunStatus::Ok;
  }
  if (text == "raise") {
    const int before = cancelRequests_.load();
    std::raise(SIGINT);
    out_ << (cancelRequests_.load() != before ? "cancelled" : "not cancelled") << std::endl;
    return lang::RunStatus::Ok;
  }
  out_ << "ran: " << text << std::endl;
  return lang::RunStatus::Ok;
}

bool FakeRunner::inputIncomplete(std::string_view text) const {
  const auto open = std::count(text.begin(), text.end(), '(');
  const auto close = std::count(text.begin(), text.end(), ')');
  const size_t last = text.find_last_not_of(" \t");
  return open > close ||
         (last != std::string_view::npos && (text[last] == '&' || text[last] == ','));
}

std::vector<std::string> FakeRunner::completions(std::string_view prefix) const {
  static const std::vector<std::string> words = {"mission", "obstacle", "object", "quit",
                                                 "region", "run", "world"};
  std::vector<std::string> out;
  for (const std::string& w : words)
    if (w.starts_with(prefix)) out.push_back(w);
  return out;
}

}  // namespace btsynth::cli::test
