// SPDX-License-Identifier: GPL-3.0-or-later
#include "interpreter/session/Session.h"

#include <unistd.h>

#include <algorithm>
#include <iostream>

#include "interpreter/model/SimTime.h"
#include "interpreter/session/SessionState.h"
#include "lang/Parser.h"

namespace btsynth::interp {

// ---- Session: the StatementRunner face -----------------------------------------

Session::Session(SessionOptions options, std::ostream& out, std::ostream& err)
    : state_(std::make_unique<SessionState>(std::move(options), out, err)) {
  startup_error_ = state_->startupError;
}
Session::~Session() = default;
RunStatus Session::runSource(const lang::SourceBuffer& source) { return state_->runSource(source); }
bool Session::inputIncomplete(std::string_view text) const { return state_->inputIncomplete(text); }
std::vector<std::string> Session::completions(std::string_view prefix) const {
  return state_->completions(prefix);
}
void Session::requestCancel() { state_->requestCancel(); }
bool Session::verdictFailed() const { return state_->verdictFailed(); }
const std::vector<std::string>& Session::traceLines() const { return state_->traceLines(); }

// ---- SessionState ----------------------------------------------------------------

static_assert(Limits{}.tickCap == Executor::kDefaultTickCap, "one default tick cap");

SessionState::SessionState(SessionOptions options, std::ostream& out, std::ostream& err)
    : options_(std::move(options)), out_(out), err_(err), limits_(options_.limits) {
  if (!options_.tracePath.empty()) startupError = trace_.open(options_.tracePath);
  exec_ = std::make_unique<Executor>(model_, symbols_, trace_, out_, options_.seed);
  exec_->setWorstSlides(options_.worstSlides);
  exec_->setTraceNodes(options_.traceNodes);
  exec_->beforeStart = [this](MissionRecord& m) { return checkStart(m); };
}

void SessionState::report(const lang::Diagnostic& d, const lang::SourceBuffer& source) {
  out_.flush();
  lang::DiagnosticStyle style;
  style.colour = options_.colour;
  err_ << lang::formatDiagnostic(d, source, style);
  err_.flush();
}

RunStatus SessionState::runSource(const lang::SourceBuffer& source) {
  cancel_.store(false);
  lang::ParseResult parsed = lang::parse(source);
  if (!parsed.diagnostics.empty()) {
    // Nothing runs from a file with syntax errors: every error is reported
    // at once, as a compiler would.
    for (const auto& d : parsed.diagnostics) report(d, source);
    return RunStatus::Error;
  }
  RunStatus s = runStatements(parsed.statements, source);
  cancel_.store(false);
  return s;
}

RunStatus SessionState::runStatements(const std::vector<lang::Statement>& stmts,
                                      const lang::SourceBuffer& source) {
  for (const auto& s : stmts) {
    bool quit = false;
    current_source_ = &source;
    StmtResult r = execute(s, source, quit);
    for (const auto& m : missions_)
      if (m->status == MissionRecord::Status::Failed) verdict_failed_ = true;
    if (auto e = trace_.takeError()) {
      out_.flush();
      err_ << "btsynth: error: " << *e << '\n';
    }
    if (r) {
      if (!r->message.empty()) report(*r, source);   // empty: a nested load already said it
      out_.flush();
      return RunStatus::Error;
    }
    if (quit) return RunStatus::Quit;
  }
  out_.flush();
  return RunStatus::Ok;
}

StmtResult SessionState::execute(const lang::Statement& s, const lang::SourceBuffer& source, bool& quit) {
  (void)source;
  return std::visit(
      [&](const auto& body) -> StmtResult {
        using T = std::decay_t<decltype(body)>;
        if constexpr (std::is_same_v<T, lang::WorldStmt>) return doWorld(s, body);
        else if constexpr (std::is_same_v<T, lang::ObstacleCellsStmt>) return doObstacleCells(s, body);
        else if constexpr (std::is_same_v<T, lang::ObstacleBoxStmt>) {
          world::Obstacle o;
          o.kind = world::Obstacle::Kind::Box;
          o.x = body.x; o.y = body.y; o.width = body.width; o.height = body.height; o.yawDeg = body.yawDeg;
          return doObstacleShape(s, body.name, o);
        } else if constexpr (std::is_same_v<T, lang::ObstacleCylinderStmt>) {
          world::Obstacle o;
          o.kind = world::Obstacle::Kind::Cylinder;
          o.x = body.x; o.y = body.y; o.radius = body.radius;
          return doObstacleShape(s, body.name, o);
        }
        else if constexpr (std::is_same_v<T, lang::RemoveStmt>) return doRemove(s, body);
        else if constexpr (std::is_same_v<T, lang::CancelStmt>) return doCancel(s, body);
        else if constexpr (std::is_same_v<T, lang::SaveStmt>) return doSave(s, body);
        else if constexpr (std::is_same_v<T, lang::RegionStmt>) return doRegion(s, body);
        else if constexpr (std::is_same_v<T, lang::SlipperyStmt>) return doSlippery(s, body);
        else if constexpr (std::is_same_v<T, lang::RobotStmt>) return doRobot(s, body);
        else if constexpr (std::is_same_v<T, lang::AgentStmt>) return doAgent(s, body);
        else if constexpr (std::is_same_v<T, lang::ObjectStmt>) return doObject(s, body);
        else if constexpr (std::is_same_v<T, lang::FactStmt>) return doFact(s, body);
        else if constexpr (std::is_same_v<T, lang::InputStmt>) return doInput(s, body);
        else if constexpr (std::is_same_v<T, lang::ActionStmt>) return doAction(s, body);
        else if constexpr (std::is_same_v<T, lang::MissionStmt>) return doMission(s, body);
        else if constexpr (std::is_same_v<T, lang::RunStmt>) return doRun(s, body);
        else if constexpr (std::is_same_v<T, lang::StepStmt>) return doStep(s, body);
        else if constexpr (std::is_same_v<T, lang::SetStmt>) return doSet(s, body);
        else if constexpr (std::is_same_v<T, lang::ShowStmt>) return doShow(s, body);
        else if constexpr (std::is_same_v<T, lang::ExportStmt>) return doExport(s, body);
        else if constexpr (std::is_same_v<T, lang::SnapshotStmt>) return doSnapshot(s, body);
        else if constexpr (std::is_same_v<T, lang::CheckStmt>) return doCheck(s, body);
        else if constexpr (std::is_same_v<T, lang::LoadStmt>) return doLoad(s, body, quit);
        else if constexpr (std::is_same_v<T, lang::HelpStmt>) return doHelp(s, body);
        else if constexpr (std::is_same_v<T, lang::QuitStmt>) { quit = true; return std::nullopt; }
        else static_assert(sizeof(T) == 0, "a statement without a handler");
      },
      s.body);
}

bool SessionState::inputIncomplete(std::string_view text) const {
  lang::SourceBuffer b("<stdin>", std::string(text));
  return lang::parse(b).incomplete;
}

std::vector<std::string> SessionState::completions(std::string_view prefix) const {
  std::vector<std::string> all;
  for (auto k : lang::allKeywords()) all.emplace_back(k);
  for (const auto& [n, r] : model_.regions) all.push_back(n);
  if (model_.robot) all.push_back(model_.robot->name);
  for (const auto& [n, o] : model_.objects) all.push_back(n);
  for (const auto& [n, r] : model_.inputs) all.push_back(n);
  for (const auto& a : model_.actions) all.push_back(a.name);
  for (const auto& m : missions_) all.push_back(m->name);
  std::vector<std::string> out;
  for (auto& s : all)
    if (s.compare(0, prefix.size(), prefix) == 0) out.push_back(std::move(s));
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

// ---- Helpers ---------------------------------------------------------------------

bool SessionState::watchedTerminal() const { return options_.interactive && isatty(2); }

StmtResult SessionState::needWorld(const lang::Statement& s) const {
  if (model_.hasWorld) return std::nullopt;
  return lang::Diagnostic::error(s.keywordRange, "no world yet: start with 'world ROWS by COLS'");
}

StmtResult SessionState::needRobot(const lang::Statement& s) const {
  if (auto e = needWorld(s)) return e;
  if (model_.robot) return std::nullopt;
  return lang::Diagnostic::error(s.keywordRange, "no robot yet: declare one with 'robot NAME at (ROW,COL)'");
}

StmtResult SessionState::checkNewName(const lang::Name& n) const {
  auto k = model_.kindOf(n.text);
  for (const auto& m : missions_)
    if (m->name == n.text) k = Model::NameKind::Mission;
  // A fact or event already spoken of (an action's pre, eff or emits, a
  // fact statement, a mission's atom) keeps its meaning: a region or input
  // of that name would change what those atoms read (found by review).
  // The first action that speaks of it, and how.
  auto predicateUse = [&]() -> std::optional<std::string> {
    for (const auto& a : model_.actions) {
      for (const auto& l : a.eff)
        if (l.atom.predicate == n.text) return "a fact (an effect of the action " + a.name + ")";
      for (const auto& e : a.emits)
        if (e.predicate == n.text) return "an event (emitted by the action " + a.name + ")";
      for (const auto& l : a.pre)
        if (l.atom.predicate == n.text) return "a fact (a precondition of the action " + a.name + ")";
    }
    return std::nullopt;
  };
  if (k == Model::NameKind::None) {
    if (auto what = predicateUse()) return lang::Diagnostic::error(n.range, "'" + n.text + "' is already " + *what);
    for (const auto& f : model_.initialFacts)
      if (f == n.text || f.rfind(n.text + "(", 0) == 0)
        return lang::Diagnostic::error(n.range, "'" + n.text + "' is already a fact ('fact " + f + "')");
    for (const auto& m : missions_)
      for (const auto& item : m->spec.items)
        for (const StateFormula* f : {&item.body, &item.trigger})
          for (const auto& a : f->atoms())
            if ((a.kind == AtomRef::Kind::Fact || a.kind == AtomRef::Kind::Event) && a.predicate == n.text)
              return lang::Diagnostic::error(n.range, "'" + n.text + "' is already a fact or event of the mission " +
                                                          m->name);
    for (auto kw : lang::allKeywords())
      if (kw == n.text)
        return lang::Diagnostic::error(n.range, "'" + n.text + "' is a keyword and cannot name anything");
    return std::nullopt;
  }
  return lang::Diagnostic::error(n.range, "'" + n.text + "' is already declared as " + nameKindNoun(k));
}

std::optional<lang::Diagnostic> SessionState::cellInGrid(const lang::CellRef& c) const {
  if (c.row >= 1 && c.col >= 1 && c.row <= model_.grid.rows && c.col <= model_.grid.cols)
    return std::nullopt;
  return lang::Diagnostic::error(c.range, "cell (" + std::to_string(c.row) + "," + std::to_string(c.col) +
                                              ") is outside the " + std::to_string(model_.grid.rows) +
                                              " by " + std::to_string(model_.grid.cols) + " grid");
}

CellIndex SessionState::indexOf(const lang::CellRef& c) const {
  return model_.grid.index(world::Cell{int32_t(c.row), int32_t(c.col)});
}

std::variant<std::vector<CellIndex>, lang::Diagnostic> SessionState::cellsOf(
    const std::vector<lang::CellItem>& items, uint64_t cap, const char* what) const {
  std::vector<CellIndex> out;
  uint64_t total = 0;
  for (const auto& it : items) {
    if (auto e = cellInGrid(it.first)) return *e;
    if (auto e = cellInGrid(it.last)) return *e;
    int64_t r0 = std::min(it.first.row, it.last.row), r1 = std::max(it.first.row, it.last.row);
    int64_t c0 = std::min(it.first.col, it.last.col), c1 = std::max(it.first.col, it.last.col);
    total += uint64_t(r1 - r0 + 1) * uint64_t(c1 - c0 + 1);
    if (total > cap)
      return lang::Diagnostic::error(it.range, std::string("too many cells for ") + what + ": more than " +
                                                   std::to_string(cap) + " (the limit)");
    for (int64_t r = r0; r <= r1; ++r)
      for (int64_t c = c0; c <= c1; ++c)
        out.push_back(model_.grid.index(world::Cell{int32_t(r), int32_t(c)}));
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

const MissionRecord* SessionState::mission(const std::string& name) const {
  for (const auto& m : missions_)
    if (m->name == name) return m.get();
  return nullptr;
}

MissionRecord* SessionState::findMission(const std::string& name) {
  for (auto& m : missions_)
    if (m->name == name) return m.get();
  return nullptr;
}

std::variant<MissionRecord*, lang::Diagnostic> SessionState::missionNamed(const lang::Name& n) {
  if (MissionRecord* m = findMission(n.text)) return m;
  return notA(n, "mission", "a mission");
}

lang::Diagnostic SessionState::notA(const lang::Name& n, const std::string& noun, const std::string& article) const {
  const auto k = model_.kindOf(n.text);
  return lang::Diagnostic::error(n.range, k == Model::NameKind::None
                                              ? "no " + noun + " named '" + n.text + "'"
                                              : "'" + n.text + "' is " + nameKindNoun(k) + ", not " + article);
}

void SessionState::markSlippery(const std::vector<CellIndex>& cells, bool on) {
  for (CellIndex c : cells) {
    if (on) model_.slippery.insert(c);
    else model_.slippery.erase(c);
    world_->setSlippery(c, on);
  }
}

bool SessionState::rebuildWorld() {
  const double radius = model_.robot ? model_.robot->radius : 0.3;
  auto w = std::make_unique<world::GridWorld>(model_.grid, radius);
  if (!w->addObstacles(model_.obstacles, &cancel_)) return false;
  obstacle_ids_.resize(model_.obstacles.size());
  for (size_t i = 0; i < obstacle_ids_.size(); ++i) obstacle_ids_[i] = world::ObstacleId(i);
  for (CellIndex c : model_.slippery) w->setSlippery(c, true);
  world_ = std::move(w);
  game_ = std::make_unique<Game>(*world_);
  exec_->setWorld(world_.get(), game_.get());
  world_trace_stale_ = true;
  return true;
}

void SessionState::traceWorldIfStale() {
  if (!world_trace_stale_ || !world_) return;
  world_trace_stale_ = false;
  trace_.world(exec_->time(), traceWorld());
}

check::TraceWorld SessionState::traceWorld() const {
  const auto& g = model_.grid;
  auto cell = [&](CellIndex c) { return TraceWriter::gridCell(g.cell(c)); };
  check::TraceWorld w;
  w.rows = g.rows;
  w.cols = g.cols;
  w.cellSide = g.cellSize;
  w.moves = g.moves;
  for (CellIndex c : world_->blockedCells()) w.blocked.push_back(cell(c));
  for (const auto& [name, r] : model_.regions)
    for (CellIndex c : r.cells) w.regions[name].push_back(cell(c));
  for (CellIndex c : model_.slippery) w.slippery.push_back(cell(c));
  w.tick = SimTime::kTickSeconds;
  for (const auto& [n, r] : model_.inputs) w.inputs.push_back(n);
  if (model_.robot) w.robots.push_back({model_.robot->name, model_.robot->radius, model_.robot->speed});
  for (const Agent& a : model_.agents)
    w.agents.push_back({a.name, cell(a.start), a.radius, a.moves8 ? 8 : 4, int64_t(a.every),
                        a.chases && model_.robot ? model_.robot->name : "", a.region.value_or("")});
  return w;
}

}  // namespace btsynth::interp
