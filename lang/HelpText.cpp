// SPDX-License-Identifier: GPL-3.0-or-later
// The help topics. Each entry is the usage line(s), what the statement does,
// and examples that run as written (they follow LANGUAGE.md and the scripts
// in samples/). The index is generated from the same table, so a topic can
// never be missing from it.
#include "lang/HelpText.h"

#include <algorithm>
#include <array>

#include "lang/Statements.h"

namespace btsynth::lang {
namespace {

struct Topic {
  std::string_view name;
  bool statement;             // listed under "Statements" in the index
  std::string_view summary;   // one line for the index
  std::string_view body;      // the full text, ending in a newline
};

constexpr std::array kTopics = {
    Topic{"world", true, "declare the grid: rows, columns, cell size, 4 or 8 moves",
          R"~(world ROWS by COLS [cell SIDE] [moves 4|8]

  Declares the grid world: ROWS rows by COLS columns of square cells, SIDE
  metres wide (default 1.0). The robot moves between neighbouring cells:
  moves 4 (the default) allows up/down/left/right, moves 8 adds diagonals.
  Declare the world before anything that names a cell.

  Cells are written (row, col), 1-based, row 1 at the top, as the paper's S_ij.
  World frame: the origin is the outer corner of cell (ROWS, 1), x runs along
  the columns, y towards row 1, z up; the centre of cell (r, c) is
  ((c - 0.5) * SIDE, (ROWS - r + 0.5) * SIDE).

  A cell is free when the robot's footprint at its centre touches no obstacle;
  a move between free neighbours exists only when the footprint swept along
  it touches none.

  Examples:
    world 7 by 9
    world 10 by 10 cell 0.5 moves 8

  See also: obstacle, region, slippery, show world.
)~"},
    Topic{"obstacle", true, "block whole cells, or place a box or a cylinder in metres",
          R"~(obstacle [NAME =] CELLS...
obstacle [NAME =] box at X Y size W H [yaw DEG]
obstacle [NAME =] cylinder at X Y radius R

  Adds collision geometry to the world. The first form blocks whole cells;
  (r1,c1)..(r2,c2) is the rectangle of cells between the two corners. The
  other forms place free geometry, in metres in the world frame (see
  `help world`): a W by H box centred at (X, Y), turned by DEG degrees, or a
  cylinder of radius R. Any cell or move whose footprint touches an obstacle
  is unusable. A name lets `remove obstacle NAME` take it back.

  An obstacle may appear at any time: the running mission is re-planned
  from where the robot is (or stops at its next cell centre, failed with the
  reason, when it can no longer win), and every queued mission is solved
  again; a change that would make a queued mission unrealizable is refused.

  Examples:
    obstacle (2,2) (2,3) (5,4)..(5,6)
    obstacle box at 3.5 2.0 size 1.0 0.4
    obstacle crate = box at 3.5 2.0 size 1.0 0.4 yaw 30
    obstacle cylinder at 6.0 6.0 radius 0.45

  See also: remove, world, show world.
)~"},
    Topic{"remove", true, "take back an obstacle, slippery cells, an object or a fact",
          R"~(remove obstacle CELLS...
remove obstacle NAME
remove slippery CELLS...
remove object NAME
remove fact ATOM

  Takes back whole-cell obstacles on the cells given, an obstacle by the
  name it was declared with (every part of it), slippery cells, an object
  lying somewhere, or a fact that holds. Like every change, it re-plans the
  running mission and solves the queued ones again, or is refused and
  changes nothing. (To move a region or an object, declare it again.)

  Examples:
    remove obstacle (2,2)..(2,4)
    remove obstacle crate
    remove slippery (3,3)
    remove object O
    remove fact ready(R)

  See also: obstacle, slippery, object, fact, cancel.
)~"},
    Topic{"save", true, "write a script that rebuilds this session",
          R"~(save "FILE"

  Writes a script that rebuilds the session as it stands: the world, its
  obstacles (with their names), regions, slippery cells, inputs and their
  values (and changes still scheduled), the robot where it stands, objects
  where they lie, the action bank, the facts that hold, and the missions
  still to run (the running one first, then the queue), each as written.
  `btsynth FILE` or `load "FILE"` in a new session plans them from there.

  Examples:
    save "site.bts"

  See also: load, export.
)~"},
    Topic{"cancel", true, "drop a queued mission, or stop the running one",
          R"~(cancel MISSION

  A queued mission is dropped and never runs; the running one stops when
  the robot reaches its next cell centre. The missions after it are planned
  again from where the robot will then be.

  Examples:
    cancel patrol

  See also: mission, show missions.
)~"},
    Topic{"region", true, "name a set of cells (restricted zones, targets, waypoints)",
          R"~(region NAME = CELLS...

  Names a set of cells: single cells and (r1,c1)..(r2,c2) rectangles, as many
  as needed. A region name can be used in a mission formula as a bare atom
  (true while the robot is in it; only when there is one robot), in at(x,
  NAME) (true while robot or object x is in one of its cells), and as an
  action argument (MoveTo(T) goes to the region T). Declaring a region
  again redefines it: the missions that name it are planned again.

  Examples:
    region RZ1 = (5,2)
    region dock = (1,1)..(2,3) (7,7)
    mission stay_out: G !RZ1 & F at(R, dock)

  See also: mission, formulas.
)~"},
    Topic{"slippery", true, "cells where the environment may push a move astray",
          R"~(slippery CELLS...

  Marks cells as slippery: a move that starts in one of them may end in any
  free neighbour, and the environment picks which. Winning sets account for
  every choice the environment can make; during `run` the choices come from
  the seed (--seed N, default 1), so a run is reproducible.

  Examples:
    slippery (3,5)..(3,7)
    slippery (2,2) (4,4)

  See also: world, cli.
)~"},
    Topic{"robot", true, "place the robot: its cell, footprint radius and speed",
          R"~(robot NAME at CELL [radius R] [speed V]

  Places a robot at the centre of CELL. Its footprint is a cylinder of radius
  R metres, used for every collision test; it moves at V metres per second.
  Facts name the robot, as in at(R, p) or free(R).

  Examples:
    robot R at (7,1)
    robot R at (7,1) radius 0.3 speed 1.0

  See also: object, action, mission.
)~"},
    Topic{"agent", true, "add an agent the environment moves: free or chasing the robot",
          R"~(agent NAME at CELL [radius R] [moves 4|8] [every K steps] [in REGION]
      [chases ROBOT]

  Adds an agent that the environment moves (a person, a forklift, a beast).
  It steps while the robot does: each time the robot moves to a neighbouring
  cell or waits one step, the agent makes one move of its set (4 or 8
  neighbours, default the world's, or stays), on one step in K (default 1).
  `in REGION` keeps it inside a region's cells. Free (the default), it may
  take any allowed move, and missions must win whatever it does (runs draw
  its moves at random; --slides worst picks the most hurtful); `chases
  ROBOT` makes it step towards the robot in every coordinate where it is 2
  or more cells away. Its footprint is a cylinder of radius R metres
  (default 0.3): the robot must never touch it, so every mission keeps away
  from it by construction. Missions are solved
  as one game over the robot's and the agent's cells; one agent per world.
  G conjuncts may read it: at(B, p), near(R, B) (a king's move apart or one
  cell) and meets(R, B), e.g. G !near(R, B). With an agent, missions of G, F
  and G F conjuncts whose plans are moves are solved; other forms (responses,
  reactions, actions such as Pick) are reported UNDECIDED.

  Examples:
    agent B at (7,8) moves 8 every 2 steps chases R
    agent F at (3,1) moves 4 in aisle

  See also: robot, mission.
)~"},
    Topic{"object", true, "place an object that actions can pick and place",
          R"~(object NAME at CELL

  Places an object in a cell; at(NAME, p) is true while it is in cell or
  region p. Actions move objects by changing at(..) facts (see `help action`).
  Declaring an object again moves it there; `remove object NAME` takes it
  away.

  Examples:
    object O at (1,1)
    mission deliver: F at(O, T)

  See also: action, fact.
)~"},
    Topic{"fact", true, "state an initial fact, e.g. free(R)",
          R"~(fact ATOM

  States a fact that holds at the start. Facts persist until an action's
  effect negates them. The robot's and objects' at(..) facts come from their
  cells and need not be stated.

  Examples:
    fact free(R)
    fact charged(R)

  See also: action, show facts.
)~"},
    Topic{"input", true, "declare an environment-controlled proposition",
          R"~(input NAME

  Declares a proposition that the environment controls, initially false.
  Change it with `set`, now or at a scheduled time; missions react to it with
  G (NAME -> F s) or G (NAME -> X s).

  Examples:
    input alarm
    mission respond: G (alarm -> F at(R, base))
    at 12 s set alarm true

  See also: set, formulas.
)~"},
    Topic{"action", true, "add an action to the robot's bank: pre, eff, emits, takes",
          R"~(action NAME(PARAM, ...) pre LITERALS|- [eff LITERALS] [emits ATOMS] [takes SECONDS]

  Adds an action to the robot's action bank. `pre` lists the literals that
  must hold to start it (`-` for none); `eff` the facts it makes true, or
  false with `!`; `emits` the events that hold only at the instant it ends;
  `takes` how long it lasts in seconds (default 0).

  An action whose effect is at(ROBOT, p) is a motion: it moves the robot along
  its winning path to p. Parameters bind by matching effects against goals
  and preconditions against the current facts (Pick's p binds to where o is).

  Examples:
    action MoveTo(p)     pre -                             eff at(R, p)
    action Pick(o, p)    pre free(R), at(R, p), at(o, p)   eff holding(R, o), !at(o, p), !free(R)  takes 1
    action Place(o, t)   pre at(R, t), holding(R, o)       eff at(o, t), free(R), !holding(R, o)   takes 1
    action TakeImage(p)  pre at(R, p)                      emits image(p)                          takes 1

  See also: mission, show bt.
)~"},
    Topic{"mission", true, "declare an F-LTL mission: synthesized, checked and queued",
          R"~(mission NAME: FORMULA

  Declares a mission in Fragmented LTL (see `help formulas`) and streams it to
  the robot: its behavior tree is synthesized and its winning set computed at
  once. A mission whose winning set does not contain the robot's state is
  reported unrealizable, with the reason, and is not executed. Otherwise it is
  queued and runs after the missions before it; a running mission gives way
  to the next queued one once each of its sub-trees has succeeded at least
  once.

  Examples:
    mission phi1: G !RZ1 & G !RZ2 & F at(O, T)
    mission phi2: G !RZ1 & G !RZ2 & GF image(p1) & GF image(p2)
    mission react: G (alarm -> F at(R, base)) & GF at(R, p1)

  See also: formulas, run, show bt, show winning, check.
)~"},
    Topic{"run", true, "execute the queued missions, until done or for a bound",
          R"~(run
run N s | run N ticks | run N cycles

  Ticks the behavior trees of the queued missions. Plain `run` goes on until
  every queued mission is done (a mission with G F parts: one full cycle). The
  bounded forms stop after N seconds of simulated time, N ticks (a tick is
  0.1 s), or N completed G F cycles. At the prompt, Ctrl-C stops a run at the
  next tick.

  Examples:
    run
    run 40 s
    run 400 ticks
    run 3 cycles

  See also: step, set, check.
)~"},
    Topic{"step", true, "advance the simulation by N ticks (default 1)",
          R"~(step [N]

  Advances the simulation by N ticks (default 1); a tick is 0.1 s of simulated
  time. Useful to watch a mission closely with `show world` in between.

  Examples:
    step
    step 10
    show world

  See also: run.
)~"},
    Topic{"set", true, "change an input now, or at a scheduled time",
          R"~(set NAME true|false
at T s set NAME true|false

  Changes an input (see `help input`). The first form changes it now; the
  second at T seconds of simulated time, during a later run.

  Examples:
    set alarm true
    at 12 s set alarm true
    at 20 s set alarm false

  See also: input, run.
)~"},
    Topic{"show", true, "print the world, a behavior tree, a winning set, a counter-strategy, facts, missions",
          R"~(show world
show bt MISSION
show winning MISSION
show counter MISSION
show facts
show missions

  Prints part of the session: the grid with obstacles, regions and the robot;
  a mission's behavior tree; the cells of its winning set; for a mission
  reported unrealizable, the environment's answer: a run in which the robot
  does its best and the slides defeat it, and the checker's report on that
  run; the facts that hold now; the missions with their status.

  Examples:
    show world
    show bt phi1
    show winning phi1
    show counter phi1
    show facts
    show missions

  See also: export, snapshot.
)~"},
    Topic{"export", true, "write a behavior tree (XML, Graphviz), a counter-run (trace), the world (JSON) or a replay (HTML)",
          R"~(export bt MISSION "FILE"
export counter MISSION "FILE.jsonl"
export world "FILE.json"
export replay "FILE.html" [with winning MISSION]

  Writes a mission's behavior tree to FILE: BehaviorTree.CPP v4 XML when FILE
  ends in ".xml", a Graphviz graph when it ends in ".dot". `export counter`
  writes the losing run of an unrealizable mission (see `show counter`) as
  a trace: a lasso ends in a `loop` line (see `help trace`). `export world`
  writes the grid as JSON: the fields of the trace's world line (see `help
  trace`) plus every obstacle's geometry. `export replay` writes the run so
  far as one self-contained HTML page (no network): the world, the robot
  over time, a timeline to scrub, the events and, when the session was
  started with --trace-nodes, each tree with its node states; `with
  winning` adds that mission's winning set and Γ layers. `btsynth --replay
  TRACE.jsonl -o FILE.html` does the same from a saved trace. Relative
  paths are relative to the current directory.

  Examples:
    export bt phi1 "phi1.xml"
    export bt phi1 "phi1.dot"
    export world "world.json"
    export replay "run.html" with winning phi1

  See also: show bt, show world.
)~"},
    Topic{"snapshot", true, "render the scene off-screen to a PNG, once or during runs",
          R"~(snapshot "FILE" [size W H] [with winning MISSION] [view top|3d]
snapshot every N s "PATTERN" [size W H] [with winning MISSION] [view top|3d]

  Renders the scene off-screen (OSMesa or EGL, see --render in `help cli`) to
  a PNG file: W by H pixels (default 800 by 600), optionally shading a
  mission's winning set, seen from the top (the default) or in perspective.
  With `every N s`, a frame is rendered every N seconds of simulated time
  during later runs; PATTERN holds one number pattern such as %04d for the
  frame number.

  Examples:
    snapshot "scene.png"
    snapshot "phi1.png" size 1024 768 with winning phi1
    snapshot "scene3d.png" view 3d
    snapshot every 1 s "frames/f%04d.png"

  See also: show world, cli.
)~"},
    Topic{"check", true, "verify the executed trace against a mission",
          R"~(check MISSION

  Checks the trace executed so far against the mission's formula and reports
  whether it holds, so that a run can be verified rather than eyeballed.

  Examples:
    run
    check phi1

  See also: run, trace.
)~"},
    Topic{"load", true, "run another script in this session",
          R"~(load "FILE"

  Reads FILE and runs its statements in this session, as if they were typed
  here. Its errors name FILE and the line.

  Examples:
    load "world.bts"
    load "missions/patrol.bts"

  See also: cli.
)~"},
    Topic{"help", true, "this index, or the help for one statement or topic",
          R"~(help
help TOPIC

  Without a topic, lists every statement and topic; with one, prints its help.
  Topics are the statement keywords and: formulas, trace, cli.

  Examples:
    help
    help mission
    help formulas
)~"},
    Topic{"quit", true, "leave the session (exit status 0)",
          R"~(quit
exit

  Ends the session with exit status 0; `exit` is the same. In a script it
  stops the script and the scripts after it. At the prompt, Ctrl-D on an
  empty line does the same.

  Examples:
    quit
)~"},
    Topic{"formulas", false, "the F-LTL forms a mission may use, and their spellings",
          R"~(Mission formulas (Fragmented LTL)

  A mission is a conjunction (&) of these forms, where s and q are state
  formulas (atoms combined with ! & | and parentheses):

    G s             always s (safety)                      winning set
    G (q -> X s)    whenever q, s at the next step         winning set
    G (q -> G s)    once q, s forever after                winning set
    F s             s once (reachability)                  a one-time sub-tree
    G F s           s again and again (recurrence)         a repeating sub-tree
    G (q -> F s)    whenever q, s eventually (reaction)    a guarded, higher-priority sub-tree

  An atom is at(x, p) (robot or object x in cell or region p), a fact such as
  holding(R, O), an event such as image(p1), an input, or a bare region name
  (the robot is in it; only when there is one robot).

  Spellings: G F X ! & && | || -> ( ), [] for G, <> for F, GF for G F, true,
  false, and the symbols □ ◇ ○ ¬ ∧ ∨ →.

  A formula outside the fragment (F G p, p U q, a top-level |, ...) is an
  error that names the part that does not fit and lists these forms.

  Examples:
    mission phi1: G !RZ1 & G !RZ2 & F at(O, T)
    mission phi2: [] !RZ1 && []<> image(p1) && []<> image(p2)
    mission phi3: □ ¬RZ1 ∧ □◇ at(R, p1)
    mission guard: G (alarm -> F at(R, base)) & G (alarm -> X !RZ1)

  See also: mission, check.
)~"},
    Topic{"trace", false, "the event trace written by --trace FILE.jsonl",
          R"~(The event trace (--trace FILE.jsonl)

  With --trace, btsynth writes one JSON object a line, in the order things
  happen, flushed as they happen. Every line has "t" (simulated seconds) and
  "ev" (its kind):

    world      rows, cols, cell, moves, blocked, regions, slippery, tick,
               inputs, robots
    mission    name, formula, status, bt_nodes
    winning    mission, cells, realizable, reason (when not realizable)
    replan     mission, cause, realizable, cells, reason, queued (a change
               re-solved the mission)
    start      mission
    done       mission, cycles
    failed     mission, reason, after_change
    cancelled  mission, reason, after_change
    end        reason (done, amount, cap, interrupted), ticks
    action     robot, action, status (start / success / failure), halted
    move       robot, from, to, intended
    cell       robot, cell
    fact       fact, value
    emit       event
    input      name, value
    collision  robot, with (should never appear)
    error      message

  The full contract is docs/trace-format.md.
  Atoms are written as in the language with one space after each comma, e.g.
  "at(O, T)"; cells as [r,c] in cell fields and (r,c) inside atoms.

  Example:
    btsynth --trace run.jsonl paper_scenario1.bts
    {"t":0.0,"ev":"world","rows":7,"cols":9,...}

  See also: cli, check.
)~"},
    Topic{"cli", false, "the btsynth command line, exit codes, prompt keys",
          R"~(The command line

  btsynth                    the prompt when stdin is a terminal, else runs
                             the script read from stdin
  btsynth FILE.bts ...       runs the scripts in order, in one session
  btsynth -i FILE.bts        runs the script, then stays at the prompt
  btsynth -e 'STATEMENTS'    runs statements given on the command line
                             (repeatable; mixes with files, in order)
  btsynth -                  runs the script read from stdin

  Options:
    --trace FILE.jsonl       write the event trace (help trace)
    --seed N                 seed of the environment's choices (default 1)
    --timing                 print how long each phase took
    --render auto|osmesa|egl the off-screen renderer for snapshot
    --help, --version

  Exit status: 0 success or quit; 1 an error in a script (message on stderr)
  or a file that cannot be read; 2 a usage error.

  At the prompt: Enter runs a complete statement and shows `...>` while it is
  unfinished; Tab completes keywords and names; Up/Down walk the history
  (kept in $XDG_STATE_HOME/btsynth/history); Ctrl-C discards the line or
  stops a running computation; Ctrl-D on an empty line leaves.

  Environment: NO_COLOR (non-empty: no colour), XDG_STATE_HOME, HOME.

  Example:
    btsynth --seed 7 --trace run.jsonl world.bts missions.bts
)~"},
};

constexpr std::array<std::pair<std::string_view, std::string_view>, 7> kAliases = {{
    {"at", "set"},     // at T s set NAME VALUE
    {"exit", "quit"},
    {"formula", "formulas"},
    {"ltl", "formulas"},
    {"fltl", "formulas"},
    {"command-line", "cli"},
    {"options", "cli"},
}};

// Every statement keyword has a topic of its own, listed as a statement, or
// an alias of one: a statement added to lang/Statements.def without help
// does not compile.
constexpr bool everyStatementHasHelp() {
  for (std::string_view keyword : kStatementKeywords) {
    std::string_view name = keyword;
    for (const auto& [alias, target] : kAliases)
      if (name == alias) name = target;
    bool found = false;
    for (const Topic& t : kTopics) found = found || (t.name == name && t.statement && !t.body.empty());
    if (!found) return false;
  }
  return true;
}
static_assert(everyStatementHasHelp(), "a keyword of lang/Statements.def has no help topic");

// ... and every statement topic is a keyword.
constexpr bool everyStatementTopicIsAKeyword() {
  for (const Topic& t : kTopics) {
    bool found = !t.statement;
    for (std::string_view keyword : kStatementKeywords) found = found || t.name == keyword;
    if (!found) return false;
  }
  return true;
}
static_assert(everyStatementTopicIsAKeyword(), "a statement topic that is no keyword of lang/Statements.def");

const Topic* findTopic(std::string_view name) {
  for (const auto& [alias, target] : kAliases)
    if (name == alias) name = target;
  for (const Topic& t : kTopics)
    if (t.name == name) return &t;
  return nullptr;
}

}  // namespace

std::optional<std::string> helpText(std::string_view topic) {
  if (const Topic* t = findTopic(topic)) return std::string(t->body);
  return std::nullopt;
}

std::string helpIndex() {
  std::string out = "Statements (help NAME for details and examples):\n";
  auto line = [&out](const Topic& t) {
    out += "  ";
    out += t.name;
    out.append(t.name.size() < 10 ? 10 - t.name.size() : 1, ' ');
    out += t.summary;
    out += '\n';
  };
  for (const Topic& t : kTopics)
    if (t.statement) line(t);
  out += "Other topics:\n";
  for (const Topic& t : kTopics)
    if (!t.statement) line(t);
  return out;
}

const std::vector<std::string_view>& helpTopics() {
  static const std::vector<std::string_view> topics = [] {
    std::vector<std::string_view> v;
    for (const Topic& t : kTopics) v.push_back(t.name);
    std::sort(v.begin(), v.end());
    return v;
  }();
  return topics;
}

}  // namespace btsynth::lang
