// SPDX-License-Identifier: GPL-3.0-or-later
#include "interpreter/check/TraceCheck.h"

#include <cctype>
#include <cmath>

#include "lang/Classifier.h"
#include "lang/Parser.h"

namespace btsynth::check {

const char* missionVerdictText(MissionVerdict v) {
  switch (v) {
    case MissionVerdict::Satisfied: return "satisfied";
    case MissionVerdict::SatisfiedSoFar: return "satisfied so far";
    case MissionVerdict::Violated: return "VIOLATED";
    case MissionVerdict::NotStarted: return "not started";
    case MissionVerdict::NotDeclared: return "no mission of that name in the trace";
    case MissionVerdict::Unreadable: return "cannot be checked";
    case MissionVerdict::Failed: return "FAILED";
    case MissionVerdict::Cancelled: return "cancelled";
  }
  return "";
}

namespace {

// The world, cell, move, fact and collision lines among events[0, end).
size_t gridEventCount(const std::vector<TraceEvent>& events, size_t end);

constexpr size_t kShownViolations = 20;

std::string collapseSpaces(std::string_view text) {
  std::string out;
  bool space = false;
  for (char ch : text) {
    if (std::isspace(static_cast<unsigned char>(ch))) {
      space = !out.empty();
      continue;
    }
    if (space) out += ' ';
    space = false;
    out += ch;
  }
  return out;
}

// The text a sub-formula covers in the formula as written. Ranges are 1-based
// with an inclusive end; a range that does not fit the text (it should always
// fit) falls back to the Spot form.
std::string writtenText(const std::string& source, const lang::Formula& f) {
  std::vector<size_t> starts{0};
  for (size_t i = 0; i < source.size(); ++i)
    if (source[i] == '\n') starts.push_back(i + 1);
  auto offset = [&](lang::SourceLoc loc) -> std::optional<size_t> {
    if (!loc.valid() || loc.line > starts.size() || loc.col == 0) return std::nullopt;
    size_t off = starts[loc.line - 1] + loc.col - 1;
    if (off >= source.size()) return std::nullopt;
    return off;
  };
  auto b = offset(f.range.begin), e = offset(f.range.end);
  if (!b || !e || *e < *b) return lang::toSpotString(f);
  return collapseSpaces(std::string_view(source).substr(*b, *e - *b + 1));
}

const MissionEvent* missionLine(const std::vector<TraceEvent>& events, const std::string& name, size_t before) {
  const MissionEvent* found = nullptr;
  for (size_t i = 0; i < before && i < events.size(); ++i)
    if (auto* m = std::get_if<MissionEvent>(&events[i].body); m && m->name == name) found = m;
  return found;
}

struct Classified {
  lang::ClassifiedMission mission;
  std::string problem;        // empty on success
};

Classified classify(const std::string& name, const std::string& formula) {
  Classified out;
  lang::SourceBuffer buffer("<mission " + name + ">", formula);
  lang::FormulaParseResult parsed = lang::parseFormula(buffer);
  if (!parsed.formula) {
    out.problem = "formula '" + formula + "' does not parse: " +
                  (parsed.diagnostics.empty() ? std::string("no diagnostic") : parsed.diagnostics.front().message);
    return out;
  }
  auto classified = lang::classifyMission(*parsed.formula);
  if (auto* d = std::get_if<lang::Diagnostic>(&classified)) {
    out.problem = "formula '" + formula + "' is outside the fragment: " + d->message;
    return out;
  }
  out.mission = std::get<lang::ClassifiedMission>(std::move(classified));
  return out;
}

// The observation loop over one window (docs/trace-check.md, "Observations").
CheckReport checkRun(const std::vector<TraceEvent>& events, size_t startIndex, bool gridRules) {
  const auto& start = std::get<StartEvent>(events[startIndex].body);
  CheckReport rep;
  rep.mission = start.mission;
  rep.begin = events[startIndex].t;

  const MissionEvent* decl = missionLine(events, start.mission, startIndex);
  if (!decl) {
    rep.verdict = MissionVerdict::NotDeclared;
    rep.problem = "started on line " + std::to_string(events[startIndex].line) + " with no mission line before";
    return rep;
  }
  rep.formula = decl->formula;
  Classified classified = classify(decl->name, decl->formula);
  if (!classified.problem.empty()) {
    rep.verdict = MissionVerdict::Unreadable;
    rep.problem = classified.problem;
    return rep;
  }

  // The window closes with the mission's done line (included) or before the
  // next start line; otherwise it runs to the end of the trace.
  size_t close = events.size();
  std::optional<size_t> loopLine;
  for (size_t j = startIndex + 1; j < events.size(); ++j) {
    if (auto* d = std::get_if<DoneEvent>(&events[j].body); d && d->mission == start.mission) {
      close = j + 1;
      rep.done = true;
      rep.cycles = d->cycles;
      break;
    }
    if (auto* st = std::get_if<StopEvent>(&events[j].body); st && st->mission == start.mission) {
      close = j + 1;
      rep.stopped = true;
      rep.stopReason = st->cancelled ? "cancelled" : st->reason;
      rep.stopCode = st->code;
      rep.stopAfterChange = st->afterChange;
      rep.verdict = st->cancelled ? MissionVerdict::Cancelled : MissionVerdict::Failed;
      break;
    }
    if (auto* s = std::get_if<StartEvent>(&events[j].body)) {
      close = j;
      rep.endedBy = s->mission;
      break;
    }
    if (auto* e = std::get_if<EndEvent>(&events[j].body)) rep.lastRunEnd = e->reason;
    if (auto* l = std::get_if<LoopEvent>(&events[j].body)) {
      // A lasso: the window ends here, and the run from `from` repeats.
      rep.loopFrom = l->from;
      loopLine = j;
      close = j + 1;
      break;
    }
  }

  std::vector<std::unique_ptr<Monitor>> monitors;
  for (const lang::Conjunct& c : classified.mission.conjuncts) {
    std::string text = writtenText(decl->formula, *c.source);
    std::string trigger = c.trigger ? writtenText(decl->formula, *c.trigger) : std::string();
    monitors.push_back(makeMonitor(c, std::move(text), std::move(trigger)));
    if (c.kind == lang::ConjunctKind::Recur) rep.recurs = true;
  }

  Replay replay;
  EvalContext ctx{&replay, decl->robot, true};
  struct LoopState {
    std::optional<GridCell> cell;
    bool atRest = false;
    std::set<std::string> facts, inputs;
    double t = 0;
  };
  std::optional<LoopState> loopStart, loopEnd;
  bool robotFixed = !ctx.robot.empty();
  for (size_t i = 0; i < close;) {
    double t = events[i].t;
    size_t j = i;
    while (j < close && std::fabs(events[j].t - t) <= kTimeEpsilon) ++j;
    bool observed = j > startIndex;
    if (observed && rep.observations > 0) {
      EvalContext persisted{&replay, ctx.robot, false};
      for (auto& m : monitors) m->between(t, persisted);
    }
    if (observed && !robotFixed) ctx.robot = replay.firstRobot();
    const RobotState* before = replay.robot(ctx.robot);
    uint64_t departures = before ? before->departures : 0, arrivals = before ? before->arrivals : 0;
    for (size_t k = i; k < j; ++k) replay.apply(events[k]);
    i = j;
    if (!observed) continue;
    if (!robotFixed && ctx.robot.empty()) ctx.robot = replay.firstRobot();
    robotFixed = true;

    const RobotState* r = replay.robot(ctx.robot);
    Observation o;
    o.t = t;
    o.tick = replay.tick();
    o.ctx = &ctx;
    o.departed = r && r->departures > departures && r->move;
    o.arrived = r && r->arrivals > arrivals;
    o.atRest = r && r->cell && (!r->move || r->departedAt >= t - kTimeEpsilon);
    o.inLoop = rep.loopFrom && t >= *rep.loopFrom - kTimeEpsilon;
    // A lasso's state where it begins, to compare with the state where it
    // closes (the loop line's own observation, the last).
    if (o.inLoop && !loopStart)
      loopStart = LoopState{r ? r->cell : std::nullopt, o.atRest, replay.facts(), replay.trueInputs(), t};
    if (o.inLoop) loopEnd = LoopState{r ? r->cell : std::nullopt, o.atRest, replay.facts(), replay.trueInputs(), t};
    for (auto& m : monitors) m->observe(o);
    ++rep.observations;
  }
  rep.tick = replay.tick();
  rep.end = close > startIndex ? events[close - 1].t : rep.begin;

  WindowEnd end{rep.done, rep.cycles, rep.end, rep.tick, rep.loopFrom};
  bool failed = false, open = false;
  for (auto& m : monitors) {
    rep.conjuncts.push_back(m->finish(end));
    failed |= rep.conjuncts.back().verdict == ConjunctVerdict::Fail;
    open |= rep.conjuncts.back().verdict == ConjunctVerdict::Open;
  }
  if (gridRules) {
    if (close == events.size()) replay.finish();
    rep.gridChecked = true;
    // The lines the grid rules read: a count that other kinds of line
    // (reports, re-plans) do not change.
    rep.gridEvents = gridEventCount(events, close);
    rep.gridViolations = replay.violations();
    // A loop line must close on the state it says repeats.
    if (loopLine) {
      const TraceEvent& l = events[*loopLine];
      std::string why;
      if (*rep.loopFrom > l.t + kTimeEpsilon || *rep.loopFrom < rep.begin - kTimeEpsilon)
        why = "loop: from t=" + timeText(*rep.loopFrom, rep.tick) + " is outside the mission's run";
      else if (!loopStart || !loopEnd || loopStart->cell != loopEnd->cell || loopStart->atRest != loopEnd->atRest ||
               loopStart->facts != loopEnd->facts || loopStart->inputs != loopEnd->inputs)
        why = "loop: the state at t=" + timeText(l.t, rep.tick) + " is not the state at t=" +
              timeText(*rep.loopFrom, rep.tick) + " that it says repeats";
      if (!why.empty()) rep.gridViolations.push_back({l.line, l.t, why});
    }
    failed |= !rep.gridViolations.empty();
  }
  // A stopped mission keeps its Failed / Cancelled verdict unless what it
  // ran broke a conjunct or a grid rule; the open conjuncts of a stopped
  // run are not failures (it never claimed them).
  if (failed) rep.verdict = MissionVerdict::Violated;
  else if (!rep.stopped)
    rep.verdict = ((rep.done || rep.loopFrom) && !open) ? MissionVerdict::Satisfied : MissionVerdict::SatisfiedSoFar;
  return rep;
}

size_t gridEventCount(const std::vector<TraceEvent>& events, size_t end) {
  size_t n = 0;
  for (size_t k = 0; k < end && k < events.size(); ++k)
    n += std::holds_alternative<WorldEvent>(events[k].body) || std::holds_alternative<CellEvent>(events[k].body) ||
         std::holds_alternative<MoveEvent>(events[k].body) || std::holds_alternative<FactEvent>(events[k].body) ||
         std::holds_alternative<CollisionEvent>(events[k].body);
  return n;
}

std::string violationText(const GridViolation& v) {
  return "line " + std::to_string(v.line) + ": " + v.message;
}

std::string gridOkLine(size_t events) {
  return "  ok   grid: " + std::to_string(events) + (events == 1 ? " event follows" : " events follow") +
         " the grid rules\n";
}

}  // namespace

std::string CheckReport::text() const {
  std::string out;
  switch (verdict) {
    case MissionVerdict::NotDeclared:
      return mission + ": " + missionVerdictText(verdict) + (problem.empty() ? "" : " (" + problem + ")") + "\n";
    case MissionVerdict::NotStarted:
      return mission + ": " + missionVerdictText(verdict) + "\n";
    case MissionVerdict::Unreadable:
      return "  FAIL " + problem + "\n" + mission + ": " + missionVerdictText(verdict) + "\n";
    default:
      break;
  }
  if (gridChecked) {
    if (gridViolations.empty()) {
      out += gridOkLine(gridEvents);
    } else {
      out += "  FAIL grid: " + violationText(gridViolations.front());
      if (gridViolations.size() > 1) out += " (and " + std::to_string(gridViolations.size() - 1) + " more)";
      out += "\n";
    }
  }
  for (const ConjunctReport& c : conjuncts) out += c.line() + "\n";
  std::string how;
  if (done) how = recurs ? "done after " + std::to_string(cycles) + (cycles == 1 ? " cycle" : " cycles") : "done";
  else if (stopped)
    how = verdict == MissionVerdict::Cancelled || stopReason == "cancelled"
              ? "cancelled"
              : "failed" + (stopCode.empty() ? std::string() : " (" + stopCode + ")") + ": " + stopReason;
  else if (loopFrom) how = "repeating from t=" + timeText(*loopFrom, tick) + " for ever";
  else if (!endedBy.empty()) how = "ended by the start of " + endedBy;
  else if (lastRunEnd == "cap") how = "still running when the run stopped at the tick cap";
  else if (lastRunEnd == "interrupted") how = "still running when the run was interrupted";
  else how = "still running";
  out += mission + ": " + missionVerdictText(verdict) + " (t=" + timeText(begin, tick) + ".." + timeText(end, tick) +
         ", " + how + ")\n";
  return out;
}

CheckReport checkMission(const std::vector<TraceEvent>& events, const CheckRequest& request) {
  size_t last = events.size();
  for (size_t i = 0; i < events.size(); ++i)
    if (auto* s = std::get_if<StartEvent>(&events[i].body); s && s->mission == request.mission) last = i;
  if (last < events.size()) return checkRun(events, last, request.gridRules);

  CheckReport rep;
  rep.mission = request.mission;
  if (const MissionEvent* decl = missionLine(events, request.mission, events.size())) {
    rep.verdict = MissionVerdict::NotStarted;
    rep.formula = decl->formula;
  } else {
    rep.verdict = MissionVerdict::NotDeclared;
  }
  return rep;
}

CheckReport checkMission(const std::vector<TraceEvent>& events, const std::string& missionName) {
  CheckRequest request;
  request.mission = missionName;
  return checkMission(events, request);
}

std::vector<GridViolation> checkGridRules(const std::vector<TraceEvent>& events) {
  Replay replay;
  for (const TraceEvent& e : events) replay.apply(e);
  replay.finish();
  return replay.violations();
}

TraceCheckResult checkTrace(const TraceParseResult& trace, const std::string& name) {
  TraceCheckResult result;
  std::string& out = result.report;
  out += name + ": " + std::to_string(trace.events.size()) + (trace.events.size() == 1 ? " event" : " events") + "\n";
  if (!trace.errors.empty()) {
    result.errors = trace.errors;
    for (size_t i = 0; i < trace.errors.size() && i < kShownViolations; ++i) {
      const TraceError& e = trace.errors[i];
      out += name + (e.line ? ":" + std::to_string(e.line) : std::string()) + ": error: " + e.message + "\n";
    }
    if (trace.errors.size() > kShownViolations)
      out += name + ": and " + std::to_string(trace.errors.size() - kShownViolations) + " more malformed lines\n";
    out += name + ": FAILED (malformed trace, not checked further)\n";
    return result;
  }

  const std::vector<TraceEvent>& events = trace.events;
  result.gridViolations = checkGridRules(events);
  if (result.gridViolations.empty()) out += gridOkLine(gridEventCount(events, events.size()));
  for (size_t i = 0; i < result.gridViolations.size() && i < kShownViolations; ++i)
    out += "  FAIL grid: " + violationText(result.gridViolations[i]) + "\n";
  if (result.gridViolations.size() > kShownViolations)
    out += "  FAIL grid: and " + std::to_string(result.gridViolations.size() - kShownViolations) + " more\n";

  bool ok = result.gridViolations.empty();
  for (size_t i = 0; i < events.size(); ++i) {
    if (!std::holds_alternative<StartEvent>(events[i].body)) continue;
    CheckReport run = checkRun(events, i, false);
    ok &= run.passed();
    out += run.text();
    result.runs.push_back(std::move(run));
  }
  result.ok = ok;
  out += name + (ok ? ": ok\n" : ": FAILED\n");
  return result;
}

bool checkTraceFile(const std::string& path, std::string& report) {
  TraceCheckResult result = checkTrace(parseTraceFile(path), path);
  report = std::move(result.report);
  return result.ok;
}

}  // namespace btsynth::check
