#pragma once
// `droplab record`: the engine steps in its own thread and hands a snapshot at every exact frame
// time (k * frame-dt) to this thread, which renders it and encodes it.
#include <optional>
#include <string>
#include <vector>

#include "render/view.h"

namespace droplab {

struct RecordOptions {
  std::string case_path;
  std::vector<std::string> overrides;
  std::string mode = "phase", overlays = "interface,caption", png_dir, mp4_path;
  std::string style = "particles";  // render/view.h: "particles" or "smooth"
  int fps = 30, threads = 0, width = 1280, height = 720;
  double frame_dt = 0;  // 0: time.output_interval
  std::optional<WorldRect> zoom;
};

// Exit codes as for run: 0 done, 1 bad input (refused before the simulation starts),
// 3 blew up, 130 interrupted; the movie is closed and playable in every case but 1.
int Record(RecordOptions options);

}  // namespace droplab
