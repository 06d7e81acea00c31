#pragma once
// The session-script language (app/README.md), read and checked before anything runs into typed
// commands: each line's command, its number of words and the form of its numbers, sizes and
// comparisons. What the words name (a widget, a case, a file) is checked when the line runs. A
// script with a mistake on line 50 is refused at once, not after 49 lines of simulation.
#include <istream>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

#include "app/case/input_error.h"

namespace droplab {

// `load CASE [KEY=VALUE]...`
struct LoadCommand {
  std::string case_path;
  std::vector<std::string> overrides;
};
// `click "LABEL"`
struct ClickCommand {
  std::string label;
};
// `set "LABEL" VALUE`: VALUE typed into the widget as written.
struct SetCommand {
  std::string label, value;
};
// `drag "LABEL" VALUE`
struct DragCommand {
  std::string label;
  double value = 0;
};
// `select "LABEL" "ITEM"`
struct SelectCommand {
  std::string label, item;
};
// `wait t=SECONDS`, `wait frames=N`, `wait steady`; `text` as written, for messages.
struct WaitCommand {
  enum Until { kTime, kFrames, kSteady } until = kSteady;
  double time = 0;
  long frames = 0;
  std::string text;
};
// `screenshot FILE [WxH]`; a size of 0 x 0: the frame itself.
struct ScreenshotCommand {
  std::string file;
  int width = 0, height = 0;
};
// `record start FILE`, `record stop`
struct RecordCommand {
  bool start = false;
  std::string file;
};
// `expect NAME OP VALUE`. VALUE is a number, `mark`, `frame` or (with ==) a widget's text;
// `value` as written, `number` when it is one.
struct ExpectCommand {
  enum Op { kEqual, kLess, kGreater, kLessOrEqual, kGreaterOrEqual } op = kEqual;
  enum Against { kNumber, kMark, kFrame, kText } against = kNumber;
  std::string name, op_text, value;
  double number = 0;
};
struct MarkCommand {};
// `show panels on|off`
struct ShowPanelsCommand {
  bool on = true;
};
struct QuitCommand {};

using ScriptCommand = std::variant<LoadCommand, ClickCommand, SetCommand, DragCommand,
                                   SelectCommand, WaitCommand, ScreenshotCommand, RecordCommand,
                                   ExpectCommand, MarkCommand, ShowPanelsCommand, QuitCommand>;

struct ScriptLine {
  int number;  // 1-based line in the file
  ScriptCommand command;
};

// `wait frames=N` at most this many frames (about 9 hours of a 30 fps movie).
inline constexpr long kMaxWaitFrames = 1000000;

// Throws InputError "FILE:LINE: what" for the first line that is not a valid command.
// Blank and comment lines are left out of the result.
std::vector<ScriptLine> ParseScript(std::istream& in, const std::string& file);

// A screenshot size "WxH", both even and from 16 to 8192; false otherwise.
bool ParseScreenshotSize(const std::string& text, int& width, int& height);

}  // namespace droplab
