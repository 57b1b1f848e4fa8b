// SPDX-License-Identifier: GPL-3.0-or-later
// A StatementRunner that stands in for the Session in the prompt's tests and
// in cli_fake_prompt. It records what it was asked to run and answers by a
// few fixed rules, so each test can predict every line of output.
#pragma once

#include <atomic>
#include <ostream>
#include <string>
#include <vector>

#include "lang/StatementRunner.h"
#include "lang/Source.h"

namespace btsynth::cli::test {

class FakeRunner final : public lang::StatementRunner {
 public:
  struct Run {
    std::string name;
    std::string text;
    friend bool operator==(const Run&, const Run&) = default;
  };

  // Writes "ran: TEXT" for each run to `out` and "NAME:1:1: error: ..."
  // for failing ones to `err`.
  FakeRunner(std::ostream& out, std::ostream& err) : out_(out), err_(err) {}

  // `quit` quits; text containing "bad" fails; `spin` waits (up to 10 s)
  // until requestCancel; `raise` sends itself SIGINT and reports whether
  // requestCancel came; anything else succeeds.
  lang::RunStatus runSource(const lang::SourceBuffer& source) override;

  // Unfinished when the text ends in '&' or ',' or has an unclosed '(' (the
  // real parser's rule, reduced to what the tests type).
  bool inputIncomplete(std::string_view text) const override;

  // The sorted words of a fixed list that start with `prefix`.
  std::vector<std::string> completions(std::string_view prefix) const override;

  void requestCancel() override { cancelRequests_.fetch_add(1); }

  const std::vector<Run>& runs() const { return runs_; }
  int cancelRequests() const { return cancelRequests_.load(); }

 private:
  std::ostream& out_;
  std::ostream& err_;
  std::vector<Run> runs_;
  std::atomic<int> cancelRequests_{0};
};

// Hands a runner that the test keeps to code that wants to own one
// (RunnerFactory), so the test can look at it afterwards.
class BorrowedRunner final : public lang::StatementRunner {
 public:
  explicit BorrowedRunner(lang::StatementRunner& r) : r_(r) {}
  lang::RunStatus runSource(const lang::SourceBuffer& s) override { return r_.runSource(s); }
  bool inputIncomplete(std::string_view t) const override { return r_.inputIncomplete(t); }
  std::vector<std::string> completions(std::string_view p) const override {
    return r_.completions(p);
  }
  void requestCancel() override { r_.requestCancel(); }

 private:
  lang::StatementRunner& r_;
};

}  // namespace btsynth::cli::test
