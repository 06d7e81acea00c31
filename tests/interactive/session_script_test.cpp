// The session-script reader refuses a bad line before anything runs, naming file and line.
#include "app/interactive/session_script.h"

#include <gtest/gtest.h>

#include <sstream>

namespace droplab {
namespace {

std::string Problem(const std::string& script) {
  std::istringstream in(script);
  try {
    ParseScript(in, "s.session");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(SessionScript, ReadsCommandsAndLeavesOutCommentsAndBlankLines) {
  std::istringstream in(
      "# a comment\nload cases/wetting.toml surface.contact_angle=45\n\n"
      "click \"Play\"  # trailing\nwait t=0.2e-3\nexpect \"Mode\" == phase\nquit\n");
  const std::vector<ScriptLine> lines = ParseScript(in, "s.session");
  ASSERT_EQ(lines.size(), 5u);
  EXPECT_EQ(lines[1].number, 4);
  EXPECT_EQ(lines[1].words, (std::vector<std::string>{"click", "Play"}));
  EXPECT_EQ(lines[3].words[3], "phase");
}

TEST(SessionScript, RefusesABadLineWithItsNumber) {
  struct Bad {
    const char* script;
    const char* message;
  };
  for (const Bad& b :
       {Bad{"load c\nfrobnicate\n", "s.session:2: unknown command 'frobnicate'"},
        Bad{"click \"Play\"\n", "s.session:1: no case loaded yet"},
        Bad{"load c\nclick \"Play\n", "s.session:2: unclosed quote"},
        Bad{"load c\nclick\n", "s.session:2: expected: click \"LABEL\""},
        Bad{"load c\ndrag \"Contact angle\" steep\n", "expected a number to drag to, got steep"},
        Bad{"load c\nwait t=soon\n", "wait t=: expected a time >= 0"},
        Bad{"load c\nwait frames=99999999999\n",
            "wait frames=: expected a whole number from 0 to 1000000"},
        Bad{"load c\nwait forever\n", "expected: wait t=SECONDS | wait frames=N | wait steady"},
        Bad{"load c\nscreenshot a.png 15x16\n", "screenshot size: expected WxH, even, 16 to 8192"},
        Bad{"load c\nexpect time ~ 3\n", "unknown comparison ~"},
        Bad{"load c\nexpect time < soon\n", "expected a number after <, got soon"},
        Bad{"load c\nrecord pause\n", "expected: record start FILE | record stop"},
        Bad{"load c\nshow panels maybe\n", "expected: show panels on|off"}}) {
    const std::string p = Problem(b.script);
    EXPECT_NE(p.find(b.message), std::string::npos) << b.script << " gave: " << p;
  }
}

}  // namespace
}  // namespace droplab
