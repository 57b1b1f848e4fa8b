// SPDX-License-Identifier: GPL-3.0-or-later
#include "interpreter/check/Trace.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <optional>
#include <sstream>

#include <nlohmann/json.hpp>

namespace btsynth::check {

using nlohmann::json;

std::string cellText(GridCell c) {
  return "(" + std::to_string(c.row) + "," + std::to_string(c.col) + ")";
}

bool TraceWorld::isBlocked(GridCell c) const {
  return std::binary_search(blocked.begin(), blocked.end(), c);
}

bool TraceWorld::isSlippery(GridCell c) const {
  return std::binary_search(slippery.begin(), slippery.end(), c);
}

const std::vector<GridCell>* TraceWorld::region(const std::string& name) const {
  auto it = regions.find(name);
  return it == regions.end() ? nullptr : &it->second;
}

bool TraceWorld::hasRobot(const std::string& name) const {
  return std::any_of(robots.begin(), robots.end(), [&](const TraceRobot& r) { return r.name == name; });
}

const TraceAgent* TraceWorld::agent(const std::string& name) const {
  for (const TraceAgent& a : agents)
    if (a.name == name) return &a;
  return nullptr;
}

bool TraceWorld::hasInput(const std::string& name) const {
  return std::find(inputs.begin(), inputs.end(), name) != inputs.end();
}

namespace {

// Reads the fields of one event object. The first problem found is kept and
// every later read fails, so a caller can read all fields and test once.
class Fields {
 public:
  Fields(const json& obj, std::string_view ev, const TraceLimits& limits)
      : obj_(obj), ev_(ev), limits_(limits) {}

  const std::optional<std::string>& error() const { return error_; }

  bool str(const char* key, std::string& out, bool required) {
    const json* v = find(key, required);
    if (!v) return false;
    if (!v->is_string()) return fail(key, "must be a string");
    out = v->get_ref<const std::string&>();
    return true;
  }

  bool boolean(const char* key, bool& out, bool required) {
    const json* v = find(key, required);
    if (!v) return false;
    if (!v->is_boolean()) return fail(key, "must be true or false");
    out = v->get<bool>();
    return true;
  }

  bool integer(const char* key, int64_t& out, bool required, int64_t lo, int64_t hi) {
    const json* v = find(key, required);
    if (!v) return false;
    std::optional<int64_t> n = asInteger(*v, lo, hi);
    if (!n) return fail(key, "must be an integer from " + std::to_string(lo) + " to " + std::to_string(hi));
    out = *n;
    return true;
  }

  // Optional; the neighbourhood of a grid.
  bool fourOrEight(const char* key, int64_t& out) {
    const json* v = find(key, false);
    if (!v) return false;
    std::optional<int64_t> n = asInteger(*v, 4, 8);
    if (!n || (*n != 4 && *n != 8)) return fail(key, "must be 4 or 8");
    out = *n;
    return true;
  }

  bool number(const char* key, double& out, bool required) {
    const json* v = find(key, required);
    if (!v) return false;
    if (!v->is_number()) return fail(key, "must be a number");
    double d = v->get<double>();
    if (!std::isfinite(d)) return fail(key, "must be a finite number");
    out = d;
    return true;
  }

  bool cell(const char* key, GridCell& out, bool required) {
    const json* v = find(key, required);
    if (!v) return false;
    std::optional<GridCell> c = asCell(*v);
    if (!c) return fail(key, "must be [row, col] with integer row and col");
    out = *c;
    return true;
  }

  bool cellList(const char* key, std::vector<GridCell>& out, bool required) {
    const json* v = find(key, required);
    if (!v) return false;
    if (!v->is_array()) return fail(key, "must be a list of [row, col]");
    if (!readCells(*v, out)) return fail(key, "must be a list of [row, col] with integer row and col");
    return true;
  }

  bool regions(const char* key, std::map<std::string, std::vector<GridCell>>& out, bool required) {
    const json* v = find(key, required);
    if (!v) return false;
    if (!v->is_object()) return fail(key, "must be an object of region name: [[row, col], ...]");
    for (const auto& [name, cells] : v->items()) {
      std::vector<GridCell> list;
      if (!cells.is_array() || !readCells(cells, list))
        return fail(key, "region '" + name + "' must be a list of [row, col]");
      out[name] = std::move(list);
    }
    return true;
  }

  bool strings(const char* key, std::vector<std::string>& out, bool required) {
    const json* v = find(key, required);
    if (!v) return false;
    if (!v->is_array()) return fail(key, "must be a list of strings");
    for (const json& s : *v) {
      if (!s.is_string()) return fail(key, "must be a list of strings");
      out.push_back(s.get_ref<const std::string&>());
    }
    return true;
  }

  // tree ::= [{id, kind, label, parent}, ...]: ids 0..n-1 in order, each
  // parent an earlier id (or -1 for the first node alone)
  bool treeNodes(const char* key, std::vector<TreeNode>& out, bool required) {
    const json* v = find(key, required);
    if (!v) return false;
    if (!v->is_array()) return fail(key, "must be a list of {id, kind, label, parent}");
    for (const json& n : *v) {
      if (!n.is_object()) return fail(key, "must be a list of {id, kind, label, parent}");
      TreeNode node;
      auto id = n.find("id"), kind = n.find("kind"), label = n.find("label"), parent = n.find("parent");
      const int64_t next = int64_t(out.size());
      std::optional<int64_t> i = id == n.end() ? std::nullopt : asInteger(*id, next, next);
      if (!i) return fail(key, "node " + std::to_string(next) + " must have 'id' " + std::to_string(next));
      std::optional<int64_t> p = parent == n.end() ? std::nullopt : asInteger(*parent, next == 0 ? -1 : 0, next - 1);
      if (!p || (next == 0) != (*p == -1))
        return fail(key, "node " + std::to_string(next) + ": 'parent' must be an earlier node (-1 for the root only)");
      if (kind == n.end() || !kind->is_string() || (label != n.end() && !label->is_string()))
        return fail(key, "node " + std::to_string(next) + ": 'kind' and 'label' must be strings");
      node.id = *i;
      node.parent = *p;
      node.kind = kind->get_ref<const std::string&>();
      if (label != n.end()) node.label = label->get_ref<const std::string&>();
      out.push_back(std::move(node));
    }
    return true;
  }

  // set ::= [[id, state], ...] with state idle | running | success | failure
  bool nodeStates(const char* key, std::vector<std::pair<int64_t, std::string>>& out, bool required) {
    const json* v = find(key, required);
    if (!v) return false;
    if (!v->is_array()) return fail(key, "must be a list of [id, state]");
    for (const json& e : *v) {
      std::optional<int64_t> id;
      if (e.is_array() && e.size() == 2) id = asInteger(e[0], 0, INT64_MAX);
      if (!id || !e[1].is_string()) return fail(key, "must be a list of [id, state]");
      const std::string& st = e[1].get_ref<const std::string&>();
      if (st != "idle" && st != "running" && st != "success" && st != "failure")
        return fail(key, "state '" + st + "' must be idle, running, success or failure");
      out.emplace_back(*id, st);
    }
    return true;
  }

  // agents ::= [{name, cell, radius, moves, every, [chases], [region]}, ...]
  bool agents(const char* key, std::vector<TraceAgent>& out, bool required) {
    const json* v = find(key, required);
    if (!v) return false;
    if (!v->is_array()) return fail(key, "must be a list of agents");
    for (const json& a : *v) {
      TraceAgent agent;
      if (!a.is_object()) return fail(key, "must be a list of {name, cell, radius, moves, every}");
      auto get = [&](const char* field) { auto it = a.find(field); return it == a.end() ? nullptr : &*it; };
      const json* name = get("name");
      if (!name || !name->is_string()) return fail(key, "each agent needs a string 'name'");
      agent.name = name->get_ref<const std::string&>();
      const std::string who = "agent '" + agent.name + "': ";
      std::optional<GridCell> c = get("cell") ? asCell(*get("cell")) : std::nullopt;
      if (!c) return fail(key, who + "'cell' must be [row, col]");
      agent.cell = *c;
      const json* radius = get("radius");
      if (!radius || !radius->is_number() || !(radius->get<double>() > 0) || !std::isfinite(radius->get<double>()))
        return fail(key, who + "'radius' must be a positive number");
      agent.radius = radius->get<double>();
      std::optional<int64_t> moves = get("moves") ? asInteger(*get("moves"), 4, 8) : std::nullopt;
      if (!moves || (*moves != 4 && *moves != 8)) return fail(key, who + "'moves' must be 4 or 8");
      agent.moves = int(*moves);
      std::optional<int64_t> every = get("every") ? asInteger(*get("every"), 1, 64) : std::nullopt;
      if (!every) return fail(key, who + "'every' must be an integer from 1 to 64");
      agent.every = *every;
      for (auto [field, dst] : {std::pair{"chases", &agent.chases}, std::pair{"region", &agent.region}}) {
        const json* f = get(field);
        if (!f) continue;
        if (!f->is_string()) return fail(key, who + "'" + field + "' must be a string");
        *dst = f->get_ref<const std::string&>();
      }
      out.push_back(std::move(agent));
    }
    return true;
  }

  bool robots(const char* key, std::vector<TraceRobot>& out, bool required) {
    const json* v = find(key, required);
    if (!v) return false;
    if (!v->is_array()) return fail(key, "must be a list of robots");
    for (const json& r : *v) {
      if (!r.is_object()) return fail(key, "must be a list of {name, radius, speed}");
      TraceRobot robot;
      auto name = r.find("name");
      if (name == r.end() || !name->is_string()) return fail(key, "each robot needs a string 'name'");
      robot.name = name->get_ref<const std::string&>();
      for (auto [field, dst] : {std::pair{"radius", &robot.radius}, std::pair{"speed", &robot.speed}}) {
        auto it = r.find(field);
        if (it == r.end()) continue;
        if (!it->is_number() || !std::isfinite(it->get<double>()))
          return fail(key, std::string("robot '") + robot.name + "': '" + field + "' must be a number");
        *dst = it->get<double>();
      }
      out.push_back(std::move(robot));
    }
    return true;
  }

  bool fail(const char* key, const std::string& what) {
    if (!error_) error_ = std::string(ev_) + ": field '" + key + "' " + what;
    return false;
  }

 private:
  // Null when absent (an error if required) or when an error is already kept.
  const json* find(const char* key, bool required) {
    if (error_) return nullptr;
    auto it = obj_.find(key);
    if (it == obj_.end()) {
      if (required) error_ = std::string(ev_) + ": missing field '" + key + "'";
      return nullptr;
    }
    return &*it;
  }

  // JSON integers only: 3.0 is not a cell coordinate, and a float row would
  // mean the writer is confused about what it writes.
  std::optional<int64_t> asInteger(const json& v, int64_t lo, int64_t hi) const {
    if (v.is_number_unsigned()) {
      uint64_t u = v.get<uint64_t>();
      if (u > static_cast<uint64_t>(hi)) return std::nullopt;
      int64_t n = static_cast<int64_t>(u);
      if (n < lo) return std::nullopt;
      return n;
    }
    if (v.is_number_integer()) {
      int64_t n = v.get<int64_t>();
      if (n < lo || n > hi) return std::nullopt;
      return n;
    }
    return std::nullopt;
  }

  std::optional<GridCell> asCell(const json& v) const {
    if (!v.is_array() || v.size() != 2) return std::nullopt;
    auto r = asInteger(v[0], -limits_.maxCoordinate, limits_.maxCoordinate);
    auto c = asInteger(v[1], -limits_.maxCoordinate, limits_.maxCoordinate);
    if (!r || !c) return std::nullopt;
    return GridCell{*r, *c};
  }

  bool readCells(const json& list, std::vector<GridCell>& out) const {
    for (const json& item : list) {
      std::optional<GridCell> c = asCell(item);
      if (!c) return false;
      out.push_back(*c);
    }
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return true;
  }

  const json& obj_;
  std::string_view ev_;
  const TraceLimits& limits_;
  std::optional<std::string> error_;
};

// Each reader fills one kind's struct; required fields are the ones the
// checker relies on (docs/trace-check.md, "What is read").
// world ::= rows cols [cell] [moves] [blocked] [regions] [slippery] [tick] [inputs] [robots] [agents]
EventBody readWorld(Fields& f, const TraceLimits& limits) {
  auto w = std::make_shared<TraceWorld>();
  int64_t moves = 4;
  f.integer("rows", w->rows, true, 1, limits.maxCoordinate);
  f.integer("cols", w->cols, true, 1, limits.maxCoordinate);
  if (f.number("cell", w->cellSide, false) && !(w->cellSide > 0)) f.fail("cell", "must be positive");
  f.fourOrEight("moves", moves);
  w->moves = static_cast<int>(moves);
  f.cellList("blocked", w->blocked, false);
  f.regions("regions", w->regions, false);
  f.cellList("slippery", w->slippery, false);
  if (f.number("tick", w->tick, false) && !(w->tick > 0)) f.fail("tick", "must be positive");
  f.strings("inputs", w->inputs, false);
  f.robots("robots", w->robots, false);
  f.agents("agents", w->agents, false);
  return WorldEvent{std::move(w)};
}

// body ::= the fields of kind `ev` (docs/trace-format.md); an unknown kind has none we read
EventBody readBody(const std::string& ev, Fields& f, const TraceLimits& limits) {
  constexpr int64_t kMaxCount = INT64_MAX;
  if (ev == "world") return readWorld(f, limits);
  if (ev == "mission") {
    MissionEvent m;
    f.str("name", m.name, true);
    f.str("formula", m.formula, true);
    f.str("status", m.status, false);
    f.str("robot", m.robot, false);   // a project addition: whose mission it is
    f.integer("bt_nodes", m.btNodes, false, 0, kMaxCount);
    return m;
  }
  if (ev == "winning") {
    WinningEvent w;
    f.str("mission", w.mission, true);
    f.integer("cells", w.cells, false, 0, kMaxCount);
    f.boolean("realizable", w.realizable, false);
    f.str("reason", w.reason, false);
    return w;
  }
  if (ev == "replan") {
    ReplanEvent r;
    f.str("mission", r.mission, true);
    f.str("cause", r.cause, false);
    f.boolean("realizable", r.realizable, false);
    f.integer("cells", r.cells, false, 0, kMaxCount);
    f.str("reason", r.reason, false);
    f.boolean("queued", r.queued, false);
    return r;
  }
  if (ev == "start") {
    StartEvent s;
    f.str("mission", s.mission, true);
    return s;
  }
  if (ev == "done") {
    DoneEvent d;
    f.str("mission", d.mission, true);
    f.integer("cycles", d.cycles, false, 0, kMaxCount);
    return d;
  }
  if (ev == "failed" || ev == "cancelled") {
    StopEvent e;
    e.cancelled = ev == "cancelled";
    f.str("mission", e.mission, true);
    f.str("reason", e.reason, false);
    f.boolean("after_change", e.afterChange, false);
    f.str("code", e.code, false);
    return e;
  }
  if (ev == "end") {
    EndEvent e;
    f.str("reason", e.reason, false);
    f.integer("ticks", e.ticks, false, 0, kMaxCount);
    return e;
  }
  if (ev == "loop") {
    LoopEvent l;
    f.number("from", l.from, true);
    return l;
  }
  if (ev == "action") {
    ActionEvent a;
    f.str("robot", a.robot, false);
    f.str("action", a.action, false);
    f.str("status", a.status, false);
    f.boolean("halted", a.halted, false);
    f.str("code", a.code, false);
    f.str("reason", a.reason, false);
    return a;
  }
  if (ev == "tree") {
    TreeEvent e;
    f.str("mission", e.mission, true);
    f.treeNodes("nodes", e.nodes, true);
    return e;
  }
  if (ev == "nodes") {
    NodesEvent e;
    f.str("mission", e.mission, true);
    f.nodeStates("set", e.set, true);
    return e;
  }
  if (ev == "cell") {
    CellEvent c;
    f.str("agent", c.agent, false);
    f.str("robot", c.robot, c.agent.empty());
    f.cell("cell", c.cell, true);
    return c;
  }
  if (ev == "move") {
    MoveEvent m;
    f.str("robot", m.robot, true);
    f.cell("from", m.from, true);
    f.cell("to", m.to, true);
    if (!f.cell("intended", m.intended, false)) m.intended = m.to;
    return m;
  }
  if (ev == "fact") {
    FactEvent e;
    f.str("fact", e.fact, true);
    f.boolean("value", e.value, true);
    return e;
  }
  if (ev == "emit") {
    EmitEvent e;
    f.str("event", e.event, true);
    return e;
  }
  if (ev == "input") {
    InputEvent e;
    f.str("name", e.name, true);
    f.boolean("value", e.value, true);
    return e;
  }
  if (ev == "collision") {
    CollisionEvent c;
    f.str("robot", c.robot, false);
    f.str("with", c.with, false);
    return c;
  }
  if (ev == "error") {
    ErrorEvent e;
    f.str("message", e.message, false);
    return e;
  }
  return OtherEvent{ev};
}

// Deepest bracket nesting outside strings. nlohmann's parser copes with deep
// input, but a bound here keeps memory and destructor work proportional to
// what an honest trace line can contain.
size_t nestingDepth(std::string_view text, size_t stopAt) {
  size_t depth = 0, deepest = 0;
  bool inString = false, escaped = false;
  for (char ch : text) {
    if (inString) {
      if (escaped) escaped = false;
      else if (ch == '\\') escaped = true;
      else if (ch == '"') inString = false;
      continue;
    }
    if (ch == '"') inString = true;
    else if (ch == '[' || ch == '{') {
      deepest = std::max(deepest, ++depth);
      if (deepest > stopAt) return deepest;
    } else if ((ch == ']' || ch == '}') && depth > 0) --depth;
  }
  return deepest;
}

bool isBlank(std::string_view text) {
  return std::all_of(text.begin(), text.end(),
                     [](char ch) { return ch == ' ' || ch == '\t' || ch == '\r' || ch == '\n'; });
}

}  // namespace

// event ::= '{' "t": NUMBER, "ev": STRING, body '}'   (fields in any order)
std::variant<TraceEvent, TraceError> parseTraceEvent(const json& value, size_t line,
                                                     const TraceLimits& limits) {
  if (!value.is_object()) return TraceError{line, "expected a JSON object"};
  auto evIt = value.find("ev");
  if (evIt == value.end()) return TraceError{line, "missing field 'ev'"};
  if (!evIt->is_string()) return TraceError{line, "field 'ev' must be a string"};
  const std::string& ev = evIt->get_ref<const std::string&>();
  auto tIt = value.find("t");
  if (tIt == value.end()) return TraceError{line, ev + ": missing field 't'"};
  if (!tIt->is_number() || !std::isfinite(tIt->get<double>()))
    return TraceError{line, ev + ": field 't' must be a finite number"};

  TraceEvent event;
  event.line = line;
  event.t = tIt->get<double>();
  Fields fields(value, ev, limits);
  event.body = readBody(ev, fields, limits);
  if (fields.error()) return TraceError{line, *fields.error()};
  return event;
}

// line ::= JSON-text, at most maxNesting deep
std::variant<TraceEvent, TraceError> parseTraceLine(std::string_view text, size_t line,
                                                    const TraceLimits& limits) {
  if (nestingDepth(text, limits.maxNesting) > limits.maxNesting)
    return TraceError{line, "JSON nested deeper than " + std::to_string(limits.maxNesting) + " levels"};
  // nlohmann reports bad input by exception; it stops here.
  json value;
  try {
    value = json::parse(text);
  } catch (const json::parse_error& e) {
    return TraceError{line, "not valid JSON (at byte " + std::to_string(e.byte) + ")"};
  } catch (const json::exception&) {
    return TraceError{line, "not valid JSON (a number out of range)"};
  }
  return parseTraceEvent(value, line, limits);
}

TraceParseResult parseTraceLines(const std::vector<std::string>& lines, const TraceLimits& limits) {
  TraceParseResult result;
  for (const std::string& text : lines) {
    size_t line = ++result.lines;
    if (isBlank(text)) continue;
    auto parsed = parseTraceLine(text, line, limits);
    if (auto* e = std::get_if<TraceEvent>(&parsed)) result.events.push_back(std::move(*e));
    else result.errors.push_back(std::get<TraceError>(std::move(parsed)));
  }
  return result;
}

TraceParseResult parseTraceText(std::string_view text, const TraceLimits& limits) {
  std::vector<std::string> lines;
  size_t begin = 0;
  while (begin < text.size()) {
    size_t end = text.find('\n', begin);
    if (end == std::string_view::npos) end = text.size();
    lines.emplace_back(text.substr(begin, end - begin));
    begin = end + 1;
  }
  return parseTraceLines(lines, limits);
}

TraceParseResult parseTraceFile(const std::string& path, const TraceLimits& limits) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    TraceParseResult result;
    result.errors.push_back(TraceError{0, "cannot open trace file '" + path + "'"});
    return result;
  }
  std::ostringstream text;
  text << in.rdbuf();
  return parseTraceText(text.str(), limits);
}

}  // namespace btsynth::check
