#pragma once
// The session-script language (app/README.md), read and checked before anything runs: each
// line's command, its number of words and the form of its numbers, sizes and comparisons. What
// the words name (a widget, a case, a file) is checked when the line runs. A script with a
// mistake on line 50 is refused at once, not after 49 lines of simulation.
#include <istream>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/case/input_error.h"

namespace droplab {

struct ScriptLine {
  int number;                      // 1-based line in the file
  std::vector<std::string> words;  // quoted strings arrive without their quotes; never empty
};

// `wait frames=N` at most this many frames (about 9 hours of a 30 fps movie).
inline constexpr long kMaxWaitFrames = 1000000;

// Throws InputError "FILE:LINE: what" for the first line that is not a valid command.
// Blank and comment lines are left out of the result.
std::vector<ScriptLine> ParseScript(std::istream& in, const std::string& file);

// A screenshot size "WxH", both even and from 16 to 8192; false otherwise.
bool ParseScreenshotSize(const std::string& text, int& width, int& height);

}  // namespace droplab
