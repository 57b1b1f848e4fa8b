// SPDX-License-Identifier: GPL-3.0-or-later
#include "interpreter/cli/Interrupt.h"

#include <atomic>
#include <cassert>

#include "lang/StatementRunner.h"

namespace btsynth::cli {
namespace {

// Only lock-free atomics may be touched from a signal handler.
std::atomic<bool> g_pending{false};
std::atomic<lang::StatementRunner*> g_target{nullptr};
static_assert(std::atomic<bool>::is_always_lock_free);
static_assert(std::atomic<lang::StatementRunner*>::is_always_lock_free);

extern "C" void onSigint(int) {
  g_pending.store(true);
  if (lang::StatementRunner* r = g_target.load()) r->requestCancel();
}

}  // namespace

InterruptGuard::InterruptGuard() {
  struct sigaction sa {};
  sa.sa_handler = onSigint;
  sigemptyset(&sa.sa_mask);
  // SA_RESTART: a write to the terminal that the signal interrupts goes on,
  // instead of failing with EINTR and leaving std::cout bad (every later
  // line of the session lost: seen under load at the prompt).
  sa.sa_flags = SA_RESTART;
  sigaction(SIGINT, &sa, &previous_);
  g_pending.store(false);
}

InterruptGuard::~InterruptGuard() { sigaction(SIGINT, &previous_, nullptr); }

bool takeInterrupt() { return g_pending.exchange(false); }

CancelScope::CancelScope(lang::StatementRunner& runner) {
  [[maybe_unused]] lang::StatementRunner* old = g_target.exchange(&runner);
  assert(old == nullptr && "CancelScopes do not nest");
}

CancelScope::~CancelScope() { g_target.store(nullptr); }

}  // namespace btsynth::cli
