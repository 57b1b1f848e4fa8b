// SPDX-License-Identifier: GPL-3.0-or-later
// `show counter NAME` and `export counter NAME "FILE.jsonl"`: the
// environment's answer to an unrealizable mission (WinningResult::counter,
// docs/semantics.md "Counter-strategies") as a trace of the losing run, and
// the independent checker's report on it.
#include <cmath>
#include <limits>

#include "interpreter/check/TraceCheck.h"
#include "interpreter/session/Files.h"
#include "interpreter/session/SessionState.h"
#include "interpreter/trace/TraceWriter.h"

namespace btsynth::interp {

using lang::Diagnostic;

namespace {

// Ticks a move takes, as the executor advances it (Executor::advanceMotion).
uint64_t moveTicks(const world::GridWorld& w, CellIndex from, CellIndex to, double speed) {
  const double length = (w.cellCentre(to) - w.cellCentre(from)).norm();
  const double perTick = speed * SimTime::kTickSeconds;
  return std::max<uint64_t>(1, uint64_t(std::ceil((length - 1e-9) / perTick)));
}

}  // namespace

std::optional<std::vector<std::string>> SessionState::counterTrace(const MissionRecord& m, std::string& why) const {
  const WinningResult& w = m.winning;
  if (w.realizable) {
    why = m.name + " is realizable: the environment has no winning answer";
    return std::nullopt;
  }
  if (!model_.robot || !world_) {
    why = "there is no robot to run it";
    return std::nullopt;
  }
  if (m.changesAtVerdict != changes_) {
    why = "the session has changed since " + m.name + " was refused; declare it again for the counter-strategy "
          "on the world as it is now";
    return std::nullopt;
  }
  if (!w.counter) {
    why = w.counterNote.empty() ? "no counter-strategy was made for " + m.name + " (it was refused before its winning set)"
                                : w.counterNote;
    return std::nullopt;
  }
  const CounterPlay& play = *w.counter;
  TraceWriter t;
  const std::string robot = model_.robot->name;
  const double speed = model_.robot->speed;
  const auto cell = [&](CellIndex c) { return TraceWriter::gridCell(model_.grid.cell(c)); };
  uint64_t now = 0;
  auto at = [&] { return SimTime::ofTicks(now); };
  t.world(at(), traceWorld());
  t.mission(at(), {.name = m.name, .formula = m.formulaText, .status = "counter", .robot = robot,
                   .btNodes = int64_t(m.synth.tree.size())});
  t.start(at(), {m.name});
  t.cell(at(), {robot, cell(play.start)});
  // What holds when the mission starts: its facts and where objects lie.
  const PlanState& st0 = m.startState;
  for (uint32_t f : st0.facts) t.fact(at(), {symbols_.facts.name(f), true});
  auto objectAt = [&](size_t o, CellIndex c) {
    return "at(" + symbols_.objects.name(uint32_t(o)) + ", " + cellText(c) + ")";
  };
  std::vector<std::optional<CellIndex>> objects(st0.objects.size());
  for (size_t o = 0; o < st0.objects.size(); ++o)
    if (st0.objects[o].present && st0.objects[o].cells.size() == 1) {
      objects[o] = *st0.objects[o].cells.begin();
      t.fact(at(), {objectAt(o, *objects[o]), true});
    }
  // The inputs the environment sets: all false at the start, then changed
  // at a decision point before the robot decides.
  std::vector<bool> inputs(play.inputs.size(), false);
  auto setInputs = [&](const std::vector<bool>& want) {
    for (size_t k = 0; k < want.size() && k < inputs.size(); ++k)
      if (want[k] != inputs[k]) {
        inputs[k] = want[k];
        t.input(at(), {symbols_.inputs.name(play.inputs[k]), want[k]});
      }
  };
  std::vector<uint64_t> departed(play.moves.size(), 0);
  constexpr uint32_t kNone = std::numeric_limits<uint32_t>::max();
  uint32_t trying = kNone;   // the action whose start was written last
  for (size_t i = 0; i < play.moves.size(); ++i) {
    const CounterMove& mv = play.moves[i];
    departed[i] = now;
    setInputs(mv.inputs);
    const GroundAction& a = m.synth.plan.actions[mv.action];
    if (trying != mv.action) {
      t.action(at(), {robot, a.label, "start"});
      trying = mv.action;
    }
    if (mv.stay) {
      ++now;
      continue;
    }
    if (mv.step) {
      // Another action: it takes its time, then its effects hold (as
      // Executor::applyEffects writes them).
      const PlanStep& step = m.synth.plan.steps[*mv.step];
      now += a.durationTicks;
      for (uint32_t f : step.before.facts)
        if (!step.after.facts.count(f)) t.fact(at(), {symbols_.facts.name(f), false});
      for (uint32_t f : step.after.facts)
        if (!step.before.facts.count(f)) t.fact(at(), {symbols_.facts.name(f), true});
      for (const ObjectChange& c : applyObjectEffects(a, mv.from, objects))
        t.fact(at(), {objectAt(c.object, c.cell), c.there});
      for (uint32_t e : a.emits) t.emit(at(), {symbols_.events.name(e)});
      t.action(at(), {robot, a.label, "success"});
      trying = kNone;
      continue;
    }
    t.move(at(), {robot, cell(mv.from), cell(mv.to), cell(mv.intended)});
    now += moveTicks(*world_, mv.from, mv.to, speed);
    t.cell(at(), {robot, cell(mv.to)});
    if (a.motionTarget->contains(mv.to)) {
      t.action(at(), {robot, a.label, "success"});
      trying = kNone;
    }
  }
  if (!play.finalInputs.empty()) setInputs(play.finalInputs);
  if (play.loopFrom) {
    // The state the loop closes on is the one it began in, inputs included.
    setInputs(play.moves[*play.loopFrom].inputs);
    t.loop(at(), {SimTime::ofTicks(departed[*play.loopFrom]).seconds()});
  }
  else t.end(at(), {"counter", int64_t(now)});
  // Only a run the independent checker finds violated is the environment's
  // answer; any other is never shown as one (the environment's play is not
  // complete: it raises a reaction's trigger at most once; docs/semantics.md).
  auto lines = t.lines();
  const auto parsed = check::parseTraceLines(lines);
  const check::CheckReport rep = check::checkMission(parsed.events, m.name);
  if (rep.verdict != check::MissionVerdict::Violated || !rep.gridViolations.empty()) {
    why = !m.synth.reactions.empty()
              ? "the environment's play found no run the checker finds violated (it raises a reaction's trigger at "
                "most once: docs/semantics.md, \"Counter-strategies\")"
              : "the environment's play found no run the checker finds violated (it plays ranks, not a complete "
                "strategy: docs/semantics.md, \"Counter-strategies\")";
    return std::nullopt;
  }
  return lines;
}

void SessionState::showCounter(const MissionRecord& m) {
  std::string why;
  auto lines = counterTrace(m, why);
  if (!lines) {
    out_ << "no counter-strategy for " << m.name << ": " << why << '\n';
    return;
  }
  const CounterPlay& play = *m.winning.counter;
  out_ << "counter-strategy for " << m.name << ": the environment wins from " << cellText(play.start) << '\n';
  // The moves, slides marked, at most kShown of them.
  constexpr size_t kShown = 24;
  for (size_t i = 0; i < play.moves.size() && i < kShown; ++i) {
    const CounterMove& mv = play.moves[i];
    const std::string label = m.synth.plan.actions[mv.action].label;
    if (play.loopFrom && *play.loopFrom == i) out_ << "  from here the run repeats for ever:\n";
    {
      // The inputs the environment changes before this step.
      const std::vector<bool>* before = i == 0 ? nullptr : &play.moves[i - 1].inputs;
      std::string set;
      for (size_t k = 0; k < mv.inputs.size(); ++k)
        if (before ? (k < before->size() && (*before)[k] != mv.inputs[k]) : mv.inputs[k])
          set += std::string(set.empty() ? "" : ", ") + symbols_.inputs.name(play.inputs[k]) + " " +
                 (mv.inputs[k] ? "true" : "false");
      if (!set.empty()) out_ << "  the environment sets " << set << " at " << cellText(mv.from) << '\n';
    }
    if (mv.step) out_ << "  " << label << " at " << cellText(mv.from) << '\n';
    else if (mv.stay) out_ << "  " << label << ": the robot stays in " << cellText(mv.from) << " (no way on)\n";
    else if (mv.to != mv.intended)
      out_ << "  " << label << ": " << cellText(mv.from) << " slides to " << cellText(mv.to) << " (sent to "
           << cellText(mv.intended) << ")\n";
    else out_ << "  " << label << ": " << cellText(mv.from) << " to " << cellText(mv.to) << '\n';
  }
  if (play.moves.size() > kShown)
    out_ << "  ... and " << play.moves.size() - kShown << " more moves (export counter " << m.name << " writes them all)\n";
  if (play.breaksSafety)
    out_ << "  the run ends in " << cellText(play.moves.empty() ? play.start : play.moves.back().to)
         << ", where a G conjunct fails\n";
  if (play.breaksResponse)
    out_ << "  the run ends in " << cellText(play.moves.back().to) << ", where a due next-step response is not answered\n";
  out_ << "check of that run:\n";
  auto parsed = check::parseTraceLines(*lines);
  out_ << check::checkMission(parsed.events, m.name).text();
}

StmtResult SessionState::exportCounter(const lang::Statement& s, const lang::ExportStmt& e) {
  auto named = missionNamed(*e.name);
  if (auto* d = std::get_if<Diagnostic>(&named)) return *d;
  std::string why;
  auto lines = counterTrace(*std::get<MissionRecord*>(named), why);
  if (!lines) return Diagnostic::error(e.name->range, "no counter-strategy for " + e.name->text + ": " + why);
  std::string text;
  for (const auto& l : *lines) text += l + '\n';
  if (auto err = writeFile(e.path, text)) return Diagnostic::error(e.pathRange, *err);
  out_ << "wrote " << e.path << '\n';
  return std::nullopt;
}

}  // namespace btsynth::interp
