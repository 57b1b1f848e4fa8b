// SPDX-License-Identifier: GPL-3.0-or-later
#include "bench/common/Scenario.h"

#include <unistd.h>

#include <cassert>
#include <fstream>
#include <cstdio>
#include <cstring>
#include <random>
#include <set>

#include "lang/Classifier.h"
#include "lang/Parser.h"
#include "lang/Source.h"

namespace btsynth::bench {

using namespace btsynth::interp;

// ---- The session ----------------------------------------------------------------

Scenario::Scenario(const std::string& declarations)
    : session_(std::make_unique<SessionState>(SessionOptions{}, out_, err_)) {
  run(declarations);
}

void Scenario::run(const std::string& statements) {
  err_.str("");
  if (session_->runSource(lang::SourceBuffer("<bench>", statements)) != RunStatus::Ok) {
    std::fprintf(stderr, "bench scenario: the declarations failed:\n%s", err_.str().c_str());
    std::abort();
  }
  out_.str("");
  for (const auto& [id, atom] : session_->factAtoms()) fact_atoms_.emplace(id, atom);
}

// ---- Missions -------------------------------------------------------------------

MissionSpec Scenario::resolve(const std::string& formula, std::string& error) {
  auto spec = session_->resolveFormula(formula);
  if (auto* d = std::get_if<lang::Diagnostic>(&spec)) {
    error = d->message;
    return {};
  }
  return std::get<MissionSpec>(std::move(spec));
}

SynthesizedMission Scenario::synthesize(const MissionSpec& spec) {
  Resolver resolver(model(), symbols());
  return synthesizeMission(spec, model(), resolver, start(), fact_atoms_);
}

Scenario::Mission Scenario::mission(const std::string& formula) {
  Mission m;
  m.spec = resolve(formula, m.error);
  if (!m.error.empty()) return m;
  m.synth = synthesize(m.spec);
  if (!m.synth.ok()) m.error = m.synth.error;
  for (const auto& [id, atom] : m.synth.plan.factAtoms) fact_atoms_.emplace(id, atom);
  return m;
}

WinningRequest Scenario::request(const Mission& m) const {
  WinningRequest r;
  r.game = &game();
  r.model = &model();
  r.spec = &m.spec;
  r.mission = &m.synth;
  r.startState = start();
  r.startCells = r.startState.robot;
  return r;
}

// ---- The paper's scenarios ------------------------------------------------------

std::unique_ptr<Scenario> scenario1() {
  const std::string path = std::string(BTSYNTH_SAMPLES_DIR) + "/paper_scenario1.bts";
  std::ifstream in(path);
  if (!in) {
    std::fprintf(stderr, "bench scenario: cannot read %s\n", path.c_str());
    std::abort();
  }
  std::string declarations;
  for (std::string line; std::getline(in, line) && !line.starts_with("mission ");) declarations += line + "\n";
  return std::make_unique<Scenario>(declarations);
}

Scenario2 scenario2(const Scenario2Options& o) {
  for (uint64_t seed = o.seed;; ++seed) {
    Scenario2 out;
    out.seedUsed = seed;
    const int32_t n = o.n;
    std::mt19937_64 rng(seed);
    std::uniform_int_distribution<int32_t> pick(1, n);
    // Obstacles first, as k×k blocks of cells: single cells in one
    // statement, or one box each (one FCL object each, so at most ~10^5).
    const int32_t k = std::max(1, n / 1000);
    std::string script = "world " + std::to_string(n) + " by " + std::to_string(n) + "\n";
    const uint64_t blocks = uint64_t(o.obstacleShare * double(n) * double(n) / double(k * k));
    std::uniform_int_distribution<int32_t> corner(1, std::max(1, n - k + 1));
    std::string cells;
    for (uint64_t i = 0; i < blocks; ++i) {
      const int32_t r = corner(rng), c = corner(rng);
      if (k == 1) {
        cells += " " + termText(world::Cell{r, c});
      } else {
        char box[128];
        std::snprintf(box, sizeof box, "obstacle box at %g %g size %d %d\n", (c - 1) + k / 2.0,
                      (n - (r - 1 + k)) + k / 2.0, k, k);
        script += box;
      }
    }
    if (!cells.empty()) script += "obstacle" + cells + "\n";
    out.scenario = std::make_unique<Scenario>(script);
    Scenario& s = *out.scenario;
    // `w` is the session's world until `robot R at` below rebuilds it: it is
    // read only before s.run(rest).
    const world::GridWorld& w = s.world();
    // Five distinct free cells: RZ1, RZ2, p1, p2, the robot.
    std::set<CellIndex> used;
    auto freeCell = [&] {
      for (;;) {
        CellIndex c = s.cell(pick(rng), pick(rng));
        if (w.isFree(c) && used.insert(c).second) return c;
      }
    };
    auto text = [&](CellIndex c) { return termText(w.spec().cell(c)); };
    const CellIndex rz1 = freeCell(), rz2 = freeCell(), p1 = freeCell(), p2 = freeCell(), r = freeCell();
    std::string rest;
    if (o.slipperyShare > 0) {
      std::bernoulli_distribution slip(o.slipperyShare);
      std::string slippery;
      for (CellIndex c = 0; c < w.cellCount(); ++c)
        if (w.isFree(c) && !used.count(c) && slip(rng)) {
          slippery += " " + text(c);
          ++out.slippery;
        }
      if (!slippery.empty()) rest += "slippery" + slippery + "\n";
    }
    out.blocked = w.cellCount();
    for (CellIndex c = 0; c < w.cellCount(); ++c) out.blocked -= w.isFree(c);
    rest += "region RZ1 = " + text(rz1) + "\nregion RZ2 = " + text(rz2) + "\nregion p1 = " + text(p1) +
            "\nregion p2 = " + text(p2) + "\nrobot R at " + text(r) + "\n" +
            "action MoveTo(p) pre - eff at(R, p)\n"
            "action TakeImage(p) pre at(R, p) emits image(p) takes 1\n";
    s.run(rest);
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
