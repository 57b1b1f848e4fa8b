// SPDX-License-Identifier: GPL-3.0-or-later
// `snapshot "FILE.png" [size W H] [with winning NAME] [view top|3d]` and
// `snapshot every N s "frames/f%04d.png"`: the session's state as a
// render::Scene, drawn off-screen (render/README.md).
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "interpreter/model/SimTime.h"
#include "interpreter/session/Files.h"
#include "interpreter/session/SessionState.h"
#include "interpreter/winning/AgentGame.h"
#include "interpreter/winning/Fixpoints.h"
#include "render/Renderer.h"

namespace btsynth::interp {

using lang::Diagnostic;

namespace {

render::Cell toCell(const world::GridSpec& g, CellIndex c) {
  return {g.cell(c).row, g.cell(c).col};
}

// A printf pattern with exactly one integer conversion, nothing else.
bool validFramePattern(const std::string& p) {
  int conversions = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    if (p[i] != '%') continue;
    if (i + 1 < p.size() && p[i + 1] == '%') { ++i; continue; }
    size_t j = i + 1;
    if (j < p.size() && p[j] == '0') ++j;
    while (j < p.size() && std::isdigit(static_cast<unsigned char>(p[j]))) ++j;
    if (j >= p.size() || p[j] != 'd') return false;
    ++conversions;
    i = j;
  }
  return conversions == 1;
}

// A snapshot writes PNG: a name ending otherwise would get PNG bytes.
bool pngName(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& ch : ext) ch = char(std::tolower(static_cast<unsigned char>(ch)));
  return ext == ".png";
}

// The motion actions of a mission in the order they run: each goal's first
// pass, then the cycle of its G F goals (attractors are stored by action
// number, which is not that order).
std::vector<uint32_t> motionsInOrder(const MissionRecord& m) {
  std::vector<uint32_t> out;
  auto add = [&](StepRange r) {
    for (size_t i = r.begin; i < r.end; ++i) {
      const uint32_t a = m.synth.plan.steps[i].action;
      if (m.winning.attractorOf.count(a)) out.push_back(a);
    }
  };
  for (const auto& g : m.synth.goals) add(g.steps);
  add(m.synth.cycleSteps);
  return out;
}

// The leg of the mission a snapshot shows (its Γ layers, the planned path):
// the move in progress; once the robot is at that move's target, the move
// after it; before the mission starts, its first move. None when it has no
// move left (a delivered object).
std::optional<size_t> legToShow(const MissionRecord& m, bool active, int currentMotion, CellIndex at) {
  const std::vector<uint32_t> order = motionsInOrder(m);
  if (!active || currentMotion < 0 || !m.winning.attractorOf.count(uint32_t(currentMotion))) {
    if (order.empty()) return std::nullopt;
    return m.winning.attractorOf.at(order.front());
  }
  const size_t cur = m.winning.attractorOf.at(uint32_t(currentMotion));
  if (m.winning.attractors[cur].layerOf(at) != 0) return cur;
  auto it = std::find(order.begin(), order.end(), uint32_t(currentMotion));
  if (it == order.end() || ++it == order.end()) return std::nullopt;
  return m.winning.attractorOf.at(*it);
}

}  // namespace

StmtResult SessionState::doSnapshot(const lang::Statement& s, const lang::SnapshotStmt& sn) {
  if (auto e = needWorld(s)) return e;
  if (!pngName(sn.path))
    return Diagnostic::error(sn.pathRange, "snapshot writes PNG images: the file name must end in .png, not '" +
                                               std::filesystem::path(sn.path).filename().string() + "'");
  if (sn.width < 16 || sn.height < 16 || sn.width > 8192 || sn.height > 8192)
    return Diagnostic::error(s.range, "a snapshot is between 16 and 8192 pixels wide and high");
  const MissionRecord* winning = nullptr;
  if (sn.withWinning) {
    auto named = missionNamed(*sn.withWinning);
    if (auto* d = std::get_if<Diagnostic>(&named)) return *d;
    winning = std::get<MissionRecord*>(named);
  }
  auto backend = render::parseBackendChoice(options_.renderBackend).value_or(render::BackendChoice::Auto);

  auto scene = [this, sn, winning]() {
    const auto& g = model_.grid;
    render::Scene sc;
    sc.rows = g.rows;
    sc.cols = g.cols;
    sc.cellSize = g.cellSize;
    sc.width = int(sn.width);
    sc.height = int(sn.height);
    sc.view = sn.view == lang::SnapshotStmt::View::ThreeD ? render::View::Oblique : render::View::Top;
    sc.blocked.assign(world_->cellCount(), false);
    for (CellIndex c : world_->blockedCells()) sc.blocked[c] = true;
    if (!model_.slippery.empty()) {
      sc.slippery.assign(world_->cellCount(), false);
      for (CellIndex c : model_.slippery) sc.slippery[c] = true;
    }
    for (const auto& o : model_.obstacles) {
      if (o.kind == world::Obstacle::Kind::Cell) sc.obstacles.push_back(render::SceneObstacle::atCell({o.row, o.col}));
      else if (o.kind == world::Obstacle::Kind::Box)
        sc.obstacles.push_back(render::SceneObstacle::box({o.x, o.y}, o.width, o.height, o.yawDeg));
      else sc.obstacles.push_back(render::SceneObstacle::cylinder({o.x, o.y}, o.radius));
    }
    // Regions a mission forbids are restricted zones; regions it moves to are targets.
    for (const auto& [name, r] : model_.regions) {
      render::SceneRegion reg{name, {}, render::RegionKind::Other};
      for (CellIndex c : r.cells) reg.cells.push_back(toCell(g, c));
      for (const auto& m : missions_) {
        for (const auto& item : m->spec.items) {
          if (item.kind != lang::ConjunctKind::Safety) continue;
          auto lits = item.body.asConjunctionOfLiterals();
          if (lits)
            for (const auto& l : *lits)
              if (l.negated && l.atom->kind == AtomRef::Kind::RobotIn && l.atom->args.size() == 2 && isEntity(l.atom->args[1], name))
                reg.kind = render::RegionKind::Restricted;
        }
        if (reg.kind == render::RegionKind::Other)
          for (const auto& a : m->synth.plan.actions)
            if (a.isMotion() && isEntity(a.motionTerm, name)) reg.kind = render::RegionKind::Target;
      }
      sc.regions.push_back(std::move(reg));
    }
    for (const auto& [name, o] : model_.objects) {
      render::SceneObject so;
      so.name = name;
      auto c = exec_->objectCell(symbols_.objects.find(name));
      if (c) so.cell = toCell(g, *c);
      else { so.held = true; so.holder = model_.robot ? model_.robot->name : ""; }
      sc.objects.push_back(std::move(so));
    }
    if (model_.robot) {
      render::SceneRobot rb;
      rb.name = model_.robot->name;
      auto pose = exec_->robotPose();
      rb.pose = {pose.x(), pose.y()};
      rb.radius = model_.robot->radius;
      for (CellIndex c : exec_->trajectory()) {
        auto p = world_->cellCentre(c);
        rb.trajectory.push_back({p.x(), p.y()});
      }
      // The planned path: the strategy of the leg in progress (or of the
      // next mission's first move) from where the robot is.
      const MissionRecord* m = exec_->active() ? exec_->active() : (exec_->queue().empty() ? nullptr : exec_->queue().front());
      const std::optional<size_t> leg =
          m ? legToShow(*m, m == exec_->active(), exec_->currentMotion(), exec_->restCell()) : std::nullopt;
      if (leg) {
        const Attractor& a = m->winning.attractors[*leg];
        CellIndex c = exec_->restCell();
        rb.plannedPath.push_back(rb.pose);
        for (size_t guard = 0; guard < world_->cellCount() && a.cells.test(c); ++guard) {
          auto p = world_->cellCentre(c);
          if (render::Point2{p.x(), p.y()} != rb.plannedPath.back()) rb.plannedPath.push_back({p.x(), p.y()});
          int d = strategyMove(*game_, a, c);
          if (d < 0) break;
          c = game_->step(c, d);
        }
        // A robot already at the target has no path to draw (nor to list in the legend).
        if (rb.plannedPath.size() < 2) rb.plannedPath.clear();
      }
      sc.robots.push_back(std::move(rb));
    }
    for (size_t i = 0; i < model_.agents.size(); ++i) {
      render::SceneAgent ag;
      ag.name = model_.agents[i].name;
      const auto pose = exec_->agentPose(i);
      ag.pose = {pose.x(), pose.y()};
      ag.radius = model_.agents[i].radius;
      for (CellIndex c : exec_->agentTrajectory(i)) {
        auto p = world_->cellCentre(c);
        ag.trajectory.push_back({p.x(), p.y()});
      }
      sc.agents.push_back(std::move(ag));
    }
    std::optional<size_t> shownLeg =
        winning ? legToShow(*winning, winning == exec_->active(), exec_->currentMotion(), exec_->restCell())
                : std::nullopt;
    // A refused mission: the leg its reason names, and what blocks it.
    if (winning && !winning->winning.realizable && winning->winning.failingMove)
      if (auto it = winning->winning.attractorOf.find(*winning->winning.failingMove);
          it != winning->winning.attractorOf.end()) {
        shownLeg = it->second;
        for (CellIndex c : winning->winning.blocking) {
          const world::Cell cell = g.cell(c);
          sc.blocking.push_back({int(cell.row), int(cell.col)});
        }
      }
    if (winning && !model_.agents.empty()) {
      // With an agent W depends on where it is: the robot's cells that win
      // with the agent where it now is (a refused mission: where it was
      // when refused), one shade (the legs' ranks are no distances).
      const WinningResult& w = winning->winning;
      const AgentState at = exec_->agentState();
      sc.winningLayer.assign(world_->cellCount(), -1);
      for (CellIndex c = 0; c < world_->cellCount(); ++c)
        if (w.agentPlan ? w.agentPlan->wins(uint32_t(c), at) : (w.winning.size() > c && w.winning.test(c)))
          sc.winningLayer[c] = 0;
      sc.winningName = winning->name + " with " + model_.agents.front().name + " at " +
                       cellText(w.agentPlan ? CellIndex(at.cell) : w.agentStart.value_or(model_.agents.front().start));
      sc.winningLayered = false;
      shownLeg.reset();
    }
    if (shownLeg) {
      const WinningResult& w = winning->winning;
      const Attractor* a = &w.attractors[*shownLeg];
      std::string label = w.attractorLabels[*shownLeg];
      // A refused mission's move restricted by the exact game may have no
      // cell left: the snapshot then draws what the move alone could do.
      if (!w.realizable)
        for (const auto& [action, idx] : w.attractorOf)
          if (idx == *shownLeg)
            if (auto whole = w.unrestricted.find(action); whole != w.unrestricted.end()) {
              a = &whole->second;
              label += " alone";
            }
      sc.winningLayer = layersByCell(*a, world_->cellCount());
      sc.winningName = winning->name + " " + label;
    }
    // A refused mission: its counter-strategy's losing run, from its start.
    if (winning && !winning->winning.realizable && winning->winning.counter && !sc.robots.empty()) {
      const CounterPlay& play = *winning->winning.counter;
      auto point = [&](CellIndex c) {
        auto p = world_->cellCentre(c);
        return render::Point2{p.x(), p.y()};
      };
      auto& path = sc.robots.front().counterPath;
      path.push_back(point(play.start));
      for (const CounterMove& mv : play.moves)
        if (!mv.stay && !mv.step && point(mv.to) != path.back()) path.push_back(point(mv.to));
      sc.robots.front().counterBreaks = play.breaksSafety;
    }
    sc.title = "t = " + SimTime::ofTicks(exec_->now()).text();
    return sc;
  };

  if (sn.everySeconds) {
    if (!(*sn.everySeconds > 0) || !std::isfinite(*sn.everySeconds) || *sn.everySeconds > 1e6)
      return Diagnostic::error(s.range, "frames come every more than 0 and at most 1000000 seconds");
    if (!validFramePattern(sn.path))
      return Diagnostic::error(sn.pathRange, "a frame path needs one number pattern such as %04d");
    const uint64_t every = std::max<uint64_t>(1, SimTime::ofSeconds(*sn.everySeconds)->ticks());
    auto frame = std::make_shared<uint64_t>(0);
    std::string pattern = sn.path;
    exec_->afterTick = [this, every, frame, pattern, scene, backend]() {
      if (exec_->now() % every) return;
      char path[4096];
      std::snprintf(path, sizeof path, pattern.c_str(), int((*frame)++));
      makeParentFolders(path);
      render::RenderRequest req{scene(), path, backend};
      auto r = render::renderToPng(req);
      if (!r.ok) {
        trace_.error(exec_->time(), {"snapshot: " + r.error});
        out_ << "snapshot frame failed: " << r.error << "; frames stop\n";
        exec_->afterTick = nullptr;
      }
    };
    out_ << "frames every " << *sn.everySeconds << " s to " << sn.path << " during runs\n";
    return std::nullopt;
  }
  makeParentFolders(sn.path);
  render::RenderRequest req{scene(), sn.path, backend};
  auto r = render::renderToPng(req);
  if (!r.ok) return Diagnostic::error(sn.pathRange, "snapshot failed: " + r.error);
  out_ << "wrote " << sn.path << " (" << sn.width << "x" << sn.height << ")\n";
  return std::nullopt;
}

}  // namespace btsynth::interp
