#pragma once
// Capturing what a command prints without hiding it. The text is handed back for the test to
// check and also written to the real stream afterwards, so ctest shows it with a failing test
// (`--output-on-failure`). A sanitizer report does not go through here: the sanitizer scripts
// send reports to files (log_path) that they print, so a report is never swallowed by a capture.
#include <functional>
#include <string>

namespace droplab::test {

struct Captured {
  int code = 0;
  std::string out, err;
};

// Runs `command` with stdout and stderr captured; returns its exit code and both texts.
Captured Capture(const std::function<int()>& command);

}  // namespace droplab::test
