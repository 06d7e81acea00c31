// The session-script reader refuses a bad line before anything runs, naming file and line.
#include "app/interactive/session_script.h"

#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <variant>
#include <vector>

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
  const auto& load = std::get<LoadCommand>(lines[0].command);
  EXPECT_EQ(load.case_path, "cases/wetting.toml");
  EXPECT_EQ(load.overrides, (std::vector<std::string>{"surface.contact_angle=45"}));
  EXPECT_EQ(lines[1].number, 4);
  EXPECT_EQ(std::get<ClickCommand>(lines[1].command).label, "Play");
  const auto& wait = std::get<WaitCommand>(lines[2].command);
  EXPECT_EQ(wait.until, WaitCommand::kTime);
  EXPECT_EQ(wait.time, 0.2e-3);
  const auto& expect = std::get<ExpectCommand>(lines[3].command);
  EXPECT_EQ(expect.name, "Mode");
  EXPECT_EQ(expect.op, ExpectCommand::kEqual);
  EXPECT_EQ(expect.against, ExpectCommand::kText);
  EXPECT_EQ(expect.value, "phase");
  EXPECT_TRUE(std::holds_alternative<QuitCommand>(lines[4].command));
}

// Numbers, sizes and comparisons arrive parsed, as the session runs them.
TEST(SessionScript, ParsesNumbersSizesAndComparisonsOnce) {
  std::istringstream in(
      "load c\ndrag \"Contact angle\" 120.5\nwait frames=7\nscreenshot a.png 320x180\n"
      "expect time >= mark\nexpect contact_length < 0.2e-3\nshow panels off\nrecord stop\n");
  const std::vector<ScriptLine> lines = ParseScript(in, "s.session");
  ASSERT_EQ(lines.size(), 8u);
  EXPECT_EQ(std::get<DragCommand>(lines[1].command).value, 120.5);
  EXPECT_EQ(std::get<WaitCommand>(lines[2].command).frames, 7);
  const auto& shot = std::get<ScreenshotCommand>(lines[3].command);
  EXPECT_EQ(shot.width, 320);
  EXPECT_EQ(shot.height, 180);
  const auto& mark = std::get<ExpectCommand>(lines[4].command);
  EXPECT_EQ(mark.op, ExpectCommand::kGreaterOrEqual);
  EXPECT_EQ(mark.against, ExpectCommand::kMark);
  const auto& below = std::get<ExpectCommand>(lines[5].command);
  EXPECT_EQ(below.op, ExpectCommand::kLess);
  EXPECT_EQ(below.number, 0.2e-3);
  EXPECT_FALSE(std::get<ShowPanelsCommand>(lines[6].command).on);
  EXPECT_FALSE(std::get<RecordCommand>(lines[7].command).start);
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
