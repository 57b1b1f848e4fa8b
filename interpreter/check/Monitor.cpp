// SPDX-License-Identifier: GPL-3.0-or-later
#include "interpreter/check/Monitor.h"

#include <cmath>
#include <optional>
#include <vector>

namespace btsynth::check {

std::string ConjunctReport::line() const {
  const char* tag = verdict == ConjunctVerdict::Ok ? "  ok   " : verdict == ConjunctVerdict::Open ? "  open " : "  FAIL ";
  return tag + formula + ": " + detail;
}

namespace {

std::string times(uint64_t n, const char* one, const char* many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

ConjunctReport report(const lang::Conjunct& c, const std::string& text, ConjunctVerdict v, std::string detail) {
  ConjunctReport r;
  r.kind = c.kind;
  r.formula = text;
  r.verdict = v;
  r.detail = std::move(detail);
  return r;
}

// The first observation where s fails, with why.
struct FirstFailure {
  double t = 0;
  double trigger = 0;
  std::string why;
};

// G s: s in every observation.
class SafetyMonitor final : public Monitor {
 public:
  SafetyMonitor(const lang::Conjunct& c, std::string text) : c_(c), text_(std::move(text)) {}

  void observe(const Observation& o) override {
    ++observations_;
    tick_ = o.tick;
    if (evalState(*c_.body, *o.ctx)) return;
    ++failures_;
    if (!first_) first_ = FirstFailure{o.t, 0, describeState(*c_.body, *o.ctx)};
  }

  ConjunctReport finish(const WindowEnd& end) override {
    if (!first_)
      return report(c_, text_, ConjunctVerdict::Ok, "held over " + times(observations_, "observation", "observations"));
    return report(c_, text_, ConjunctVerdict::Fail,
                  "violated at t=" + timeText(first_->t, tick_) + ": " + first_->why + " (" +
                      std::to_string(failures_) + " of " + times(observations_, "observation", "observations") + ")");
  }

 private:
  lang::Conjunct c_;
  std::string text_;
  uint64_t observations_ = 0, failures_ = 0;
  std::optional<FirstFailure> first_;
  double tick_ = kDefaultTick;
};

// F s: s in some observation.
class ReachMonitor final : public Monitor {
 public:
  ReachMonitor(const lang::Conjunct& c, std::string text) : c_(c), text_(std::move(text)) {}

  void observe(const Observation& o) override {
    if (!seen_ && evalState(*c_.body, *o.ctx)) {
      seen_ = o.t;
      tick_ = o.tick;
    }
  }

  ConjunctReport finish(const WindowEnd& end) override {
    if (seen_) return report(c_, text_, ConjunctVerdict::Ok, "witnessed at t=" + timeText(*seen_, tick_));
    if (end.loopFrom)
      return report(c_, text_, ConjunctVerdict::Fail,
                    "never witnessed: the run repeats from t=" + timeText(*end.loopFrom, end.tick) + " for ever");
    if (end.done)
      return report(c_, text_, ConjunctVerdict::Fail, "not witnessed before done at t=" + timeText(end.t, end.tick));
    return report(c_, text_, ConjunctVerdict::Open, "not yet witnessed");
  }

 private:
  lang::Conjunct c_;
  std::string text_;
  std::optional<double> seen_;
  double tick_ = kDefaultTick;
};

// G F s: the observations where s holds, counted.
class RecurMonitor final : public Monitor {
 public:
  RecurMonitor(const lang::Conjunct& c, std::string text) : c_(c), text_(std::move(text)) {}

  void observe(const Observation& o) override {
    if (!evalState(*c_.body, *o.ctx)) return;
    ++count_;
    inLoop_ += o.inLoop;
    last_ = o.t;
    tick_ = o.tick;
  }

  ConjunctReport finish(const WindowEnd& end) override {
    if (end.loopFrom) {
      const std::string from = timeText(*end.loopFrom, end.tick);
      if (inLoop_ == 0)
        return report(c_, text_, ConjunctVerdict::Fail,
                      "not witnessed in the part that repeats for ever (from t=" + from + ")" +
                          (count_ ? ", only " + times(count_, "time", "times") + " before it" : std::string()));
      return report(c_, text_, ConjunctVerdict::Ok,
                    "witnessed " + times(inLoop_, "time", "times") + " in the part that repeats from t=" + from);
    }
    if (count_ == 1) return report(c_, text_, ConjunctVerdict::Ok, "witnessed once (at t=" + timeText(last_, tick_) + ")");
    if (count_ > 1)
      return report(c_, text_, ConjunctVerdict::Ok,
                    "witnessed " + std::to_string(count_) + " times (last at t=" + timeText(last_, tick_) + ")");
    if (end.done && end.cycles >= 1)
      return report(c_, text_, ConjunctVerdict::Fail,
                    "never witnessed, but done reports " + times(static_cast<uint64_t>(end.cycles), "cycle", "cycles"));
    if (end.done) return report(c_, text_, ConjunctVerdict::Open, "not witnessed (done after 0 cycles)");
    return report(c_, text_, ConjunctVerdict::Open, "not yet witnessed");
  }

 private:
  lang::Conjunct c_;
  std::string text_;
  uint64_t count_ = 0, inLoop_ = 0;
  double last_ = 0;
  double tick_ = kDefaultTick;
};

// G (q -> X s): at every decision point where q holds, s holds at the next
// decision point: the arrival of the move departing now, or the next tick
// when the robot stays.
class NextResponseMonitor final : public Monitor {
 public:
  NextResponseMonitor(const lang::Conjunct& c, std::string text) : c_(c), text_(std::move(text)) {}

  void between(double next, const EvalContext& persisted) override {
    if (due_ && *due_ < next - kTimeEpsilon) answer(*due_, persisted);
  }

  void observe(const Observation& o) override {
    tick_ = o.tick;
    if (waitingArrival_ && o.arrived) answer(o.t, *o.ctx);
    else if (due_ && std::fabs(*due_ - o.t) <= kTimeEpsilon) answer(o.t, *o.ctx);
    if (!o.atRest || waitingArrival_ || due_ || !evalState(*c_.trigger, *o.ctx)) return;
    ++triggers_;
    trigger_ = o.t;
    if (o.departed) waitingArrival_ = true;
    else due_ = o.t + o.tick;
  }

  ConjunctReport finish(const WindowEnd& end) override {
    uint64_t pending = (waitingArrival_ || due_) ? 1 : 0;
    if (first_)
      return report(c_, text_, ConjunctVerdict::Fail,
                    "violated at t=" + timeText(first_->t, tick_) + " (triggered at t=" +
                        timeText(first_->trigger, tick_) + "): " + first_->why);
    if (triggers_ == 0) return report(c_, text_, ConjunctVerdict::Ok, "never triggered");
    uint64_t answered = triggers_ - pending;
    std::string detail = answered == 1 ? std::string("answered 1 trigger")
                                       : "answered all " + std::to_string(answered) + " triggers";
    if (pending) detail = answered == 0 ? std::string("1 trigger, pending at the end") : detail + ", 1 pending at the end";
    return report(c_, text_, ConjunctVerdict::Ok, detail);
  }

 private:
  void answer(double t, const EvalContext& ctx) {
    waitingArrival_ = false;
    due_.reset();
    if (!first_ && !evalState(*c_.body, ctx)) first_ = FirstFailure{t, trigger_, describeState(*c_.body, ctx)};
  }

  lang::Conjunct c_;
  std::string text_;
  uint64_t triggers_ = 0;
  double trigger_ = 0;
  bool waitingArrival_ = false;
  std::optional<double> due_;
  std::optional<FirstFailure> first_;
  double tick_ = kDefaultTick;
};

// G (q -> G s): from the first observation where q holds on, s always.
class PersistResponseMonitor final : public Monitor {
 public:
  PersistResponseMonitor(const lang::Conjunct& c, std::string text) : c_(c), text_(std::move(text)) {}

  void observe(const Observation& o) override {
    tick_ = o.tick;
    if (!trigger_ && evalState(*c_.trigger, *o.ctx)) trigger_ = o.t;
    const bool s = evalState(*c_.body, *o.ctx);
    // In a lasso the repeating part comes again after any trigger.
    if (o.inLoop && !s && !loopFailure_) loopFailure_ = FirstFailure{o.t, 0, describeState(*c_.body, *o.ctx)};
    if (!trigger_) return;
    ++observations_;
    if (!first_ && !s) first_ = FirstFailure{o.t, *trigger_, describeState(*c_.body, *o.ctx)};
  }

  ConjunctReport finish(const WindowEnd& end) override {
    if (!trigger_) return report(c_, text_, ConjunctVerdict::Ok, "never triggered");
    if (first_)
      return report(c_, text_, ConjunctVerdict::Fail,
                    "violated at t=" + timeText(first_->t, tick_) + " (triggered at t=" +
                        timeText(first_->trigger, tick_) + "): " + first_->why);
    if (loopFailure_)
      return report(c_, text_, ConjunctVerdict::Fail,
                    "violated when the part that repeats comes again (triggered at t=" + timeText(*trigger_, tick_) +
                        "; at t=" + timeText(loopFailure_->t, tick_) + " " + loopFailure_->why + ")");
    return report(c_, text_, ConjunctVerdict::Ok,
                  "triggered at t=" + timeText(*trigger_, tick_) + ", held over " +
                      times(observations_, "observation", "observations"));
  }

 private:
  lang::Conjunct c_;
  std::string text_;
  std::optional<double> trigger_;
  uint64_t observations_ = 0;
  std::optional<FirstFailure> first_, loopFailure_;
  double tick_ = kDefaultTick;
};

// G (q -> F s): every rise of q is answered by a later-or-equal observation
// where s holds.
class ReactionMonitor final : public Monitor {
 public:
  ReactionMonitor(const lang::Conjunct& c, std::string text, std::string triggerText)
      : c_(c), text_(std::move(text)), trigger_text_(std::move(triggerText)) {}

  void observe(const Observation& o) override {
    tick_ = o.tick;
    bool q = evalState(*c_.trigger, *o.ctx);
    if (q && !previous_) triggers_.push_back(Trigger{o.t, std::nullopt});
    previous_ = q;
    if (o.inLoop && evalState(*c_.body, *o.ctx)) answeredInLoop_ = true;
    if (unanswered_ < triggers_.size() && evalState(*c_.body, *o.ctx)) {
      for (size_t i = unanswered_; i < triggers_.size(); ++i) triggers_[i].answer = o.t;
      unanswered_ = triggers_.size();
    }
  }

  ConjunctReport finish(const WindowEnd& end) override {
    if (triggers_.empty()) return report(c_, text_, ConjunctVerdict::Ok, "never triggered");
    constexpr size_t kShown = 5;
    std::string detail;
    for (size_t i = 0; i < triggers_.size() && i < kShown; ++i) {
      const Trigger& tr = triggers_[i];
      if (i) detail += "; ";
      detail += trigger_text_ + " at t=" + timeText(tr.t, tick_);
      if (tr.answer) detail += " answered at t=" + timeText(*tr.answer, tick_);
      else detail += end.done ? " never answered" : " pending";
    }
    size_t pending = triggers_.size() - unanswered_;
    if (triggers_.size() > kShown) {
      size_t hidden = triggers_.size() - kShown;
      size_t hiddenPending = std::min(hidden, pending);
      detail += "; and " + std::to_string(hidden) + " more";
      if (hiddenPending)
        detail += " (" + std::to_string(hiddenPending) + (end.done ? " never answered)" : " pending)");
    }
    ConjunctVerdict v = pending == 0 ? ConjunctVerdict::Ok : end.done ? ConjunctVerdict::Fail : ConjunctVerdict::Open;
    if (pending > 0 && end.loopFrom) {
      // The repeating part answers them next time round, if s holds in it.
      v = answeredInLoop_ ? ConjunctVerdict::Ok : ConjunctVerdict::Fail;
      if (!answeredInLoop_) detail += "; never answered: the run repeats from t=" + timeText(*end.loopFrom, end.tick) + " for ever";
    }
    return report(c_, text_, v, detail);
  }

 private:
  struct Trigger {
    double t;
    std::optional<double> answer;
  };
  lang::Conjunct c_;
  std::string text_;
  std::string trigger_text_;
  std::vector<Trigger> triggers_;
  size_t unanswered_ = 0;     // triggers_[unanswered_..] wait for s
  bool answeredInLoop_ = false;   // s holds somewhere in a lasso's repeating part
  bool previous_ = false;     // q at the previous observation; false before the window
  double tick_ = kDefaultTick;
};

}  // namespace

std::unique_ptr<Monitor> makeMonitor(const lang::Conjunct& conjunct, std::string text, std::string triggerText) {
  switch (conjunct.kind) {
    case lang::ConjunctKind::Safety: return std::make_unique<SafetyMonitor>(conjunct, std::move(text));
    case lang::ConjunctKind::Reach: return std::make_unique<ReachMonitor>(conjunct, std::move(text));
    case lang::ConjunctKind::Recur: return std::make_unique<RecurMonitor>(conjunct, std::move(text));
    case lang::ConjunctKind::NextResponse: return std::make_unique<NextResponseMonitor>(conjunct, std::move(text));
    case lang::ConjunctKind::PersistResponse:
      return std::make_unique<PersistResponseMonitor>(conjunct, std::move(text));
    case lang::ConjunctKind::Reaction:
      return std::make_unique<ReactionMonitor>(conjunct, std::move(text), std::move(triggerText));
  }
  return nullptr;
}

}  // namespace btsynth::check
