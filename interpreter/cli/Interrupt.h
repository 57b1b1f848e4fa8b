// SPDX-License-Identifier: GPL-3.0-or-later
// Ctrl-C at the prompt. While an InterruptGuard lives, SIGINT never kills
// the program: it is recorded as a pending interrupt (the line reader
// discards the half-typed line), and while a CancelScope lives it is also
// forwarded to that runner's requestCancel(), which is async-signal-safe.
#pragma once

#include <csignal>

namespace btsynth::lang { class StatementRunner; }

namespace btsynth::cli {

class InterruptGuard {
 public:
  InterruptGuard();    // installs the handler (no SA_RESTART: reads see EINTR)
  ~InterruptGuard();   // restores the previous disposition
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;

 private:
  struct sigaction previous_ {};
};

// Consumes the pending interrupt: true when Ctrl-C came since the last call.
bool takeInterrupt();

// Makes `runner` the target of Ctrl-C for the duration of one runSource.
class CancelScope {
 public:
  explicit CancelScope(lang::StatementRunner& runner);
  ~CancelScope();
  CancelScope(const CancelScope&) = delete;
  CancelScope& operator=(const CancelScope&) = delete;
};

}  // namespace btsynth::cli
