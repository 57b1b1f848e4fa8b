// SPDX-License-Identifier: GPL-3.0-or-later
#include "interpreter/winning/AgentGame.h"

#include <algorithm>
#include <cassert>
#include <chrono>

namespace btsynth::interp {

AgentPlan::AgentPlan(ProductGame game, std::vector<Leg> legs, ProductSet first)
    : game_(std::move(game)), legs_(std::move(legs)), first_(std::move(first)) {}

AgentPlan AgentPlan::cycle(ProductGame game, const std::vector<std::vector<uint8_t>>& goals) {
  ProductSet z = game.buchi(goals);
  std::vector<Leg> legs;
  for (size_t k = 0; k < goals.size(); ++k) {
    ProductSet target = z;
    const size_t n = game.cells();
    for (size_t b = 0; b < target.blocks(); ++b) {
      uint64_t* w = target.block(b);
      for (size_t c = 0; c < n; ++c)
        if (!goals[k][c]) w[c >> 6] &= ~(uint64_t{1} << (c & 63));
    }
    legs.push_back({uint32_t(k), true, std::move(target), z});
  }
  return AgentPlan(std::move(game), std::move(legs), std::move(z));
}

std::optional<size_t> AgentPlan::legOf(uint32_t action) const {
  for (size_t k = 0; k < legs_.size(); ++k)
    if (legs_[k].action == action) return k;
  return std::nullopt;
}

const std::vector<uint32_t>& AgentPlan::ranks(size_t leg) {
  std::erase(recent_, leg);
  recent_.push_back(leg);
  if (recent_.size() > kKeptLegs) {
    ranks_.erase(recent_.front());
    recent_.erase(recent_.begin());
  }
  auto it = ranks_.find(leg);
  if (it != ranks_.end()) return it->second;
  std::vector<uint32_t>& r = ranks_[leg];
  game_.rankedAttractor(legs_[leg].target, legs_[leg].within, r);
  return r;
}

std::vector<uint32_t> AgentPlan::answers(AgentState a, uint32_t to) const {
  std::vector<uint32_t> out;
  game_.forEachAnswer(a.cell, a.phase, to, [&](uint32_t c) { out.push_back(c); });
  return out;
}

std::optional<uint32_t> AgentPlan::nextCell(size_t leg, uint32_t robot, AgentState a) {
  return bestMove(leg, robot, a, false);
}

std::optional<size_t> AgentPlan::cycleLeg() const {
  for (size_t k = 0; k < legs_.size(); ++k)
    if (legs_[k].recurring) return k;
  return std::nullopt;
}

std::optional<uint32_t> AgentPlan::holdCell(uint32_t robot, AgentState a) {
  const std::optional<size_t> leg = cycleLeg();
  return leg ? bestMove(*leg, robot, a, true) : std::nullopt;
}

uint32_t AgentPlan::rank(size_t leg, uint32_t robot, AgentState a) {
  const size_t cells = game_.cells();
  return ranks(leg)[(size_t(a.phase) * cells + a.cell) * cells + robot];
}

std::optional<uint32_t> AgentPlan::bestMove(size_t leg, uint32_t robot, AgentState a, bool hold) {
  const std::vector<uint32_t>& rank = ranks(leg);
  const size_t cells = game_.cells();
  auto rankOf = [&](uint32_t r, uint32_t agent, uint32_t phase) {
    return rank[(size_t(phase) * cells + agent) * cells + r];
  };
  const uint32_t here = rankOf(robot, a.cell, a.phase);
  if (here == ProductGame::kNoRank || (here == 0 && !hold)) return std::nullopt;
  const uint32_t next = nextPhase(a.phase);
  const double touch = game_.spec().touch;
  std::optional<uint32_t> best;
  uint32_t bestWorst = ProductGame::kNoRank;
  game_.forEachRobotMove(robot, [&](uint32_t to) {
    if (to == a.cell) return;
    uint32_t worst = 0;
    bool ok = true;
    game_.forEachAnswer(a.cell, a.phase, to, [&](uint32_t a2) {
      if (!ok) return;
      if (a2 == to || (touch > 0 && touches(robot, to, a.cell, a2, game_.spec().cols, touch))) {
        ok = false;
        return;
      }
      worst = std::max(worst, rankOf(to, a2, next));
    });
    // Progress: every answer ranks lower (kNoRank, outside, never does);
    // holding: every answer stays in the leg's attractor.
    if (!ok || (hold ? worst == ProductGame::kNoRank : worst >= here)) return;
    if (!best || worst < bestWorst) {
      best = to;
      bestWorst = worst;
    }
  });
  assert(best && "a ranked state has a move whose every answer ranks lower (or stays ranked)");
  return best;
}

namespace {

// `notYet`: a form the product does not solve yet (said so), else a limit.
WinningResult undecided(std::string why, bool notYet = true) {
  WinningResult w;
  w.undecided = true;
  w.reason = std::move(why) + (notYet ? " (issue 12: not solved over the product with an agent yet)" : "");
  return w;
}

ProductSet cellsAsStates(const ProductGame& g, const std::vector<uint8_t>& cells, const ProductSet& within) {
  ProductSet out = within;
  const size_t n = g.cells();
  std::vector<uint64_t> words((n + 63) / 64, 0);
  for (size_t c = 0; c < n; ++c)
    if (cells[c]) words[c >> 6] |= uint64_t{1} << (c & 63);
  for (size_t b = 0; b < out.blocks(); ++b) {
    uint64_t* w = out.block(b);
    for (size_t i = 0; i < out.wordsPerBlock(); ++i) w[i] &= words[i];
  }
  return out;
}

}  // namespace

WinningResult getAgentWinningRegion(const AgentRequest& request) {
  const auto t0 = std::chrono::steady_clock::now();
  const WinningRequest& req = *request.base;
  const Game& grid = *req.game;
  const Model& model = *req.model;
  const MissionSpec& spec = *req.spec;
  const SynthesizedMission& synth = *req.mission;
  assert(model.agents.size() == 1 && model.robot);
  const Agent& agent = model.agents.front();

  // What the product solves: G of places, F and G F goals, moves only.
  for (const auto& item : spec.items) {
    switch (item.kind) {
      case lang::ConjunctKind::Safety:
      case lang::ConjunctKind::Reach:
      case lang::ConjunctKind::Recur: break;
      default:
        return undecided(std::string("the ") + lang::conjunctKindName(item.kind) + " " + item.text +
                         " in a world with the agent " + agent.name);
    }
  }
  for (const auto& a : synth.plan.actions)
    if (!a.isMotion()) return undecided("the action " + a.label + " is not a move");
  if (!model.slippery.empty()) return undecided("slippery cells in a world with the agent " + agent.name);
  if (!synth.reactions.empty()) return undecided("reactions in a world with the agent " + agent.name);
  if (!synth.heldPlaceBetweenCycles.empty()) return undecided(synth.heldPlaceBetweenCycles);

  const size_t n = grid.cellCount();
  const auto& g = model.grid;
  // The product's size: a set is a bit a state, a leg's ranks 4 bytes.
  const double states = double(n) * double(n) * double(agent.every);
  if (states > double(kMaxProductStates))
    return undecided("the game with the agent " + agent.name + " has " + std::to_string(uint64_t(states)) +
                     " states (" + std::to_string(n) + " cells squared, times every " + std::to_string(agent.every) +
                     "); the limit is " + std::to_string(kMaxProductStates),
                     false);
  // The robot's cells: free, and where every G conjunct holds (in the
  // prediction; the agent does not change facts or objects). A G conjunct
  // that reads where the agent is holds per state: below.
  auto readsAgent = [](const StateFormula& f) {
    for (const auto& a : f.atoms())
      if (a.readsAgent()) return true;
    return false;
  };
  CellBits safeCells(n, true);
  std::vector<const StateFormula*> byAgent;
  for (const auto& item : spec.items) {
    if (item.kind != lang::ConjunctKind::Safety) {
      if (readsAgent(item.body))
        return undecided("the goal " + item.text + " reads where the agent is (only G conjuncts may)");
      continue;
    }
    if (readsAgent(item.body)) byAgent.push_back(&item.body);
    else safeCells &= cellsWhere(grid, item.body, req.startState, true);
  }
  ProductSpec ps;
  ps.rows = g.rows;
  ps.cols = g.cols;
  ps.robotMoves8 = grid.directions() == 8;
  ps.agentMoves8 = agent.moves8;
  ps.every = agent.every;
  ps.behaviour = agent.chases ? ProductSpec::Behaviour::Chase : ProductSpec::Behaviour::Free;
  ps.touch = (model.robot->radius + agent.radius) / g.cellSize;
  ps.robotFree.assign(n, 0);
  ps.agentFree.assign(n, 0);
  const Region* region = agent.region ? &model.regions.at(*agent.region) : nullptr;
  for (CellIndex c = 0; c < n; ++c) {
    ps.robotFree[c] = grid.isFree(c) && safeCells.test(c);
    ps.agentFree[c] = grid.isFree(c) && (!region || region->cells.contains(c));
  }
  if (!byAgent.empty()) {
    // Per agent cell, the robot cells where those conjuncts hold.
    const size_t wpb = (n + 63) / 64;
    ps.robotOkByAgent.assign(n * wpb, 0);
    for (CellIndex a = 0; a < n; ++a) {
      if (!ps.agentFree[a]) continue;
      for (CellIndex r = 0; r < n; ++r) {
        if (!ps.robotFree[r]) continue;
        bool all = true;
        for (const StateFormula* f : byAgent) {
          const std::optional<bool> holds = holdsWhatever(*f, r, AgentCells{a, g.cols}, req.startState, true);
          if (!holds) return undecided("the G conjunct " + f->text + " reads more inputs than the search allows");
          all = all && *holds;
        }
        if (all) ps.robotOkByAgent[a * wpb + (r >> 6)] |= uint64_t{1} << (r & 63);
      }
    }
  }
  ps.robotMoves.assign(n, {});
  for (CellIndex c = 0; c < n; ++c) {
    if (!ps.robotFree[c]) continue;
    const uint8_t mask = grid.moveMask(c);
    for (int d = 0; d < grid.directions(); ++d)
      if (mask & (1u << d)) {
        const CellIndex m = grid.step(c, d);
        if (ps.robotFree[m]) ps.robotMoves[c].push_back(uint32_t(m));
      }
  }
  ProductGame game(std::move(ps));

  // The legs, in the tree's order: the F goals' moves, then the cycle's.
  struct Goal {
    uint32_t action;
    bool recurring;
    size_t item = 0;   // an F goal's conjunct
  };
  std::vector<Goal> goals;
  for (const auto& goal : synth.goals) {
    if (goal.recurring) continue;
    if (goal.steps.end - goal.steps.begin > 1)
      return undecided("the goal " + spec.items[goal.item].text + " needs several moves");
    if (goal.steps.end > goal.steps.begin)
      goals.push_back({synth.plan.steps[goal.steps.begin].action, false, goal.item});
  }
  // Where a goal's formula holds: for every input (the tree then takes it
  // as reached), or for some (it may). Facts and objects stay as predicted
  // (moves only).
  auto goalCells = [&](size_t item, bool surely) {
    const CellBits bits = cellsWhere(grid, spec.items[item].body, req.startState, surely);
    std::vector<uint8_t> cells(n, 0);
    for (CellIndex c = 0; c < n; ++c) cells[c] = bits.test(c);
    return cells;
  };
  // The cycle's moves: those of its first pass (a goal that holds at the
  // start has none) and of the cycles after it, each once. Every one is a
  // leg of the same generalized Büchi game, whose region is one for all.
  auto addRecurring = [&](uint32_t action) {
    if (std::none_of(goals.begin(), goals.end(), [&](const Goal& x) { return x.recurring && x.action == action; }))
      goals.push_back({action, true});
  };
  for (const auto& goal : synth.goals)
    if (goal.recurring)
      for (size_t i = goal.steps.begin; i < goal.steps.end; ++i) addRecurring(synth.plan.steps[i].action);
  for (size_t i = synth.cycleSteps.begin; i < synth.cycleSteps.end; ++i) addRecurring(synth.plan.steps[i].action);
  // A G F goal that held where it was planned is guarded by its move
  // (plan.standby; MissionSynthesis keeps places in a patrol with an agent,
  // whose cycles may begin off the place the last one ended in): a leg of
  // the cycle too, its cells a G F goal. An F goal's guard, if any, counts
  // as one (sound: a smaller region).
  const bool patrol = std::any_of(synth.goals.begin(), synth.goals.end(), [](const auto& g) { return g.recurring; });
  if (patrol)
    for (uint32_t a : synth.plan.standby)
      if (synth.plan.actions[a].isMotion()) addRecurring(a);
  if (patrol && std::none_of(goals.begin(), goals.end(), [](const Goal& g) { return g.recurring; }))
    return undecided("the plan takes its G F goals as held where the cycle starts and moves to none of them "
                     "(with an agent the robot may have to leave them)");
  for (size_t i = 0; i < goals.size(); ++i)
    for (size_t j = 0; j < i; ++j)
      if (goals[i].action == goals[j].action)
        return undecided("the move " + synth.plan.actions[goals[i].action].label + " serves two goals");

  auto cellsOf = [&](uint32_t action) {
    std::vector<uint8_t> cells(n, 0);
    for (CellIndex c : *synth.plan.actions[action].motionTarget) cells[c] = 1;
    return cells;
  };
  const ProductSet safe = game.safe();
  std::vector<AgentPlan::Leg> legs(goals.size());
  std::vector<std::vector<uint8_t>> cycle;
  for (const Goal& goal : goals)
    if (goal.recurring) cycle.push_back(cellsOf(goal.action));
  // The cycle's region: every G F goal visited for ever, safely.
  ProductSet terminal = cycle.empty() ? safe : game.buchi(cycle);
  for (size_t k = 0; k < goals.size(); ++k)
    if (goals[k].recurring) legs[k] = {goals[k].action, true, cellsAsStates(game, cellsOf(goals[k].action), terminal), terminal};
  // The F goals backwards: goal k's target is where its formula holds and
  // goal k + 1 (or the cycle) wins; on the way the robot keeps out of the
  // other cells where the formula may hold, the move's own target or not
  // (the tree would take the goal as reached there; found in review:
  // F (Q | Z) planned MoveTo(Q), passed Z and stopped there).
  ProductSet next = terminal;
  size_t fLegs = 0;
  while (fLegs < goals.size() && !goals[fLegs].recurring) ++fLegs;
  for (size_t k = fLegs; k-- > 0;) {
    ProductSet target = cellsAsStates(game, goalCells(goals[k].item, true), next);
    ProductSet within = safe;
    const ProductSet inCells = cellsAsStates(game, goalCells(goals[k].item, false), safe);
    for (size_t b = 0; b < within.blocks(); ++b) {
      uint64_t* w = within.block(b);
      const uint64_t* in = inCells.block(b);
      const uint64_t* t = target.block(b);
      for (size_t i = 0; i < within.wordsPerBlock(); ++i) w[i] &= ~(in[i] & ~t[i]);
    }
    next = game.attractor(target, within);
    legs[k] = {goals[k].action, false, std::move(target), std::move(within)};
  }
  ProductSet first = fLegs > 0 ? next : terminal;

  WinningResult w;
  const AgentState a0 = request.agent;
  w.agentStart = CellIndex(a0.cell);
  w.safe = CellBits(n);
  w.winning = CellBits(n);
  for (CellIndex c = 0; c < n; ++c) {
    if (game.test(safe, c, a0.cell, a0.phase)) w.safe.set(c);
    if (game.test(first, c, a0.cell, a0.phase)) w.winning.set(c);
  }
  w.realizable = true;
  for (CellIndex c : req.startCells) {
    if (w.winning.test(c)) continue;
    w.realizable = false;
    const std::string at = cellName(g, c), b = agent.name + " at " + cellName(g, a0.cell);
    if (!game.spec().agentFree[a0.cell])
      w.reason = "the agent " + b + " stands outside the cells it may take";
    else if (!w.safe.test(c))
      w.reason = c == a0.cell        ? "the robot starts on the agent " + agent.name
                 : !grid.isFree(c) ? "the robot starts at " + at + ", which is not free"
                                   : "the robot starts at " + at + ", where a G conjunct fails (with " + b + ")";
    else if (!game.test(game.safety(safe), c, a0.cell, a0.phase))
      w.reason = "from " + at + " with " + b + ", the agent can force a meeting" +
                 (std::any_of(spec.items.begin(), spec.items.end(),
                              [](const auto& i) { return i.kind == lang::ConjunctKind::Safety && !i.body.atoms().empty(); })
                      ? " or a G conjunct's cells"
                      : "") +
                 ", whatever the robot does";
    else if (!cycle.empty() && !game.test(terminal, c, a0.cell, a0.phase) && fLegs == 0)
      w.reason = "from " + at + " with " + b + ", the agent can keep the robot from visiting every G F goal for ever";
    else {
      std::string order;
      for (size_t k = 0; k < fLegs; ++k) order += (k ? ", then " : "") + synth.plan.actions[goals[k].action].label;
      if (!cycle.empty()) order += std::string(fLegs ? ", then " : "") + "the G F cycle";
      w.reason = "from " + at + " with " + b + ", the agent can keep the robot from " + order +
                 " (in the tree's order), whatever the robot does";
    }
    break;
  }
  for (size_t k = 0; k < legs.size(); ++k) w.attractorLabels.push_back(synth.plan.actions[legs[k].action].label);
  // Where the robot may be when the mission gives way: where a pass ends,
  // which is where the tree's last goal may hold, in states the run keeps
  // to (the cycle's region, or the last F leg's target) for any place of
  // the agent (found in review: a patrol's hand-over was taken from its
  // winning cells for the agent's start, and GF Q ends in Q). The next
  // mission is decided for the agent where it stands then (and again when
  // it starts), so not on the agent's cell.
  std::vector<CellIndex> ends;
  if (synth.goals.empty()) {
    // Nothing to do: the robot stays where it starts (found in review: a
    // re-plan whose goals all held gave the next mission no start cell).
    for (CellIndex c : req.startCells) ends.push_back(c);
  } else {
    const std::vector<uint8_t> last = goalCells(synth.goals.back().item, false);
    const ProductSet& kept = !cycle.empty() ? terminal : fLegs > 0 ? legs[fLegs - 1].target : safe;
    for (CellIndex c = 0; c < n; ++c) {
      bool in = false;
      for (size_t b = 0; b < kept.blocks() && !in && last[c]; ++b) in = (kept.block(b)[c >> 6] >> (c & 63)) & 1;
      if (in && c != CellIndex(a0.cell)) ends.push_back(c);
    }
  }
  w.endCells = CellSet(std::move(ends));
  if (!w.realizable) w.counterNote = "no counter-run is made in a world with an agent yet";
  w.reachMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  if (w.realizable) w.agentPlan = std::make_shared<AgentPlan>(std::move(game), std::move(legs), std::move(first));
  return w;
}

}  // namespace btsynth::interp
