// SPDX-License-Identifier: GPL-3.0-or-later
#include <gtest/gtest.h>

#include "LangTestUtil.h"

namespace btsynth::lang {
namespace {

using namespace test;

std::string cellsText(const std::vector<CellItem>& cells) {
  std::string s;
  for (const CellItem& c : cells) {
    if (!s.empty()) s += " ";
    s += "(" + std::to_string(c.first.row) + "," + std::to_string(c.first.col) + ")";
    if (c.isRange)
      s += "..(" + std::to_string(c.last.row) + "," + std::to_string(c.last.col) + ")";
  }
  return s;
}

std::string literalsText(const std::vector<Literal>& ls) {
  std::string s;
  for (const Literal& l : ls) s += (s.empty() ? "" : " ") + std::string(l.negated ? "!" : "") + atomText(l.atom);
  return s;
}

TEST(Parser, EmptyAndCommentsOnly) {
  Parsed p = parseText("");
  EXPECT_TRUE(p.result.statements.empty());
  EXPECT_TRUE(p.result.diagnostics.empty());
  EXPECT_FALSE(p.result.incomplete);
  p = parseText("# only a comment\n\n   \t# another\n");
  EXPECT_TRUE(p.result.statements.empty());
  EXPECT_TRUE(p.result.diagnostics.empty());
}

TEST(Parser, World) {
  WorldStmt w = single<WorldStmt>("world 7 by 9");
  EXPECT_EQ(w.rows, 7);
  EXPECT_EQ(w.cols, 9);
  EXPECT_EQ(w.cell, 1.0);
  EXPECT_EQ(w.moves, 4);
  w = single<WorldStmt>("world 10 by 12 cell 0.5 moves 8");
  EXPECT_EQ(w.rows, 10);
  EXPECT_EQ(w.cols, 12);
  EXPECT_EQ(w.cell, 0.5);
  EXPECT_EQ(w.moves, 8);
  w = single<WorldStmt>("world 2 by 3 moves 4 cell 2");   // options in any order
  EXPECT_EQ(w.moves, 4);
  EXPECT_EQ(w.cell, 2.0);
}

TEST(Parser, WorldErrors) {
  EXPECT_EQ(errorOf("world"), "expected the number of rows after 'world'");
  EXPECT_EQ(errorOf("world 7"), "expected 'by' after the number of rows");
  EXPECT_EQ(errorOf("world 7 by"), "expected the number of columns after 'by'");
  EXPECT_EQ(errorOf("world 7.5 by 9"), "the number of rows must be a whole number");
  EXPECT_EQ(errorOf("world 0 by 9"), "the number of rows must be at least 1");
  EXPECT_EQ(errorOf("world 7 by -1"), "the number of columns must be at least 1");
  EXPECT_EQ(errorOf("world 7 by 9 moves 6"), "'moves' must be 4 or 8");
  EXPECT_EQ(errorOf("world 7 by 9 moves"), "expected 4 or 8 after 'moves'");
  EXPECT_EQ(errorOf("world 7 by 9 cell 0"), "'cell' must be positive");
  EXPECT_EQ(errorOf("world 7 by 9 cell"), "expected a number after 'cell'");
  EXPECT_EQ(errorOf("world 7 by 9 cel 1"), "unknown option 'cel' for 'world'; did you mean 'cell'?");
  EXPECT_EQ(errorOf("world 7 by 9 zoom 1"),
            "unknown option 'zoom' for 'world'; expected 'cell' or 'moves'");
  EXPECT_EQ(errorOf("world 7 by 9 , 1"), "unexpected ',' in 'world'; expected 'cell' or 'moves'");
  EXPECT_EQ(errorOf("world 7 by 9 cell 1 cell 2"), "duplicate option 'cell'");
  EXPECT_EQ(errorOf("world 7s by 9"), "unexpected 's' after the number '7'");
}

TEST(Parser, DuplicateOptionPointsBack) {
  Parsed p = parseText("world 7 by 9 cell 1 cell 2");
  ASSERT_EQ(p.result.diagnostics.size(), 1u);
  const Diagnostic& d = p.result.diagnostics[0];
  EXPECT_EQ(d.range, rangeOf(1, 21, 24));
  ASSERT_EQ(d.notes.size(), 1u);
  EXPECT_EQ(d.notes[0].message, "first given here");
  EXPECT_EQ(d.notes[0].range, rangeOf(1, 14, 17));
}

TEST(Parser, ObstacleCells) {
  ObstacleCellsStmt o = single<ObstacleCellsStmt>("obstacle (2,2) (2,3) (5,4)..(5,6)");
  EXPECT_EQ(cellsText(o.cells), "(2,2) (2,3) (5,4)..(5,6)");
  ASSERT_EQ(o.cells.size(), 3u);
  EXPECT_FALSE(o.cells[0].isRange);
  EXPECT_EQ(o.cells[0].last.row, 2);
  EXPECT_EQ(o.cells[0].last.col, 2);
  EXPECT_EQ(o.cells[0].range, rangeOf(1, 10, 14));
  EXPECT_TRUE(o.cells[2].isRange);
  EXPECT_EQ(o.cells[2].range, rangeOf(1, 22, 33));
  EXPECT_EQ(o.cells[2].first.range, rangeOf(1, 22, 26));
  EXPECT_EQ(o.cells[2].last.range, rangeOf(1, 29, 33));
  // Spaces inside cells and commas between items are fine.
  o = single<ObstacleCellsStmt>("obstacle ( 1 , 2 ), (3,4)");
  EXPECT_EQ(cellsText(o.cells), "(1,2) (3,4)");
}

TEST(Parser, ObstacleCellErrors) {
  EXPECT_EQ(errorOf("obstacle"), "expected a cell '(row, col)', 'box' or 'cylinder' after 'obstacle'");
  EXPECT_EQ(errorOf("obstacle (x"), "expected a row number after '('");
  EXPECT_EQ(errorOf("obstacle (1 2)"), "expected ',' after cell row");
  EXPECT_EQ(errorOf("obstacle (1,)"), "expected a column number after ','");
  EXPECT_EQ(errorOf("obstacle (1,2 (3,4)"), "expected ')' after cell column");
  EXPECT_EQ(errorOf("obstacle (0,2)"), "the cell row must be at least 1");
  EXPECT_EQ(errorOf("obstacle (1,2.5)"), "the cell column must be a whole number");
  EXPECT_EQ(errorOf("obstacle (1,2).."), "expected a cell '(row, col)' after '..'");
  EXPECT_EQ(errorOf("obstacle (1,2),"), "expected a cell '(row, col)' after ','");
  EXPECT_EQ(errorOf("obstacle (1,2) x"), "unexpected 'x' at the end of the 'obstacle' statement");
  EXPECT_EQ(errorOf("obstacle bx at 1 1 size 1 1"), "unknown obstacle kind 'bx'; did you mean 'box'?");
}

TEST(Parser, ObstacleBoxAndCylinder) {
  ObstacleBoxStmt b = single<ObstacleBoxStmt>("obstacle box at 3.5 2.0 size 1.0 0.4");
  EXPECT_EQ(b.x, 3.5);
  EXPECT_EQ(b.y, 2.0);
  EXPECT_EQ(b.width, 1.0);
  EXPECT_EQ(b.height, 0.4);
  EXPECT_EQ(b.yawDeg, 0.0);
  b = single<ObstacleBoxStmt>("obstacle box at -1 0 size 2 3 yaw -30");
  EXPECT_EQ(b.x, -1.0);
  EXPECT_EQ(b.yawDeg, -30.0);
  ObstacleCylinderStmt c = single<ObstacleCylinderStmt>("obstacle cylinder at 6.0 6.0 radius 0.45");
  EXPECT_EQ(c.x, 6.0);
  EXPECT_EQ(c.y, 6.0);
  EXPECT_EQ(c.radius, 0.45);

  EXPECT_EQ(errorOf("obstacle box 1 2"), "expected 'at' after 'box'");
  EXPECT_EQ(errorOf("obstacle box at 1"), "expected the y coordinate after the x coordinate");
  EXPECT_EQ(errorOf("obstacle box at 1 2 3 4"), "expected 'size' after the box position");
  EXPECT_EQ(errorOf("obstacle box at 1 2 size 0 4"), "the box width must be positive");
  EXPECT_EQ(errorOf("obstacle box at 1 2 size 1 -4"), "the box height must be positive");
  EXPECT_EQ(errorOf("obstacle box at 1 2 size 1 1 yaw"), "expected an angle in degrees after 'yaw'");
  EXPECT_EQ(errorOf("obstacle box at 1 2 size 1 1 yaw 1 yaw 2"), "duplicate option 'yaw'");
  EXPECT_EQ(errorOf("obstacle cylinder at 1 2"), "expected 'radius' after the cylinder position");
  EXPECT_EQ(errorOf("obstacle cylinder at 1 2 radius"), "expected a number after 'radius'");
  EXPECT_EQ(errorOf("obstacle cylinder at 1 2 radius -1"), "'radius' must be positive");
}

TEST(Parser, RegionAndSlippery) {
  RegionStmt r = single<RegionStmt>("region RZ1 = (5,2)");
  EXPECT_EQ(r.name.text, "RZ1");
  EXPECT_EQ(r.name.range, rangeOf(1, 8, 10));
  EXPECT_EQ(cellsText(r.cells), "(5,2)");
  r = single<RegionStmt>("region dock = (1,1)..(2,2) (4,4)");
  EXPECT_EQ(cellsText(r.cells), "(1,1)..(2,2) (4,4)");
  SlipperyStmt s = single<SlipperyStmt>("slippery (3,5)..(3,7)");
  EXPECT_EQ(cellsText(s.cells), "(3,5)..(3,7)");

  EXPECT_EQ(errorOf("region = (1,1)"), "expected a region name after 'region'");
  EXPECT_EQ(errorOf("region A (1,1)"), "expected '=' after the region name");
  EXPECT_EQ(errorOf("region A ="), "expected a cell '(row, col)' after '='");
  EXPECT_EQ(errorOf("slippery"), "expected a cell '(row, col)' after 'slippery'");
}

TEST(Parser, RobotAndObject) {
  RobotStmt r = single<RobotStmt>("robot R at (7,1)");
  EXPECT_EQ(r.name.text, "R");
  EXPECT_EQ(r.at.row, 7);
  EXPECT_EQ(r.at.col, 1);
  EXPECT_FALSE(r.radius.has_value());
  EXPECT_FALSE(r.speed.has_value());
  r = single<RobotStmt>("robot R at (7,1) radius 0.3 speed 1.0");
  EXPECT_EQ(r.radius, 0.3);
  EXPECT_EQ(r.speed, 1.0);
  r = single<RobotStmt>("robot R2 at (1,1) speed 2");
  EXPECT_EQ(r.speed, 2.0);
  EXPECT_FALSE(r.radius.has_value());
  ObjectStmt o = single<ObjectStmt>("object O at (1,1)");
  EXPECT_EQ(o.name.text, "O");
  EXPECT_EQ(o.at.row, 1);
  EXPECT_EQ(o.at.range, rangeOf(1, 13, 17));

  EXPECT_EQ(errorOf("robot at (1,1)"), "expected 'at' after the robot name");
  EXPECT_EQ(errorOf("robot R at"), "expected a cell '(row, col)' after 'at'");
  EXPECT_EQ(errorOf("robot R at (7,1) radius"), "expected a number after 'radius'");
  EXPECT_EQ(errorOf("robot R at (7,1) speed 0"), "'speed' must be positive");
  EXPECT_EQ(errorOf("robot R at (7,1) radus 1"), "unknown option 'radus' for 'robot'; did you mean 'radius'?");
  EXPECT_EQ(errorOf("robot 3 at (7,1)"), "expected a robot name after 'robot'");
  EXPECT_EQ(errorOf("object O at (1,1) radius 1"),
            "unexpected 'radius' at the end of the 'object' statement");
}

TEST(Parser, Agent) {
  AgentStmt a = single<AgentStmt>("agent B at (7,8)");
  EXPECT_EQ(a.name.text, "B");
  EXPECT_EQ(a.at.row, 7);
  EXPECT_EQ(a.at.col, 8);
  EXPECT_FALSE(a.radius || a.moves || a.every || a.region || a.chases);
  a = single<AgentStmt>("agent B at (7,8) moves 4 every 2 steps radius 0.2 in yard chases R");
  EXPECT_EQ(a.moves, 4);
  EXPECT_EQ(a.every, 2u);
  EXPECT_EQ(a.radius, 0.2);
  ASSERT_TRUE(a.region && a.chases);
  EXPECT_EQ(a.region->text, "yard");
  EXPECT_EQ(a.region->range, rangeOf(1, 54, 57));
  EXPECT_EQ(a.chases->text, "R");
  EXPECT_EQ(single<AgentStmt>("agent B at (1,1) every 3").every, 3u);
  EXPECT_EQ(single<AgentStmt>("agent B at (1,1) every 1 step").every, 1u);

  EXPECT_EQ(errorOf("agent"), "expected an agent name after 'agent'");
  EXPECT_EQ(errorOf("agent B (1,1)"), "expected 'at' after the agent name");
  EXPECT_EQ(errorOf("agent B at (1,1) moves 5"), "'moves' must be 4 or 8");
  EXPECT_EQ(errorOf("agent B at (1,1) every 0"), "'every' must be a whole number of steps from 1 to 64");
  EXPECT_EQ(errorOf("agent B at (1,1) every 2.5"), "'every' must be a whole number of steps from 1 to 64");
  EXPECT_EQ(errorOf("agent B at (1,1) in"), "expected a region name after 'in'");
  EXPECT_EQ(errorOf("agent B at (1,1) chases"), "expected the robot's name after 'chases'");
  EXPECT_EQ(errorOf("agent B at (1,1) chase R"), "unknown option 'chase' for 'agent'; did you mean 'chases'?");
}

TEST(Parser, FactAndInput) {
  FactStmt f = single<FactStmt>("fact free(R)");
  EXPECT_EQ(atomText(f.atom), "free(R)");
  EXPECT_TRUE(f.atom.hasParens);
  EXPECT_EQ(f.atom.range, rangeOf(1, 6, 12));
  f = single<FactStmt>("fact docked");
  EXPECT_EQ(atomText(f.atom), "docked");
  EXPECT_FALSE(f.atom.hasParens);
  f = single<FactStmt>("fact at(O, (2,3))");
  ASSERT_EQ(f.atom.args.size(), 2u);
  EXPECT_EQ(f.atom.args[1].kind, Term::Kind::Cell);
  EXPECT_EQ(f.atom.args[1].cell.row, 2);
  EXPECT_EQ(f.atom.args[1].cell.col, 3);
  f = single<FactStmt>("fact reset()");
  EXPECT_TRUE(f.atom.hasParens);
  EXPECT_TRUE(f.atom.args.empty());
  InputStmt i = single<InputStmt>("input alarm");
  EXPECT_EQ(i.name.text, "alarm");

  EXPECT_EQ(errorOf("fact"), "expected a fact after 'fact'");
  EXPECT_EQ(errorOf("fact !free(R)"), "a fact cannot be negated (what is not stated is false)");
  EXPECT_EQ(errorOf("fact free(R"), "expected ',' or ')' after an argument of 'free'");
  EXPECT_EQ(errorOf("fact free(,)"), "expected a name or a cell after '('");
  EXPECT_EQ(errorOf("fact free(a,)"), "expected a name or a cell after ','");
  EXPECT_EQ(errorOf("input"), "expected an input name after 'input'");
  EXPECT_EQ(errorOf("input a b"), "unexpected 'b' at the end of the 'input' statement");
}

TEST(Parser, Action) {
  ActionStmt a = single<ActionStmt>(
      "action Pick(o, p)    pre free(R), at(R, p), at(o, p)   eff holding(R, o), !at(o, p), "
      "!free(R)  takes 1");
  EXPECT_EQ(a.name.text, "Pick");
  ASSERT_EQ(a.params.size(), 2u);
  EXPECT_EQ(a.params[0].text, "o");
  EXPECT_EQ(a.params[1].text, "p");
  EXPECT_EQ(literalsText(a.pre), "free(R) at(R,p) at(o,p)");
  EXPECT_EQ(literalsText(a.eff), "holding(R,o) !at(o,p) !free(R)");
  EXPECT_TRUE(a.emits.empty());
  EXPECT_EQ(a.takes, 1.0);
  EXPECT_EQ(a.takesRange.begin.col, 102u);
  EXPECT_EQ(a.eff[1].range, rangeOf(1, 75, 83));

  a = single<ActionStmt>("action MoveTo(p) pre - eff at(R, p)");
  EXPECT_TRUE(a.pre.empty());
  EXPECT_EQ(literalsText(a.eff), "at(R,p)");
  EXPECT_EQ(a.takes, 0.0);

  a = single<ActionStmt>("action TakeImage(p) pre at(R, p) emits image(p), shot takes 1.5 s");
  EXPECT_EQ(a.emits.size(), 2u);
  EXPECT_EQ(atomText(a.emits[0]), "image(p)");
  EXPECT_EQ(atomText(a.emits[1]), "shot");
  EXPECT_EQ(a.takes, 1.5);

  // Any clause order, '¬' for '!', glued seconds, no parameters.
  a = single<ActionStmt>("action Reset() takes 2s eff ¬busy pre busy");
  EXPECT_TRUE(a.params.empty());
  EXPECT_EQ(literalsText(a.pre), "busy");
  EXPECT_EQ(literalsText(a.eff), "!busy");
  EXPECT_EQ(a.takes, 2.0);
}

TEST(Parser, ActionErrors) {
  EXPECT_EQ(errorOf("action"), "expected an action name after 'action'");
  EXPECT_EQ(errorOf("action A pre -"), "expected '(' after the action name");
  EXPECT_EQ(errorOf("action A(p q) pre -"), "expected ',' or ')' after parameter 'p'");
  EXPECT_EQ(errorOf("action A(p,) pre -"), "expected a parameter name after ','");
  EXPECT_EQ(errorOf("action A(p, p) pre -"), "duplicate parameter 'p'");
  EXPECT_EQ(errorOf("action A(p) eff a"), "action 'A' has no 'pre' clause (write 'pre -' for none)");
  EXPECT_EQ(errorOf("action A(p) pre"), "expected a condition or '-' after 'pre'");
  EXPECT_EQ(errorOf("action A(p) pre a,"), "expected a condition after ','");
  EXPECT_EQ(errorOf("action A(p) pre - eff"), "expected an effect after 'eff'");
  EXPECT_EQ(errorOf("action A(p) pre - emits !e"), "an event cannot be negated (it holds only when emitted)");
  EXPECT_EQ(errorOf("action A(p) pre - emits"), "expected an event after 'emits'");
  EXPECT_EQ(errorOf("action A(p) pre - takes"), "expected a number of seconds after 'takes'");
  EXPECT_EQ(errorOf("action A(p) pre - takes -1"), "'takes' must not be negative");
  EXPECT_EQ(errorOf("action A(p) pre - takes 1m"), "unknown time unit 'm'; times are in seconds ('s')");
  EXPECT_EQ(errorOf("action A(p) pre - pre a"), "duplicate clause 'pre'");
  EXPECT_EQ(errorOf("action A(p) pre - ef a"), "unknown clause 'ef' for 'action'; did you mean 'eff'?");
}

TEST(Parser, Mission) {
  MissionStmt m = single<MissionStmt>("mission phi1:   G !RZ1 & G !RZ2 & F at(O, T)   # note");
  EXPECT_EQ(m.name.text, "phi1");
  EXPECT_EQ(m.text, "G !RZ1 & G !RZ2 & F at(O, T)");
  ASSERT_TRUE(m.formula);
  EXPECT_EQ(sexpr(*m.formula), "(& (& (G (! RZ1)) (G (! RZ2))) (F at(O,T)))");
  EXPECT_EQ(m.formula->range, rangeOf(1, 17, 44));

  EXPECT_EQ(errorOf("mission: F a"), "expected a mission name after 'mission'");
  EXPECT_EQ(errorOf("mission m F a"), "expected ':' after the mission name");
  EXPECT_EQ(errorOf("mission m:"), "expected a formula after ':'");
  EXPECT_EQ(errorOf("mission m: F a b"), "expected an operator before 'b'");
  EXPECT_EQ(errorOf("mission m: F a)"), "unmatched ')'");
  EXPECT_EQ(errorOf("mission m: F (a"), "expected ')'");
  EXPECT_EQ(errorOf("mission m: a & U"), "expected a formula after '&'");
}

TEST(Parser, MissionOverContinuationLines) {
  Parsed p = parseText(
      "mission m: G !RZ1 &     # stay out\n"
      "           G (alarm ->\n"
      "\n"
      "     F at(R, base))\n"
      "run\n");
  EXPECT_EQ(renderAll(p), "");
  ASSERT_EQ(p.result.statements.size(), 2u);
  const Statement& s = p.result.statements[0];
  const auto& m = std::get<MissionStmt>(s.body);
  EXPECT_EQ(m.text, "G !RZ1 & G (alarm -> F at(R, base))");
  EXPECT_EQ(sexpr(*m.formula), "(& (G (! RZ1)) (G (-> alarm (F at(R,base)))))");
  EXPECT_EQ(s.range, (SourceRange{{1, 1}, {4, 19}}));
  EXPECT_EQ(s.keywordRange, rangeOf(1, 1, 7));
  EXPECT_TRUE(std::holds_alternative<RunStmt>(p.result.statements[1].body));
  EXPECT_EQ(p.result.statements[1].range, rangeOf(5, 1, 3));
}

TEST(Parser, ContinuationAfterCommaAndInsideCells) {
  Parsed p = parseText(
      "action Pick(o,\n"
      "            p) pre free(R),\n"
      "                   at(R, p)\n"
      "obstacle (1,1) (1,\n"
      "  2)\n");
  EXPECT_EQ(renderAll(p), "");
  ASSERT_EQ(p.result.statements.size(), 2u);
  const auto& a = std::get<ActionStmt>(p.result.statements[0].body);
  EXPECT_EQ(a.params.size(), 2u);
  EXPECT_EQ(literalsText(a.pre), "free(R) at(R,p)");
  const auto& o = std::get<ObstacleCellsStmt>(p.result.statements[1].body);
  EXPECT_EQ(cellsText(o.cells), "(1,1) (1,2)");
}

TEST(Parser, Run) {
  RunStmt r = single<RunStmt>("run");
  EXPECT_EQ(r.bound, RunStmt::Bound::UntilDone);
  r = single<RunStmt>("run 40 s");
  EXPECT_EQ(r.bound, RunStmt::Bound::Seconds);
  EXPECT_EQ(r.amount, 40.0);
  EXPECT_EQ(r.amountRange, rangeOf(1, 5, 6));
  for (const char* text : {"run 2.5 sec", "run 2.5 seconds", "run 2.5s"}) {
    r = single<RunStmt>(text);
    EXPECT_EQ(r.bound, RunStmt::Bound::Seconds) << text;
    EXPECT_EQ(r.amount, 2.5) << text;
  }
  r = single<RunStmt>("run 400 ticks");
  EXPECT_EQ(r.bound, RunStmt::Bound::Ticks);
  EXPECT_EQ(r.amount, 400.0);
  EXPECT_EQ(single<RunStmt>("run 1 tick").bound, RunStmt::Bound::Ticks);
  r = single<RunStmt>("run 3 cycles");
  EXPECT_EQ(r.bound, RunStmt::Bound::Cycles);
  EXPECT_EQ(r.amount, 3.0);
  EXPECT_EQ(single<RunStmt>("run 1 cycle").bound, RunStmt::Bound::Cycles);

  EXPECT_EQ(errorOf("run 40"), "expected a unit after '40': 's', 'ticks' or 'cycles'");
  EXPECT_EQ(errorOf("run forever"), "expected a number after 'run'");
  EXPECT_EQ(errorOf("run 4 tiks"), "unknown unit 'tiks'; did you mean 'ticks'?");
  EXPECT_EQ(errorOf("run 4 years"),
            "unknown unit 'years'; expected 's', 'sec', 'seconds', 'tick', 'ticks', 'cycle' or 'cycles'");
  EXPECT_EQ(errorOf("run 0 s"), "the run length must be positive");
  EXPECT_EQ(errorOf("run 2.5 ticks"), "the number of ticks must be a whole number");
  EXPECT_EQ(errorOf("run 1.5 cycles"), "the number of cycles must be a whole number");
  EXPECT_EQ(errorOf("run 1 s 2"), "unexpected '2' at the end of the 'run' statement");
}

TEST(Parser, StepSetAt) {
  EXPECT_EQ(single<StepStmt>("step").ticks, 1);
  EXPECT_EQ(single<StepStmt>("step 25").ticks, 25);
  EXPECT_EQ(single<StepStmt>("step 3 ticks").ticks, 3);
  EXPECT_EQ(errorOf("step 0"), "the number of ticks must be at least 1");
  EXPECT_EQ(errorOf("step 1.5"), "the number of ticks must be a whole number");

  SetStmt s = single<SetStmt>("set alarm true");
  EXPECT_EQ(s.name.text, "alarm");
  EXPECT_TRUE(s.value);
  EXPECT_FALSE(s.atSeconds.has_value());
  EXPECT_FALSE(single<SetStmt>("set alarm false").value);
  EXPECT_EQ(errorOf("set alarm on"), "expected 'true' or 'false' after 'alarm'");
  EXPECT_EQ(errorOf("set"), "expected an input name after 'set'");

  for (const char* text : {"at 12 s set alarm true", "at 12 set alarm true", "at 12s set alarm true",
                           "at 12 seconds set alarm true"}) {
    s = single<SetStmt>(text);
    EXPECT_EQ(s.atSeconds, 12.0) << text;
    EXPECT_EQ(s.name.text, "alarm") << text;
    EXPECT_TRUE(s.value) << text;
  }
  EXPECT_EQ(single<SetStmt>("at 0.5 s set door false").atSeconds, 0.5);
  EXPECT_EQ(errorOf("at set alarm true"), "expected a time after 'at'");
  EXPECT_EQ(errorOf("at 12 s alarm true"), "expected 'set' after the time");
  EXPECT_EQ(errorOf("at -1 s set alarm true"), "the time must not be negative");
}

TEST(Parser, Show) {
  EXPECT_EQ(single<ShowStmt>("show world").what, ShowStmt::What::World);
  EXPECT_EQ(single<ShowStmt>("show facts").what, ShowStmt::What::Facts);
  EXPECT_EQ(single<ShowStmt>("show missions").what, ShowStmt::What::Missions);
  ShowStmt s = single<ShowStmt>("show bt phi1");
  EXPECT_EQ(s.what, ShowStmt::What::Bt);
  ASSERT_TRUE(s.name.has_value());
  EXPECT_EQ(s.name->text, "phi1");
  s = single<ShowStmt>("show winning phi2");
  EXPECT_EQ(s.what, ShowStmt::What::Winning);
  EXPECT_EQ(s.name->text, "phi2");
  EXPECT_FALSE(single<ShowStmt>("show world").name.has_value());
  s = single<ShowStmt>("show counter phi3");
  EXPECT_EQ(s.what, ShowStmt::What::Counter);
  EXPECT_EQ(s.name->text, "phi3");

  EXPECT_EQ(errorOf("show"),
            "expected what to show after 'show': 'world', 'bt', 'winning', 'counter', 'facts' or 'missions'");
  EXPECT_EQ(errorOf("show counter"), "expected a mission name after 'counter'");
  EXPECT_EQ(errorOf("show wrld"), "unknown 'show' target 'wrld'; did you mean 'world'?");
  EXPECT_EQ(errorOf("show bt"), "expected a mission name after 'bt'");
  EXPECT_EQ(errorOf("show winning"), "expected a mission name after 'winning'");
  EXPECT_EQ(errorOf("show world now"), "unexpected 'now' at the end of the 'show' statement");
}

TEST(Parser, Export) {
  ExportStmt e = single<ExportStmt>("export bt phi1 \"phi1.xml\"");
  EXPECT_EQ(e.what, ExportStmt::What::Bt);
  EXPECT_EQ(e.name->text, "phi1");
  EXPECT_EQ(e.path, "phi1.xml");
  EXPECT_EQ(e.pathRange, rangeOf(1, 16, 25));
  e = single<ExportStmt>("export world \"out/w.json\"");
  EXPECT_EQ(e.what, ExportStmt::What::World);
  EXPECT_FALSE(e.name.has_value());
  EXPECT_EQ(e.path, "out/w.json");
  e = single<ExportStmt>("export counter m \"m.jsonl\"");
  EXPECT_EQ(e.what, ExportStmt::What::Counter);
  EXPECT_EQ(e.name->text, "m");
  EXPECT_EQ(e.path, "m.jsonl");

  EXPECT_EQ(errorOf("export"), "expected 'bt', 'counter', 'world' or 'replay' after 'export'");
  EXPECT_EQ(errorOf("export counter"), "expected a mission name after 'counter'");
  EXPECT_EQ(errorOf("export tb phi1 \"x\""), "unknown 'export' target 'tb'; did you mean 'bt'?");
  EXPECT_EQ(errorOf("export bt phi1"), "expected a quoted file name after the mission name");
  EXPECT_EQ(errorOf("export bt phi1 phi1.xml"), "expected a quoted file name after the mission name");
  EXPECT_EQ(errorOf("export world"), "expected a quoted file name after 'world'");
  EXPECT_EQ(errorOf("export world \"\""), "the file name is empty");
}

TEST(Parser, Snapshot) {
  SnapshotStmt s = single<SnapshotStmt>("snapshot \"scene.png\"");
  EXPECT_EQ(s.path, "scene.png");
  EXPECT_EQ(s.width, 800);
  EXPECT_EQ(s.height, 600);
  EXPECT_FALSE(s.withWinning.has_value());
  EXPECT_EQ(s.view, SnapshotStmt::View::Top);
  EXPECT_FALSE(s.everySeconds.has_value());

  s = single<SnapshotStmt>("snapshot \"a.png\" size 640 480 with winning phi1 view 3d");
  EXPECT_EQ(s.width, 640);
  EXPECT_EQ(s.height, 480);
  EXPECT_EQ(s.withWinning->text, "phi1");
  EXPECT_EQ(s.view, SnapshotStmt::View::ThreeD);

  s = single<SnapshotStmt>("snapshot every 2 s \"f%04d.png\" view top size 10 20");
  EXPECT_EQ(s.everySeconds, 2.0);
  EXPECT_EQ(s.path, "f%04d.png");
  EXPECT_EQ(s.view, SnapshotStmt::View::Top);
  EXPECT_EQ(s.width, 10);
  EXPECT_EQ(single<SnapshotStmt>("snapshot every 0.5s \"f.png\"").everySeconds, 0.5);
  EXPECT_EQ(single<SnapshotStmt>("snapshot every 1 \"f.png\"").everySeconds, 1.0);

  EXPECT_EQ(errorOf("snapshot"), "expected a quoted file name after 'snapshot'");
  EXPECT_EQ(errorOf("snapshot every 2 s"), "expected a quoted file name after 's'");
  EXPECT_EQ(errorOf("snapshot every 0 s \"f.png\""), "'every' must be positive");
  EXPECT_EQ(errorOf("snapshot \"a.png\" size 640"), "expected the height after the width");
  EXPECT_EQ(errorOf("snapshot \"a.png\" size 0 5"), "the width must be at least 1");
  EXPECT_EQ(errorOf("snapshot \"a.png\" with phi1"), "expected 'winning' after 'with'");
  EXPECT_EQ(errorOf("snapshot \"a.png\" view side"), "expected 'top' or '3d' after 'view'");
  EXPECT_EQ(errorOf("snapshot \"a.png\" view 3"), "expected 'top' or '3d' after 'view'");
  EXPECT_EQ(errorOf("snapshot \"a.png\" sise 1 1"),
            "unknown option 'sise' for 'snapshot'; did you mean 'size'?");
}

TEST(Parser, CheckLoadHelpQuit) {
  EXPECT_EQ(single<CheckStmt>("check phi1").name.text, "phi1");
  EXPECT_EQ(single<LoadStmt>("load \"other.bts\"").path, "other.bts");
  EXPECT_EQ(single<LoadStmt>(":load \"other.bts\"").path, "other.bts");
  EXPECT_FALSE(single<HelpStmt>("help").topic.has_value());
  EXPECT_EQ(single<HelpStmt>("help world").topic->text, "world");   // a keyword
  EXPECT_EQ(single<HelpStmt>("help formulas").topic->text, "formulas");
  EXPECT_EQ(single<HelpStmt>(":help G").topic->text, "G");
  single<QuitStmt>("quit");
  single<QuitStmt>("exit");
  single<QuitStmt>(":quit");
  single<QuitStmt>(":exit");

  EXPECT_EQ(errorOf("check"), "expected a mission name after 'check'");
  EXPECT_EQ(errorOf("load other.bts"), "expected a quoted file name after 'load'");
  EXPECT_EQ(errorOf("quit now"), "unexpected 'now' at the end of the 'quit' statement");
  EXPECT_EQ(errorOf("exit 1"), "unexpected '1' at the end of the 'exit' statement");
  EXPECT_EQ(errorOf(":lod \"x\""), "unknown command ':lod'; did you mean ':load'?");
  EXPECT_EQ(errorOf(":frob"), "unknown command ':frob'; expected ':help', ':load' or ':quit'");
  EXPECT_EQ(errorOf(": help"), "expected ':help', ':load' or ':quit'");
}

TEST(Parser, KeywordRanges) {
  Parsed p = parseText("  :help world\n\tquit");
  ASSERT_EQ(p.result.statements.size(), 2u);
  EXPECT_EQ(p.result.statements[0].keywordRange, rangeOf(1, 3, 7));
  EXPECT_EQ(p.result.statements[0].range, rangeOf(1, 3, 13));
  EXPECT_EQ(p.result.statements[1].keywordRange, rangeOf(2, 2, 5));   // a tab is one column
}

TEST(Parser, UnknownStatements) {
  EXPECT_EQ(errorOf("wrold 7 by 9"), "unknown statement 'wrold'; did you mean 'world'?");
  EXPECT_EQ(errorOf("rn"), "unknown statement 'rn'; did you mean 'run'?");
  EXPECT_EQ(errorOf("mision m: F a"), "unknown statement 'mision'; did you mean 'mission'?");
  EXPECT_EQ(errorOf("World 7 by 9"), "unknown statement 'World'; did you mean 'world'?");
  EXPECT_EQ(errorOf("frobnicate"), "unknown statement 'frobnicate'");
  EXPECT_EQ(errorOf("(1,1)"), "expected a statement, found '('");
  EXPECT_EQ(errorOf("42"), "expected a statement, found '42'");
}

TEST(Parser, StatementsInOrderWithRanges) {
  Parsed p = parseText("world 2 by 2\n\n# c\nrobot R at (1,1)\nrun");
  EXPECT_EQ(renderAll(p), "");
  ASSERT_EQ(p.result.statements.size(), 3u);
  EXPECT_EQ(p.result.statements[0].range, rangeOf(1, 1, 12));
  EXPECT_EQ(p.result.statements[1].range, rangeOf(4, 1, 16));
  EXPECT_EQ(p.result.statements[2].range, rangeOf(5, 1, 3));
}

TEST(Parser, IncompleteInput) {
  auto incomplete = [](const std::string& text) { return parseText(text).result.incomplete; };
  EXPECT_TRUE(incomplete("mission m: G (a &"));
  EXPECT_TRUE(incomplete("robot R at (7,"));
  EXPECT_TRUE(incomplete("action A(p) pre a,"));
  EXPECT_TRUE(incomplete("load \"x"));
  EXPECT_FALSE(incomplete("mission m: G (a & b)"));
  EXPECT_FALSE(incomplete("mission m: G"));
  EXPECT_FALSE(incomplete("wrold"));
  // The unfinished statement is still an error, for scripts.
  Parsed p = parseText("mission m: G (a &");
  ASSERT_EQ(p.result.diagnostics.size(), 1u);
  EXPECT_EQ(p.result.diagnostics[0].message, "expected a formula after '&'");
  EXPECT_EQ(p.result.diagnostics[0].range, rangeOf(1, 18, 18));
}

TEST(Parser, Keywords) {
  const auto& s = statementKeywords();
  EXPECT_TRUE(std::is_sorted(s.begin(), s.end()));
  EXPECT_EQ(s.size(), 26u);
  EXPECT_EQ(s.front(), "action");
  EXPECT_EQ(s.back(), "world");
  const auto& all = allKeywords();
  EXPECT_TRUE(std::is_sorted(all.begin(), all.end()));
  EXPECT_EQ(std::adjacent_find(all.begin(), all.end()), all.end());
  for (std::string_view k : s) EXPECT_TRUE(std::binary_search(all.begin(), all.end(), k)) << k;
  for (std::string_view k : {"by", "cell", "moves", "box", "cylinder", "size", "yaw", "radius",
                             "speed", "pre", "eff", "emits", "takes", "ticks", "cycles", "bt",
                             "winning", "facts", "missions", "every", "with", "view", "top", "3d",
                             "true", "false", "steps", "chases", "in"})
    EXPECT_TRUE(std::binary_search(all.begin(), all.end(), k)) << k;
}

}  // namespace
}  // namespace btsynth::lang
