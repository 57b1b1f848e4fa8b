// SPDX-License-Identifier: GPL-3.0-or-later
// The declaration statements: world, obstacle, region, slippery, robot,
// object, fact, input, action. Each checks everything before it changes
// anything.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <sstream>

#include "interpreter/model/SimTime.h"
#include "interpreter/session/Progress.h"
#include "interpreter/session/SessionState.h"
#include "interpreter/winning/WinningRegion.h"
#include "lang/Keywords.h"

namespace btsynth::interp {

using lang::Diagnostic;

namespace {

std::string number(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

// Every digit it needs to read back the same (0.4999999999, not 0.5).
std::string exactNumber(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

}  // namespace

StmtResult SessionState::doWorld(const lang::Statement& s, const lang::WorldStmt& w) {
  if (model_.hasWorld)
    return Diagnostic::error(s.keywordRange, "the world is already declared (" +
                                                 std::to_string(model_.grid.rows) + " by " +
                                                 std::to_string(model_.grid.cols) +
                                                 "); a session has one world");
  if (w.rows < 1 || w.cols < 1)
    return Diagnostic::error(s.range, "a world needs at least one row and one column");
  const uint64_t cells = uint64_t(w.rows) * uint64_t(w.cols);
  if (cells > limits_.maxCells)
    return Diagnostic::error(s.range, "a " + std::to_string(w.rows) + " by " + std::to_string(w.cols) +
                                          " grid has " + std::to_string(cells) + " cells; the limit is " +
                                          std::to_string(limits_.maxCells));
  if (!(w.cell > 0) || w.cell > 1000)
    return Diagnostic::error(s.range, "the cell side must be more than 0 and at most 1000 metres");
  if (w.moves != 4 && w.moves != 8) return Diagnostic::error(s.range, "'moves' must be 4 or 8");
  model_.hasWorld = true;
  model_.grid = world::GridSpec{int32_t(w.rows), int32_t(w.cols), w.cell, w.moves};
  (void)rebuildWorld();   // no obstacles yet: nothing to stop
  return std::nullopt;
}

StmtResult SessionState::doObstacleCells(const lang::Statement& s, const lang::ObstacleCellsStmt& o) {
  if (auto e = needWorld(s)) return e;
  if (o.name)
    if (auto e = checkNewName(*o.name)) return e;
  auto cells = cellsOf(o.cells, limits_.maxObstacleCells, "obstacles");
  if (auto* d = std::get_if<Diagnostic>(&cells)) return *d;
  const auto& list = std::get<std::vector<CellIndex>>(cells);
  uint64_t existing = 0;
  for (const auto& ob : model_.obstacles) existing += ob.kind == world::Obstacle::Kind::Cell;
  if (existing + list.size() > limits_.maxObstacleCells)
    return Diagnostic::error(s.range, "more than " + std::to_string(limits_.maxObstacleCells) +
                                          " obstacle cells in one world (the limit)");
  for (CellIndex c : list) {
    if (model_.robot && (exec_->robotCell() == c || exec_->restCell() == c))
      return Diagnostic::error(s.range, "obstacle " + cellText(c) + " would cover the robot " + model_.robot->name);
    for (const auto& [name, obj] : model_.objects)
      if (exec_->objectCell(symbols_.objects.find(name)) == std::optional<CellIndex>(c))
        return Diagnostic::error(s.range, "obstacle " + cellText(c) + " would cover the object " + name);
  }
  std::vector<world::Obstacle> added;
  for (CellIndex c : list) {
    world::Obstacle ob;
    ob.kind = world::Obstacle::Kind::Cell;
    ob.row = model_.grid.cell(c).row;
    ob.col = model_.grid.cell(c).col;
    ob.label = o.name ? o.name->text : "obstacle " + cellText(c);
    added.push_back(ob);
  }
  // Each cell is an FCL object. They go in in batches that at least double
  // the world's obstacles (CollisionScene::insertMany then builds the broad
  // phase in one go: O(n log n) in all; one by one, 7*10^5 cells took 187 s).
  // Ctrl-C at the prompt takes back what was added; a terminal sees how far
  // it got.
  std::vector<world::ObstacleId> ids;
  ProgressLine progress(err_, watchedTerminal());
  auto interrupted = [&] {
    for (auto id : ids)
      if (world_->obstacleAlive(id)) world_->removeObstacle(id);
    return Diagnostic::error(s.keywordRange, "interrupted while adding " + std::to_string(added.size()) +
                                                 " obstacle cells; none is added");
  };
  for (size_t done = 0; done < added.size();) {
    if (cancel_.load(std::memory_order_relaxed)) return interrupted();
    if (done) progress.show("adding obstacles: " + std::to_string(done) + " of " + std::to_string(added.size()) + " cells");
    const size_t batch = std::min(added.size() - done, std::max<size_t>(4096, world_->obstacleSlots()));
    const auto first = world::ObstacleId(world_->obstacleSlots());
    const std::vector<world::Obstacle> part(added.begin() + ptrdiff_t(done), added.begin() + ptrdiff_t(done + batch));
    const bool whole = world_->addObstacles(part, &cancel_);
    for (size_t i = 0; i < batch; ++i) ids.push_back(world::ObstacleId(first + i));
    if (!whole) return interrupted();
    done += batch;
  }
  progress.clear();
  const size_t first = model_.obstacles.size();
  model_.obstacles.insert(model_.obstacles.end(), added.begin(), added.end());
  obstacle_ids_.insert(obstacle_ids_.end(), ids.begin(), ids.end());
  if (o.name) model_.obstacleNames.insert(o.name->text);
  Change change;
  change.cause = o.name ? "obstacle " + o.name->text
                        : "obstacle " + cellText(list.front()) + (list.size() > 1 ? " and more" : "");
  change.world = true;
  change.undo = [this, first, name = o.name ? o.name->text : std::string()] {
    for (size_t i = first; i < obstacle_ids_.size(); ++i) world_->removeObstacle(obstacle_ids_[i]);
    model_.obstacles.resize(first);
    obstacle_ids_.resize(first);
    if (!name.empty()) model_.obstacleNames.erase(name);
  };
  return commitChange(s, std::move(change));
}

StmtResult SessionState::doObstacleShape(const lang::Statement& s, const std::optional<lang::Name>& name,
                                         const world::Obstacle& in) {
  if (auto e = needWorld(s)) return e;
  if (name)
    if (auto e = checkNewName(*name)) return e;
  world::Obstacle o = in;
  const double W = model_.grid.cols * model_.grid.cellSize, H = model_.grid.rows * model_.grid.cellSize;
  if (o.kind == world::Obstacle::Kind::Box) {
    if (!(o.width > 0) || !(o.height > 0))
      return Diagnostic::error(s.range, "a box needs a positive size");
    o.label = "box at " + number(o.x) + " " + number(o.y);
  } else {
    if (!(o.radius > 0)) return Diagnostic::error(s.range, "a cylinder needs a positive radius");
    o.label = "cylinder at " + number(o.x) + " " + number(o.y);
  }
  if (name) o.label = name->text;
  const double reach = std::max({o.width, o.height, o.radius * 2});
  if (o.x < -reach || o.y < -reach || o.x > W + reach || o.y > H + reach)
    return Diagnostic::error(s.range, "this obstacle lies outside the world (" + number(W) + " by " +
                                          number(H) + " metres, origin at the corner of cell (" +
                                          std::to_string(model_.grid.rows) + ",1))");
  const auto id = world_->addObstacle(o);
  model_.obstacles.push_back(o);
  obstacle_ids_.push_back(id);
  if (name) model_.obstacleNames.insert(name->text);
  Change change;
  change.cause = name ? "obstacle " + name->text : o.label;
  change.world = true;
  change.undo = [this, id, n = name ? name->text : std::string()] {
    world_->removeObstacle(id);
    model_.obstacles.pop_back();
    obstacle_ids_.pop_back();
    if (!n.empty()) model_.obstacleNames.erase(n);
  };
  return commitChange(s, std::move(change));
}

StmtResult SessionState::doRegion(const lang::Statement& s, const lang::RegionStmt& r) {
  if (auto e = needWorld(s)) return e;
  // Declaring a region again redefines it: every mission that names it is
  // planned again with its new cells (or the change is refused).
  auto existing = model_.regions.find(r.name.text);
  if (existing == model_.regions.end())
    if (auto e = checkNewName(r.name)) return e;
  auto cells = cellsOf(r.cells, limits_.maxRegionCells, "a region");
  if (auto* d = std::get_if<Diagnostic>(&cells)) return *d;
  Region reg{r.name.text, CellSet(std::get<std::vector<CellIndex>>(std::move(cells)))};
  Change change;
  if (existing != model_.regions.end()) {
    Region before = existing->second;
    existing->second = std::move(reg);
    change.cause = "region " + r.name.text + " redefined";
    change.world = true;
    change.undo = [this, before] { model_.regions[before.name] = before; };
  } else {
    model_.regions.emplace(r.name.text, std::move(reg));
    change.cause = "region " + r.name.text;
    change.undo = [this, n = r.name.text] { model_.regions.erase(n); };
  }
  world_trace_stale_ = true;
  return commitChange(s, std::move(change));
}

StmtResult SessionState::doSlippery(const lang::Statement& s, const lang::SlipperyStmt& r) {
  if (auto e = needWorld(s)) return e;
  auto cells = cellsOf(r.cells, limits_.maxRegionCells, "slippery cells");
  if (auto* d = std::get_if<Diagnostic>(&cells)) return *d;
  std::vector<CellIndex> added;
  for (CellIndex c : std::get<std::vector<CellIndex>>(cells))
    if (!model_.slippery.count(c)) added.push_back(c);
  if (added.empty()) return std::nullopt;   // nothing new
  return commitSlippery(s, std::move(added), true);
}

StmtResult SessionState::doRobot(const lang::Statement& s, const lang::RobotStmt& r) {
  if (auto e = needWorld(s)) return e;
  if (model_.robot)
    return Diagnostic::error(r.name.range, "a robot is already declared (" + model_.robot->name +
                                               "); this version runs one robot per world");
  if (auto e = checkNewName(r.name)) return e;
  if (auto e = cellInGrid(r.at)) return e;
  Robot robot{r.name.text, indexOf(r.at), r.radius.value_or(0.3), r.speed.value_or(1.0)};
  if (!(robot.radius > 0) || robot.radius > 100 * model_.grid.cellSize)
    return Diagnostic::error(s.range, "the robot's radius must be more than 0 and at most 100 cells");
  if (!(robot.speed > 0) || robot.speed > 1000)
    return Diagnostic::error(s.range, "the robot's speed must be more than 0 and at most 1000 m/s");
  // The abstraction depends on the footprint: build it for this radius and
  // keep it only if the robot's cell is free.
  auto previous = std::move(world_);
  auto previousGame = std::move(game_);
  auto previousIds = obstacle_ids_;
  model_.robot = robot;
  const bool built = rebuildWorld();
  if (!built) {
    // Ctrl-C: with 10^5 obstacles the rebuild takes seconds.
    model_.robot.reset();
    world_ = std::move(previous);
    game_ = std::move(previousGame);
    obstacle_ids_ = previousIds;
    exec_->setWorld(world_.get(), game_.get());
    return Diagnostic::error(s.keywordRange, "interrupted while building the world for the footprint of " +
                                                 robot.name + "; the robot is not added");
  }
  // Objects lie in cells the robot can stand in: a wider footprint may
  // make one of them unusable.
  if (auto blockedObject = objectInObstacle()) {
    model_.robot.reset();
    world_ = std::move(previous);
    game_ = std::move(previousGame);
    obstacle_ids_ = previousIds;
    exec_->setWorld(world_.get(), game_.get());
    return Diagnostic::error(s.range, "with radius " + number(robot.radius) + " m the robot could not reach the object " +
                                          *blockedObject + ": it would lie in an obstacle");
  }
  if (!world_->isFree(robot.start)) {
    model_.robot.reset();
    world_ = std::move(previous);
    game_ = std::move(previousGame);
    obstacle_ids_ = previousIds;
    exec_->setWorld(world_.get(), game_.get());
    return Diagnostic::error(r.at.range, "the robot " + robot.name + " at " + cellText(robot.start) +
                                             " would stand in an obstacle (radius " + number(robot.radius) + " m)");
  }
  traceWorldIfStale();
  exec_->placeRobot(robot.start);
  return std::nullopt;
}

StmtResult SessionState::doAgent(const lang::Statement& s, const lang::AgentStmt& a) {
  if (auto e = needWorld(s)) return e;
  if (!model_.robot)
    return Diagnostic::error(a.name.range, "declare the robot before an agent: missions keep the robot away from it");
  if (!model_.agents.empty())
    return Diagnostic::error(a.name.range, "an agent is already declared (" + model_.agents.front().name +
                                               "); this version plays against one agent per world");
  // A mission solved without the agent would not keep away from it.
  for (const auto& m : missions_)
    if (m->status == MissionRecord::Status::Queued || m->status == MissionRecord::Status::Running)
      return Diagnostic::error(s.keywordRange, "the mission " + m->name + " was solved without agents; an agent "
                                                   "must be declared before the missions that meet it (cancel " +
                                                   m->name + " first)");
  if (auto e = checkNewName(a.name)) return e;
  if (auto e = cellInGrid(a.at)) return e;
  Agent agent;
  agent.name = a.name.text;
  agent.start = indexOf(a.at);
  agent.radius = a.radius.value_or(0.3);
  agent.moves8 = a.moves.value_or(model_.grid.moves) == 8;
  agent.every = a.every.value_or(1);
  agent.chases = a.chases.has_value();
  if (a.chases && a.chases->text != model_.robot->name)
    return Diagnostic::error(a.chases->range, lang::quoted(a.chases->text) + " is " +
                                                  nameKindNoun(model_.kindOf(a.chases->text)) +
                                                  "; an agent chases the robot (" + model_.robot->name + ")");
  if (a.region) {
    auto it = model_.regions.find(a.region->text);
    if (it == model_.regions.end())
      return Diagnostic::error(a.region->range, model_.kindOf(a.region->text) == Model::NameKind::None
                                                    ? lang::quoted(a.region->text) + " is not a declared region"
                                                    : lang::quoted(a.region->text) + " is " +
                                                          nameKindNoun(model_.kindOf(a.region->text)) + ", not a region");
    if (!it->second.cells.contains(agent.start))
      return Diagnostic::error(a.at.range, "the agent starts at " + cellText(agent.start) + ", outside its region " +
                                               a.region->text);
    agent.region = a.region->text;
  }
  const double side = model_.grid.cellSize;
  // A clear margin below the side: the game's footprint test counts a
  // touch within 1e-9 of its reach, and must never at a cell's distance
  // (found in review: 0.5 + 0.4999999999 m made a realizable mission fail).
  if (!(model_.robot->radius + agent.radius <= side * (1 - 1e-6)))
    return Diagnostic::error(s.range, "the robot's radius and the agent's (" + exactNumber(model_.robot->radius) + " + " +
                                          exactNumber(agent.radius) + " m) must add up to less than the cell side (" +
                                          number(side) + " m) by a millionth of it at least: footprints in "
                                          "neighbouring cells would touch");
  if (exec_->moving())
    return Diagnostic::error(s.keywordRange, "the robot " + model_.robot->name + " is moving (to " +
                                                 cellText(exec_->restCell()) +
                                                 "); an agent joins while the robot is at a cell centre (step, then declare it)");
  if (!world_->isFree(agent.start))
    return Diagnostic::error(a.at.range, "the agent " + agent.name + " at " + cellText(agent.start) +
                                             " would stand in an obstacle");
  if (agent.start == exec_->robotCell() || agent.start == exec_->restCell())
    return Diagnostic::error(a.at.range, "the agent " + agent.name + " at " + cellText(agent.start) +
                                             " would stand on the robot " + model_.robot->name);
  model_.agents.push_back(agent);
  world_trace_stale_ = true;   // the world line lists the agents
  traceWorldIfStale();
  exec_->placeAgent(model_.agents.size() - 1, agent.start);
  return std::nullopt;
}

StmtResult SessionState::doObject(const lang::Statement& s, const lang::ObjectStmt& o) {
  if (auto e = needWorld(s)) return e;
  const bool moving = model_.objects.count(o.name.text) > 0;
  if (!moving)
    if (auto e = checkNewName(o.name)) return e;
  if (auto e = cellInGrid(o.at)) return e;
  CellIndex c = indexOf(o.at);
  if (!world_->isFree(c))
    return Diagnostic::error(o.at.range, "the object " + o.name.text + " at " + cellText(c) + " would lie in an obstacle");
  if (moving) {
    // Declaring an object again moves it (someone carried it there).
    const uint32_t id = symbols_.objects.find(o.name.text);
    const auto from = exec_->objectCell(id);
    if (!from)
      return Diagnostic::error(o.name.range, "the object " + o.name.text +
                                                 " lies nowhere now (it is held or was used up): it cannot be moved");
    traceWorldIfStale();
    exec_->moveObject(id, c);
    Change change;
    change.cause = "object " + o.name.text + " moved to " + cellText(c);
    change.objects = {id};
    change.undo = [this, id, back = *from] { exec_->moveObject(id, back); };
    return commitChange(s, std::move(change));
  }
  model_.objects.emplace(o.name.text, Object{o.name.text, c});
  uint32_t id = symbols_.objects.intern(o.name.text);
  traceWorldIfStale();
  exec_->placeObject(id, c);
  Change change;
  change.cause = "object " + o.name.text;
  change.undo = [this, id, n = o.name.text] {
    exec_->unplaceObject(id);
    model_.objects.erase(n);
  };
  return commitChange(s, std::move(change));
}

StmtResult SessionState::doFact(const lang::Statement& s, const lang::FactStmt& f) {
  if (auto e = needWorld(s)) return e;
  if (f.atom.predicate.text == "at")
    return Diagnostic::error(f.atom.range, "places are not facts: put the robot or an object somewhere with "
                                           "'robot NAME at CELL' or 'object NAME at CELL'");
  if (model_.regions.count(f.atom.predicate.text) || model_.inputs.count(f.atom.predicate.text))
    return Diagnostic::error(f.atom.predicate.range, "'" + f.atom.predicate.text + "' is " +
                                                         nameKindNoun(model_.kindOf(f.atom.predicate.text)) +
                                                         ", not a fact");
  Resolver res(model_, symbols_);
  // A new fact name is fine here: the statement is what declares it.
  Model probe = model_;
  probe.initialFacts.insert(f.atom.predicate.text);
  Resolver probeRes(probe, symbols_);
  auto r = probeRes.atom(f.atom);
  if (auto* d = std::get_if<Diagnostic>(&r)) return *d;
  const AtomRef& a = std::get<AtomRef>(r);
  if (a.kind == AtomRef::Kind::Event)
    return Diagnostic::error(f.atom.range, "'" + a.text + "' is an event (an action emits it); events "
                                           "happen, they are not facts");
  const bool wasFact = model_.initialFacts.count(a.text) > 0, wasTrue = exec_->fact(a.id);
  model_.initialFacts.insert(a.text);
  fact_atoms_.emplace(a.id, a);
  traceWorldIfStale();
  exec_->setFact(a.id, true);
  Change change;
  change.cause = "fact " + a.text;
  change.facts = {a.id};
  change.undo = [this, wasFact, wasTrue, id = a.id, text = a.text] {
    if (!wasFact) model_.initialFacts.erase(text);
    exec_->setFact(id, wasTrue);
  };
  return commitChange(s, std::move(change));
}

StmtResult SessionState::doInput(const lang::Statement& s, const lang::InputStmt& i) {
  if (auto e = needWorld(s)) return e;
  if (auto e = checkNewName(i.name)) return e;
  model_.inputs.emplace(i.name.text, i.name.range);
  symbols_.inputs.intern(i.name.text);
  world_trace_stale_ = true;
  Change change;
  change.cause = "input " + i.name.text;
  change.undo = [this, n = i.name.text] { model_.inputs.erase(n); };
  return commitChange(s, std::move(change));
}

StmtResult SessionState::doAction(const lang::Statement& s, const lang::ActionStmt& a) {
  if (auto e = needWorld(s)) return e;
  if (auto e = checkNewName(a.name)) return e;
  ActionSchema schema;
  schema.name = a.name.text;
  for (const auto& p : a.params) {
    for (const auto& q : schema.params)
      if (q == p.text) return Diagnostic::error(p.range, "parameter '" + p.text + "' appears twice");
    // A parameter shadows a region, object or robot of the same name inside
    // the action (lexical scoping: parameters are looked up first, below).
    schema.params.push_back(p.text);
  }
  auto convert = [&](const lang::Atom& at, SchemaAtom& out) -> StmtResult {
    out.predicate = at.predicate.text;
    out.bare = !at.hasParens && at.args.empty();
    if (model_.inputs.count(out.predicate) && out.bare)
      return std::nullopt;   // an input in a precondition; effects are checked below
    for (const auto& t : at.args) {
      SchemaTerm st;
      if (t.kind == lang::Term::Kind::Cell) {
        if (auto e = cellInGrid(t.cell)) return e;
        st = Term(Resolver::termOf(t));
      } else {
        auto it = std::find(schema.params.begin(), schema.params.end(), t.name.text);
        if (it != schema.params.end()) {
          st = Param{size_t(it - schema.params.begin())};
        } else {
          auto k = model_.kindOf(t.name.text);
          if (k != Model::NameKind::Robot && k != Model::NameKind::Object && k != Model::NameKind::Region)
            return Diagnostic::error(t.range, "'" + t.name.text + "' is neither a parameter of " + schema.name +
                                                  " nor the robot, an object or a region");
          st = Term(Entity{t.name.text});
        }
      }
      out.args.push_back(std::move(st));
    }
    return std::nullopt;
  };
  for (const auto& l : a.pre) {
    SchemaLiteral sl{l.negated, {}};
    if (auto e = convert(l.atom, sl.atom)) return e;
    schema.pre.push_back(std::move(sl));
  }
  const std::string robot = model_.robot ? model_.robot->name : std::string();
  for (const auto& l : a.eff) {
    SchemaLiteral sl{l.negated, {}};
    if (auto e = convert(l.atom, sl.atom)) return e;
    if (sl.atom.bare && model_.inputs.count(sl.atom.predicate))
      return Diagnostic::error(l.range, "'" + sl.atom.predicate + "' is an input: only the environment changes it");
    if (sl.atom.bare && model_.regions.count(sl.atom.predicate))
      return Diagnostic::error(l.range, "write a move as at(" + (robot.empty() ? std::string("ROBOT") : robot) +
                                            ", " + sl.atom.predicate + ")");
    if (sl.atom.predicate == "at") {
      if (sl.atom.args.size() != 2)
        return Diagnostic::error(l.range, "at(...) takes two arguments: who and where");
      const SchemaTerm& who = sl.atom.args[0];
      if (const Term* g = groundOf(who); g && isEntity(*g, robot)) {
        if (sl.negated)
          return Diagnostic::error(l.range, "an effect cannot take the robot out of a place; move it somewhere instead");
        if (schema.motionEffect)
          return Diagnostic::error(l.range, "an action moves the robot to one place only");
        schema.motionEffect = schema.eff.size();
      }
    }
    schema.eff.push_back(std::move(sl));
  }
  for (const auto& e : a.emits) {
    SchemaAtom sa;
    if (auto d = convert(e, sa)) return d;
    if (sa.predicate == "at")
      return Diagnostic::error(e.range, "a place is not an event: use eff at(...) to move things");
    if (sa.bare && (model_.inputs.count(sa.predicate) || model_.regions.count(sa.predicate)))
      return Diagnostic::error(e.range, "'" + sa.predicate + "' is " + nameKindNoun(model_.kindOf(sa.predicate)) +
                                            ", not an event");
    schema.emits.push_back(std::move(sa));
  }
  // One predicate is either persistent (eff) or instantaneous (emits).
  auto isEffPred = [&](const std::string& p, const ActionSchema& sc) {
    for (const auto& l : sc.eff) if (l.atom.predicate == p) return true;
    return false;
  };
  auto isEmitPred = [&](const std::string& p, const ActionSchema& sc) {
    for (const auto& e : sc.emits) if (e.predicate == p) return true;
    return false;
  };
  // schema.emits and schema.eff run parallel to a.emits and a.eff, so the
  // error can point at the clause that clashes.
  for (size_t i = 0; i < schema.emits.size(); ++i) {
    const SchemaAtom& e = schema.emits[i];
    bool clash = isEffPred(e.predicate, schema);
    for (const auto& other : model_.actions) clash = clash || isEffPred(e.predicate, other);
    for (const auto& f : model_.initialFacts) clash = clash || f.rfind(e.predicate + "(", 0) == 0 || f == e.predicate;
    if (clash)
      return Diagnostic::error(a.emits[i].range, "'" + e.predicate + "' is both an event (emits) and a fact (eff or fact)");
  }
  for (size_t i = 0; i < schema.eff.size(); ++i)
    for (const auto& other : model_.actions)
      if (isEmitPred(schema.eff[i].atom.predicate, other))
        return Diagnostic::error(a.eff[i].range, "'" + schema.eff[i].atom.predicate + "' is an event of " + other.name +
                                                     " and cannot also be an effect");
  // An effect and its negation on the same atom: which one the world ends
  // with is the order of the clauses, and the planner takes either as
  // achieved (found in review: Flip() eff a, !a made F (a & !a) realizable).
  for (size_t i = 0; i < schema.eff.size(); ++i)
    for (size_t j = 0; j < i; ++j) {
      const SchemaLiteral& x = schema.eff[j];
      const SchemaLiteral& y = schema.eff[i];
      if (x.negated != y.negated && x.atom.predicate == y.atom.predicate && x.atom.args == y.atom.args)
        return Diagnostic::error(a.eff[i].range, "this effect undoes an earlier one of " + a.name.text +
                                                     ": an action may not both set and clear '" +
                                                     y.atom.predicate + "'");
    }
  if (!(a.takes >= 0) || !std::isfinite(a.takes) || a.takes > 1e6)
    return Diagnostic::error(a.takesRange.begin.valid() ? a.takesRange : s.range,
                             "'takes' must be between 0 and 1000000 seconds");
  schema.durationTicks = static_cast<uint32_t>(SimTime::ofSeconds(a.takes)->ticks());
  if (schema.motionEffect && schema.durationTicks)
    return Diagnostic::error(a.takesRange, "a motion action takes as long as its path: drop 'takes'");
  model_.actions.push_back(std::move(schema));
  Change change;
  change.cause = "action " + a.name.text;
  change.undo = [this] { model_.actions.pop_back(); };
  return commitChange(s, std::move(change));
}

}  // namespace btsynth::interp
