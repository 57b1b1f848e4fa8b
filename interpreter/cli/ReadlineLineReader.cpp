// SPDX-License-Identifier: GPL-3.0-or-later
#include "interpreter/cli/ReadlineLineReader.h"

#include <cassert>
#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>

#include <poll.h>
#include <pthread.h>

#include <readline/history.h>
#include <readline/readline.h>

#include "interpreter/cli/Interrupt.h"

namespace btsynth::cli {
namespace {

ReadlineLineReader* g_active = nullptr;   // readline's callbacks take no context

}  // namespace

ReadlineLineReader::ReadlineLineReader(FILE* in, FILE* out, std::string historyPath,
                                       size_t historyCapacity)
    : in_(in), out_(out), history_(std::move(historyPath), historyCapacity) {
  assert(g_active == nullptr && "one ReadlineLineReader at a time");
  g_active = this;
  rl_readline_name = "btsynth";      // for $if btsynth in ~/.inputrc
  rl_instream = in_;
  rl_outstream = out_;
  rl_catch_signals = 0;              // Ctrl-C is ours (Interrupt.h)
  // Readline's SIGWINCH handler stays installed while we wait in ppoll, so
  // a resize interrupts the wait and is acted on at once (rl_check_signals).
  rl_persistent_signal_handlers = 1;
  rl_attempted_completion_function = &ReadlineLineReader::onComplete;
  // Inside "..." (load, export, snapshot) readline completes file names.
  rl_completer_quote_characters = "\"";
  rl_basic_word_break_characters = " \t\n\"(),!&|:=<>";
  using_history();
  stifle_history(static_cast<int>(historyCapacity));
  for (const std::string& e : history_.load()) {
    add_history(e.c_str());
    lastEntry_ = e;
  }
}

ReadlineLineReader::~ReadlineLineReader() {
  clear_history();
  rl_attempted_completion_function = nullptr;
  g_active = nullptr;
}

std::optional<std::string> ReadlineLineReader::readLine(const std::string& prompt) {
  done_ = false;
  interrupted_ = false;
  line_.reset();
  std::fflush(out_);

  // SIGINT stays blocked except inside ppoll, so a Ctrl-C cannot arrive
  // between looking for one and starting to wait (and then go unnoticed
  // until the next key).
  sigset_t sigint, saved;
  sigemptyset(&sigint);
  sigaddset(&sigint, SIGINT);
  pthread_sigmask(SIG_BLOCK, &sigint, &saved);
  sigset_t waiting = saved;
  sigdelset(&waiting, SIGINT);

  rl_callback_handler_install(prompt.c_str(), &ReadlineLineReader::onLine);
  while (!done_) {
    if (takeInterrupt()) {
      abandonLine();
      interrupted_ = true;
      break;
    }
    pollfd p{fileno(in_), POLLIN, 0};
    const int n = ppoll(&p, 1, nullptr, &waiting);
    if (n < 0 && errno == EINTR) {
      rl_check_signals();
      continue;
    }
    if (n < 0 || (p.revents & POLLNVAL)) {
      // The terminal is gone: the same as Ctrl-D.
      rl_callback_handler_remove();
      break;
    }
    rl_callback_read_char();   // may call onLine, which sets done_
  }
  pthread_sigmask(SIG_SETMASK, &saved, nullptr);
  return line_;
}

void ReadlineLineReader::onLine(char* line) {
  ReadlineLineReader& self = *g_active;
  self.done_ = true;
  if (line != nullptr) {
    self.line_ = line;
    std::free(line);
  } else {
    std::fputc('\n', self.out_);   // so that the shell's prompt starts a new line
  }
  // Removed here, or readline would print the prompt again at once.
  rl_callback_handler_remove();
}

// Ctrl-C: show ^C after the text (as shells do), forget the line, restore
// the terminal.
void ReadlineLineReader::abandonLine() {
  rl_point = rl_end;
  rl_redisplay();
  rl_free_line_state();
  rl_callback_sigcleanup();
  rl_cleanup_after_signal();
  rl_callback_handler_remove();
  std::fputs("^C\n", out_);
  std::fflush(out_);
}

void ReadlineLineReader::addHistory(const std::string& entry) {
  if (entry.empty() || entry == lastEntry_) return;
  add_history(entry.c_str());
  history_.append(entry);
  lastEntry_ = entry;
}

char** ReadlineLineReader::onComplete(const char* text, int, int) {
  if (rl_completion_quote_character == '"') return nullptr;   // file names
  rl_attempted_completion_over = 1;
  ReadlineLineReader& self = *g_active;
  if (!self.completer_) return nullptr;
  self.matches_ = self.completer_(text);
  self.nextMatch_ = 0;
  return rl_completion_matches(text, &ReadlineLineReader::nextMatch);
}

char* ReadlineLineReader::nextMatch(const char*, int) {
  ReadlineLineReader& self = *g_active;
  if (self.nextMatch_ >= self.matches_.size()) return nullptr;
  return strdup(self.matches_[self.nextMatch_++].c_str());   // readline frees it
}

}  // namespace btsynth::cli
