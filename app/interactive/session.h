#pragma once
// `droplab session`: runs the application with no display, driven by a script that uses the panels
// as a person would, through ImGui's mouse and keyboard input. The session runs in lock-step on
// simulated time: while playing, every frame advances the simulation by the frame interval (the
// case's output interval unless the Record panel changes it), so the same script gives the same
// frames. Script commands (one a line, # comments; labels in double quotes) are documented in
// app/README.md.
#include <functional>
#include <string>
#include <vector>

namespace droplab {

struct Frame;

struct SessionOptions {
  std::string script;
  std::string out = "out/session";     // where the files the script names are written
  std::vector<std::string> overrides;  // added to every `load` of the script
  int width = 1280, height = 720;      // of the frames, even
  // Called with every frame (droplab gui --session shows it in its window); false ends the
  // session as `quit` would.
  std::function<bool(const Frame&)> present;
};

// 0 when the script ran to its end or `quit`; 1 on a bad script, a widget not on screen or a
// failed expectation (the message names the script's file and line); 130 when stopped by Ctrl-C.
// A movie being recorded is closed and playable in every case.
int RunSession(const SessionOptions& options);

}  // namespace droplab
