// SPDX-License-Identifier: GPL-3.0-or-later
// `save` writes a script that rebuilds the session: loaded into a new
// session it shows the same world and facts, and saving that session again
// writes the same script (but for the time in its first line).
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "interpreter/session/Session.h"
#include "lang/Source.h"

namespace btsynth::interp {
namespace {

struct Prompt {
  std::ostringstream out, err;
  Session session{SessionOptions{}, out, err};
  std::string enter(const std::string& text) {
    out.str("");
    err.str("");
    EXPECT_EQ(session.runSource(lang::SourceBuffer("<stdin>", text)), RunStatus::Ok) << text << "\n" << err.str();
    return out.str();
  }
};

// What a new session cannot share with the saved one: the clock (the
// first line) and the path walked so far.
std::string withoutHistory(std::string view) {
  view = view.substr(view.find('\n') + 1);
  for (char& c : view)
    if (c == '+') c = '.';
  for (size_t walked; (walked = view.find(", walked ")) != std::string::npos;) {
    const size_t end = view.find(" moves", walked);
    view.erase(walked, end + 6 - walked);
  }
  return view;
}

std::string readAfterFirstLine(const std::filesystem::path& p) {
  std::ifstream f(p);
  std::string first, rest((std::istreambuf_iterator<char>(f)), {});
  return rest.substr(rest.find('\n') + 1);
}

TEST(Save, ALoadedSessionShowsTheSameWorldAndSavesTheSameScript) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("btsynth_save_" + std::to_string(getpid()));
  fs::create_directories(dir);
  Prompt a;
  a.enter(
      "world 5 by 6 moves 8\nobstacle (2,2) (2,3) (4,4)\nobstacle crate = box at 4.5 1.5 size 0.6 0.4 yaw 30\n"
      "obstacle pillar = cylinder at 1.5 4.5 radius 0.3\nobstacle wall = (5,3)..(5,4)\nregion RZ = (3,1)..(3,2)\n"
      "region T = (5,6)\nslippery (1,5)\ninput alarm\ninput door\nrobot R at (1,1) speed 2\nobject O at (5,1)\n"
      "action MoveTo(p) pre - eff at(R, p)\n"
      "action Pick(o, p) pre at(R, p), at(o, p) eff holding(R, o), !at(o, p)\n"
      "action Snap(p) pre at(R, p) emits image(p) takes 1.5\nfact ready(R)\nset door true\n"
      "mission a: G !RZ & F T\nmission b: G (alarm -> F T)\nrun 1.5 s\nat 20 s set alarm true\n");
  a.enter("save \"" + (dir / "a.bts").string() + "\"");
  const std::string worldA = a.enter("show world"), factsA = a.enter("show facts");

  Prompt b;
  b.enter("load \"" + (dir / "a.bts").string() + "\"");
  EXPECT_EQ(withoutHistory(b.enter("show world")), withoutHistory(worldA));
  EXPECT_EQ(withoutHistory(b.enter("show facts")), withoutHistory(factsA));
  b.enter("save \"" + (dir / "b.bts").string() + "\"");
  EXPECT_EQ(readAfterFirstLine(dir / "b.bts"), readAfterFirstLine(dir / "a.bts"));
  fs::remove_all(dir);
}

// With an agent: saved where its step ends, with its rules; the loaded
// session shows it there and solves the mission with it.
TEST(Save, AnAgentIsSavedWithItsRules) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("btsynth_save_agent_" + std::to_string(getpid()));
  fs::create_directories(dir);
  Prompt a;
  a.enter("world 4 by 6 moves 8\nregion yard = (3,1)..(4,6)\nregion T = (1,6)\nregion H = (2,1)\nrobot R at (1,1)\n"
          "agent B at (4,6) radius 0.25 moves 4 in yard chases R\naction MoveTo(p) pre - eff at(R, p)\n"
          "mission m: G F T & G F H\nrun 3.5 s\n");
  a.enter("save \"" + (dir / "a.bts").string() + "\"");
  const std::string worldA = a.enter("show world");
  EXPECT_NE(worldA.find("agent B at"), std::string::npos) << worldA;
  std::ifstream saved(dir / "a.bts");
  const std::string text((std::istreambuf_iterator<char>(saved)), {});
  EXPECT_NE(text.find(" radius 0.25 moves 4 in yard chases R\n"), std::string::npos) << text;
  Prompt b;
  const std::string loaded = b.enter("load \"" + (dir / "a.bts").string() + "\"");
  EXPECT_NE(loaded.find("realizable from"), std::string::npos) << loaded;
  EXPECT_EQ(withoutHistory(b.enter("show world")), withoutHistory(worldA));
  b.enter("save \"" + (dir / "b.bts").string() + "\"");
  EXPECT_EQ(readAfterFirstLine(dir / "b.bts"), readAfterFirstLine(dir / "a.bts"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace btsynth::interp
