// SPDX-License-Identifier: GPL-3.0-or-later
// Everything a statement can read or change, and the statement handlers.
// Each handler validates first and changes state only once nothing can fail,
// so a statement that fails changes nothing.
#pragma once

#include <atomic>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "interpreter/exec/Executor.h"
#include "interpreter/exec/Mission.h"
#include "interpreter/model/Model.h"
#include "interpreter/model/Resolver.h"
#include "interpreter/model/Symbols.h"
#include "interpreter/session/Session.h"
#include "interpreter/trace/TraceWriter.h"
#include "interpreter/winning/Game.h"
#include "interpreter/winning/VisitGame.h"
#include "lang/Ast.h"
#include "lang/Diagnostic.h"
#include "world/GridWorld.h"

namespace btsynth::interp {

// The outcome of one statement: nothing (success), or the diagnostic.
using StmtResult = std::optional<lang::Diagnostic>;

class SessionState {
 public:
  SessionState(SessionOptions options, std::ostream& out, std::ostream& err);

  RunStatus runSource(const lang::SourceBuffer& source);
  bool inputIncomplete(std::string_view text) const;
  std::vector<std::string> completions(std::string_view prefix) const;
  void requestCancel() { cancel_.store(true); }
  // A mission was reported unrealizable, failed at run time, or a `check`
  // found a violation: a script then exits 1 (docs/cli.md).
  bool verdictFailed() const { return verdict_failed_; }
  const std::vector<std::string>& traceLines() const { return trace_.lines(); }
  std::optional<std::string> startupError;

  // ---- Read-only views for tools that time one phase at a time ------------
  // (bench/common/Scenario.h): what the declarations so far have built.
  const Model& model() const { return model_; }
  Symbols& symbols() { return symbols_; }
  const world::GridWorld* world() const { return world_.get(); }
  const Game* game() const { return game_.get(); }
  const std::map<uint32_t, AtomRef>& factAtoms() const { return fact_atoms_; }
  // Where the next mission would start (after the queued ones).
  PlanState predictedStart() const;
  // `formula` parsed, classified and resolved as the `mission` statement
  // does it; not planned and not queued. The diagnostic on failure.
  std::variant<MissionSpec, lang::Diagnostic> resolveFormula(const std::string& formula);
  // A declared mission (refused ones included), or nullptr.
  const MissionRecord* mission(const std::string& name) const;
  // An unrealizable mission's counter-strategy as the trace lines of its
  // losing run (session/Counter.cpp), or nullopt with why there is none.
  std::optional<std::vector<std::string>> counterTrace(const MissionRecord& m, std::string& why) const;

 private:
  RunStatus runStatements(const std::vector<lang::Statement>& stmts, const lang::SourceBuffer& source);
  StmtResult execute(const lang::Statement& s, const lang::SourceBuffer& source, bool& quit);
  void report(const lang::Diagnostic& d, const lang::SourceBuffer& source);

  // Declarations (Declarations.cpp).
  StmtResult doWorld(const lang::Statement& s, const lang::WorldStmt& w);
  StmtResult doObstacleCells(const lang::Statement& s, const lang::ObstacleCellsStmt& o);
  StmtResult doObstacleShape(const lang::Statement& s, const std::optional<lang::Name>& name,
                             const world::Obstacle& o);
  StmtResult doRegion(const lang::Statement& s, const lang::RegionStmt& r);
  StmtResult doSlippery(const lang::Statement& s, const lang::SlipperyStmt& r);
  StmtResult doRobot(const lang::Statement& s, const lang::RobotStmt& r);
  StmtResult doAgent(const lang::Statement& s, const lang::AgentStmt& a);
  StmtResult doObject(const lang::Statement& s, const lang::ObjectStmt& o);
  StmtResult doFact(const lang::Statement& s, const lang::FactStmt& f);
  StmtResult doInput(const lang::Statement& s, const lang::InputStmt& i);
  StmtResult doAction(const lang::Statement& s, const lang::ActionStmt& a);
  // Taking things back (Changes.cpp).
  StmtResult doRemove(const lang::Statement& s, const lang::RemoveStmt& r);
  StmtResult doCancel(const lang::Statement& s, const lang::CancelStmt& c);
  StmtResult removeObject(const lang::Statement& s, const lang::Name& name);
  StmtResult removeFact(const lang::Statement& s, const lang::Atom& atom);
  // `save "FILE"` (Save.cpp): a script that rebuilds this session.
  StmtResult doSave(const lang::Statement& s, const lang::SaveStmt& sv);
  std::string sessionScript() const;
  // Missions (Missions.cpp).
  StmtResult doMission(const lang::Statement& s, const lang::MissionStmt& m);
  // Commands (Commands.cpp).
  StmtResult doRun(const lang::Statement& s, const lang::RunStmt& r);
  StmtResult doStep(const lang::Statement& s, const lang::StepStmt& r);
  StmtResult doSet(const lang::Statement& s, const lang::SetStmt& r);
  StmtResult doCheck(const lang::Statement& s, const lang::CheckStmt& c);
  StmtResult doLoad(const lang::Statement& s, const lang::LoadStmt& l, bool& quit);
  StmtResult doHelp(const lang::Statement& s, const lang::HelpStmt& h);
  StmtResult doExport(const lang::Statement& s, const lang::ExportStmt& e);
  // Looking (Show.cpp, Snapshot.cpp).
  StmtResult doShow(const lang::Statement& s, const lang::ShowStmt& sh);
  StmtResult doSnapshot(const lang::Statement& s, const lang::SnapshotStmt& sn);
  void showWorld();
  void showFacts();
  void showMissions();
  void showBt(const MissionRecord& m);
  void showWinning(const MissionRecord& m);
  void showCounter(const MissionRecord& m);
  StmtResult exportCounter(const lang::Statement& s, const lang::ExportStmt& e);
  StmtResult exportReplay(const lang::Statement& s, const lang::ExportStmt& e);

  // Helpers.
  StmtResult needWorld(const lang::Statement& s) const;
  StmtResult needRobot(const lang::Statement& s) const;
  StmtResult checkNewName(const lang::Name& n) const;
  std::variant<std::vector<CellIndex>, lang::Diagnostic> cellsOf(const std::vector<lang::CellItem>& items,
                                                                 uint64_t cap, const char* what) const;
  std::optional<lang::Diagnostic> cellInGrid(const lang::CellRef& c) const;
  CellIndex indexOf(const lang::CellRef& c) const;
  std::string cellText(CellIndex c) const { return cellName(model_.grid, c); }
  MissionRecord* findMission(const std::string& name);
  // The mission a statement names, or the error saying what the name is.
  std::variant<MissionRecord*, lang::Diagnostic> missionNamed(const lang::Name& n);
  // "no NOUN named 'x'", or "'x' is a region, not ARTICLE-NOUN".
  lang::Diagnostic notA(const lang::Name& n, const std::string& noun, const std::string& article) const;
  // Sets or clears the slippery flag of `cells` in the model and the world.
  void markSlippery(const std::vector<CellIndex>& cells, bool on);
  // Marks `cells` slippery (on) or not, then commits that as one change.
  StmtResult commitSlippery(const lang::Statement& s, std::vector<CellIndex> cells, bool on);
  // Builds (or rebuilds, for a new robot radius) the abstraction.
  // false: Ctrl-C stopped it, and world_ is as it was.
  bool rebuildWorld();
  void traceWorldIfStale();
  check::TraceWorld traceWorld() const;   // the world as its trace line states it
  bool watchedTerminal() const;

  // ---- The one path for every change (Changes.cpp) -----------------------
  // What a statement changed once it has applied it.
  struct Change {
    std::string cause;                 // "obstacle (2,3)": in messages and the replan event
    bool world = false;                // free cells, moves, slippery cells or regions changed
    std::vector<uint32_t> facts;       // facts set or cleared
    std::vector<uint32_t> objects;     // objects moved or removed
    std::function<void()> undo;        // takes the change back exactly
  };
  // After a statement applied `change`: re-plans the running mission from
  // where the robot is (when the change touches it), then every queued
  // mission in order from where the one before gives way; commits all of
  // it, or takes the change back (undo) and says why. Every declaration
  // and removal ends here, so none can skip a step.
  StmtResult commitChange(const lang::Statement& s, Change change);
  // What the change did, as plain data: the core (applyChange) decides and
  // commits, reportChange only formats it.
  struct ChangeOutcome {
    struct Replan {
      std::string mission;
      bool realizable = false;
      CellIndex from = 0;          // where the new plan starts
      size_t nodes = 0, cells = 0; // its tree and winning set
      std::string reason;          // !realizable: why
    };
    std::string cause;
    std::optional<Replan> running;   // when the change touched the running mission
  };
  std::variant<ChangeOutcome, lang::Diagnostic> applyChange(const lang::Statement& s, Change change);
  void reportChange(const ChangeOutcome& outcome);
  bool touches(const MissionRecord& m, const Change& change) const;
  // `m` planned again from the robot's state now (the running mission after
  // a change, or a queued one at its start); null on Ctrl-C.
  std::unique_ptr<PendingPlan> planFromNow(MissionRecord& m, const std::string& cause);
  // The robot's footprint, at rest or along the rest of its move, is clear.
  bool robotClear() const;
  // The first object lying in a cell the robot cannot stand in, as "NAME at (r,c)".
  std::optional<std::string> objectInObstacle() const;
  MissionRecord* runningMission();
  // Executor::beforeStart: a queued mission whose predicted start differs
  // from the state it really starts in (a reaction of the mission before it
  // set a fact, say) is planned again from there, or fails before it runs.
  Executor::StartCheck checkStart(MissionRecord& m);

  // ---- Missions (Missions.cpp) -----------------------------------------
  struct Planned : MissionPlan {
    bool cancelled = false;
    double synthMs = 0;
  };
  std::variant<MissionSpec, lang::Diagnostic> resolveSpec(const lang::ClassifiedMission& c);
  // Synthesis and the winning set from `start` (Ctrl-C and progress
  // included), with every plan it tried in its --timing figures. A
  // refusal is checked before it is reported (docs/semantics.md, "The
  // order of F goals", "Refusals with reactions are the tree's"):
  //   planChecked: a refusal with reactions stands only where the game
  //     was compared, or without the reactions too; else UNDECIDED;
  //   planInOrders: the other orders of the F goals (up to
  //     kMaxGoalOrders), then the visit game or each goal alone;
  //   planOnce: one synthesis and one winning set.
  Planned planMission(const std::string& name, const MissionSpec& spec, const PlanState& start,
                      const CellSet& startCells);
  Planned planChecked(const std::string& name, const MissionSpec& spec, const PlanState& start,
                      const CellSet& startCells);
  Planned planInOrders(const std::string& name, const MissionSpec& spec, const PlanState& start,
                       const CellSet& startCells);
  Planned planOnce(const std::string& name, const MissionSpec& spec, const PlanState& start, const CellSet& startCells);
  // What the plans tried for one planMission cost (--timing).
  struct PlanCost {
    double synthMs = 0, safetyMs = 0, reachMs = 0;
  } cost_;
  // The free cells where every G conjunct holds, when they all read only
  // places (none otherwise): where any strategy must keep the robot.
  std::optional<CellBits> safePlaces(const MissionSpec& spec, const PlanState& start) const;
  // The game of the goals visited for a mission of G conjuncts and F goals
  // of places with moves only (winning/VisitGame.h); none for any other.
  std::optional<VisitGameResult> visitGame(const MissionSpec& spec, const SynthesizedMission& synth,
                                           const PlanState& start, const CellSet& startCells) const;
  // Where `m` gives way: its (re-)plan's predicted end.
  PlanState predictionAfter(const MissionRecord& m) const;
  // What the reactions of the missions ahead may change: their answers
  // run only if their triggers come, so the prediction cannot say (facts
  // by id, each with who may change it; objects: who may move one).
  struct AnswerEffects {
    std::map<uint32_t, std::string> facts;
    std::string objects;
  };
  // Of a mission as it will run (its re-plan's when it has one), or of one plan.
  void addAnswerEffects(const MissionRecord& m, AnswerEffects& into) const;
  void addAnswerEffects(const MissionPlan& p, const std::string& name, AnswerEffects& into) const;
  // planMission, then, for a mission that reads what `ahead` may change,
  // from each other value of those facts too: realizable only if it wins
  // from all of them, else UNDECIDED with the first one's reason (found in
  // review: G (T -> F a) then G !a was called realizable, and the answer's
  // a refused it when it started).
  Planned planAfterAnswers(const std::string& name, const MissionSpec& spec, const PlanState& start,
                           const CellSet& startCells, const AnswerEffects& ahead);
  static constexpr size_t kMaxAnswerFacts = 4;   // 2^4 plans at most; past that UNDECIDED
  void runAndReport(const RunLimit& limit);

  SessionOptions options_;
  std::ostream& out_;
  std::ostream& err_;
  Limits limits_;
  Model model_;
  Symbols symbols_;
  std::map<uint32_t, AtomRef> fact_atoms_;
  std::unique_ptr<world::GridWorld> world_;
  std::unique_ptr<Game> game_;
  bool world_trace_stale_ = true;
  TraceWriter trace_;
  std::unique_ptr<Executor> exec_;
  std::vector<std::unique_ptr<MissionRecord>> missions_;
  std::vector<world::ObstacleId> obstacle_ids_;   // the world's id of each model_.obstacles entry
  bool verdict_failed_ = false;
  uint64_t changes_ = 0;            // commitChange calls that took effect (counter-strategies are for one world)
  const lang::SourceBuffer* current_source_ = nullptr;   // of the statement being executed
  std::atomic<bool> cancel_{false};
  int load_depth_ = 0;
  std::vector<std::string> load_stack_;
};

}  // namespace btsynth::interp
