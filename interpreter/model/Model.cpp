// SPDX-License-Identifier: GPL-3.0-or-later
#include "interpreter/model/Model.h"

namespace btsynth::interp {

Model::NameKind Model::kindOf(const std::string& name) const {
  if (regions.count(name)) return NameKind::Region;
  if (robot && robot->name == name) return NameKind::Robot;
  if (agent(name)) return NameKind::Agent;
  if (objects.count(name)) return NameKind::Object;
  if (inputs.count(name)) return NameKind::Input;
  if (action(name)) return NameKind::Action;
  if (obstacleNames.count(name)) return NameKind::Obstacle;
  return NameKind::None;
}

const ActionSchema* Model::action(const std::string& name) const {
  for (const auto& a : actions)
    if (a.name == name) return &a;
  return nullptr;
}

const Agent* Model::agent(const std::string& name) const {
  for (const auto& a : agents)
    if (a.name == name) return &a;
  return nullptr;
}

const char* nameKindNoun(Model::NameKind k) {
  switch (k) {
    case Model::NameKind::None: return "not declared";
    case Model::NameKind::Region: return "a region";
    case Model::NameKind::Robot: return "the robot";
    case Model::NameKind::Agent: return "an agent";
    case Model::NameKind::Object: return "an object";
    case Model::NameKind::Input: return "an input";
    case Model::NameKind::Action: return "an action";
    case Model::NameKind::Mission: return "a mission";
    case Model::NameKind::Obstacle: return "an obstacle";
  }
  return "?";
}

std::string cellName(const world::GridSpec& g, CellIndex c) {
  const world::Cell cell = g.cell(c);
  return "(" + std::to_string(cell.row) + "," + std::to_string(cell.col) + ")";
}

}  // namespace btsynth::interp
