// SPDX-License-Identifier: GPL-3.0-or-later
#include "interpreter/check/Replay.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "interpreter/check/AtomText.h"

namespace btsynth::check {

std::string gridText(const TraceWorld& w) {
  return std::to_string(w.rows) + " by " + std::to_string(w.cols);
}

std::string timeText(double t, double tick) {
  int decimals = 1;
  // The fewest decimals that write every multiple of the tick exactly.
  while (decimals < 6) {
    double scaled = tick * std::pow(10.0, decimals);
    if (std::fabs(scaled - std::round(scaled)) < 1e-6 * std::max(1.0, scaled)) break;
    ++decimals;
  }
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, t);
  return buf;
}

namespace {

// Off-grid times are shown with all their digits: "12.34", not "12.3".
std::string rawTime(double t) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.10g", t);
  return buf;
}

}  // namespace

const RobotState* Replay::robot(const std::string& name) const {
  auto it = robots_.find(name);
  return it == robots_.end() ? nullptr : &it->second;
}

const AgentTrack* Replay::agent(const std::string& name) const {
  auto it = agents_.find(name);
  return it == agents_.end() ? nullptr : &it->second;
}

bool Replay::isRobot(const std::string& name) const {
  return robots_.count(name) != 0 || (world_ && world_->hasRobot(name));
}

std::string Replay::firstRobot() const {
  if (world_ && !world_->robots.empty()) return world_->robots.front().name;
  return robot_order_.empty() ? std::string() : robot_order_.front();
}

bool Replay::isInput(const std::string& name) const {
  return inputs_.count(name) != 0 || (world_ && world_->hasInput(name));
}

std::set<std::string> Replay::trueInputs() const {
  std::set<std::string> out;
  for (const auto& [name, value] : inputs_)
    if (value) out.insert(name);
  return out;
}

bool Replay::input(const std::string& name) const {
  auto it = inputs_.find(name);
  return it != inputs_.end() && it->second;
}

void Replay::violation(const TraceEvent& e, std::string message) {
  violations_.push_back(GridViolation{e.line, e.t, std::move(message)});
}

void Replay::apply(const TraceEvent& e) {
  checkTime(e);
  if (step_ && e.t > step_->t + kTimeEpsilon) settleStep(e);
  // Emitted events hold only at their instant: a later time clears them.
  if (!started_ || e.t > now_ + kTimeEpsilon) emits_.clear();
  if (!started_ || e.t > now_) now_ = e.t;
  started_ = true;
  ++applied_;

  const EventBody& b = e.body;
  if (auto* w = std::get_if<WorldEvent>(&b)) applyWorld(e, *w);
  else if (auto* c = std::get_if<CellEvent>(&b)) applyCell(e, *c);
  else if (auto* m = std::get_if<MoveEvent>(&b)) applyMove(e, *m);
  else if (auto* f = std::get_if<FactEvent>(&b)) applyFact(e, *f);
  else if (auto* x = std::get_if<EmitEvent>(&b)) emits_.insert(canonicalAtom(x->event));
  else if (auto* i = std::get_if<InputEvent>(&b)) inputs_[i->name] = i->value;
  else if (auto* k = std::get_if<CollisionEvent>(&b))
    violation(e, "collision: " + (k->robot.empty() ? std::string("a robot") : k->robot) + " touched " +
                     (k->with.empty() ? std::string("an obstacle") : k->with));
}

void Replay::checkTime(const TraceEvent& e) {
  if (e.t < 0) violation(e, "t=" + rawTime(e.t) + " is negative");
  else if (started_ && e.t < now_ - kTimeEpsilon)
    violation(e, "t=" + rawTime(e.t) + " is earlier than the previous t=" + rawTime(now_));
  double ticks = e.t / tick();
  if (std::fabs(ticks - std::round(ticks)) > 1e-6)
    violation(e, "t=" + rawTime(e.t) + " is not a multiple of the tick (" + rawTime(tick()) + " s)");
}

void Replay::applyWorld(const TraceEvent& e, const WorldEvent& w) {
  bool first = !world_;
  world_ = w.world;
  for (auto& [name, r] : robots_) r.mayPlace = true;
  if (!first) return;
  // Positions written before the world existed are checked against it now.
  std::vector<Deferred> waiting = std::move(deferred_);
  deferred_.clear();
  for (const Deferred& d : waiting) {
    TraceEvent at{d.line, d.t, {}};
    checkPlace(at, d.cell, d.what, d.robot);
  }
}

void Replay::checkPlace(const TraceEvent& e, GridCell c, const std::string& what, bool robot) {
  if (!world_) {
    deferred_.push_back(Deferred{e.line, e.t, c, what, robot});
    return;
  }
  if (!world_->inside(c))
    violation(e, what + " " + cellText(c) + ", outside the " + gridText(*world_) + " grid");
  else if (robot && world_->isBlocked(c))
    violation(e, what + " " + cellText(c) + ", which is blocked");
}

void Replay::finish() {
  if (step_) settleStep(TraceEvent{0, step_->t, {}});
  for (const Deferred& d : deferred_)
    violations_.push_back(GridViolation{d.line, d.t, d.what + " " + cellText(d.cell) +
                                                         ", but the trace has no world line"});
  deferred_.clear();
}

void Replay::applyCell(const TraceEvent& e, const CellEvent& c) {
  if (!c.agent.empty()) {
    applyAgentCell(e, c);
    return;
  }
  auto [it, fresh] = robots_.try_emplace(c.robot);
  if (fresh) robot_order_.push_back(c.robot);
  RobotState& r = it->second;
  const std::optional<GridCell> departed = r.move ? std::optional<GridCell>(r.move->from) : std::nullopt;
  const bool placed = !r.move && (!r.cell || *r.cell != c.cell);
  // An arrival where the move said was checked with the move.
  bool checked = false;
  if (r.move) {
    checked = c.cell == r.move->to;
    if (!checked)
      violation(e, c.robot + " arrives in " + cellText(c.cell) + ", but its move from " +
                       cellText(r.move->from) + " goes to " + cellText(r.move->to));
    r.move.reset();
    ++r.arrivals;
  } else if (r.cell && *r.cell != c.cell && !r.mayPlace) {
    violation(e, c.robot + " appears in " + cellText(c.cell) + " with no move (it is in " +
                     cellText(*r.cell) + ")");
    checked = true;
  }
  r.cell = c.cell;
  r.mayPlace = false;
  if (!checked) checkPlace(e, c.cell, c.robot + " is in", true);
  // Placed (not arriving) on an agent: they meet (found in review). An
  // arrival is judged with the agents' answers (settleStep).
  if (placed && world_)
    for (const TraceAgent& a : world_->agents) {
      auto it = agents_.find(a.name);
      const GridCell at = it != agents_.end() && it->second.cell ? *it->second.cell : a.cell;
      if (at == c.cell && (it != agents_.end() && it->second.cell)) violation(e, c.robot + " meets the agent " + a.name + " in " + cellText(at));
    }
  // A step with agents in the world: judged once their answers at this
  // instant are in (settleStep).
  if (world_ && !world_->agents.empty() && departed) step_ = Step{c.robot, *departed, c.cell, e.t, e.line, {}};
}

bool Replay::touchesAgent(const std::string& robot, GridCell rFrom, GridCell rTo, const TraceAgent& a,
                          GridCell aFrom, GridCell aTo) const {
  double radius = 0;
  for (const TraceRobot& r : world_->robots)
    if (r.name == robot) radius = r.radius;
  // The agent relative to the robot, o + t v for t in [0, 1], in metres.
  const double s = world_->cellSide;
  const double ox = double(aFrom.col - rFrom.col) * s, oy = double(aFrom.row - rFrom.row) * s;
  const double vx = double((aTo.col - aFrom.col) - (rTo.col - rFrom.col)) * s;
  const double vy = double((aTo.row - aFrom.row) - (rTo.row - rFrom.row)) * s;
  const double vv = vx * vx + vy * vy;
  const double t = vv > 0 ? std::clamp(-(ox * vx + oy * vy) / vv, 0.0, 1.0) : 0.0;
  const double dx = ox + t * vx, dy = oy + t * vy;
  const double reach = radius + a.radius;
  return dx * dx + dy * dy <= reach * reach * (1 + 1e-9);
}

void Replay::meetingViolation(const TraceEvent& e, const std::string& robot, GridCell rFrom, GridCell rTo,
                              const TraceAgent& a, GridCell aFrom, GridCell aTo) {
  if (rTo == aTo) {
    violation(e, robot + " meets the agent " + a.name + " in " + cellText(rTo));
    return;
  }
  if (!touchesAgent(robot, rFrom, rTo, a, aFrom, aTo)) return;
  auto part = [&](const std::string& who, GridCell f, GridCell t) {
    return who + (f == t ? " staying in " + cellText(f) : " moving " + cellText(f) + " -> " + cellText(t));
  };
  violation(e, "collision: " + part(robot, rFrom, rTo) + " touches " + part("the agent " + a.name, aFrom, aTo));
}

void Replay::applyAgentCell(const TraceEvent& e, const CellEvent& c) {
  const TraceAgent* a = world_ ? world_->agent(c.agent) : nullptr;
  if (!a) {
    violation(e, "the agent " + c.agent + " is not in the world line's agents");
    return;
  }
  AgentTrack& track = agents_[c.agent];
  const std::optional<GridCell> before = track.cell;
  // One step an instant (found in review: a two-cell jump split over two
  // lines at one t passed).
  if (track.lastAt && std::fabs(*track.lastAt - e.t) <= kTimeEpsilon)
    violation(e, "the agent " + c.agent + " moves twice at t=" + timeText(e.t, tick()));
  track.lastAt = e.t;
  track.cell = c.cell;
  if (!world_->inside(c.cell)) {
    violation(e, "the agent " + c.agent + " is in " + cellText(c.cell) + ", outside the " + gridText(*world_) + " grid");
    return;
  }
  if (world_->isBlocked(c.cell)) violation(e, "the agent " + c.agent + " is in " + cellText(c.cell) + ", which is blocked");
  if (!a->region.empty()) {
    const std::vector<GridCell>* cells = world_->region(a->region);
    if (!cells || !std::binary_search(cells->begin(), cells->end(), c.cell))
      violation(e, "the agent " + c.agent + " leaves its region " + a->region + " for " + cellText(c.cell));
  }
  const std::string robot = firstRobot();
  const RobotState* r = this->robot(robot);
  if (!before) {
    if (c.cell != a->cell)
      violation(e, "the agent " + c.agent + " is first in " + cellText(c.cell) + ", but the world line starts it in " +
                       cellText(a->cell));
    if (r && r->cell && *r->cell == c.cell) violation(e, "the agent " + c.agent + " is placed on " + robot);
    return;
  }
  ++track.steps;
  const int64_t dr = std::llabs(c.cell.row - before->row), dc = std::llabs(c.cell.col - before->col);
  if (!(a->moves == 8 ? dr <= 1 && dc <= 1 : dr + dc <= 1))
    violation(e, "the agent " + c.agent + " moves from " + cellText(*before) + " to " + cellText(c.cell) +
                     ", which is not a " + std::to_string(a->moves) + "-neighbour");
  if (!r || !r->cell) return;
  if (step_ && step_->robot == robot && std::fabs(step_->t - e.t) <= kTimeEpsilon) {
    step_->moved.insert(c.agent);
    meetingViolation(e, robot, step_->from, step_->to, *a, *before, c.cell);
  } else if (r->move) {
    violation(e, "the agent " + c.agent + " steps while " + robot + " is between cells (out of step)");
  } else {
    meetingViolation(e, robot, *r->cell, *r->cell, *a, *before, c.cell);
  }
}

void Replay::settleStep(const TraceEvent& e) {
  Step st = std::move(*step_);
  step_.reset();
  for (const TraceAgent& a : world_->agents) {
    if (st.moved.count(a.name)) continue;
    auto it = agents_.find(a.name);
    const GridCell at = it != agents_.end() && it->second.cell ? *it->second.cell : a.cell;
    TraceEvent when = e;
    when.t = st.t;
    when.line = st.line;
    meetingViolation(when, st.robot, st.from, st.to, a, at, at);
  }
}

bool Replay::checkStep(const TraceEvent& e, const std::string& robot, GridCell from, GridCell to,
                       const char* what) {
  const TraceWorld& w = *world_;
  int64_t dr = std::llabs(to.row - from.row), dc = std::llabs(to.col - from.col);
  bool neighbour = w.moves == 8 ? (dr <= 1 && dc <= 1 && dr + dc > 0) : dr + dc == 1;
  std::string prefix = robot + (what[0] ? std::string("'s ") + what + " move" : std::string(" moves"));
  if (!w.inside(to)) {
    violation(e, prefix + " to " + cellText(to) + ", outside the " + gridText(w) + " grid");
    return false;
  }
  if (!neighbour) {
    violation(e, prefix + " from " + cellText(from) + " to " + cellText(to) + ", which is not a " +
                     std::to_string(w.moves) + "-neighbour");
    return false;
  }
  if (w.isBlocked(to)) {
    violation(e, prefix + " to " + cellText(to) + ", which is blocked");
    return false;
  }
  return true;
}

void Replay::applyMove(const TraceEvent& e, const MoveEvent& m) {
  auto [it, fresh] = robots_.try_emplace(m.robot);
  if (fresh) robot_order_.push_back(m.robot);
  RobotState& r = it->second;
  if (!world_) {
    violation(e, m.robot + " moves before any world line");
  } else if (!r.cell) {
    violation(e, m.robot + " moves before its first cell event");
  } else if (r.move) {
    violation(e, m.robot + " departs " + cellText(m.from) + " while still moving from " +
                     cellText(r.move->from) + " to " + cellText(r.move->to));
  } else if (m.from != *r.cell) {
    violation(e, m.robot + " departs " + cellText(m.from) + ", but it is in " + cellText(*r.cell));
  } else if (checkStep(e, m.robot, m.from, m.to, "")) {
    if (!world_->isSlippery(m.from)) {
      if (m.intended != m.to)
        violation(e, m.robot + " was sent to " + cellText(m.intended) + " but moves to " +
                         cellText(m.to) + ", and " + cellText(m.from) + " is not slippery");
    } else if (m.intended != m.to) {
      checkStep(e, m.robot, m.from, m.intended, "intended");
    }
  }
  // Follow the trace: the robot is now in transit from `from`.
  r.cell = m.from;
  r.move = m;
  r.departedAt = e.t;
  r.mayPlace = false;
  ++r.departures;
}

void Replay::applyFact(const TraceEvent& e, const FactEvent& f) {
  std::string text = canonicalAtom(f.fact);
  if (!f.value) {
    facts_.erase(text);
    return;
  }
  facts_.insert(text);
  // A location fact names a cell of the grid.
  auto parts = splitAtom(f.fact);
  if (parts && parts->predicate == "at" && parts->args.size() == 2)
    if (auto c = parseCellText(parts->args[1])) checkPlace(e, *c, "fact " + text + " names", false);
}

}  // namespace btsynth::check
