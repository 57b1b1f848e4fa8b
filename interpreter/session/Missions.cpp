// SPDX-License-Identifier: GPL-3.0-or-later
// `mission NAME: FORMULA`: classify (lang/Classifier.h), resolve, synthesize
// the tree (Algorithm 2), compute the winning set (Algorithm 9), report, and
// queue it if it is realizable (Algorithm 1).
#include <unistd.h>

#include <bit>
#include <chrono>
#include <cstdio>

#include "interpreter/session/SessionState.h"
#include "interpreter/synthesis/MissionSynthesis.h"
#include "interpreter/winning/WinningRegion.h"
#include "lang/Classifier.h"

namespace btsynth::interp {

using lang::Diagnostic;

namespace {

std::string ms(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f ms", v);
  return buf;
}

}  // namespace

PlanState SessionState::predictedStart() const {
  // A queued mission starts where the one before it gives way.
  for (auto it = missions_.rbegin(); it != missions_.rend(); ++it) {
    const auto& m = **it;
    if (m.status == MissionRecord::Status::Queued || m.status == MissionRecord::Status::Running) {
      PlanState s = m.synth.endState;
      s.robot = m.winning.endCells;
      return s;
    }
  }
  return exec_->currentPrediction(symbols_.objects.size());
}

CellSet SessionState::predictedStartCells() const {
  for (auto it = missions_.rbegin(); it != missions_.rend(); ++it) {
    const auto& m = **it;
    if (m.status == MissionRecord::Status::Queued || m.status == MissionRecord::Status::Running)
      return m.winning.endCells;
  }
  // Mid-move, a mission starts once the robot reaches the next centre.
  return CellSet::single(exec_->restCell());
}

StmtResult SessionState::doMission(const lang::Statement& s, const lang::MissionStmt& m) {
  if (auto e = needRobot(s)) return e;
  if (auto e = checkNewName(m.name)) return e;
  auto t0 = std::chrono::steady_clock::now();
  auto classified = lang::classifyMission(*m.formula);
  if (auto* d = std::get_if<Diagnostic>(&classified)) return *d;
  auto record = std::make_unique<MissionRecord>();
  record->name = m.name.text;
  record->formulaText = m.text;
  record->spotText = lang::toSpotString(*m.formula);
  record->classified = std::get<lang::ClassifiedMission>(std::move(classified));

  Resolver resolver(model_, symbols_);
  for (const auto& c : record->classified.conjuncts) {
    MissionSpec::Item item;
    item.kind = c.kind;
    item.text = lang::toSpotString(*c.source);
    if (c.trigger) {
      auto q = resolver.stateFormula(*c.trigger);
      if (auto* d = std::get_if<Diagnostic>(&q)) return *d;
      item.trigger = std::get<StateFormula>(std::move(q));
    }
    auto body = resolver.stateFormula(*c.body);
    if (auto* d = std::get_if<Diagnostic>(&body)) return *d;
    item.body = std::get<StateFormula>(std::move(body));
    if ((c.kind == lang::ConjunctKind::Safety || c.kind == lang::ConjunctKind::PersistResponse ||
         c.kind == lang::ConjunctKind::NextResponse) &&
        item.body.mentions(AtomRef::Kind::Input))
      return Diagnostic::error(c.body->range, "'" + item.body.text + "' reads an input, which the environment "
                                              "controls: the robot cannot guarantee it");
    record->spec.items.push_back(std::move(item));
  }

  const PlanState start = predictedStart();
  // Ctrl-C at the prompt stops synthesis and the winning-set search; on a
  // terminal, either shows how far it got once it takes over half a second.
  const bool watched = options_.interactive && isatty(2);
  bool shown = false;
  auto slow = [&] { return std::chrono::steady_clock::now() - t0 > std::chrono::milliseconds(500); };
  SynthesisControl synthControl;
  synthControl.cancel = &cancel_;
  if (watched)
    synthControl.progress = [&](uint64_t orders) {
      if (!slow()) return;
      err_ << "\r  synthesizing " << record->name << ": " << orders
           << " orders of preconditions tried (Ctrl-C stops)   " << std::flush;
      shown = true;
    };
  record->synth = synthesizeMission(record->spec, model_, resolver, start, fact_atoms_, &synthControl);
  if (shown) err_ << "\r" << std::string(100, ' ') << "\r" << std::flush;
  shown = false;
  if (record->synth.cancelled)
    return Diagnostic::error(s.keywordRange, "interrupted while synthesizing the behavior tree of " +
                                                 record->name + "; the mission is not added");
  for (const auto& [id, atom] : record->synth.plan.factAtoms) fact_atoms_.emplace(id, atom);
  if (!record->synth.ok())
    return Diagnostic::error(m.formula->range, "cannot synthesize " + record->name + ": " + record->synth.error);
  const double synthMs =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();

  WinningRequest req;
  req.game = game_.get();
  req.model = &model_;
  req.spec = &record->spec;
  req.mission = &record->synth;
  req.startCells = predictedStartCells();
  req.startState = start;
  req.cancel = &cancel_;
  if (watched) {
    req.progress = [&](const std::string& label, size_t index, size_t count, double share) {
      if (!slow()) return;
      char buf[160];
      std::snprintf(buf, sizeof buf, "\r  solving %s: %s (%zu of %zu), %.0f%% of its safe set (Ctrl-C stops)   ",
                    record->name.c_str(), label.c_str(), index + 1, count, 100.0 * share);
      err_ << buf << std::flush;
      shown = true;
    };
  }
  record->winning = getWinningRegion(req);
  if (shown) err_ << "\r" << std::string(100, ' ') << "\r" << std::flush;
  if (record->winning.cancelled)
    return Diagnostic::error(s.keywordRange, "interrupted while solving the winning set of " + record->name +
                                                 "; the mission is not added");
  record->startCells = req.startCells;
  record->startState = req.startState;

  // Report, then trace, then queue.
  traceWorldIfStale();
  const size_t nodes = record->synth.tree.size();
  trace_.write(exec_->now(), "mission", {{"name", record->name}, {"formula", record->formulaText},
                                         {"status", "synthesized"}, {"bt_nodes", nodes}});
  TraceWriter::Json w = {{"mission", record->name}, {"cells", record->winning.winning.count()},
                         {"realizable", record->winning.realizable}};
  if (!record->winning.realizable) w["reason"] = record->winning.reason;
  trace_.write(exec_->now(), "winning", std::move(w));

  out_ << "mission " << record->name << ": " << record->spotText << '\n';
  out_ << "  behavior tree: " << nodes << " nodes";
  if (nodes) out_ << " (show bt " << record->name << ")";
  out_ << '\n';
  auto planText = [&](StepRange r) {
    std::string t;
    for (size_t i = r.begin; i < r.end; ++i)
      t += (t.empty() ? "" : ", ") + record->synth.plan.actions[record->synth.plan.steps[i].action].label;
    return t;
  };
  std::string first;
  for (const auto& g : record->synth.goals) {
    std::string t = planText(g.steps);
    if (!t.empty()) first += (first.empty() ? "" : ", ") + t;
  }
  if (!first.empty()) out_ << "  plan: " << first << '\n';
  if (record->synth.cycleSteps.end > record->synth.cycleSteps.begin)
    out_ << "  each cycle: " << planText(record->synth.cycleSteps) << '\n';
  for (const auto& r : record->synth.reactions)
    out_ << "  on " << record->spec.items[r.item].trigger.text << ": " << planText(r.steps) << '\n';
  size_t freeCells = 0;
  for (size_t i = 0, words = (world_->cellCount() + 63) / 64; i < words; ++i)
    freeCells += size_t(std::popcount(world_->freeWords()[i]));
  if (record->winning.realizable) {
    std::string from;
    for (CellIndex c : req.startCells) from += (from.empty() ? "" : ", ") + cellText(c);
    out_ << "  winning set: " << record->winning.winning.count() << " of " << freeCells
         << " free cells; realizable from " << from << '\n';
  } else {
    out_ << "  UNREALIZABLE: " << record->winning.reason << '\n';
  }
  if (options_.timing)
    out_ << "  took: synthesis " << ms(synthMs) << ", safety " << ms(record->winning.safetyMs)
         << ", reachable " << ms(record->winning.reachMs) << '\n';
  if (record->winning.realizable) {
    size_t ahead = exec_->queue().size() + (exec_->active() ? 1 : 0);
    out_ << "  queued" << (ahead ? " after " + std::to_string(ahead) + (ahead == 1 ? " mission" : " missions")
                                 : std::string(": runs next")) << '\n';
    record->status = MissionRecord::Status::Queued;
    exec_->enqueue(record.get());
  } else {
    out_ << "  not queued: it will not run\n";
    record->status = MissionRecord::Status::Unrealizable;
  }
  missions_.push_back(std::move(record));
  return std::nullopt;
}

}  // namespace btsynth::interp
