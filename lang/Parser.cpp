// SPDX-License-Identifier: GPL-3.0-or-later
// The statement grammar (docs/language.md). One statement per line; each
// parse function below opens with the rule it implements.
#include "lang/Parser.h"

#include <array>
#include <cassert>

#include "lang/FormulaParser.h"
#include "lang/Keywords.h"
#include "lang/Lexer.h"
#include "lang/ParseContext.h"
#include "lang/Statements.h"
#include "lang/Terms.h"

namespace btsynth::lang {

namespace {

// The options of a statement that may come in any order, each at most once.
class OptionSet {
 public:
  OptionSet(std::string_view owner, std::string_view noun, std::vector<std::string_view> names)
      : owner_(owner), noun_(noun), names_(std::move(names)), first_(names_.size()) {}

  // The next option word, consumed; empty at the end of the statement.
  std::string_view next(ParseContext& cx);
  bool seen(std::string_view name) const;

 private:
  std::string_view owner_;
  std::string_view noun_;
  std::vector<std::string_view> names_;
  std::vector<SourceRange> first_;   // where each was given; line 0 until then
};

std::string_view OptionSet::next(ParseContext& cx) {
  if (cx.atStatementEnd()) return {};
  const Token& t = cx.peek();
  if (t.kind != TokenKind::Identifier)
    cx.failHere("unexpected " + cx.describe(t) + " in " + quoted(owner_) + "; expected " +
                quotedList(names_));
  for (size_t i = 0; i < names_.size(); ++i) {
    if (names_[i] != t.text) continue;
    if (first_[i].begin.valid()) {
      Diagnostic d = Diagnostic::error(t.range, "duplicate " + std::string(noun_) + " " +
                                                    quoted(t.text));
      d.withNote(first_[i], "first given here");
      cx.fail(std::move(d));
    }
    first_[i] = t.range;
    cx.advance();
    return names_[i];
  }
  std::string message = "unknown " + std::string(noun_) + " " + quoted(t.text) + " for " +
                        quoted(owner_);
  if (auto guess = closestWord(t.text, names_))
    message += "; did you mean " + quoted(*guess) + "?";
  else
    message += "; expected " + quotedList(names_);
  cx.failAt(t.range, std::move(message));
}

bool OptionSet::seen(std::string_view name) const {
  for (size_t i = 0; i < names_.size(); ++i)
    if (names_[i] == name) return first_[i].begin.valid();
  return false;
}

// A word out of a closed set ("world" after `show`), with a guess on a typo.
std::string unknownWord(std::string_view what, std::string_view word,
                        const std::vector<std::string_view>& choices) {
  std::string message = "unknown " + std::string(what) + " " + quoted(word);
  if (auto guess = closestWord(word, choices))
    return message + "; did you mean " + quoted(*guess) + "?";
  return message + "; expected " + quotedList(choices);
}

bool isSecondsWord(std::string_view w) {
  return w == "s" || w == "sec" || w == "seconds";
}

class StatementParser {
 public:
  explicit StatementParser(ParseContext& cx) : cx_(cx) {}
  Statement parseStatement();

 private:
  ParseContext& cx_;

  Name expectName(std::string message);
  std::string expectPath(std::string message, SourceRange& range);
  bool expectBool(const Name& after);
  double expectPositive(std::string_view option);
  // An optional seconds unit after a time, glued ("12s") or not ("12 s").
  void acceptSeconds(const Token& number);
  void expectEnd(std::string_view keyword);
  std::string joinedText(size_t first, size_t end) const;

  StatementBody parseWorld();
  StatementBody parseObstacle();
  StatementBody parseObstacleShape();
  StatementBody parseRegion();
  StatementBody parseSlippery();
  StatementBody parseRobot();
  StatementBody parseAgent();
  StatementBody parseObject();
  StatementBody parseFact();
  StatementBody parseInput();
  StatementBody parseAction();
  std::vector<Literal> parseLiterals(std::string_view noun);
  std::vector<Atom> parseEvents();
  StatementBody parseMission();
  StatementBody parseRemove();
  StatementBody parseCancel();
  StatementBody parseSave();
  StatementBody parseRun();
  StatementBody parseStep();
  StatementBody parseSet();
  StatementBody parseAt();
  StatementBody parseShow();
  StatementBody parseExport();
  StatementBody parseSnapshot();
  StatementBody parseCheck();
  StatementBody parseLoad();
  StatementBody parseHelp();
  StatementBody parseQuit();
};

Name StatementParser::expectName(std::string message) {
  const Token& t = cx_.expect(TokenKind::Identifier, std::move(message));
  return {std::string(t.text), t.range};
}

std::string StatementParser::expectPath(std::string message, SourceRange& range) {
  const Token& t = cx_.expect(TokenKind::String, std::move(message));
  const std::string& path = cx_.valueOf(t);
  if (path.empty()) cx_.failAt(t.range, "the file name is empty");
  range = t.range;
  return path;
}

bool StatementParser::expectBool(const Name& after) {
  if (cx_.acceptWord("true")) return true;
  if (cx_.acceptWord("false")) return false;
  cx_.failHere("expected 'true' or 'false' after " + quoted(after.text));
}

double StatementParser::expectPositive(std::string_view option) {
  const Token& t = expectNumber(cx_, "expected a number after " + quoted(option));
  if (t.number <= 0) cx_.failAt(t.range, quoted(option) + " must be positive");
  return t.number;
}

void StatementParser::acceptSeconds(const Token& number) {
  if (!number.suffix().empty()) {
    if (!isSecondsWord(number.suffix()))
      cx_.failAt(number.range, "unknown time unit " + quoted(number.suffix()) +
                                   "; times are in seconds ('s')");
    return;
  }
  if (cx_.check(TokenKind::Identifier) && isSecondsWord(cx_.peek().text)) cx_.advance();
}

void StatementParser::expectEnd(std::string_view keyword) {
  if (!cx_.atStatementEnd())
    cx_.failHere("unexpected " + cx_.describe(cx_.peek()) + " at the end of the " +
                 quoted(keyword) + " statement");
}

// The text of tokens [first, end) as written, one line at a time (so that
// comments and indentation of continuation lines drop out), lines joined
// by single spaces.
std::string StatementParser::joinedText(size_t first, size_t end) const {
  std::string text;
  std::string_view all = cx_.source().text();
  size_t i = first;
  while (i < end) {
    size_t j = i;
    while (j + 1 < end && cx_.tokenAt(j + 1).range.begin.line == cx_.tokenAt(i).range.begin.line)
      ++j;
    const Token& a = cx_.tokenAt(i);
    const Token& b = cx_.tokenAt(j);
    if (!text.empty()) text += ' ';
    text.append(all.substr(a.offset, b.offset + b.text.size() - a.offset));
    i = j + 1;
  }
  return text;
}

// statement ::= keyword ... | ':' ('help' | 'load' | 'quit' | 'exit') ...
Statement StatementParser::parseStatement() {
  static const std::vector<std::string_view> kAliases = {"help", "load", "quit", "exit"};
  const Token& first = cx_.peek();
  Statement stmt;
  std::string_view keyword;
  if (first.kind == TokenKind::Colon) {
    // `:help` and friends, for people used to other prompts.
    const Token& colon = cx_.advance();
    const Token& word = cx_.peek();
    bool glued = word.kind == TokenKind::Identifier && word.offset == colon.offset + 1;
    if (!glued) cx_.failAt(colon.range, "expected ':help', ':load' or ':quit'");
    SourceRange range = spanOf(colon.range, word.range);
    bool known = false;
    for (std::string_view a : kAliases) known = known || a == word.text;
    if (!known) {
      std::string message = "unknown command ':" + std::string(word.text) + "'";
      if (auto guess = closestWord(word.text, kAliases))
        message += "; did you mean ':" + std::string(*guess) + "'?";
      else
        message += "; expected ':help', ':load' or ':quit'";
      cx_.failAt(range, std::move(message));
    }
    cx_.advance();
    keyword = word.text;
    stmt.keywordRange = range;
  } else if (first.kind == TokenKind::Identifier) {
    const auto& keywords = statementKeywords();
    bool known = false;
    for (std::string_view k : keywords) known = known || k == first.text;
    if (!known) {
      std::string message = "unknown statement " + quoted(first.text);
      if (auto guess = closestWord(first.text, keywords))
        message += "; did you mean " + quoted(*guess) + "?";
      cx_.failAt(first.range, std::move(message));
    }
    cx_.advance();
    keyword = first.text;
    stmt.keywordRange = first.range;
  } else {
    // A statement's first token is never missing, so the error is at it
    // (failHere would put it after the previous line's last token).
    if (first.kind == TokenKind::Error) cx_.failAt(first.range, cx_.valueOf(first));
    cx_.failAt(first.range, "expected a statement, found " + cx_.describe(first));
  }

  using Rule = StatementBody (StatementParser::*)();
  // One rule per keyword of lang/Statements.def: a keyword whose parse
  // function is missing does not compile.
  static constexpr std::array<Rule, kStatementCount> kRules = {
#define STATEMENT(KEYWORD, RULE) &StatementParser::parse##RULE,
#include "lang/Statements.def"
  };
  for (size_t i = 0; i < kStatementCount; ++i) {
    if (kStatementKeywords[i] != keyword) continue;
    stmt.body = (this->*kRules[i])();
    stmt.range = spanOf(first.range, cx_.previous().range);
    return stmt;
  }
  assert(false && "statementKeywords() and lang/Statements.def disagree");
  cx_.failAt(first.range, "unknown statement " + quoted(keyword));
}

// world ::= 'world' INTEGER 'by' INTEGER {'cell' NUMBER | 'moves' ('4' | '8')}
StatementBody StatementParser::parseWorld() {
  WorldStmt w;
  w.rows = expectWholeNumber(cx_, "expected the number of rows after 'world'",
                             "the number of rows", 1);
  cx_.expectWord("by", "expected 'by' after the number of rows");
  w.cols = expectWholeNumber(cx_, "expected the number of columns after 'by'",
                             "the number of columns", 1);
  OptionSet options("world", "option", {"cell", "moves"});
  for (std::string_view o; !(o = options.next(cx_)).empty();) {
    if (o == "cell") {
      w.cell = expectPositive("cell");
    } else {
      const Token& t = expectNumber(cx_, "expected 4 or 8 after 'moves'");
      if (t.number != 4 && t.number != 8) cx_.failAt(t.range, "'moves' must be 4 or 8");
      w.moves = static_cast<int>(t.number);
    }
  }
  return w;
}

// obstacle ::= 'obstacle' [NAME '='] shape
// shape    ::= cells
//            | 'box' 'at' NUMBER NUMBER 'size' NUMBER NUMBER ['yaw' NUMBER]
//            | 'cylinder' 'at' NUMBER NUMBER 'radius' NUMBER
StatementBody StatementParser::parseObstacle() {
  std::optional<Name> name;
  if (cx_.check(TokenKind::Identifier) && cx_.peek(1).kind == TokenKind::Equals) {
    name = expectName("expected an obstacle name");
    cx_.advance();   // '='
  }
  StatementBody body = parseObstacleShape();
  if (auto* o = std::get_if<ObstacleCellsStmt>(&body)) o->name = name;
  if (auto* o = std::get_if<ObstacleBoxStmt>(&body)) o->name = name;
  if (auto* o = std::get_if<ObstacleCylinderStmt>(&body)) o->name = name;
  return body;
}

StatementBody StatementParser::parseObstacleShape() {
  if (cx_.acceptWord("box")) {
    ObstacleBoxStmt b;
    cx_.expectWord("at", "expected 'at' after 'box'");
    b.x = expectNumber(cx_, "expected the x coordinate after 'at'").number;
    b.y = expectNumber(cx_, "expected the y coordinate after the x coordinate").number;
    cx_.expectWord("size", "expected 'size' after the box position");
    const Token& w = expectNumber(cx_, "expected the width after 'size'");
    if (w.number <= 0) cx_.failAt(w.range, "the box width must be positive");
    const Token& h = expectNumber(cx_, "expected the height after the width");
    if (h.number <= 0) cx_.failAt(h.range, "the box height must be positive");
    b.width = w.number;
    b.height = h.number;
    OptionSet options("obstacle box", "option", {"yaw"});
    while (!options.next(cx_).empty())
      b.yawDeg = expectNumber(cx_, "expected an angle in degrees after 'yaw'").number;
    return b;
  }
  if (cx_.acceptWord("cylinder")) {
    ObstacleCylinderStmt c;
    cx_.expectWord("at", "expected 'at' after 'cylinder'");
    c.x = expectNumber(cx_, "expected the x coordinate after 'at'").number;
    c.y = expectNumber(cx_, "expected the y coordinate after the x coordinate").number;
    cx_.expectWord("radius", "expected 'radius' after the cylinder position");
    c.radius = expectPositive("radius");
    expectEnd("obstacle");
    return c;
  }
  if (cx_.check(TokenKind::Identifier))
    cx_.failAt(cx_.peek().range, unknownWord("obstacle kind", cx_.peek().text, {"box", "cylinder"}));
  if (!cx_.check(TokenKind::LParen))
    cx_.failHere("expected a cell '(row, col)', 'box' or 'cylinder' after 'obstacle'");
  ObstacleCellsStmt o;
  o.cells = parseCellList(cx_, "obstacle");
  expectEnd("obstacle");
  return o;
}

// region ::= 'region' NAME '=' cells
StatementBody StatementParser::parseRegion() {
  RegionStmt r;
  r.name = expectName("expected a region name after 'region'");
  cx_.expect(TokenKind::Equals, "expected '=' after the region name");
  r.cells = parseCellList(cx_, "=");
  expectEnd("region");
  return r;
}

// slippery ::= 'slippery' cells
StatementBody StatementParser::parseSlippery() {
  SlipperyStmt s;
  s.cells = parseCellList(cx_, "slippery");
  expectEnd("slippery");
  return s;
}

// robot ::= 'robot' NAME 'at' cell {'radius' NUMBER | 'speed' NUMBER}
StatementBody StatementParser::parseRobot() {
  RobotStmt r;
  r.name = expectName("expected a robot name after 'robot'");
  cx_.expectWord("at", "expected 'at' after the robot name");
  if (!cx_.check(TokenKind::LParen)) cx_.failHere("expected a cell '(row, col)' after 'at'");
  r.at = parseCell(cx_);
  OptionSet options("robot", "option", {"radius", "speed"});
  for (std::string_view o; !(o = options.next(cx_)).empty();) {
    if (o == "radius")
      r.radius = expectPositive("radius");
    else
      r.speed = expectPositive("speed");
  }
  return r;
}

// agent ::= 'agent' NAME 'at' cell { 'radius' NUMBER | 'moves' ('4' | '8')
//           | 'every' INT ['steps'] | 'in' NAME | 'chases' NAME }
StatementBody StatementParser::parseAgent() {
  AgentStmt a;
  a.name = expectName("expected an agent name after 'agent'");
  cx_.expectWord("at", "expected 'at' after the agent name");
  if (!cx_.check(TokenKind::LParen)) cx_.failHere("expected a cell '(row, col)' after 'at'");
  a.at = parseCell(cx_);
  OptionSet options("agent", "option", {"radius", "moves", "every", "in", "chases"});
  for (std::string_view o; !(o = options.next(cx_)).empty();) {
    if (o == "radius") {
      a.radius = expectPositive("radius");
    } else if (o == "moves") {
      const Token& t = expectNumber(cx_, "expected 4 or 8 after 'moves'");
      if (t.number != 4 && t.number != 8) cx_.failAt(t.range, "'moves' must be 4 or 8");
      a.moves = static_cast<int>(t.number);
    } else if (o == "every") {
      const Token& t = expectNumber(cx_, "expected a number of steps after 'every'");
      if (!t.whole || t.number < 1 || t.number > 64)
        cx_.failAt(t.range, "'every' must be a whole number of steps from 1 to 64");
      a.every = static_cast<uint32_t>(t.number);
      cx_.acceptWord("steps") || cx_.acceptWord("step");
    } else if (o == "in") {
      a.region = expectName("expected a region name after 'in'");
    } else {
      a.chases = expectName("expected the robot's name after 'chases'");
    }
  }
  return a;
}

// object ::= 'object' NAME 'at' cell
StatementBody StatementParser::parseObject() {
  ObjectStmt o;
  o.name = expectName("expected an object name after 'object'");
  cx_.expectWord("at", "expected 'at' after the object name");
  if (!cx_.check(TokenKind::LParen)) cx_.failHere("expected a cell '(row, col)' after 'at'");
  o.at = parseCell(cx_);
  expectEnd("object");
  return o;
}

// fact ::= 'fact' atom
StatementBody StatementParser::parseFact() {
  if (cx_.check(TokenKind::Not))
    cx_.failAt(cx_.peek().range, "a fact cannot be negated (what is not stated is false)");
  if (!atAtom(cx_)) cx_.failHere("expected a fact after 'fact'");
  FactStmt f;
  f.atom = parseAtom(cx_);
  expectEnd("fact");
  return f;
}

// input ::= 'input' NAME
StatementBody StatementParser::parseInput() {
  InputStmt i;
  i.name = expectName("expected an input name after 'input'");
  expectEnd("input");
  return i;
}

// action ::= 'action' NAME '(' [NAME {',' NAME}] ')' clause {clause}
// clause ::= 'pre' ('-' | literals) | 'eff' literals | 'emits' events
//          | 'takes' NUMBER ['s']
StatementBody StatementParser::parseAction() {
  ActionStmt a;
  a.name = expectName("expected an action name after 'action'");
  const Token& open = cx_.expect(TokenKind::LParen, "expected '(' after the action name");
  if (!cx_.check(TokenKind::RParen)) {
    for (;;) {
      Name p = expectName("expected a parameter name after " + cx_.describe(cx_.previous()));
      for (const Name& q : a.params) {
        if (q.text != p.text) continue;
        Diagnostic d = Diagnostic::error(p.range, "duplicate parameter " + quoted(p.text));
        d.withNote(q.range, "first declared here");
        cx_.fail(std::move(d));
      }
      a.params.push_back(std::move(p));
      if (cx_.accept(TokenKind::Comma)) continue;
      if (cx_.check(TokenKind::RParen)) break;
      cx_.failHere("expected ',' or ')' after parameter " + quoted(a.params.back().text),
                   open.range, "to match this '('");
    }
  }
  cx_.advance();
  // The clauses read best in the order pre, eff, emits, takes, but any
  // order is accepted: each says what it is.
  OptionSet clauses("action", "clause", {"pre", "eff", "emits", "takes"});
  for (std::string_view c; !(c = clauses.next(cx_)).empty();) {
    if (c == "pre") {
      if (!cx_.accept(TokenKind::Minus)) a.pre = parseLiterals("condition");
    } else if (c == "eff") {
      a.eff = parseLiterals("effect");
    } else if (c == "emits") {
      a.emits = parseEvents();
    } else {
      const Token& t = cx_.expect(TokenKind::Number, "expected a number of seconds after 'takes'");
      if (t.number < 0) cx_.failAt(t.range, "'takes' must not be negative");
      acceptSeconds(t);
      a.takes = t.number;
      a.takesRange = t.range;
    }
  }
  if (!clauses.seen("pre"))
    cx_.failAt(a.name.range,
               "action " + quoted(a.name.text) + " has no 'pre' clause (write 'pre -' for none)");
  return a;
}

// literals ::= literal {',' literal}     literal ::= ['!' | '¬'] atom
std::vector<Literal> StatementParser::parseLiterals(std::string_view noun) {
  std::vector<Literal> literals;
  do {
    Literal l;
    SourceRange begin = cx_.peek().range;
    l.negated = cx_.accept(TokenKind::Not);
    if (!atAtom(cx_)) {
      bool firstAfterPre = cx_.previous().text == "pre";
      cx_.failHere("expected " + std::string(noun == "effect" ? "an " : "a ") + std::string(noun) +
                   (firstAfterPre ? " or '-'" : "") + " after " + cx_.describe(cx_.previous()));
    }
    l.atom = parseAtom(cx_);
    l.range = spanOf(begin, l.atom.range);
    literals.push_back(std::move(l));
  } while (cx_.accept(TokenKind::Comma));
  return literals;
}

// events ::= atom {',' atom}
std::vector<Atom> StatementParser::parseEvents() {
  std::vector<Atom> events;
  do {
    if (cx_.check(TokenKind::Not))
      cx_.failAt(cx_.peek().range, "an event cannot be negated (it holds only when emitted)");
    if (!atAtom(cx_)) cx_.failHere("expected an event after " + cx_.describe(cx_.previous()));
    events.push_back(parseAtom(cx_));
  } while (cx_.accept(TokenKind::Comma));
  return events;
}

// mission ::= 'mission' NAME ':' formula
StatementBody StatementParser::parseMission() {
  MissionStmt m;
  m.name = expectName("expected a mission name after 'mission'");
  cx_.expect(TokenKind::Colon, "expected ':' after the mission name");
  size_t first = cx_.position();
  m.formula = parseFormulaToEnd(cx_);
  m.text = joinedText(first, cx_.position());
  return m;
}

// run ::= 'run' [NUMBER unit]
// unit ::= 's' | 'sec' | 'seconds' | 'tick' | 'ticks' | 'cycle' | 'cycles'
StatementBody StatementParser::parseRun() {
  RunStmt r;
  if (cx_.atStatementEnd()) return r;
  const Token& n = cx_.expect(TokenKind::Number, "expected a number after 'run'");
  std::string_view number = n.digits();
  std::string_view unit = n.suffix();
  SourceRange unitRange = n.range;
  if (unit.empty()) {
    if (!cx_.check(TokenKind::Identifier))
      cx_.failHere("expected a unit after " + quoted(number) + ": 's', 'ticks' or 'cycles'");
    unit = cx_.peek().text;
    unitRange = cx_.advance().range;
  }
  static const std::vector<std::string_view> kUnits = {"s",    "sec",   "seconds", "tick",
                                                       "ticks", "cycle", "cycles"};
  if (isSecondsWord(unit))
    r.bound = RunStmt::Bound::Seconds;
  else if (unit == "tick" || unit == "ticks")
    r.bound = RunStmt::Bound::Ticks;
  else if (unit == "cycle" || unit == "cycles")
    r.bound = RunStmt::Bound::Cycles;
  else
    cx_.failAt(unitRange, unknownWord("unit", unit, kUnits));
  if (n.number <= 0) cx_.failAt(n.range, "the run length must be positive");
  if (r.bound != RunStmt::Bound::Seconds && !n.whole)
    cx_.failAt(n.range, std::string(r.bound == RunStmt::Bound::Ticks ? "the number of ticks"
                                                                     : "the number of cycles") +
                            " must be a whole number");
  r.amount = n.number;
  r.amountRange = n.range;
  expectEnd("run");
  return r;
}

// step ::= 'step' [INTEGER ['tick' | 'ticks']]
StatementBody StatementParser::parseStep() {
  StepStmt s;
  if (cx_.atStatementEnd()) return s;
  s.ticks = expectWholeNumber(cx_, "expected a number of ticks after 'step'", "the number of ticks", 1);
  if (!cx_.acceptWord("ticks")) cx_.acceptWord("tick");
  expectEnd("step");
  return s;
}

// set ::= 'set' NAME ('true' | 'false')
StatementBody StatementParser::parseSet() {
  SetStmt s;
  s.name = expectName("expected an input name after 'set'");
  s.value = expectBool(s.name);
  expectEnd("set");
  return s;
}

// at ::= 'at' NUMBER ['s'] 'set' NAME ('true' | 'false')
StatementBody StatementParser::parseAt() {
  const Token& t = cx_.expect(TokenKind::Number, "expected a time after 'at'");
  if (t.number < 0) cx_.failAt(t.range, "the time must not be negative");
  acceptSeconds(t);
  cx_.expectWord("set", "expected 'set' after the time");
  SetStmt s;
  s.atSeconds = t.number;
  s.name = expectName("expected an input name after 'set'");
  s.value = expectBool(s.name);
  expectEnd("at");
  return s;
}

// show ::= 'show' ('world' | 'bt' NAME | 'winning' NAME | 'counter' NAME | 'facts' | 'missions')
StatementBody StatementParser::parseShow() {
  static const std::vector<std::string_view> kWhat = {"world", "bt", "winning", "counter", "facts",
                                                      "missions"};
  if (!cx_.check(TokenKind::Identifier))
    cx_.failHere("expected what to show after 'show': " + quotedList(kWhat));
  const Token& t = cx_.peek();
  ShowStmt s;
  if (t.text == "world") {
    s.what = ShowStmt::What::World;
  } else if (t.text == "bt") {
    s.what = ShowStmt::What::Bt;
  } else if (t.text == "winning") {
    s.what = ShowStmt::What::Winning;
  } else if (t.text == "counter") {
    s.what = ShowStmt::What::Counter;
  } else if (t.text == "facts") {
    s.what = ShowStmt::What::Facts;
  } else if (t.text == "missions") {
    s.what = ShowStmt::What::Missions;
  } else {
    cx_.failAt(t.range, unknownWord("'show' target", t.text, kWhat));
  }
  cx_.advance();
  if (s.what == ShowStmt::What::Bt || s.what == ShowStmt::What::Winning || s.what == ShowStmt::What::Counter)
    s.name = expectName("expected a mission name after " + quoted(t.text));
  expectEnd("show");
  return s;
}

// export ::= 'export' ('bt' | 'counter') NAME STRING | 'export' 'world' STRING
//          | 'export' 'replay' STRING ['with' 'winning' NAME]
StatementBody StatementParser::parseExport() {
  ExportStmt e;
  if (cx_.check(TokenKind::Identifier) && (cx_.peek().text == "bt" || cx_.peek().text == "counter")) {
    const std::string word(cx_.peek().text);
    cx_.advance();
    e.what = word == "bt" ? ExportStmt::What::Bt : ExportStmt::What::Counter;
    e.name = expectName("expected a mission name after '" + word + "'");
    e.path = expectPath("expected a quoted file name after the mission name", e.pathRange);
  } else if (cx_.acceptWord("world")) {
    e.what = ExportStmt::What::World;
    e.path = expectPath("expected a quoted file name after 'world'", e.pathRange);
  } else if (cx_.acceptWord("replay")) {
    e.what = ExportStmt::What::Replay;
    e.path = expectPath("expected a quoted file name after 'replay'", e.pathRange);
    if (cx_.acceptWord("with")) {
      cx_.expectWord("winning", "expected 'winning' after 'with'");
      e.name = expectName("expected a mission name after 'winning'");
    }
  } else if (cx_.check(TokenKind::Identifier)) {
    cx_.failAt(cx_.peek().range, unknownWord("'export' target", cx_.peek().text, {"bt", "counter", "world", "replay"}));
  } else {
    cx_.failHere("expected 'bt', 'counter', 'world' or 'replay' after 'export'");
  }
  expectEnd("export");
  return e;
}

// snapshot ::= 'snapshot' ['every' NUMBER ['s']] STRING
//              {'size' INTEGER INTEGER | 'with' 'winning' NAME | 'view' ('top' | '3d')}
StatementBody StatementParser::parseSnapshot() {
  SnapshotStmt s;
  if (cx_.acceptWord("every")) {
    const Token& t = cx_.expect(TokenKind::Number, "expected a number of seconds after 'every'");
    if (t.number <= 0) cx_.failAt(t.range, "'every' must be positive");
    acceptSeconds(t);
    s.everySeconds = t.number;
  }
  s.path = expectPath("expected a quoted file name after " + cx_.describe(cx_.previous()),
                      s.pathRange);
  OptionSet options("snapshot", "option", {"size", "with", "view"});
  for (std::string_view o; !(o = options.next(cx_)).empty();) {
    if (o == "size") {
      s.width = expectWholeNumber(cx_, "expected the width after 'size'", "the width", 1);
      s.height = expectWholeNumber(cx_, "expected the height after the width", "the height", 1);
    } else if (o == "with") {
      cx_.expectWord("winning", "expected 'winning' after 'with'");
      s.withWinning = expectName("expected a mission name after 'winning'");
    } else if (cx_.acceptWord("top")) {   // o == "view"
      s.view = SnapshotStmt::View::Top;
    } else if (cx_.check(TokenKind::Number) && cx_.peek().text == "3d") {
      // "3d" lexes as the number 3 with the word "d" glued to it.
      cx_.advance();
      s.view = SnapshotStmt::View::ThreeD;
    } else {
      cx_.failHere("expected 'top' or '3d' after 'view'");
    }
  }
  return s;
}

// check ::= 'check' NAME
StatementBody StatementParser::parseCheck() {
  CheckStmt c;
  c.name = expectName("expected a mission name after 'check'");
  expectEnd("check");
  return c;
}

// remove ::= 'remove' ( 'obstacle' (cells | NAME) | 'slippery' cells | 'object' NAME | 'fact' atom )
StatementBody StatementParser::parseRemove() {
  RemoveStmt r;
  if (cx_.acceptWord("obstacle")) {
    r.what = RemoveStmt::What::Obstacle;
    if (cx_.check(TokenKind::Identifier)) {
      r.name = expectName("expected an obstacle name or cells after 'obstacle'");
      expectEnd("remove");
      return r;
    }
    if (!cx_.check(TokenKind::LParen))
      cx_.failHere("expected a cell '(row, col)' or an obstacle's name after 'remove obstacle'");
    r.cells = parseCellList(cx_, "obstacle");
  } else if (cx_.acceptWord("slippery")) {
    r.what = RemoveStmt::What::Slippery;
    if (!cx_.check(TokenKind::LParen)) cx_.failHere("expected a cell '(row, col)' after 'remove slippery'");
    r.cells = parseCellList(cx_, "slippery");
  } else if (cx_.acceptWord("object")) {
    r.what = RemoveStmt::What::Object;
    r.name = expectName("expected an object name after 'remove object'");
  } else if (cx_.acceptWord("fact")) {
    r.what = RemoveStmt::What::Fact;
    if (!atAtom(cx_)) cx_.failHere("expected a fact after 'remove fact'");
    r.atom = parseAtom(cx_);
  } else if (cx_.check(TokenKind::Identifier)) {
    cx_.failAt(cx_.peek().range,
               unknownWord("thing to remove", cx_.peek().text, {"obstacle", "slippery", "object", "fact"}));
  } else {
    cx_.failHere("expected 'obstacle', 'slippery', 'object' or 'fact' after 'remove'");
  }
  expectEnd("remove");
  return r;
}

// save ::= 'save' STRING
StatementBody StatementParser::parseSave() {
  SaveStmt sv;
  sv.path = expectPath("expected a quoted file name after 'save'", sv.pathRange);
  expectEnd("save");
  return sv;
}

// cancel ::= 'cancel' NAME
StatementBody StatementParser::parseCancel() {
  CancelStmt c;
  c.name = expectName("expected a mission name after 'cancel'");
  expectEnd("cancel");
  return c;
}

// load ::= 'load' STRING
StatementBody StatementParser::parseLoad() {
  LoadStmt l;
  l.path = expectPath("expected a quoted file name after 'load'", l.pathRange);
  expectEnd("load");
  return l;
}

// help ::= 'help' [WORD]
StatementBody StatementParser::parseHelp() {
  HelpStmt h;
  if (cx_.check(TokenKind::Identifier)) {
    const Token& t = cx_.advance();
    h.topic = Name{std::string(t.text), t.range};
  }
  expectEnd("help");
  return h;
}

// quit ::= 'quit' | 'exit'
StatementBody StatementParser::parseQuit() {
  expectEnd(cx_.previous().text);
  return QuitStmt{};
}

}  // namespace

ParseResult parse(const SourceBuffer& source, const ParseLimits& limits) {
  ParseResult result;
  LexResult lexed = lex(source, limits, LexMode::Script);
  result.incomplete = lexed.incomplete;
  ParseContext cx(source, std::move(lexed), LexMode::Script, limits, result.diagnostics);
  StatementParser parser(cx);
  uint32_t errors = 0;
  while (!cx.atInputEnd()) {
    if (cx.accept(TokenKind::Newline)) continue;
    size_t start = cx.position();
    try {
      result.statements.push_back(parser.parseStatement());
      assert(cx.atStatementEnd() && "a statement rule stopped short of the line's end");
    } catch (const SyntaxError&) {
      // Resynchronise at the next statement: one error per statement, so a
      // mistake never cascades into errors about what follows it.
      cx.skipStatement(start);
      if (++errors > limits.maxErrors) {
        result.diagnostics.back() = Diagnostic::error(
            {}, "too many errors (more than " + std::to_string(limits.maxErrors) +
                    "), stopping now");
        break;
      }
    }
  }
  return result;
}

FormulaParseResult parseFormula(const SourceBuffer& source, const ParseLimits& limits) {
  FormulaParseResult result;
  LexResult lexed = lex(source, limits, LexMode::Formula);
  ParseContext cx(source, std::move(lexed), LexMode::Formula, limits, result.diagnostics);
  try {
    result.formula = parseFormulaToEnd(cx);
  } catch (const SyntaxError&) {
    result.formula = nullptr;
  }
  return result;
}

}  // namespace btsynth::lang
