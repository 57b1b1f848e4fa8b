// SPDX-License-Identifier: GPL-3.0-or-later
// The commands: run, step, set, check, load, help, export.
#include <cassert>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "interpreter/export/ReplayPage.h"
#include "interpreter/export/DotRender.h"
#include "interpreter/export/TreeExport.h"
#include "interpreter/check/Trace.h"
#include "interpreter/check/TraceCheck.h"
#include "lang/HelpText.h"
#include "interpreter/model/SimTime.h"
#include "interpreter/session/Progress.h"
#include "interpreter/session/Files.h"
#include "interpreter/session/SessionState.h"
#include "lang/Parser.h"

namespace btsynth::interp {

using lang::Diagnostic;

namespace {

std::string seconds(uint64_t ticks) { return SimTime::ofTicks(ticks).text(); }

// A diagnostic that was already printed (by a nested `load`): it fails the
// statement without printing anything more.
Diagnostic alreadyReported() { return Diagnostic::error({}, ""); }

}  // namespace

void SessionState::runAndReport(const RunLimit& limit) {
  traceWorldIfStale();
  const uint64_t before = exec_->now();
  const auto t0 = std::chrono::steady_clock::now();
  // Progress only where someone watches: on a terminal, after half a second.
  ProgressLine progress(err_, watchedTerminal());
  if (progress.watched())
    exec_->onProgress = [&](uint64_t ticks) {
      progress.show("running: " + std::to_string(ticks) + " ticks, t=" + seconds(exec_->now()));
    };
  RunOutcome r = exec_->run(limit, cancel_, limits_.tickCap);
  exec_->onProgress = nullptr;
  progress.clear();
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  out_ << "ran " << r.ticks << (r.ticks == 1 ? " tick" : " ticks") << " to t=" << seconds(exec_->now())
       << "; " << model_.robot->name << " at " << cellText(exec_->robotCell())
       << (exec_->moving() ? " (moving to " + cellText(exec_->restCell()) + ")" : std::string()) << '\n';
  if (r.capped)
    out_ << "stopped at the tick cap (" << r.ticks << " ticks): 'run N s' runs further\n";
  if (r.cancelled) out_ << "interrupted at t=" << seconds(exec_->now()) << "; the state is consistent\n";
  if (options_.timing) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "  took: execution %.3f ms (%.0f ticks/s)\n", ms,
                  ms > 0 ? double(exec_->now() - before) / (ms / 1000.0) : 0.0);
    out_ << buf;
  }
}

StmtResult SessionState::doRun(const lang::Statement& s, const lang::RunStmt& r) {
  if (auto e = needRobot(s)) return e;
  RunLimit limit;
  if (r.bound != lang::RunStmt::Bound::UntilDone) {
    if (!(r.amount > 0) || !std::isfinite(r.amount) || r.amount > 1e9)
      return Diagnostic::error(r.amountRange, "the amount must be more than 0 and at most 1000000000");
  }
  switch (r.bound) {
    case lang::RunStmt::Bound::UntilDone:
      if (!exec_->busy()) {
        out_ << "nothing to run: no mission is queued or running\n";
        return std::nullopt;
      }
      break;
    case lang::RunStmt::Bound::Seconds:
      limit = {RunLimit::Kind::Ticks, SimTime::ofSeconds(r.amount)->ticks()};
      if (limit.amount == 0) limit.amount = 1;
      break;
    case lang::RunStmt::Bound::Ticks:
      if (r.amount != std::floor(r.amount))
        return Diagnostic::error(r.amountRange, "a number of ticks is a whole number");
      limit = {RunLimit::Kind::Ticks, uint64_t(r.amount)};
      break;
    case lang::RunStmt::Bound::Cycles: {
      if (r.amount != std::floor(r.amount))
        return Diagnostic::error(r.amountRange, "a number of cycles is a whole number");
      bool recurring = exec_->active() && exec_->active()->recurring();
      for (const auto* m : exec_->queue()) recurring = recurring || m->recurring();
      if (!recurring)
        return Diagnostic::error(s.range, "'run N cycles' needs a G F mission running or queued");
      limit = {RunLimit::Kind::Cycles, uint64_t(r.amount)};
      break;
    }
  }
  runAndReport(limit);
  return std::nullopt;
}

StmtResult SessionState::doStep(const lang::Statement& s, const lang::StepStmt& st) {
  if (auto e = needRobot(s)) return e;
  if (st.ticks < 1 || st.ticks > 1'000'000'000)
    return Diagnostic::error(s.range, "step takes between 1 and 1000000000 ticks");
  runAndReport({RunLimit::Kind::Ticks, uint64_t(st.ticks)});
  return std::nullopt;
}

StmtResult SessionState::doSet(const lang::Statement& s, const lang::SetStmt& st) {
  if (auto e = needWorld(s)) return e;
  if (!model_.inputs.count(st.name.text)) {
    // Model::kindOf does not know missions; the session keeps those.
    auto k = findMission(st.name.text) ? Model::NameKind::Mission : model_.kindOf(st.name.text);
    // Declaring an input only helps when the name is still free.
    const std::string hint = k == Model::NameKind::None
                                 ? " (declare one with 'input " + st.name.text + "')"
                                 : std::string();
    return Diagnostic::error(st.name.range, "'" + st.name.text + "' is " + nameKindNoun(k) +
                                                "; only inputs can be set" + hint);
  }
  uint32_t id = symbols_.inputs.intern(st.name.text);
  traceWorldIfStale();
  if (!st.atSeconds) {
    exec_->setInput(id, st.value);
    return std::nullopt;
  }
  if (!(*st.atSeconds >= 0) || !std::isfinite(*st.atSeconds) || *st.atSeconds > 1e9)
    return Diagnostic::error(s.range, "the time must be between 0 and 1000000000 seconds");
  uint64_t tick = SimTime::ofSeconds(*st.atSeconds)->ticks();
  if (tick < exec_->now())
    return Diagnostic::error(s.range, "t=" + seconds(tick) + " is in the past (now t=" + seconds(exec_->now()) + ")");
  exec_->scheduleInput(tick, id, st.value);
  return std::nullopt;
}

StmtResult SessionState::doCheck(const lang::Statement& s, const lang::CheckStmt& c) {
  auto named = missionNamed(c.name);
  if (auto* d = std::get_if<Diagnostic>(&named)) return *d;
  auto parsed = check::parseTraceLines(trace_.lines());
  check::CheckReport rep = check::checkMission(parsed.events, c.name.text);
  out_ << rep.text();
  if (rep.verdict == check::MissionVerdict::Violated) {
    // Reported, and the script goes on to its end; it then exits 1.
    verdict_failed_ = true;
    report(Diagnostic::error(s.range, "the executed run violates " + c.name.text), *current_source_);
  }
  return std::nullopt;
}

StmtResult SessionState::doLoad(const lang::Statement& s, const lang::LoadStmt& l, bool& quit) {
  namespace fs = std::filesystem;
  if (load_depth_ >= limits_.maxLoadDepth)
    return Diagnostic::error(s.range, "'load' nests more than " + std::to_string(limits_.maxLoadDepth) + " files deep");
  fs::path p(l.path);
  if (p.is_relative() && !load_stack_.empty()) p = fs::path(load_stack_.back()).parent_path() / p;
  const std::string path = p.lexically_normal().string();
  for (const auto& open : load_stack_)
    if (open == path) return Diagnostic::error(l.pathRange, "'" + l.path + "' is already being loaded");
  std::error_code ec;
  if (fs::is_directory(p, ec)) return Diagnostic::error(l.pathRange, "cannot load '" + l.path + "': it is a directory");
  std::ifstream f(p, std::ios::binary);
  if (!f) return Diagnostic::error(l.pathRange, "cannot load '" + l.path + "': " + std::strerror(errno));
  std::string text;
  char buf[65536];
  while (f.read(buf, sizeof buf) || f.gcount()) {
    text.append(buf, size_t(f.gcount()));
    if (text.size() > limits_.maxFileBytes)
      return Diagnostic::error(l.pathRange, "cannot load '" + l.path + "': larger than " +
                                                std::to_string(limits_.maxFileBytes >> 20) + " MiB (the limit)");
  }
  lang::SourceBuffer source(path, std::move(text));
  lang::ParseResult parsed = lang::parse(source);
  if (!parsed.diagnostics.empty()) {
    for (const auto& d : parsed.diagnostics) report(d, source);
    return alreadyReported();
  }
  ++load_depth_;
  load_stack_.push_back(path);
  RunStatus st = runStatements(parsed.statements, source);
  load_stack_.pop_back();
  --load_depth_;
  if (st == RunStatus::Quit) quit = true;
  if (st == RunStatus::Error) return alreadyReported();
  return std::nullopt;
}

StmtResult SessionState::doHelp(const lang::Statement& s, const lang::HelpStmt& h) {
  if (!h.topic) {
    out_ << lang::helpIndex();
    return std::nullopt;
  }
  auto text = lang::helpText(h.topic->text);
  if (!text) return Diagnostic::error(h.topic->range, "no help on '" + h.topic->text + "'; 'help' lists the topics");
  out_ << *text;
  return std::nullopt;
}

// export replay "FILE.html" [with winning NAME]: the trace so far as the
// replay page (export/ReplayPage.h), with that mission's winning set.
StmtResult SessionState::exportReplay(const lang::Statement& s, const lang::ExportStmt& e) {
  namespace fs = std::filesystem;
  if (fs::path(e.path).extension() != ".html")
    return Diagnostic::error(e.pathRange, "export replay writes one HTML page: the file name must end in .html, not '" +
                                              fs::path(e.path).filename().string() + "'");
  std::optional<ReplayWinning> winning;
  if (e.name) {
    if (auto d = needWorld(s)) return d;
    auto named = missionNamed(*e.name);
    if (auto* d = std::get_if<Diagnostic>(&named)) return *d;
    const MissionRecord& m = *std::get<MissionRecord*>(named);
    const auto& g = model_.grid;
    const size_t n = world_->cellCount();
    ReplayWinning w;
    w.mission = m.name;
    w.rows = g.rows;
    w.cols = g.cols;
    w.realizable = m.winning.realizable;
    if (!m.startCells.empty()) {
      const world::Cell c = g.cell(*m.startCells.begin());
      w.start = std::pair<int64_t, int64_t>{c.row, c.col};
    }
    // Cells in index order, which is the page's (row-major, row 1 first).
    w.safe.assign(n, 0);
    for (CellIndex c = 0; c < n; ++c) w.safe[c] = m.winning.safe.test(c) ? 1 : 0;
    for (size_t i = 0; i < m.winning.attractors.size(); ++i)
      w.legs.push_back({m.winning.attractorLabels[i], layersByCell(m.winning.attractors[i], n)});
    winning = std::move(w);
  }
  const std::string title = load_stack_.empty() ? std::string("btsynth session") : load_stack_.front();
  ReplayPageResult page = replayPage({title, &trace_.lines(), winning ? &*winning : nullptr});
  assert(page.ok() && "the session's own trace lines are JSON objects");
  if (!page.ok()) return Diagnostic::error(e.pathRange, page.error);
  if (auto err = writeFile(e.path, page.html)) return Diagnostic::error(e.pathRange, *err);
  out_ << "wrote " << e.path << '\n';
  return std::nullopt;
}

std::optional<std::string> writeReplayOfTrace(const std::string& tracePath, const std::string& pagePath) {
  namespace fs = std::filesystem;
  if (fs::path(pagePath).extension() != ".html")
    return "the replay page is one HTML file: '" + pagePath + "' must end in .html";
  std::ifstream f(tracePath, std::ios::binary);
  if (!f) return "cannot read the trace '" + tracePath + "': " + std::strerror(errno);
  std::vector<std::string> lines;
  for (std::string line; std::getline(f, line);) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    lines.push_back(std::move(line));
  }
  // The checker's reader first: a line it refuses is named, as `check` would.
  const check::TraceParseResult parsed = check::parseTraceLines(lines);
  if (!parsed.ok())
    return tracePath + ":" + std::to_string(parsed.errors.front().line) + ": " + parsed.errors.front().message;
  std::erase_if(lines, [](const std::string& l) { return l.find_first_not_of(" \t") == std::string::npos; });
  ReplayPageResult page = replayPage({fs::path(tracePath).filename().string(), &lines, nullptr});
  if (!page.ok()) return tracePath + ": " + page.error;
  return writeFile(pagePath, page.html);
}

StmtResult SessionState::doExport(const lang::Statement& s, const lang::ExportStmt& e) {
  namespace fs = std::filesystem;
  const std::string ext = fs::path(e.path).extension().string();
  std::string text;
  if (e.what == lang::ExportStmt::What::Counter) return exportCounter(s, e);
  if (e.what == lang::ExportStmt::What::Replay) return exportReplay(s, e);
  if (e.what == lang::ExportStmt::What::Bt) {
    if (!e.name) return Diagnostic::error(s.range, "which mission? e.g. 'export bt phi1 \"phi1.xml\"'");
    auto named = missionNamed(*e.name);
    if (auto* d = std::get_if<Diagnostic>(&named)) return *d;
    MissionRecord* m = std::get<MissionRecord*>(named);
    if (ext == ".xml") {
      std::vector<bt::ActionInfo> infos;
      for (const auto& a : m->synth.plan.actions) {
        bt::ActionInfo info{model_.actions[a.schema].name, {}};
        for (size_t i = 0; i < a.args.size(); ++i) info.ports.emplace_back(model_.actions[a.schema].params[i], termText(a.args[i]));
        infos.push_back(std::move(info));
      }
      text = bt::toBtCppXml(m->name, m->synth.tree, infos);
    } else if (ext == ".dot") {
      text = bt::toDot(m->name, m->synth.tree);
    } else if (ext == ".svg" || ext == ".png") {
      // Drawn by Graphviz's library where the build found it (export/DotRender.h).
      bt::DotRenderResult drawn = bt::renderDot(bt::toDot(m->name, m->synth.tree), ext.substr(1));
      if (!drawn.ok) return Diagnostic::error(e.pathRange, drawn.error);
      text = std::move(drawn.bytes);
    } else {
      return Diagnostic::error(e.pathRange, "export bt writes .xml (BehaviorTree.CPP v4), .dot (Graphviz), .svg or .png, not '" +
                                                ext + "'");
    }
  } else {
    if (auto d = needWorld(s)) return d;
    if (ext != ".json") return Diagnostic::error(e.pathRange, "export world writes .json");
    // The world trace line is the interchange format, plus the obstacles' geometry.
    nlohmann::ordered_json j = TraceWriter::worldFields(traceWorld());
    nlohmann::ordered_json obs = nlohmann::ordered_json::array();
    for (const auto& o : model_.obstacles) {
      if (o.kind == world::Obstacle::Kind::Cell) obs.push_back({{"kind", "cell"}, {"cell", {o.row, o.col}}});
      else if (o.kind == world::Obstacle::Kind::Box)
        obs.push_back({{"kind", "box"}, {"x", o.x}, {"y", o.y}, {"width", o.width}, {"height", o.height}, {"yaw", o.yawDeg}});
      else obs.push_back({{"kind", "cylinder"}, {"x", o.x}, {"y", o.y}, {"radius", o.radius}});
    }
    j["obstacles"] = std::move(obs);
    text = j.dump(2) + "\n";
  }
  if (auto err = writeFile(e.path, text)) return Diagnostic::error(e.pathRange, *err);
  out_ << "wrote " << e.path << '\n';
  return std::nullopt;
}

}  // namespace btsynth::interp
