// SPDX-License-Identifier: GPL-3.0-or-later
// `save "FILE"`: a script that rebuilds the session as it stands now — the
// world and its obstacles (with their names), regions, slippery cells,
// inputs (their values, and the changes still scheduled), the robot where it
// stands (the cell it is arriving at, mid-move), the agents likewise, objects where they lie, the
// action bank, the facts that hold, and the missions still to run (the
// running one first, then the queue, each as written). Loading it in a new
// session plans those missions from that state.
#include <cerrno>
#include <charconv>
#include <cstring>
#include <fstream>
#include <map>

#include "interpreter/model/SimTime.h"
#include "interpreter/session/Files.h"
#include "interpreter/session/SessionState.h"

namespace btsynth::interp {

using lang::Diagnostic;

namespace {

// The shortest text that reads back as the same double.
std::string number(double v) {
  char buf[64];
  auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::string termText(const SchemaTerm& t, const ActionSchema& a) {
  if (const Param* p = paramOf(t)) return a.params[p->index];
  return termText(*groundOf(t));
}

std::string atomText(const SchemaAtom& at, const ActionSchema& a) {
  if (at.bare) return at.predicate;
  std::string s = at.predicate + "(";
  for (size_t i = 0; i < at.args.size(); ++i) s += (i ? ", " : "") + termText(at.args[i], a);
  return s + ")";
}

std::string literals(const std::vector<SchemaLiteral>& ls, const ActionSchema& a) {
  std::string s;
  for (size_t i = 0; i < ls.size(); ++i) s += (i ? ", " : "") + std::string(ls[i].negated ? "!" : "") + atomText(ls[i].atom, a);
  return s;
}

// Cells as rectangles of whole rows: (r,c1)..(r,c2) for each run of a row.
std::string cellList(const world::GridSpec& g, const std::vector<CellIndex>& sorted) {
  std::string out;
  for (size_t i = 0; i < sorted.size();) {
    size_t j = i;
    while (j + 1 < sorted.size() && sorted[j + 1] == sorted[j] + 1 && g.cell(sorted[j + 1]).row == g.cell(sorted[i]).row) ++j;
    out += (out.empty() ? "" : " ") + cellName(g, sorted[i]);
    if (j > i) out += ".." + cellName(g, sorted[j]);
    i = j + 1;
  }
  return out;
}

}  // namespace

std::string SessionState::sessionScript() const {
  const auto& g = model_.grid;
  std::string out = "# A btsynth session saved at t=" + SimTime::ofTicks(exec_->now()).text() +
                    "; loading it rebuilds the session as it stood.\n";
  out += "world " + std::to_string(g.rows) + " by " + std::to_string(g.cols);
  if (g.cellSize != 1.0) out += " cell " + number(g.cellSize);
  if (g.moves != 4) out += " moves " + std::to_string(g.moves);
  out += "\n";
  // Obstacles in declaration order; the cells of one named obstacle together.
  std::map<std::string, std::vector<CellIndex>> namedCells;
  std::vector<std::string> namedOrder;
  std::vector<CellIndex> plainCells;
  std::string shapes;
  for (const auto& o : model_.obstacles) {
    const bool named = model_.obstacleNames.count(o.label) > 0;
    const std::string prefix = named ? "obstacle " + o.label + " = " : "obstacle ";
    if (o.kind == world::Obstacle::Kind::Cell) {
      const CellIndex c = g.index(world::Cell{o.row, o.col});
      if (!named) {
        plainCells.push_back(c);
        continue;
      }
      if (!namedCells.count(o.label)) namedOrder.push_back(o.label);
      namedCells[o.label].push_back(c);
    } else if (o.kind == world::Obstacle::Kind::Box) {
      shapes += prefix + "box at " + number(o.x) + " " + number(o.y) + " size " + number(o.width) + " " +
                number(o.height) + (o.yawDeg != 0 ? " yaw " + number(o.yawDeg) : std::string()) + "\n";
    } else {
      shapes += prefix + "cylinder at " + number(o.x) + " " + number(o.y) + " radius " + number(o.radius) + "\n";
    }
  }
  std::sort(plainCells.begin(), plainCells.end());
  if (!plainCells.empty()) out += "obstacle " + cellList(g, plainCells) + "\n";
  for (const auto& name : namedOrder) {
    auto& cells = namedCells[name];
    std::sort(cells.begin(), cells.end());
    out += "obstacle " + name + " = " + cellList(g, cells) + "\n";
  }
  out += shapes;
  for (const auto& [name, r] : model_.regions) {
    std::vector<CellIndex> cells(r.cells.begin(), r.cells.end());
    out += "region " + name + " = " + cellList(g, cells) + "\n";
  }
  if (!model_.slippery.empty())
    out += "slippery " + cellList(g, std::vector<CellIndex>(model_.slippery.begin(), model_.slippery.end())) + "\n";
  for (const auto& [name, range] : model_.inputs) out += "input " + name + "\n";
  if (model_.robot) {
    out += "robot " + model_.robot->name + " at " + cellText(exec_->restCell());
    if (model_.robot->radius != 0.3) out += " radius " + number(model_.robot->radius);
    if (model_.robot->speed != 1.0) out += " speed " + number(model_.robot->speed);
    out += "\n";
  }
  // Agents where their step in progress ends, their phase from 0 again (a
  // script cannot declare a phase: noted in the file when it differs).
  for (size_t i = 0; i < model_.agents.size(); ++i) {
    const Agent& a = model_.agents[i];
    if (exec_->agentState().phase != 0)
      out += "# " + a.name + " was " + std::to_string(exec_->agentState().phase) +
             (exec_->agentState().phase == 1 ? " step" : " steps") + " into its wait; it starts over\n";
    out += "agent " + a.name + " at " + cellText(exec_->agentNext(i));
    if (a.radius != 0.3) out += " radius " + number(a.radius);
    out += std::string(" moves ") + (a.moves8 ? "8" : "4");
    if (a.every != 1) out += " every " + std::to_string(a.every) + " steps";
    if (a.region) out += " in " + *a.region;
    if (a.chases && model_.robot) out += " chases " + model_.robot->name;
    out += "\n";
  }
  for (const auto& [name, o] : model_.objects) {
    const auto at = exec_->objectCell(symbols_.objects.find(name));
    // The language cannot declare an object that lies nowhere (held, or
    // used up): it is saved at the robot's cell, with its facts below.
    if (!at) out += "# " + name + " lies nowhere now (held or used up): saved at the robot's cell\n";
    out += "object " + name + " at " + cellText(at ? *at : exec_->restCell()) + "\n";
  }
  for (const auto& a : model_.actions) {
    out += "action " + a.name + "(";
    for (size_t i = 0; i < a.params.size(); ++i) out += (i ? ", " : "") + a.params[i];
    out += ") pre " + (a.pre.empty() ? std::string("-") : literals(a.pre, a));
    if (!a.eff.empty()) out += " eff " + literals(a.eff, a);
    if (!a.emits.empty()) {
      out += " emits ";
      for (size_t i = 0; i < a.emits.size(); ++i) out += (i ? ", " : "") + atomText(a.emits[i], a);
    }
    if (a.durationTicks) out += " takes " + number(SimTime::ofTicks(a.durationTicks).seconds());
    out += "\n";
  }
  const auto& facts = exec_->facts();
  for (uint32_t id = 0; id < facts.size(); ++id)
    if (facts[id]) out += "fact " + symbols_.facts.name(id) + "\n";
  for (const auto& [name, range] : model_.inputs)
    if (exec_->input(symbols_.inputs.find(name))) out += "set " + name + " true\n";
  for (const auto& [tick, input, value] : exec_->scheduledInputs()) {
    const uint64_t in = tick > exec_->now() ? tick - exec_->now() : 0;
    out += "at " + SimTime::ofTicks(in).text() + " set " + symbols_.inputs.name(input) +
           (value ? " true\n" : " false\n");
  }
  auto mission = [&](const MissionRecord& m) { out += "mission " + m.name + ": " + m.formulaText + "\n"; };
  if (const MissionRecord* running = exec_->active(); running && running->status == MissionRecord::Status::Running)
    mission(*running);
  for (const MissionRecord* m : exec_->queue()) mission(*m);
  return out;
}

StmtResult SessionState::doSave(const lang::Statement& s, const lang::SaveStmt& sv) {
  if (auto e = needWorld(s)) return e;
  const std::string text = sessionScript();
  if (auto err = writeFile(sv.path, text)) return Diagnostic::error(sv.pathRange, *err);
  out_ << "saved the session to " << sv.path << '\n';
  return std::nullopt;
}

}  // namespace btsynth::interp
