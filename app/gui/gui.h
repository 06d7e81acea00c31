#pragma once
// `droplab gui` (README, "The window"): the application in a window, for teaching. The engine
// runs free in its thread while the window draws at the display's rate; the panels are those of
// sessions; the mouse zooms, pans and reads particles; keys drive the run. With --session it
// runs a session script in the window instead, in lock-step as `droplab session` does, with the
// same frames.
#include <string>
#include <vector>

namespace droplab {

struct GuiOptions {
  std::string case_path;  // empty: cases/wetting.toml
  int width = 1280, height = 720;
  bool fullscreen = false;
  bool play = false;                // start playing rather than paused
  std::string style = "particles";  // render/view.h
  std::vector<std::string> overrides;
  std::string session;  // a script: run it in the window
  std::string out = "out/session";
  int threads = 0;  // the engine's; 0: all cores but one (at least one), the window drawing on it
};

// 0 on quit; 1 on bad input, or when there is no display (the message names droplab session);
// 130 when stopped by Ctrl-C.
int RunGui(const GuiOptions& options);

}  // namespace droplab
