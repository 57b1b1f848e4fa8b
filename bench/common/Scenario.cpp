// SPDX-License-Identifier: GPL-3.0-or-later
#include "bench/common/Scenario.h"

#include <unistd.h>

#include <cassert>
#include <cstdio>
#include <cstring>
#include <random>
#include <set>

#include "lang/Classifier.h"
#include "lang/Parser.h"
#include "lang/Source.h"

namespace btsynth::bench {

using namespace btsynth::interp;

// ---- Declarations ---------------------------------------------------------------

void Scenario::declareWorld(int32_t rows, int32_t cols, int moves) {
  model.hasWorld = true;
  model.grid = world::GridSpec{rows, cols, 1.0, moves};
}

void Scenario::region(const std::string& name, std::vector<CellIndex> cells) {
  model.regions.emplace(name, Region{name, CellSet(std::move(cells))});
}

void Scenario::robot(const std::string& name, CellIndex at) {
  model.robot = Robot{name, at, 0.3, 1.0};
  start.robot = CellSet::single(at);
  start.robotTerm = model.grid.cell(at);
}

void Scenario::object(const std::string& name, CellIndex at) {
  model.objects.emplace(name, Object{name, at});
  uint32_t id = symbols.objects.intern(name);
  if (start.objects.size() <= id) start.objects.resize(id + 1);
  start.objects[id] = {true, CellSet::single(at), Term(model.grid.cell(at))};
}

void Scenario::fact(const std::string& predicate, const std::vector<std::string>& args) {
  Model probe = model;
  probe.initialFacts.insert(predicate);
  Resolver r(probe, symbols);
  std::vector<Term> terms;
  for (const auto& a : args) terms.push_back(Entity{a});
  auto a = r.ground(predicate, terms, false);
  assert(std::holds_alternative<AtomRef>(a));
  const AtomRef& atom = std::get<AtomRef>(a);
  model.initialFacts.insert(atom.text);
  factAtoms.emplace(atom.id, atom);
  start.facts.insert(atom.id);
}

namespace {

// "pred(a, $0)" or "!pred": the schema literal; `$k` is parameter k.
SchemaLiteral schemaLiteral(const std::string& text) {
  SchemaLiteral l;
  std::string t = text;
  if (!t.empty() && t[0] == '!') { l.negated = true; t = t.substr(1); }
  size_t open = t.find('(');
  l.atom.predicate = t.substr(0, open);
  l.atom.bare = open == std::string::npos;
  if (l.atom.bare) return l;
  std::string inner = t.substr(open + 1, t.size() - open - 2);
  size_t pos = 0;
  while (pos <= inner.size()) {
    size_t comma = inner.find(',', pos);
    std::string arg = inner.substr(pos, comma == std::string::npos ? std::string::npos : comma - pos);
    while (!arg.empty() && arg.front() == ' ') arg.erase(arg.begin());
    SchemaTerm st;
    if (!arg.empty() && arg[0] == '$') st = Param{size_t(std::stoul(arg.substr(1)))};
    else st = Term(Entity{arg});
    l.atom.args.push_back(st);
    if (comma == std::string::npos) break;
    pos = comma + 1;
  }
  return l;
}

}  // namespace

void Scenario::action(const std::string& name, std::vector<std::string> params, const std::vector<std::string>& pre,
                      const std::vector<std::string>& eff, const std::vector<std::string>& emits, double takes) {
  ActionSchema s;
  s.name = name;
  s.params = std::move(params);
  for (const auto& p : pre) s.pre.push_back(schemaLiteral(p));
  for (const auto& e : eff) {
    SchemaLiteral l = schemaLiteral(e);
    if (l.atom.predicate == "at" && groundOf(l.atom.args[0]) && model.robot &&
        isEntity(*groundOf(l.atom.args[0]), model.robot->name))
      s.motionEffect = s.eff.size();
    s.eff.push_back(std::move(l));
  }
  for (const auto& e : emits) s.emits.push_back(schemaLiteral(e).atom);
  s.durationTicks = uint32_t(takes * 10 + 0.5);
  model.actions.push_back(std::move(s));
}

void Scenario::buildWorld(const std::vector<world::Obstacle>& obstacles, const std::vector<CellIndex>& slippery) {
  world = std::make_unique<world::GridWorld>(model.grid, model.robot ? model.robot->radius : 0.3);
  world->addObstacles(obstacles);
  model.obstacles = obstacles;
  for (CellIndex c : slippery) world->setSlippery(c, true);
  game = std::make_unique<Game>(*world);
}

// ---- Missions -------------------------------------------------------------------

MissionSpec Scenario::resolve(const std::string& formula, std::string& error) {
  // As SessionState::doMission: parse, classify, resolve each conjunct.
  MissionSpec spec;
  lang::SourceBuffer src("<bench>", formula);
  auto parsed = lang::parseFormula(src);
  if (!parsed.formula) { error = "parse error"; return spec; }
  auto classified = lang::classifyMission(*parsed.formula);
  if (auto* d = std::get_if<lang::Diagnostic>(&classified)) { error = d->message; return spec; }
  Resolver resolver(model, symbols);
  for (const auto& c : std::get<lang::ClassifiedMission>(classified).conjuncts) {
    MissionSpec::Item item;
    item.kind = c.kind;
    item.text = lang::toSpotString(*c.source);
    if (c.trigger) {
      auto q = resolver.stateFormula(*c.trigger);
      if (auto* d = std::get_if<lang::Diagnostic>(&q)) { error = d->message; return spec; }
      item.trigger = std::get<StateFormula>(std::move(q));
    }
    auto body = resolver.stateFormula(*c.body);
    if (auto* d = std::get_if<lang::Diagnostic>(&body)) { error = d->message; return spec; }
    item.body = std::get<StateFormula>(std::move(body));
    spec.items.push_back(std::move(item));
  }
  return spec;
}

SynthesizedMission Scenario::synthesize(const MissionSpec& spec) {
  Resolver resolver(model, symbols);
  return synthesizeMission(spec, model, resolver, start, factAtoms);
}

Scenario::Mission Scenario::mission(const std::string& formula) {
  Mission m;
  m.spec = resolve(formula, m.error);
  if (!m.error.empty()) return m;
  m.synth = synthesize(m.spec);
  if (!m.synth.ok()) m.error = m.synth.error;
  for (const auto& [id, atom] : m.synth.plan.factAtoms) factAtoms.emplace(id, atom);
  return m;
}

WinningRequest Scenario::request(const Mission& m) const {
  WinningRequest r;
  r.game = game.get();
  r.model = &model;
  r.spec = &m.spec;
  r.mission = &m.synth;
  r.startCells = start.robot;
  r.startState = start;
  return r;
}

// ---- The paper's scenarios ------------------------------------------------------

std::unique_ptr<Scenario> scenario1() {
  auto s = std::make_unique<Scenario>();
  s->declareWorld(7, 9);
  std::vector<world::Obstacle> obstacles;
  const int cells[][2] = {{2, 2}, {2, 3}, {2, 4}, {3, 2}, {3, 4}, {4, 2}, {4, 4}, {5, 4}, {5, 5}, {5, 6}, {7, 5}};
  for (auto [r, c] : cells) {
    world::Obstacle o;
    o.kind = world::Obstacle::Kind::Cell;
    o.row = r;
    o.col = c;
    obstacles.push_back(o);
  }
  s->region("RZ1", {s->cell(5, 2)});
  s->region("RZ2", {s->cell(4, 9)});
  s->region("T", {s->cell(6, 9)});
  s->region("p1", {s->cell(4, 3)});
  s->region("p2", {s->cell(1, 3)});
  s->region("p3", {s->cell(3, 8)});
  s->robot("R", s->cell(7, 1));
  s->buildWorld(obstacles, {});
  s->object("O", s->cell(1, 1));
  s->fact("free", {"R"});
  s->action("MoveTo", {"p"}, {}, {"at(R, $0)"}, {});
  s->action("Pick", {"o", "p"}, {"free(R)", "at(R, $1)", "at($0, $1)"}, {"holding(R, $0)", "!at($0, $1)", "!free(R)"}, {}, 1);
  s->action("Place", {"o", "t"}, {"at(R, $1)", "holding(R, $0)"}, {"at($0, $1)", "free(R)", "!holding(R, $0)"}, {}, 1);
  s->action("TakeImage", {"p"}, {"at(R, $0)"}, {}, {"image($0)"}, 1);
  return s;
}

Scenario2 scenario2(const Scenario2Options& o) {
  for (uint64_t seed = o.seed;; ++seed) {
    Scenario2 out;
    out.seedUsed = seed;
    out.scenario = std::make_unique<Scenario>();
    Scenario& s = *out.scenario;
    const int32_t n = o.n;
    s.declareWorld(n, n);
    std::mt19937_64 rng(seed);
    std::uniform_int_distribution<int32_t> pick(1, n);
    // Obstacles first, as k×k blocks of cells (one FCL box each).
    const int32_t k = std::max(1, n / 1000);
    std::vector<world::Obstacle> obstacles;
    const uint64_t blocks = uint64_t(o.obstacleShare * double(n) * double(n) / double(k * k));
    std::uniform_int_distribution<int32_t> corner(1, std::max(1, n - k + 1));
    for (uint64_t i = 0; i < blocks; ++i) {
      world::Obstacle ob;
      int32_t r = corner(rng), c = corner(rng);
      if (k == 1) {
        ob.kind = world::Obstacle::Kind::Cell;
        ob.row = r;
        ob.col = c;
      } else {
        ob.kind = world::Obstacle::Kind::Box;
        ob.width = ob.height = double(k);
        ob.x = (c - 1) + k / 2.0;
        ob.y = (n - (r - 1 + k)) + k / 2.0;
      }
      obstacles.push_back(ob);
    }
    s.robot("R", s.cell(1, 1));   // placeholder until the world says which cells are free
    s.buildWorld(obstacles, {});
    // Five distinct free cells: RZ1, RZ2, p1, p2, the robot.
    std::set<CellIndex> used;
    auto freeCell = [&] {
      for (;;) {
        CellIndex c = s.cell(pick(rng), pick(rng));
        if (s.world->isFree(c) && used.insert(c).second) return c;
      }
    };
    CellIndex rz1 = freeCell(), rz2 = freeCell(), p1 = freeCell(), p2 = freeCell(), r = freeCell();
    if (o.slipperyShare > 0) {
      std::bernoulli_distribution slip(o.slipperyShare);
      for (CellIndex c = 0; c < s.world->cellCount(); ++c)
        if (s.world->isFree(c) && !used.count(c) && slip(rng)) {
          s.world->setSlippery(c, true);
          ++out.slippery;
        }
    }
    out.blocked = s.world->cellCount();
    for (CellIndex c = 0; c < s.world->cellCount(); ++c) out.blocked -= s.world->isFree(c);
    s.region("RZ1", {rz1});
    s.region("RZ2", {rz2});
    s.region("p1", {p1});
    s.region("p2", {p2});
    s.robot("R", r);
    s.action("MoveTo", {"p"}, {}, {"at(R, $0)"}, {});
    s.action("TakeImage", {"p"}, {"at(R, $0)"}, {}, {"image($0)"}, 1);
    out.mission = s.mission(kPhi3);
    if (!out.mission.error.empty()) {
      std::fprintf(stderr, "scenario2: %s\n", out.mission.error.c_str());
      std::abort();
    }
    if (getWinningRegion(s.request(out.mission)).realizable) return out;
  }
}

// ---- Memory ---------------------------------------------------------------------

namespace {

size_t statusField(const char* name) {
  FILE* f = std::fopen("/proc/self/status", "r");
  if (!f) return 0;
  char line[256];
  size_t kb = 0;
  const size_t len = std::strlen(name);
  while (std::fgets(line, sizeof line, f))
    if (std::strncmp(line, name, len) == 0) { kb = std::strtoull(line + len, nullptr, 10); break; }
  std::fclose(f);
  return kb * 1024;
}

}  // namespace

size_t residentBytes() { return statusField("VmRSS:"); }
size_t peakResidentBytes() { return statusField("VmHWM:"); }

bool resetPeakResident() {
  FILE* f = std::fopen("/proc/self/clear_refs", "w");
  if (!f) return false;
  bool ok = std::fputs("5", f) >= 0;
  ok = std::fclose(f) == 0 && ok;
  return ok;
}

}  // namespace btsynth::bench
