// SPDX-License-Identifier: GPL-3.0-or-later
// `show world | bt NAME | winning NAME | facts | missions`: plain-text views,
// deterministic (names sorted, fixed formats).
#include <algorithm>
#include <iomanip>
#include <sstream>

#include "interpreter/bt/TreePrinter.h"
#include "interpreter/model/SimTime.h"
#include "interpreter/session/SessionState.h"

namespace btsynth::interp {

using lang::Diagnostic;

namespace {

constexpr int32_t kMaxMapSide = 80;   // larger grids are summarised, not drawn

std::string seconds(uint64_t ticks) { return SimTime::ofTicks(ticks).text(); }

std::string columnHeader(int32_t cols, int width) {
  std::ostringstream s;
  s << std::string(5, ' ');
  for (int32_t c = 1; c <= cols; ++c) s << std::setw(width) << c;
  return s.str();
}

}  // namespace

StmtResult SessionState::doShow(const lang::Statement& s, const lang::ShowStmt& sh) {
  using W = lang::ShowStmt::What;
  if (sh.what == W::Bt || sh.what == W::Winning || sh.what == W::Counter) {
    if (!sh.name) return Diagnostic::error(s.range, "which mission? e.g. 'show bt phi1'");
    auto named = missionNamed(*sh.name);
    if (auto* d = std::get_if<Diagnostic>(&named)) return *d;
    MissionRecord* m = std::get<MissionRecord*>(named);
    if (sh.what == W::Bt) showBt(*m);
    else if (sh.what == W::Counter) showCounter(*m);
    else showWinning(*m);
    return std::nullopt;
  }
  if (auto e = needWorld(s)) return e;
  switch (sh.what) {
    case W::World: showWorld(); break;
    case W::Facts: showFacts(); break;
    case W::Missions: showMissions(); break;
    default: break;
  }
  return std::nullopt;
}

void SessionState::showBt(const MissionRecord& m) {
  out_ << m.name << ": " << m.synth.tree.size() << " nodes\n" << bt::printTree(m.synth.tree);
}

void SessionState::showWinning(const MissionRecord& m) {
  const auto& g = model_.grid;
  const auto& w = m.winning;
  out_ << "winning set of " << m.name << ": " << w.winning.count() << " cells, "
       << (w.realizable ? "realizable" : "unrealizable: " + w.reason) << '\n';
  // With an agent W is a slice of the product: for where the agent stood
  // when the mission was decided (found in a new user's trial).
  if (w.agentStart && !model_.agents.empty())
    out_ << "(W for " << model_.agents.front().name << " at " << cellText(*w.agentStart)
         << ", where it stood when " << m.name << " was decided; 'snapshot \"w.png\" with winning " << m.name
         << "' draws it for where it is now)\n";
  if (w.why.size() > 1) {
    out_ << "why, step by step from the start:\n";
    for (size_t i = 0; i < w.why.size(); ++i) out_ << "  " << i + 1 << ". " << w.why[i] << '\n';
  }
  if (g.rows > kMaxMapSide || g.cols > kMaxMapSide) {
    out_ << "(the grid is larger than " << kMaxMapSide << " by " << kMaxMapSide
         << "; 'snapshot \"w.png\" with winning " << m.name << "' draws it)\n";
    return;
  }
  auto map = [&](const std::string& title, auto&& cellText) {
    out_ << title << '\n' << columnHeader(g.cols, 3) << '\n';
    for (int32_t r = 1; r <= g.rows; ++r) {
      std::ostringstream line;
      line << std::setw(4) << r << ' ';
      for (int32_t c = 1; c <= g.cols; ++c) line << std::setw(3) << cellText(g.index(world::Cell{r, c}));
      out_ << line.str() << '\n';
    }
  };
  // The start is marked, in W (R) or not (r), refused missions included.
  // The safe set is drawn too: where W is empty (a refused mission) it is
  // the map of where the robot may be at all.
  const bool safeKnown = w.safe.size() == world_->cellCount();
  map("W (. in W, - safe but outside W, x outside, # obstacle; R the start in W, r outside):",
      [&](CellIndex c) -> std::string {
        if (!world_->isFree(c)) return "#";
        if (m.startCells.contains(c)) return w.winning.test(c) ? "R" : "r";
        if (w.winning.test(c)) return ".";
        return safeKnown && w.safe.test(c) ? "-" : "x";
      });
  auto layers = [&](const std::string& title, const Attractor& a) {
    map(title, [&](CellIndex c) -> std::string {
      if (!world_->isFree(c)) return "#";
      return a.layerOf(c) == kNoLayer ? "x" : std::to_string(a.layerOf(c));
    });
  };
  for (size_t i = 0; i < w.attractors.size(); ++i) {
    // A move restricted by the exact game (docs/semantics.md) is shown as
    // solved, then towards its whole target: where it alone could go.
    uint32_t action = 0;
    for (const auto& [act, idx] : w.attractorOf)
      if (idx == i) action = act;
    const auto whole = w.unrestricted.find(action);
    if (whole == w.unrestricted.end()) {
      layers("Γ layers of " + w.attractorLabels[i] + " (0 = target, # obstacle, x outside):", w.attractors[i]);
      continue;
    }
    layers("Γ layers of " + w.attractorLabels[i] + ", ending only where the mission can go on (0 = target, # obstacle, x outside):",
           w.attractors[i]);
    layers("Γ layers of " + w.attractorLabels[i] + " alone, to any cell of its target:", whole->second);
  }
}

void SessionState::showWorld() {
  const auto& g = model_.grid;
  out_ << "world " << g.rows << " by " << g.cols << " (cell " << g.cellSize << " m, " << g.moves
       << " moves) at t=" << seconds(exec_->now()) << '\n';
  if (g.rows > kMaxMapSide || g.cols > kMaxMapSide) {
    out_ << "(the grid is larger than " << kMaxMapSide << " by " << kMaxMapSide
         << "; 'snapshot \"world.png\"' draws it)\n";
  } else {
    std::vector<char> grid(size_t(g.rows) * g.cols, '.');
    std::vector<std::string> legend;
    for (CellIndex c : model_.slippery) grid[c] = '~';
    for (CellIndex c : exec_->trajectory()) grid[c] = '+';
    char letter = 'A';
    for (const auto& [name, r] : model_.regions) {
      for (CellIndex c : r.cells) grid[c] = letter;
      legend.push_back(std::string(1, letter) + " " + name);
      letter = letter == 'Z' ? 'a' : letter == 'z' ? '?' : char(letter + 1);
    }
    if (world_) for (CellIndex c : world_->blockedCells()) grid[c] = '#';
    for (const auto& [name, o] : model_.objects)
      if (auto c = exec_->objectCell(symbols_.objects.find(name))) grid[*c] = '*';
    for (size_t i = 0; i < model_.agents.size(); ++i) grid[*exec_->agentCell(uint32_t(i))] = '&';
    if (model_.robot) grid[exec_->robotCell()] = '@';
    const int width = g.cols >= 10 ? 3 : 2;
    out_ << columnHeader(g.cols, width) << '\n';
    for (int32_t r = 1; r <= g.rows; ++r) {
      std::ostringstream line;
      line << std::setw(4) << r << ' ';
      for (int32_t c = 1; c <= g.cols; ++c) line << std::setw(width) << grid[g.index(world::Cell{r, c})];
      out_ << line.str() << '\n';
    }
    std::string l = "legend: ";
    if (model_.robot) l += "@ " + model_.robot->name + "  ";
    for (const Agent& a : model_.agents) l += "& " + a.name + "  ";
    if (!model_.objects.empty()) l += "* object  ";
    l += "# obstacle  + path walked  ~ slippery";
    out_ << l << '\n';
    if (!legend.empty()) {
      std::string regions = "regions:";
      for (const auto& e : legend) regions += "  " + e;
      out_ << regions << '\n';
    }
  }
  if (model_.robot)
    out_ << "robot " << model_.robot->name << " at " << cellText(exec_->robotCell()) << ", walked "
         << (exec_->trajectory().empty() ? 0 : exec_->trajectory().size() - 1) << " moves\n";
  for (size_t i = 0; i < model_.agents.size(); ++i) {
    const Agent& a = model_.agents[i];
    out_ << "agent " << a.name << " at " << cellText(*exec_->agentCell(uint32_t(i))) << ", walked "
         << exec_->agentTrajectory(i).size() - 1 << " moves; moves " << (a.moves8 ? 8 : 4) << ", every " << a.every
         << (a.every == 1 ? " step" : " steps") << (a.region ? ", in " + *a.region : std::string())
         << (a.chases ? ", chases " + (model_.robot ? model_.robot->name : std::string("the robot")) : std::string(", free"))
         << ", radius " << a.radius << " m\n";
  }
  for (const auto& [name, o] : model_.objects) {
    auto c = exec_->objectCell(symbols_.objects.find(name));
    out_ << "object " << name << (c ? " at " + cellText(*c) : std::string(" held")) << '\n';
  }
}

void SessionState::showFacts() {
  out_ << "at t=" << seconds(exec_->now()) << '\n';
  if (model_.robot) out_ << "  at(" << model_.robot->name << ", " << cellText(exec_->robotCell()) << ")\n";
  std::vector<std::string> lines;
  for (const auto& [name, o] : model_.objects)
    if (auto c = exec_->objectCell(symbols_.objects.find(name))) lines.push_back("at(" + name + ", " + cellText(*c) + ")");
  for (size_t i = 0; i < symbols_.facts.size(); ++i)
    if (exec_->fact(uint32_t(i))) lines.push_back(symbols_.facts.name(uint32_t(i)));
  std::sort(lines.begin(), lines.end());
  for (const auto& l : lines) out_ << "  " << l << '\n';
  for (const auto& [name, r] : model_.inputs)
    out_ << "  input " << name << " = " << (exec_->input(symbols_.inputs.find(name)) ? "true" : "false") << '\n';
}

void SessionState::showMissions() {
  if (missions_.empty()) {
    out_ << "no missions yet\n";
    return;
  }
  size_t nameWidth = 0, statusWidth = 0;
  std::vector<std::string> statuses;
  for (const auto& m : missions_) {
    std::string st = missionStatusName(m->status);
    if (m->recurring()) st += ", " + std::to_string(m->cycles) + (m->cycles == 1 ? " cycle" : " cycles");
    nameWidth = std::max(nameWidth, m->name.size());
    statusWidth = std::max(statusWidth, st.size());
    statuses.push_back(std::move(st));
  }
  out_ << "missions:\n";
  for (size_t i = 0; i < missions_.size(); ++i) {
    const auto& m = missions_[i];
    out_ << "  " << m->name << std::string(nameWidth - m->name.size() + 2, ' ') << statuses[i]
         << std::string(statusWidth - statuses[i].size() + 2, ' ') << m->spotText << '\n';
    if (m->status == MissionRecord::Status::Failed)
      out_ << "  " << std::string(nameWidth + 2, ' ') << "why (" << failureCodeName(m->failureCode) << "): " << m->failure
           << '\n';
  }
}

}  // namespace btsynth::interp
