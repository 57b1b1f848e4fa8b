// SPDX-License-Identifier: GPL-3.0-or-later
// The syntax tree of the mission language (docs/language.md). Plain structs:
// the parser fills them, the classifier reads formulas, the interpreter checks
// and applies statements. Every node keeps its source range for diagnostics.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "lang/Source.h"

namespace btsynth::lang {

// ---- Cells, names, atoms ----------------------------------------------------

// A cell `(row, col)`, 1-based, as written.
struct CellRef {
  int64_t row = 0;
  int64_t col = 0;
  SourceRange range;
};

// One item of a cell list: a single cell, or the rectangle `(r1,c1)..(r2,c2)`.
struct CellItem {
  CellRef first;
  CellRef last;            // == first for a single cell
  bool isRange = false;
  SourceRange range;
};

struct Name {
  std::string text;
  SourceRange range;
};

// An argument of an atom: a name (object, robot, region, parameter) or a cell.
struct Term {
  enum class Kind { Name, Cell } kind = Kind::Name;
  Name name;               // Kind::Name
  CellRef cell;            // Kind::Cell
  SourceRange range;
};

// `pred(arg, ...)` or a bare name (`RZ1`, `alarm`, `free` with no parentheses).
struct Atom {
  Name predicate;
  std::vector<Term> args;
  bool hasParens = false;  // `f()` vs `f`
  SourceRange range;
};

// ---- Formulas ---------------------------------------------------------------

enum class FormulaOp {
  True, False, Atom,
  Not, And, Or, Implies, Iff,
  Next, Finally, Globally,           // X F G  (GF parses as Globally(Finally))
  Until, Release, WeakUntil,         // U R W
};

struct Formula;
using FormulaPtr = std::shared_ptr<const Formula>;

struct Formula {
  FormulaOp op = FormulaOp::True;
  Atom atom;                          // FormulaOp::Atom
  std::vector<FormulaPtr> kids;       // 1 for unary, 2 for binary; And/Or are binary
  SourceRange range;                  // the whole sub-formula
  SourceRange opRange;                // the operator token (for "the 'U' here")
};

// Spot's ASCII form: `G !RZ1 & F at(O, T)`, minimal parentheses.
std::string toSpotString(const Formula& f);

// ---- Statements -------------------------------------------------------------

struct WorldStmt {            // world ROWS by COLS [cell SIDE] [moves 4|8]
  int64_t rows = 0, cols = 0;
  double cell = 1.0;
  int moves = 4;
};
// Each obstacle form may be named (`obstacle crate = box at ...`), so that
// `remove obstacle crate` can take it back.
struct ObstacleCellsStmt {    // obstacle [NAME =] CELLS...
  std::optional<Name> name;
  std::vector<CellItem> cells;
};
struct ObstacleBoxStmt {      // obstacle [NAME =] box at X Y size W H [yaw DEG]
  std::optional<Name> name;
  double x = 0, y = 0, width = 0, height = 0, yawDeg = 0;
};
struct ObstacleCylinderStmt { // obstacle [NAME =] cylinder at X Y radius R
  std::optional<Name> name;
  double x = 0, y = 0, radius = 0;
};
struct RegionStmt {           // region NAME = CELLS...
  Name name;
  std::vector<CellItem> cells;
};
struct SlipperyStmt {         // slippery CELLS...
  std::vector<CellItem> cells;
};
struct RobotStmt {            // robot NAME at CELL [radius R] [speed V]
  Name name;
  CellRef at;
  std::optional<double> radius;
  std::optional<double> speed;
};
// agent NAME at CELL [radius R] [moves 4|8] [every K steps] [in REGION]
//       [chases ROBOT]: an agent the environment moves (issue 12)
struct AgentStmt {
  Name name;
  CellRef at;
  std::optional<double> radius;
  std::optional<int> moves;
  std::optional<uint32_t> every;
  std::optional<Name> region;
  std::optional<Name> chases;
};
struct ObjectStmt {           // object NAME at CELL
  Name name;
  CellRef at;
};
struct FactStmt {             // fact ATOM
  Atom atom;
};
struct InputStmt {            // input NAME
  Name name;
};

struct Literal {              // ATOM or !ATOM
  bool negated = false;
  Atom atom;
  SourceRange range;
};
struct ActionStmt {           // action NAME(P, ...) pre LITS|- [eff LITS] [emits ATOMS] [takes SECONDS]
  Name name;
  std::vector<Name> params;
  std::vector<Literal> pre;   // empty for `pre -`
  std::vector<Literal> eff;
  std::vector<Atom> emits;
  double takes = 0.0;
  SourceRange takesRange;
};
struct MissionStmt {          // mission NAME: FORMULA
  Name name;
  FormulaPtr formula;
  std::string text;           // the formula as written (trimmed)
};

struct RemoveStmt {           // remove obstacle CELLS...|NAME | remove slippery CELLS... | remove object NAME | remove fact ATOM
  enum class What { Obstacle, Slippery, Object, Fact } what = What::Obstacle;
  std::vector<CellItem> cells;
  std::optional<Name> name;   // remove obstacle NAME, remove object NAME
  Atom atom;                  // remove fact ATOM
};
struct CancelStmt {           // cancel NAME
  Name name;
};
struct SaveStmt {             // save "FILE"
  std::string path;
  SourceRange pathRange;
};

struct RunStmt {              // run [N s|ticks|cycles]
  enum class Bound { UntilDone, Seconds, Ticks, Cycles } bound = Bound::UntilDone;
  double amount = 0;
  SourceRange amountRange;
};
struct StepStmt {             // step [N]
  int64_t ticks = 1;
};
struct SetStmt {              // [at T s] set NAME true|false
  Name name;
  bool value = false;
  std::optional<double> atSeconds;
};
struct ShowStmt {             // show world | bt N | winning N | counter N | facts | missions
  enum class What { World, Bt, Winning, Counter, Facts, Missions } what = What::World;
  std::optional<Name> name;
};
struct ExportStmt {           // export bt|counter NAME "FILE" | export world "FILE" | export replay "FILE" [with winning NAME]
  enum class What { Bt, Counter, World, Replay } what = What::Bt;
  std::optional<Name> name;    // bt, counter: the mission; replay: the mission whose winning set is drawn
  std::string path;
  SourceRange pathRange;
};
struct SnapshotStmt {         // snapshot [every N s] "FILE" [size W H] [with winning N] [view top|3d]
  std::string path;
  SourceRange pathRange;
  int64_t width = 800, height = 600;
  std::optional<Name> withWinning;
  enum class View { Top, ThreeD } view = View::Top;
  std::optional<double> everySeconds;
};
struct CheckStmt {            // check NAME
  Name name;
};
struct LoadStmt {             // load "FILE"
  std::string path;
  SourceRange pathRange;
};
struct HelpStmt {             // help [TOPIC]
  std::optional<Name> topic;
};
struct QuitStmt {};

using StatementBody = std::variant<
    WorldStmt, ObstacleCellsStmt, ObstacleBoxStmt, ObstacleCylinderStmt, RegionStmt,
    SlipperyStmt, RobotStmt, AgentStmt, ObjectStmt, FactStmt, InputStmt, ActionStmt, MissionStmt,
    RemoveStmt, CancelStmt, SaveStmt, RunStmt, StepStmt, SetStmt, ShowStmt, ExportStmt, SnapshotStmt,
    CheckStmt, LoadStmt, HelpStmt, QuitStmt>;

struct Statement {
  StatementBody body;
  SourceRange range;          // the whole statement (may span continuation lines)
  SourceRange keywordRange;   // its first keyword
};

}  // namespace btsynth::lang
