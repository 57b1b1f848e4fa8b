// SPDX-License-Identifier: GPL-3.0-or-later
#include "interpreter/trace/TraceWriter.h"

#include <sys/stat.h>

#include <cassert>
#include <cerrno>
#include <cstring>

namespace btsynth::interp {

TraceWriter::~TraceWriter() {
  if (file_) std::fclose(file_);
}

std::optional<std::string> TraceWriter::open(const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) return "cannot write the trace '" + path + "': " + std::strerror(errno);
  if (file_) std::fclose(file_);
  file_ = f;
  path_ = path;
  return std::nullopt;
}

// {"t": seconds, "ev": kind, ...fields}, the fields in the order written.
struct TraceWriter::Line {
  nlohmann::ordered_json json = nlohmann::ordered_json::object();
  Line(SimTime t, const char* ev) {
    // ticks / 10.0 is the double nearest to the decimal, so the shortest
    // round-trip form prints "12.3", never "12.300000000000001".
    json["t"] = t.seconds();
    json["ev"] = ev;
  }
  template <class T> Line& with(const char* key, T&& value) {
    json[key] = std::forward<T>(value);
    return *this;
  }
};

namespace {

nlohmann::ordered_json cellJson(check::GridCell c) { return nlohmann::ordered_json::array({c.row, c.col}); }

nlohmann::ordered_json cellsJson(const std::vector<check::GridCell>& cells) {
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  for (check::GridCell c : cells) out.push_back(cellJson(c));
  return out;
}

}  // namespace

void TraceWriter::emitLine(const Line& line) {
  std::string text = line.json.dump(-1, ' ', false, nlohmann::ordered_json::error_handler_t::replace);
  if (file_ && !failed_) {
    text.push_back('\n');
    if (std::fwrite(text.data(), 1, text.size(), file_) != text.size() || std::fflush(file_) != 0) {
      failed_ = true;
      error_ = "writing the trace '" + path_ + "' failed: " + std::strerror(errno) +
               "; the run goes on without it";
    }
    text.pop_back();
  }
  lines_.push_back(std::move(text));
}

// world ::= rows cols cell moves blocked regions slippery tick inputs robots [agents]
nlohmann::ordered_json TraceWriter::worldFields(const check::TraceWorld& w) {
  nlohmann::ordered_json regions = nlohmann::ordered_json::object();
  for (const auto& [name, cells] : w.regions) regions[name] = cellsJson(cells);
  nlohmann::ordered_json robots = nlohmann::ordered_json::array();
  for (const auto& r : w.robots)
    robots.push_back(nlohmann::ordered_json{{"name", r.name}, {"radius", r.radius}, {"speed", r.speed}});
  nlohmann::ordered_json out{{"rows", w.rows}, {"cols", w.cols}, {"cell", w.cellSide}, {"moves", w.moves},
                             {"blocked", cellsJson(w.blocked)}, {"regions", std::move(regions)},
                             {"slippery", cellsJson(w.slippery)}, {"tick", w.tick}, {"inputs", w.inputs},
                             {"robots", std::move(robots)}};
  // Only where there are agents: traces of worlds without them are as before.
  if (!w.agents.empty()) {
    nlohmann::ordered_json agents = nlohmann::ordered_json::array();
    for (const auto& a : w.agents) {
      nlohmann::ordered_json j{{"name", a.name}, {"cell", cellJson(a.cell)}, {"radius", a.radius},
                               {"moves", a.moves}, {"every", a.every}};
      if (!a.chases.empty()) j["chases"] = a.chases;
      if (!a.region.empty()) j["region"] = a.region;
      agents.push_back(std::move(j));
    }
    out["agents"] = std::move(agents);
  }
  return out;
}

void TraceWriter::world(SimTime t, const check::TraceWorld& w) {
  Line l(t, "world");
  l.json.update(worldFields(w));
  emitLine(l);
}

// mission ::= name formula status [robot] bt_nodes
void TraceWriter::mission(SimTime t, const check::MissionEvent& e) {
  Line l(t, "mission");
  l.with("name", e.name).with("formula", e.formula).with("status", e.status);
  if (!e.robot.empty()) l.with("robot", e.robot);
  emitLine(l.with("bt_nodes", e.btNodes));
}

// winning ::= mission cells realizable [reason]   (reason iff unrealizable)
void TraceWriter::winning(SimTime t, const check::WinningEvent& e) {
  Line l(t, "winning");
  l.with("mission", e.mission).with("cells", e.cells).with("realizable", e.realizable);
  if (!e.realizable) l.with("reason", e.reason);
  emitLine(l);
}

// replan ::= mission cause realizable cells [reason] [queued]
void TraceWriter::replan(SimTime t, const check::ReplanEvent& e) {
  Line l(t, "replan");
  l.with("mission", e.mission).with("cause", e.cause).with("realizable", e.realizable).with("cells", e.cells);
  if (!e.realizable) l.with("reason", e.reason);
  if (e.queued) l.with("queued", true);
  emitLine(l);
}

// start ::= mission
void TraceWriter::start(SimTime t, const check::StartEvent& e) { emitLine(Line(t, "start").with("mission", e.mission)); }

// done ::= mission cycles
void TraceWriter::done(SimTime t, const check::DoneEvent& e) {
  emitLine(Line(t, "done").with("mission", e.mission).with("cycles", e.cycles));
}

// failed | cancelled ::= mission reason after_change [code]
void TraceWriter::stop(SimTime t, const check::StopEvent& e) {
  Line l(t, e.cancelled ? "cancelled" : "failed");
  l.with("mission", e.mission).with("reason", e.reason).with("after_change", e.afterChange);
  if (!e.code.empty()) l.with("code", e.code);
  emitLine(l);
}

// end ::= reason ticks
void TraceWriter::end(SimTime t, const check::EndEvent& e) {
  emitLine(Line(t, "end").with("reason", e.reason).with("ticks", e.ticks));
}

// loop ::= from
void TraceWriter::loop(SimTime t, const check::LoopEvent& e) {
  const auto from = SimTime::ofSeconds(e.from);
  assert(from && "a loop starts at a time of the trace");
  emitLine(Line(t, "loop").with("from", from ? from->seconds() : e.from));
}

// action ::= robot action status [halted] [code reason]
void TraceWriter::action(SimTime t, const check::ActionEvent& e) {
  Line l(t, "action");
  l.with("robot", e.robot).with("action", e.action).with("status", e.status);
  if (e.halted) l.with("halted", true);
  if (!e.code.empty()) l.with("code", e.code).with("reason", e.reason);
  emitLine(l);
}

// tree ::= mission nodes   (nodes: {id, kind, label, parent} in preorder)
void TraceWriter::tree(SimTime t, const check::TreeEvent& e) {
  nlohmann::ordered_json nodes = nlohmann::ordered_json::array();
  for (const check::TreeNode& n : e.nodes)
    nodes.push_back({{"id", n.id}, {"kind", n.kind}, {"label", n.label}, {"parent", n.parent}});
  emitLine(Line(t, "tree").with("mission", e.mission).with("nodes", std::move(nodes)));
}

// nodes ::= mission set   (set: [[id, state], ...])
void TraceWriter::nodes(SimTime t, const check::NodesEvent& e) {
  nlohmann::ordered_json set = nlohmann::ordered_json::array();
  for (const auto& [id, state] : e.set) set.push_back(nlohmann::ordered_json::array({id, state}));
  emitLine(Line(t, "nodes").with("mission", e.mission).with("set", std::move(set)));
}

// cell ::= robot cell
void TraceWriter::cell(SimTime t, const check::CellEvent& e) {
  if (!e.agent.empty()) emitLine(Line(t, "cell").with("agent", e.agent).with("cell", cellJson(e.cell)));
  else emitLine(Line(t, "cell").with("robot", e.robot).with("cell", cellJson(e.cell)));
}

// move ::= robot from to intended
void TraceWriter::move(SimTime t, const check::MoveEvent& e) {
  emitLine(Line(t, "move").with("robot", e.robot).with("from", cellJson(e.from)).with("to", cellJson(e.to))
               .with("intended", cellJson(e.intended)));
}

// fact ::= fact value
void TraceWriter::fact(SimTime t, const check::FactEvent& e) {
  emitLine(Line(t, "fact").with("fact", e.fact).with("value", e.value));
}

// emit ::= event
void TraceWriter::emit(SimTime t, const check::EmitEvent& e) { emitLine(Line(t, "emit").with("event", e.event)); }

// input ::= name value
void TraceWriter::input(SimTime t, const check::InputEvent& e) {
  emitLine(Line(t, "input").with("name", e.name).with("value", e.value));
}

// collision ::= robot with
void TraceWriter::collision(SimTime t, const check::CollisionEvent& e) {
  emitLine(Line(t, "collision").with("robot", e.robot).with("with", e.with));
}

// error ::= message
void TraceWriter::error(SimTime t, const check::ErrorEvent& e) { emitLine(Line(t, "error").with("message", e.message)); }

void TraceWriter::write(SimTime t, const check::EventBody& body) {
  struct Visit {
    TraceWriter& w;
    SimTime t;
    void operator()(const check::WorldEvent& e) const { w.world(t, *e.world); }
    void operator()(const check::MissionEvent& e) const { w.mission(t, e); }
    void operator()(const check::WinningEvent& e) const { w.winning(t, e); }
    void operator()(const check::ReplanEvent& e) const { w.replan(t, e); }
    void operator()(const check::StartEvent& e) const { w.start(t, e); }
    void operator()(const check::DoneEvent& e) const { w.done(t, e); }
    void operator()(const check::StopEvent& e) const { w.stop(t, e); }
    void operator()(const check::EndEvent& e) const { w.end(t, e); }
    void operator()(const check::LoopEvent& e) const { w.loop(t, e); }
    void operator()(const check::ActionEvent& e) const { w.action(t, e); }
    void operator()(const check::CellEvent& e) const { w.cell(t, e); }
    void operator()(const check::MoveEvent& e) const { w.move(t, e); }
    void operator()(const check::FactEvent& e) const { w.fact(t, e); }
    void operator()(const check::EmitEvent& e) const { w.emit(t, e); }
    void operator()(const check::InputEvent& e) const { w.input(t, e); }
    void operator()(const check::CollisionEvent& e) const { w.collision(t, e); }
    void operator()(const check::ErrorEvent& e) const { w.error(t, e); }
    void operator()(const check::TreeEvent& e) const { w.tree(t, e); }
    void operator()(const check::NodesEvent& e) const { w.nodes(t, e); }
    void operator()(const check::OtherEvent&) const { assert(!"the writer knows every kind it writes"); }
  };
  std::visit(Visit{*this, t}, body);
}

std::optional<std::string> TraceWriter::takeError() {
  // Removing an open file is no write error: the lines would go on into an
  // inode nobody can read. Checked here, once a statement, not every line.
  struct stat st {};
  if (file_ && !failed_ && fstat(fileno(file_), &st) == 0 && S_ISREG(st.st_mode) && st.st_nlink == 0) {
    failed_ = true;
    error_ = "the trace '" + path_ + "' was removed; the run goes on without it";
  }
  auto e = std::move(error_);
  error_.reset();
  return e;
}

}  // namespace btsynth::interp
